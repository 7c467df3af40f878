#ifndef lumenGaussianDerivatives_h
#define lumenGaussianDerivatives_h

#include "lumenImagingProgress.h"
#include "lumenVoxelGrid.h"

#include <array>
#include <vector>

namespace lumen
{
/**
 * Correlation weights of a sampled Gaussian of standard deviation `sigmaVoxels` (order 0) or
 * of its first or second derivative (order 1, 2), over [-r, r] with r = ceil(4 sigma), r >= 1.
 * The weights are corrected so that the discrete filter is exact on polynomials: order 0 sums
 * to 1; order 1 gives 1 on f(t) = t; order 2 sums to 0 and gives 1 on f(t) = t²/2. Derivatives
 * are per voxel; divide by spacing^order for per mm. Throws lumen::Error for sigma <= 0 or above
 * 1000 voxels.
 */
std::vector<double> GaussianKernel(double sigmaVoxels, int order);

/**
 * Gaussian derivatives of a volume at one scale, honouring anisotropic spacing: σ is in mm and
 * becomes σ / spacing voxels along each axis, and a derivative of order n along an axis is per
 * mm^n. Separable: the constructor filters along k (z) for the orders up to `maxOrderZ` (own
 * code, in parallel over slices), and Slice() filters each slice along i and j with OpenCV's
 * sepFilter2D. Borders are reflected (the edge voxel repeated, OpenCV's BORDER_REFLECT).
 */
class GaussianDerivativeFilter
{
public:
  GaussianDerivativeFilter(const std::vector<float>& values, const VoxelGrid& grid, double sigma,
    int maxOrderZ, const ProgressStage& stage);

  /**
   * Writes ∂^(ox+oy+oz) (G_σ * f) / ∂x^ox ∂y^oy ∂z^oz at slice k (nx * ny floats, row-major
   * with i fastest) to `out`. oz must not exceed the constructor's maxOrderZ; each order ≤ 2.
   */
  void Slice(int k, int ox, int oy, int oz, float* out) const;

  const VoxelGrid& Grid() const { return this->Grid_; }

private:
  VoxelGrid Grid_;
  std::array<std::vector<double>, 3> KernelX, KernelY;
  std::vector<std::vector<float>> AlongZ; // per z order
};
}

#endif
