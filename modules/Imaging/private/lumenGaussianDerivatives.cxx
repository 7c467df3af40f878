#include "lumenGaussianDerivatives.h"

#include "lumenError.h"
#include "lumenParallelFor.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
// Reflects an index into [0, n): -1 -> 0, n -> n - 1 (the edge repeated), as BORDER_REFLECT.
int Reflect(int i, int n)
{
  if (n == 1)
  {
    return 0;
  }
  const int period = 2 * n;
  i %= period;
  if (i < 0)
  {
    i += period;
  }
  return i < n ? i : period - 1 - i;
}
}

std::vector<double> lumen::GaussianKernel(double sigmaVoxels, int order)
{
  if (!(sigmaVoxels > 0.0) || order < 0 || order > 2)
  {
    throw Error("Gaussian kernel: sigma must be positive and the order 0, 1 or 2");
  }
  if (sigmaVoxels > 1000.0)
  {
    throw Error("Gaussian kernel: a scale of " + std::to_string(sigmaVoxels) +
      " voxels is too large (at most 1000)");
  }
  const int r = std::max(1, static_cast<int>(std::ceil(4.0 * sigmaVoxels)));
  std::vector<double> w(2 * r + 1);
  const double s2 = sigmaVoxels * sigmaVoxels;
  for (int t = -r; t <= r; ++t)
  {
    const double g = std::exp(-0.5 * t * t / s2);
    // Correlation weights: sum_t f(x + t) w(t) is the derivative of the smoothed f at x.
    w[t + r] = order == 0 ? g : order == 1 ? t * g / s2 : (t * t / s2 - 1.0) * g / s2;
  }
  if (order == 0)
  {
    double sum = 0.0;
    for (double v : w)
      sum += v;
    for (double& v : w)
      v /= sum;
  }
  else if (order == 1)
  {
    double moment = 0.0;
    for (int t = -r; t <= r; ++t)
      moment += t * w[t + r];
    for (double& v : w)
      v /= moment;
  }
  else
  {
    double sum = 0.0;
    for (double v : w)
      sum += v;
    const double mean = sum / static_cast<double>(w.size());
    for (double& v : w)
      v -= mean;
    double moment = 0.0;
    for (int t = -r; t <= r; ++t)
      moment += 0.5 * t * t * w[t + r];
    for (double& v : w)
      v /= moment;
  }
  return w;
}

lumen::GaussianDerivativeFilter::GaussianDerivativeFilter(const std::vector<float>& values,
  const VoxelGrid& grid, double sigma, int maxOrderZ, const ProgressStage& stage)
  : Grid_(grid)
{
  if (!(sigma > 0.0) || !std::isfinite(sigma))
  {
    throw Error("Gaussian derivatives: the scale must be a positive number of mm");
  }
  if (values.size() != grid.Count() || maxOrderZ < 0 || maxOrderZ > 2)
  {
    throw Error("Gaussian derivatives: bad volume or order");
  }
  for (int order = 0; order < 3; ++order)
  {
    this->KernelX[order] = GaussianKernel(sigma / grid.Spacing[0], order);
    this->KernelY[order] = GaussianKernel(sigma / grid.Spacing[1], order);
    const double perMmX = std::pow(grid.Spacing[0], order);
    const double perMmY = std::pow(grid.Spacing[1], order);
    for (double& v : this->KernelX[order])
      v /= perMmX;
    for (double& v : this->KernelY[order])
      v /= perMmY;
  }
  const int nx = grid.Dimensions[0], ny = grid.Dimensions[1], nz = grid.Dimensions[2];
  const std::size_t plane = static_cast<std::size_t>(nx) * ny;
  this->AlongZ.resize(maxOrderZ + 1);
  for (int order = 0; order <= maxOrderZ; ++order)
  {
    std::vector<double> kz = GaussianKernel(sigma / grid.Spacing[2], order);
    const double perMm = std::pow(grid.Spacing[2], order);
    for (double& v : kz)
      v /= perMm;
    const int r = static_cast<int>(kz.size() / 2);
    std::vector<float>& out = this->AlongZ[order];
    out.assign(values.size(), 0.0f);
    ParallelFor(
      static_cast<std::size_t>(nz), 0,
      [&](std::size_t k)
      {
        std::vector<double> sum(plane, 0.0);
        for (int t = -r; t <= r; ++t)
        {
          const float* in =
            values.data() + static_cast<std::size_t>(Reflect(static_cast<int>(k) + t, nz)) * plane;
          const double w = kz[t + r];
          for (std::size_t p = 0; p < plane; ++p)
            sum[p] += w * in[p];
        }
        float* o = out.data() + k * plane;
        for (std::size_t p = 0; p < plane; ++p)
          o[p] = static_cast<float>(sum[p]);
      },
      stage.Sub(static_cast<double>(order) / (maxOrderZ + 1), 1.0 / (maxOrderZ + 1)).Callback(),
      stage.What());
  }
}

void lumen::GaussianDerivativeFilter::Slice(int k, int ox, int oy, int oz, float* out) const
{
  if (oz < 0 || oz >= static_cast<int>(this->AlongZ.size()) || ox < 0 || ox > 2 || oy < 0 ||
    oy > 2 || k < 0 || k >= this->Grid_.Dimensions[2])
  {
    throw Error("Gaussian derivatives: order or slice out of range");
  }
  const int nx = this->Grid_.Dimensions[0], ny = this->Grid_.Dimensions[1];
  const std::size_t plane = static_cast<std::size_t>(nx) * ny;
  // OpenCV wraps the slice without copying; sepFilter2D correlates, as the kernels expect.
  const cv::Mat in(ny, nx, CV_32F,
    const_cast<float*>(this->AlongZ[oz].data() + static_cast<std::size_t>(k) * plane));
  cv::Mat result(ny, nx, CV_32F, out);
  const cv::Mat kx(this->KernelX[ox], true);
  const cv::Mat ky(this->KernelY[oy], true);
  cv::sepFilter2D(in, result, CV_32F, kx, ky, cv::Point(-1, -1), 0.0, cv::BORDER_REFLECT);
}
