#include "lumenDistanceTransform.h"

#include "lumenParallelFor.h"

#include <limits>

namespace
{
// One line: f holds squared distances (or infinity) at positions t * spacing; replaces them by
// min_s (f(s) + ((t - s) spacing)²).
void Envelope1D(std::vector<double>& f, double spacing, std::vector<int>& v, std::vector<double>& z,
  std::vector<double>& out)
{
  const int n = static_cast<int>(f.size());
  const double inf = std::numeric_limits<double>::infinity();
  const double s2 = spacing * spacing;
  int k = -1;
  for (int q = 0; q < n; ++q)
  {
    if (f[q] == inf)
      continue;
    while (k >= 0)
    {
      const int p = v[k];
      // Intersection of the parabolas from p and q, in index units.
      const double s = ((f[q] + s2 * q * q) - (f[p] + s2 * p * p)) / (2.0 * s2 * (q - p));
      if (s <= z[k])
        --k;
      else
      {
        ++k;
        v[k] = q;
        z[k] = s;
        break;
      }
    }
    if (k < 0)
    {
      k = 0;
      v[0] = q;
      z[0] = -inf;
    }
  }
  if (k < 0)
  {
    return; // no finite value on this line
  }
  z[k + 1] = inf;
  int j = 0;
  for (int q = 0; q < n; ++q)
  {
    while (z[j + 1] < q)
      ++j;
    const double d = (q - v[j]) * spacing;
    out[q] = d * d + f[v[j]];
  }
  for (int q = 0; q < n; ++q)
    f[q] = out[q];
}
}

std::vector<float> lumen::SquaredDistanceTransform(
  const std::vector<std::uint8_t>& feature, const VoxelGrid& grid, const ProgressStage& stage)
{
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> d(grid.Count());
  for (std::size_t i = 0; i < d.size(); ++i)
    d[i] = feature[i] ? 0.0f : inf;
  const int n[3] = { grid.Dimensions[0], grid.Dimensions[1], grid.Dimensions[2] };
  const std::size_t stride[3] = { 1, static_cast<std::size_t>(n[0]),
    static_cast<std::size_t>(n[0]) * n[1] };
  for (int axis = 0; axis < 3; ++axis)
  {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    // Lines in blocks of one (a, b) row each, so that the parallel loop hands out big chunks.
    ParallelFor(
      static_cast<std::size_t>(n[b]), 0,
      [&](std::size_t ib)
      {
        std::vector<double> f(n[axis]), out(n[axis]), z(n[axis] + 1);
        std::vector<int> v(n[axis]);
        for (int ia = 0; ia < n[a]; ++ia)
        {
          const std::size_t base = ia * stride[a] + ib * stride[b];
          for (int t = 0; t < n[axis]; ++t)
            f[t] = d[base + t * stride[axis]];
          Envelope1D(f, grid.Spacing[axis], v, z, out);
          for (int t = 0; t < n[axis]; ++t)
            d[base + t * stride[axis]] = static_cast<float>(f[t]);
        }
      },
      stage.Sub(axis / 3.0, 1.0 / 3.0).Callback(), stage.What());
  }
  return d;
}
