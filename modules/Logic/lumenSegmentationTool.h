#ifndef lumenSegmentationTool_h
#define lumenSegmentationTool_h

#include "lumenImagingProgress.h"
#include "lumenLabelEditModel.h"
#include "lumenVoxelGrid.h"

#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

class vtkImageData;

namespace lumen
{
/** The main window's segmentation tools: one per modules/Imaging operation. */
enum class SegmentationOperation
{
  Threshold,
  Window,
  Grow,
  Vesselness,
  Dilate,
  Erode,
  Open,
  Close,
  FillHoles,
  Components,
  KeepLargest,
  RemoveIslands,
  Split
};

/** lumen-segment's name of the operation ("threshold", "grow", "keep-largest", ...). */
const char* ToString(SegmentationOperation operation);
/** Every operation, in the order of the enum. */
std::vector<SegmentationOperation> SegmentationOperations();
/** Whether the operation works on the image (else on a segment of the label map). */
bool TakesImage(SegmentationOperation operation);
/** Whether it needs seeds (grow; split needs seeds of two segments or more). */
bool TakesSeeds(SegmentationOperation operation);

/**
 * One tool run's parameters; each operation reads the fields its lumen-segment options set
 * (docs/segmentation.md) and ignores the others.
 */
struct SegmentationToolParameters
{
  SegmentationOperation Operation = SegmentationOperation::Threshold;
  double Lower = 0.0;          // threshold, grow (range), vesselness (intensity range)
  double Upper = 0.0;          //
  double Center = 0.0;         // window
  double Width = 0.0;          //
  bool Confidence = false;     // grow: confidence interval instead of [Lower, Upper]
  double Multiplier = 2.5;     // grow (confidence)
  int Iterations = 4;          // grow (confidence)
  int InitialRadius = 1;       // grow (confidence)
  bool Connectivity26 = false; // grow, components, keep-largest, remove-islands, split
  std::vector<double> Scales{ { 1.0, 2.0, 3.0 } }; // vesselness, mm
  double C = 0.0;                                  // vesselness (0: automatic)
  double ResponseThreshold = 0.05;                 // vesselness: voxels whose response exceeds this
  double Radius = 1.0;                             // dilate, erode, open, close: mm
  bool Box = false;                                // ... a box instead of a ball
  int Count = 1;                                   // keep-largest, components
  double MinimumVolume = 10.0;                     // remove-islands: mm³
  double GradientScale = 1.0;                      // split: mm
};

/** What a tool works on, taken from the model before the run (so it may run on a thread). */
struct SegmentationToolInput
{
  vtkSmartPointer<vtkImageData> Image;
  /** uint8 0/1: the source segment's voxels (label operations, split's mask). */
  vtkSmartPointer<vtkImageData> Source;
  /** World seeds; each seed's Label is its segment id (split), 1 for grow. */
  std::vector<SeedPoint> Seeds;
  /**
   * The image's value range (window clips to it), taken by MakeToolInput on the calling thread:
   * VTK caches a range in the array, so computing it on a worker while the GUI reads the same
   * image would race. Empty (low > high): the run computes it.
   */
  std::array<double, 2> Range{ { 1.0, 0.0 } };
};

/** A tool's result. */
struct SegmentationToolResult
{
  /**
   * uint8: a binary mask (non-zero = in) for ApplyMask; for split the segment id of each voxel
   * of the mask (uint16 when an id exceeds 255), for ApplyLabels; for components the rank of
   * each component (uint16), for SplitComponents.
   */
  vtkSmartPointer<vtkImageData> Result;
  /** One line for the status bar ("grow: 1234 voxels, interval [250, 600]"). */
  std::string Summary;
};

/**
 * The input of a run against the model's current state: the image, the mask of segment
 * `source` (label operations and split; 0 means every labelled voxel), and the model's seeds
 * (grow takes every seed, split each with its segment). Throws lumen::Error when the model has
 * no image, or the operation lacks seeds it needs.
 */
SegmentationToolInput MakeToolInput(
  const LabelEditModel& model, SegmentationOperation operation, std::uint16_t source);

/**
 * Runs one operation through modules/Imaging (the functions lumen-segment calls): threshold,
 * window (clipped to the image's range), grow, vesselness (response > ResponseThreshold and
 * value in [Lower, Upper]), dilate/erode/open/close, fill holes, components, keep largest,
 * remove islands (MinimumVolume in mm³), split. Progress and lumen::Cancelled as in Imaging;
 * lumen::Error for bad parameters. Touches nothing but its input, so it may run on a worker
 * thread.
 */
SegmentationToolResult RunSegmentationTool(const SegmentationToolParameters& parameters,
  const SegmentationToolInput& input, const ImagingProgress& progress = {});

/**
 * Puts a result into the model as the operation calls for: split through ApplyLabels,
 * components through SplitComponents (parameters.Count new segments from `source`), every
 * other operation through ApplyMask into `target` by `mode`. One undo step named after the
 * operation. Returns the number of voxels that changed.
 */
std::size_t ApplyToolResult(LabelEditModel& model, const SegmentationToolParameters& parameters,
  const SegmentationToolResult& result, std::uint16_t target, std::uint16_t source, ApplyMode mode);
}

#endif
