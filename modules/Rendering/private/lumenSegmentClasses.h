#ifndef lumenSegmentClasses_h
#define lumenSegmentClasses_h

#include "lumenClassifier.h"
#include "lumenLabelField.h"
#include "lumenSegmentTable.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class vtkImageData;

namespace lumen
{
/**
 * The label part of a frame that every Lumen mapper shares: a label map on the volume's grid,
 * its segment table, and what the integration core classifies with (lumenLabelField.h).
 *
 * Prepare checks the map (one-component uint8 or uint16 point scalars with the volume's
 * dimensions), keeps its labels as uint16 voxels and which ids occur (re-read only when the map
 * or its scalars change), builds the transfer function of each visible segment whose id occurs
 * into a Classifier over the volume's range (kept until the table or the volume's data change;
 * a segment no voxel holds is never looked up and gets no tables), corrects each for the sample
 * distance over its own unit distance, and maps every label id to its class: 0 for label 0 and
 * ids without a segment (the volume's own tables), i + 1 for segment i, LabelField::Hidden for a
 * hidden segment. A class needs the gradient when it shades or has gradient opacity; the field's
 * AnyGradient counts visible classes only, so hidden segments cost no gradient work.
 *
 * The tables cost TableBytes(entries) each (24 bytes per entry of the volume's table, which has
 * up to 65536 entries: 1.5 MiB for 16-bit data, 6 KiB for 8-bit; plus 16 KiB with gradient
 * opacity). Prepare refuses, before allocating, segments in use whose tables would exceed
 * MaximumTableBytes (1 GiB) together.
 *
 * The mappers keep their own rules on which blends and classifications labels combine with.
 */
class SegmentClasses
{
public:
  /** Sets the map (nullptr: no labels). Returns whether it changed. */
  bool SetLabelMap(vtkImageData* labels);
  vtkImageData* GetLabelMap() const;
  /** Sets the segment table; every call counts as a change. */
  void SetSegments(const SegmentTable& table);
  const SegmentTable& GetSegments() const { return this->Segments; }

  /**
   * Readies the field for a frame with the volume's `dims`, its tables `volume` (class 0, shaded
   * when `shade`), its scalar range and integer-ness as Classifier::Build takes them, `dataTime`
   * (the volume's modification time: the segments' tables follow its range), the sample distance
   * in mm (0: leave the correction to CorrectFor) and the lookup. Returns an empty string, or the
   * error (the field is then unusable).
   */
  std::string Prepare(const int dims[3], const Classifier& volume, bool shade,
    const double range[2], bool integer, vtkMTimeType dataTime, double sampleDistance,
    LabelField::Lookup lookup);

  /** Corrects each segment's opacity for a sample distance in mm over its own unit distance. */
  void CorrectFor(double sampleDistance);

  /** What one segment's tables take for a volume table of `entries` entries (see above). */
  static std::size_t TableBytes(int entries, bool gradientOpacity);
  /** The most the segments' tables may take together: 1 GiB. */
  static constexpr std::size_t MaximumTableBytes = std::size_t(1) << 30;

  const LabelField& GetField() const { return this->Field; }
  /** The labels, uint16 per voxel (x fastest). */
  const std::vector<std::uint16_t>& GetVoxels() const { return this->Voxels; }
  /** Bumped whenever Prepare re-reads the label voxels. */
  unsigned long GetVoxelsVersion() const { return this->VoxelsVersion; }
  /** Bumped whenever the labels, the classes or their tables change. */
  unsigned long GetVersion() const { return this->Version; }
  /**
   * The classes, 0 the volume's and i + 1 segment i's (valid after a successful Prepare); a class
   * whose segment no voxel holds has no tables.
   */
  const std::vector<LabelClass>& GetClasses() const { return this->Classes; }
  /** The class of each label id below its size (larger ids are class 0). */
  const std::vector<std::uint32_t>& GetClassOf() const { return this->ClassOf; }

private:
  vtkSmartPointer<vtkImageData> LabelMap;
  SegmentTable Segments;
  unsigned long SegmentsVersion = 0;

  std::vector<std::uint16_t> Voxels;
  vtkImageData* VoxelSource = nullptr;
  vtkMTimeType VoxelTime = 0;
  unsigned long VoxelsVersion = 0;

  // Built for the visible segments in use only (null: not built).
  std::string BuildTablesInUse(int entries, const double range[2], bool integer);

  std::vector<std::uint8_t> Present; // per label id: whether a voxel holds it
  std::vector<std::unique_ptr<Classifier>> SegmentTables;
  unsigned long TablesSegmentsVersion = 0;
  vtkMTimeType TablesDataTime = 0;
  bool TablesBuilt = false;
  std::vector<LabelClass> Classes;
  std::vector<std::uint32_t> ClassOf;
  LabelField Field;
  unsigned long Version = 0;
};
}

#endif
