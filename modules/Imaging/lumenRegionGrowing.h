#ifndef lumenRegionGrowing_h
#define lumenRegionGrowing_h

#include "lumenImagingProgress.h"
#include "lumenNeighbourhood.h"
#include "lumenVoxelGrid.h"

#include <vtkSmartPointer.h>

#include <cstddef>
#include <vector>

class vtkImageData;

namespace lumen
{
/** How region growing decides that a voxel belongs to the region. */
enum class GrowingCriterion
{
  /** A fixed intensity range [Lower, Upper]. */
  Range,
  /**
   * A confidence interval, as ITK's ConfidenceConnectedImageFilter: the mean m and standard
   * deviation s of the voxels within InitialRadius voxels (a cube) of the seeds give the
   * interval [m - Multiplier s, m + Multiplier s]; the region grown with it gives new m and s
   * (over the region), and so on for Iterations rounds. Each interval is widened to include
   * every seed's own value, so the region is never empty.
   */
  Confidence
};

struct RegionGrowingParameters
{
  /** At least one; index or world (mm) positions. A seed outside the image is an error. */
  std::vector<SeedPoint> Seeds;
  Connectivity Neighbours = Connectivity::Faces6;
  GrowingCriterion Criterion = GrowingCriterion::Range;
  /** Range: the closed intensity range. A seed whose value lies outside it is an error. */
  double Lower = 0.0;
  double Upper = 0.0;
  /** Confidence: the interval's half-width in standard deviations (> 0, ITK's default 2.5). */
  double Multiplier = 2.5;
  /** Confidence: rounds of re-estimation after the first growth (0..100, ITK's default 4). */
  int Iterations = 4;
  /** Confidence: half-size in voxels of the cube around each seed for the first estimate. */
  int InitialRadius = 1;
  /** The value written into the region (1..255); 0 elsewhere. */
  int Label = 1;
};

struct RegionGrowingResult
{
  /** uint8 on the image's grid. */
  vtkSmartPointer<vtkImageData> Labels;
  /** The interval of the last growth (for Range, the range itself). */
  double Lower = 0.0;
  double Upper = 0.0;
  std::size_t Voxels = 0;
};

/**
 * Grows a connected region from seed points: a flood fill (breadth first, 6- or
 * 26-connected) over the voxels whose value lies in the criterion's interval. Any scalar type.
 * Throws lumen::Error for no seeds, a seed outside the image, an empty or inverted range, a
 * seed outside a Range, or parameters outside the documented bounds; lumen::Cancelled when the
 * progress callback asks to stop.
 */
RegionGrowingResult GrowRegion(vtkImageData* image, const RegionGrowingParameters& parameters,
  const ImagingProgress& progress = {});
}

#endif
