#ifndef lumenPresetLibrary_h
#define lumenPresetLibrary_h

#include "lumenPreset.h"

#include <string>
#include <vector>

namespace lumen
{
/**
 * Finds presets by name in the preset directories: $LUMEN_PRESET_PATH (colon-separated), then
 * the shipped presets, ShippedResourceDirectory("presets") (<prefix>/share/lumen/presets beside
 * the executable's bin folder; the source tree's resources/presets for the build tree).
 * A name ending in .json, or containing a '/', is read as a file instead.
 */
class PresetLibrary
{
public:
  PresetLibrary();
  /** Searches only these directories (tests use this). */
  explicit PresetLibrary(std::vector<std::string> directories);

  /** Shipped preset names, sorted, without the .json suffix. */
  std::vector<std::string> Names() const;
  /** The preset of that name or file; throws lumen::Error listing the known names otherwise. */
  Preset Load(const std::string& nameOrFile) const;

private:
  std::vector<std::string> Dirs;
};

/**
 * The file of a segment table: a name without '/' and without the .json suffix is a shipped
 * table in ShippedResourceDirectory("segments") ("phantom-vessels"); anything else is a path.
 */
std::string SegmentTablePath(const std::string& nameOrFile);
}

#endif
