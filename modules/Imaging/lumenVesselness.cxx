#include "lumenVesselness.h"

#include "lumenError.h"
#include "lumenGaussianDerivatives.h"
#include "lumenParallelFor.h"
#include "lumenVoxelGrid.h"

#include <vtkImageData.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

std::array<double, 3> lumen::SymmetricEigenvaluesByMagnitude(
  double xx, double yy, double zz, double xy, double xz, double yz)
{
  std::array<double, 3> e;
  const double offDiagonal = xy * xy + xz * xz + yz * yz;
  const double q = (xx + yy + zz) / 3.0;
  const double p2 =
    (xx - q) * (xx - q) + (yy - q) * (yy - q) + (zz - q) * (zz - q) + 2.0 * offDiagonal;
  if (p2 <= 1e-30 * (q * q + 1e-300))
  {
    e = { { xx, yy, zz } };
  }
  else
  {
    const double p = std::sqrt(p2 / 6.0);
    // B = (A - qI) / p; r = det(B) / 2 in [-1, 1].
    const double b11 = (xx - q) / p, b22 = (yy - q) / p, b33 = (zz - q) / p;
    const double b12 = xy / p, b13 = xz / p, b23 = yz / p;
    const double det =
      b11 * (b22 * b33 - b23 * b23) - b12 * (b12 * b33 - b23 * b13) + b13 * (b12 * b23 - b22 * b13);
    const double r = std::clamp(0.5 * det, -1.0, 1.0);
    const double phi = std::acos(r) / 3.0;
    const double pi = 3.14159265358979323846;
    e[0] = q + 2.0 * p * std::cos(phi);
    e[2] = q + 2.0 * p * std::cos(phi + 2.0 * pi / 3.0);
    e[1] = 3.0 * q - e[0] - e[2];
  }
  std::sort(e.begin(), e.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  return e;
}

double lumen::FrangiVesselness(const std::array<double, 3>& l, double alpha, double beta, double c)
{
  if (l[1] >= 0.0 || l[2] >= 0.0)
  {
    return 0.0;
  }
  const double a1 = std::abs(l[0]), a2 = std::abs(l[1]), a3 = std::abs(l[2]);
  const double ra = a2 / a3;
  const double rb = a1 / std::sqrt(a2 * a3);
  const double s2 = a1 * a1 + a2 * a2 + a3 * a3;
  return (1.0 - std::exp(-ra * ra / (2.0 * alpha * alpha))) *
    std::exp(-rb * rb / (2.0 * beta * beta)) * (1.0 - std::exp(-s2 / (2.0 * c * c)));
}

namespace
{
std::string Number(double v)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g", v);
  return text;
}

// Scales from a tenth of the smallest voxel spacing (finer, a Gaussian is no longer sampled) to
// the volume's largest extent (coarser, the smoothed image is constant): outside, say so rather
// than report "the image is constant".
void CheckScales(const std::vector<double>& scales, const lumen::VoxelGrid& grid)
{
  const double smallest = std::min({ grid.Spacing[0], grid.Spacing[1], grid.Spacing[2] });
  double extent = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    extent = std::max(extent, grid.Dimensions[a] * grid.Spacing[a]);
  }
  for (double s : scales)
  {
    if (s < 0.1 * smallest)
    {
      throw lumen::Error("vesselness: scale " + Number(s) + " mm is absurd for voxels of " +
        Number(smallest) + " mm (at least a tenth of the smallest spacing)");
    }
    if (s > extent)
    {
      throw lumen::Error("vesselness: scale " + Number(s) + " mm is absurd for a volume " +
        Number(extent) + " mm across (at most its largest extent)");
    }
  }
}

// Visits the σ²-normalised Hessian eigenvalues of every voxel at one scale, slice by slice in
// parallel: visit(k, offset in slice, eigenvalues).
template <typename Visit>
void ForEachHessian(const std::vector<float>& values, const lumen::VoxelGrid& grid, double sigma,
  const lumen::ProgressStage& stage, Visit&& visit)
{
  const lumen::GaussianDerivativeFilter filter(values, grid, sigma, 2, stage.Sub(0.0, 0.4));
  const std::size_t plane = static_cast<std::size_t>(grid.Dimensions[0]) * grid.Dimensions[1];
  const double s2 = sigma * sigma;
  lumen::ParallelFor(
    static_cast<std::size_t>(grid.Dimensions[2]), 0,
    [&](std::size_t kk)
    {
      const int k = static_cast<int>(kk);
      std::vector<float> dxx(plane), dyy(plane), dzz(plane), dxy(plane), dxz(plane), dyz(plane);
      filter.Slice(k, 2, 0, 0, dxx.data());
      filter.Slice(k, 0, 2, 0, dyy.data());
      filter.Slice(k, 0, 0, 2, dzz.data());
      filter.Slice(k, 1, 1, 0, dxy.data());
      filter.Slice(k, 1, 0, 1, dxz.data());
      filter.Slice(k, 0, 1, 1, dyz.data());
      for (std::size_t p = 0; p < plane; ++p)
      {
        visit(kk, p,
          lumen::SymmetricEigenvaluesByMagnitude(
            s2 * dxx[p], s2 * dyy[p], s2 * dzz[p], s2 * dxy[p], s2 * dxz[p], s2 * dyz[p]));
      }
    },
    stage.Sub(0.4, 0.6).Callback(), stage.What());
}
}

lumen::VesselnessResult lumen::Vesselness(
  vtkImageData* image, const VesselnessParameters& p, const ImagingProgress& progress)
{
  if (p.Scales.empty() || p.Scales.size() > 64)
  {
    throw Error("vesselness: give between 1 and 64 scales");
  }
  for (double s : p.Scales)
  {
    if (!(s > 0.0) || !std::isfinite(s))
    {
      throw Error("vesselness: every scale must be a positive number of mm");
    }
  }
  if (!(p.Alpha > 0.0) || !(p.Beta > 0.0) || !(p.C >= 0.0) || !std::isfinite(p.Alpha) ||
    !std::isfinite(p.Beta) || !std::isfinite(p.C))
  {
    throw Error("vesselness: alpha and beta must be positive and c positive or 0 (automatic)");
  }
  const VoxelGrid grid = GridOf(image, "vesselness");
  CheckScales(p.Scales, grid);
  const std::vector<float> values = ScalarsAsFloat(image, "vesselness");
  const ProgressStage stage(progress, "vesselness");
  stage.Report(0.0);
  const std::size_t plane = static_cast<std::size_t>(grid.Dimensions[0]) * grid.Dimensions[1];
  const double passes = p.C > 0.0 ? 1.0 : 2.0;
  const double perScale = 1.0 / (passes * static_cast<double>(p.Scales.size()));

  VesselnessResult result;
  result.C = p.C;
  if (p.C <= 0.0)
  {
    // Frangi's c: half the largest structureness over the volume and the scales.
    double largest = 0.0;
    for (std::size_t s = 0; s < p.Scales.size(); ++s)
    {
      std::vector<double> perSlice(static_cast<std::size_t>(grid.Dimensions[2]), 0.0);
      ForEachHessian(values, grid, p.Scales[s], stage.Sub(s * perScale, perScale),
        [&](std::size_t k, std::size_t, const std::array<double, 3>& l)
        {
          const double norm = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
          perSlice[k] = std::max(perSlice[k], norm);
        });
      for (double v : perSlice)
        largest = std::max(largest, v);
    }
    result.C = 0.5 * largest;
    // Rounding leaves a structureness of about 1e-7 of the values on a constant image.
    double magnitude = 0.0;
    for (float v : values)
      magnitude = std::max(magnitude, static_cast<double>(std::abs(v)));
    if (!(result.C > 1e-5 * magnitude))
    {
      throw Error("vesselness: the image is constant, so no automatic c exists");
    }
  }
  result.Response = MakeImageLike(image, VTK_FLOAT);
  result.Scale = MakeImageLike(image, VTK_FLOAT);
  float* response = static_cast<float*>(result.Response->GetScalarPointer());
  float* scale = static_cast<float*>(result.Scale->GetScalarPointer());
  const double done = passes == 2.0 ? 0.5 : 0.0;
  for (std::size_t s = 0; s < p.Scales.size(); ++s)
  {
    const double sigma = p.Scales[s];
    ForEachHessian(values, grid, sigma, stage.Sub(done + s * perScale, perScale),
      [&](std::size_t k, std::size_t at, const std::array<double, 3>& l)
      {
        const std::size_t i = k * plane + at;
        const float v = static_cast<float>(FrangiVesselness(l, p.Alpha, p.Beta, result.C));
        if (v > response[i])
        {
          response[i] = v;
          scale[i] = static_cast<float>(sigma);
        }
      });
  }
  stage.Report(1.0);
  return result;
}
