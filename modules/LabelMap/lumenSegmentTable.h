#ifndef lumenSegmentTable_h
#define lumenSegmentTable_h

#include "lumenPreset.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace lumen
{
/**
 * One segment of a label map: the voxels whose label is Id. Its intensity transfer function is
 * a preset restricted to the keys that classify a sample (color, opacity, gradient_opacity,
 * scalar_opacity_unit_distance, shade); lighting coefficients, blend and interpolation stay the
 * scene's.
 */
struct Segment
{
  std::uint16_t Id = 1; // 1..65535; 0 is "unlabelled" and takes the volume's own function
  std::string Name;
  std::array<double, 3> Color{ { 1.0, 1.0, 1.0 } }; // the segment's display colour (lists, MPR)
  bool Visible = true;
  Preset TransferFunction;
};

/** The segments of a label map, in file order, with unique ids. */
struct SegmentTable
{
  std::string Name;
  std::string Description;
  std::vector<Segment> Segments;

  /** The segment with that id, or nullptr. */
  const Segment* Find(std::uint16_t id) const;
  Segment* Find(std::uint16_t id);
};

/**
 * Parses a segment table (the `--segments` file; docs/label-maps.md):
 *
 *     {"name": "...", "description": "...", "segments": [
 *       {"id": 3, "name": "vessel", "color": [1, 0.2, 0.2], "visible": true,
 *        "transfer_function": {"color": [[v, r, g, b], ...], "opacity": [[v, a], ...],
 *          "gradient_opacity": [[g, a], ...], "scalar_opacity_unit_distance": 1, "shade": true}}]}
 *
 * The transfer function uses the preset format's keys and rules (ParsePreset). Unknown keys are
 * errors at every level, as are ids outside 1..65535, duplicate ids and preset keys that do not
 * belong to a segment. `source` names the text in messages; every error names it (malformed
 * JSON, nesting deeper than jsoncpp's 1000 levels, a segment's transfer function). The text may
 * hold at most MaximumSegmentTableBytes, and each transfer function the preset limits
 * (lumenPreset.h). Throws lumen::Error.
 */
SegmentTable ParseSegmentTable(const std::string& json, const std::string& source);

/**
 * The size limit of a segment table's text: 16 MiB (lumenTextFile.h), room for tens of thousands
 * of segments (a shipped table is a few KB).
 */
constexpr std::size_t MaximumSegmentTableBytes = std::size_t(16) << 20;

/**
 * Reads and parses a segment table file (lumen::ReadTextFile: a regular file of at most
 * MaximumSegmentTableBytes); throws lumen::Error naming the file.
 */
SegmentTable ReadSegmentTableFile(const std::string& path);

/** JSON that ParseSegmentTable reads back to an equal table. */
std::string WriteSegmentTable(const SegmentTable& table);

/** Writes WriteSegmentTable's text to a file; throws lumen::Error when it cannot. */
void WriteSegmentTableFile(const SegmentTable& table, const std::string& path);
}

#endif
