#ifndef lumenDICOMGeometry_h
#define lumenDICOMGeometry_h

#include "lumenDICOMSeries.h"

#include <array>
#include <string>
#include <vector>

namespace lumen
{
/**
 * The stack geometry of a series, from its frames' ImagePositionPatient (IPP) and
 * ImageOrientationPatient (IOP):
 * - the slice normal is the cross product of the IOP row and column vectors;
 * - frames are ordered by IPP projected on the normal (ties: InstanceNumber, then file order);
 *   frames at one position (to 1e-3 mm) are duplicates: the first is kept, each is reported;
 * - neighbour distances are measured along the normal, never taken from SliceThickness;
 * - spacing is uneven when a distance differs from the median by more than 1 % (and 0.01 mm);
 *   a distance of about k times the median (k >= 2, to 10 %) reports k - 1 missing slices;
 * - the stack is tilted (sheared, e.g. gantry tilt) when a slice's IPP is displaced within the
 *   slice plane, relative to the first, by more than 1 % of a pixel; the angle is that of the
 *   line from the first to the last IPP to the normal.
 * A series without positions keeps its file and frame order (InstanceNumber for single-frame
 * files), with a z spacing of SpacingBetweenSlices, else SliceThickness, else 1 mm, and says so.
 * Throws lumen::Error when orientation vectors are degenerate.
 */
struct DICOMStackGeometry
{
  bool HasPositions = false;
  std::vector<size_t> Order; // indices into the series' frames, in stack order
  std::array<double, 3> Row{ { 1, 0, 0 } };
  std::array<double, 3> Column{ { 0, 1, 0 } };
  std::array<double, 3> Normal{ { 0, 0, 1 } };
  std::array<double, 3> FirstPosition{ { 0, 0, 0 } };
  std::vector<double> NormalPositions;               // per ordered frame, mm along Normal
  std::vector<std::array<double, 2>> InPlaneOffsets; // per ordered frame, mm along Row, Column
  std::vector<double> Distances;                     // neighbour distances along Normal
  double ColumnSpacing = 1.0;                        // mm between columns (x)
  double RowSpacing = 1.0;                           // mm between rows (y)
  double DefaultSliceSpacing = 1.0;                  // mm, when there are no positions
  bool Uneven = false;
  bool Tilted = false;
  double TiltDegrees = 0.0;
  int MissingSlices = 0;
  int Duplicates = 0;
  std::vector<std::string> Warnings;
};

DICOMStackGeometry AnalyzeDICOMStack(const DICOMSeries& series);

/** The voxel grid a stack is loaded onto, in LPS patient coordinates. */
struct DICOMGrid
{
  std::array<int, 3> Dimensions{ { 0, 0, 0 } };
  std::array<double, 3> Spacing{ { 1, 1, 1 } };
  std::array<double, 3> Origin{ { 0, 0, 0 } };
  std::array<double, 9> Direction{ { 1, 0, 0, 0, 1, 0, 0, 0, 1 } }; // row-major, columns = axes
  bool Resample = false; // false: voxel (i, j, k) is pixel (i, j) of ordered frame k
  // With Resample, the grid in the stack frame: offsets along Row and Column of voxel (0, 0, 0)
  // from the first frame's IPP, and its position along Normal.
  double RowOffset = 0.0;
  double ColumnOffset = 0.0;
  double NormalStart = 0.0;
};

/**
 * The grid for a stack of `columns` x `rows` frames: the frames as they are when they are
 * evenly spaced and not tilted; otherwise, following `options`, a resampled grid (uneven: a
 * uniform step no larger than the smallest distance, fitted so that the first and last frames lie
 * on grid planes; tilt: the normal as third axis and the in-plane extent grown to hold every
 * frame) or the frames kept (mean spacing; a sheared third axis). Adds what it chose to warnings.
 */
DICOMGrid ChooseDICOMGrid(const DICOMStackGeometry& geometry, int columns, int rows,
  const DICOMLoadOptions& options, std::vector<std::string>& warnings);
}

#endif
