#ifndef lumenSegmentationMetrics_h
#define lumenSegmentationMetrics_h

#include "lumenVoxelGrid.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lumen
{
/** Agreement of a segmentation with a reference mask on the same grid. */
struct SegmentationAgreement
{
  /** 2 |A ∩ B| / (|A| + |B|); 1 when both are empty. */
  double Dice = 0.0;
  /**
   * Mean symmetric surface distance in mm: the surface voxels of each mask (foreground voxels
   * with a 6-neighbour that is background or outside the image) each contribute their distance
   * to the nearest surface voxel centre of the other, averaged over both surfaces together.
   * +infinity when exactly one mask is empty; 0 when both are.
   */
  double MeanSurfaceDistance = 0.0;
  /** The largest of those distances (the Hausdorff distance between the surfaces), mm. */
  double HausdorffDistance = 0.0;
  std::size_t Voxels = 0;          // |A|
  std::size_t ReferenceVoxels = 0; // |B|
};

/** Compares two masks (non-zero is foreground) on one grid; distances through the exact EDT. */
SegmentationAgreement CompareSegmentations(const std::vector<std::uint8_t>& segmentation,
  const std::vector<std::uint8_t>& reference, const VoxelGrid& grid);
}

#endif
