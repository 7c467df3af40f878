#ifndef lumenDistanceTransform_h
#define lumenDistanceTransform_h

#include "lumenImagingProgress.h"
#include "lumenVoxelGrid.h"

#include <cstdint>
#include <vector>

namespace lumen
{
/**
 * The exact squared Euclidean distance in mm² from each voxel centre to the nearest voxel
 * centre where `feature` is non-zero, honouring anisotropic spacing (Felzenszwalb and
 * Huttenlocher's lower envelope of parabolas, one pass per axis, in parallel over lines).
 * Without any feature voxel every distance is +infinity. Only voxels inside the grid count:
 * the outside of the image is neither feature nor background.
 */
std::vector<float> SquaredDistanceTransform(
  const std::vector<std::uint8_t>& feature, const VoxelGrid& grid, const ProgressStage& stage);
}

#endif
