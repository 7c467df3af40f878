#ifndef lumenSegmentClasses_h
#define lumenSegmentClasses_h

#include "lumenClassifier.h"
#include "lumenLabelField.h"
#include "lumenSegmentTable.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <cstdint>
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
 * dimensions), keeps its labels as uint16 voxels (re-read only when the map or its scalars
 * change), builds each segment's transfer function into a Classifier over the volume's range
 * (rebuilt only when the table or the volume's data change), corrects each for the sample
 * distance over its own unit distance, and maps every label id to its class: 0 for label 0 and
 * ids without a segment (the volume's own tables), i + 1 for segment i, LabelField::Hidden for a
 * hidden segment. A class needs the gradient when it shades or has gradient opacity; the field's
 * AnyGradient counts visible classes only, so hidden segments cost no gradient work.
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

  const LabelField& GetField() const { return this->Field; }
  /** The labels, uint16 per voxel (x fastest). */
  const std::vector<std::uint16_t>& GetVoxels() const { return this->Voxels; }
  /** Bumped whenever Prepare re-reads the label voxels. */
  unsigned long GetVoxelsVersion() const { return this->VoxelsVersion; }
  /** Bumped whenever the labels, the classes or their tables change. */
  unsigned long GetVersion() const { return this->Version; }
  /** The classes, 0 the volume's and i + 1 segment i's (valid after a successful Prepare). */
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

  std::vector<Classifier> SegmentTables;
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
