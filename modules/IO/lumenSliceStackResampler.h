#ifndef lumenSliceStackResampler_h
#define lumenSliceStackResampler_h

// Private to the IO module: puts an ordered stack of slices onto a regular grid.

#include "lumenDICOMGeometry.h"
#include "lumenParallelFor.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

namespace lumen
{
namespace detail
{
inline double Snap(double x)
{
  const double r = std::round(x);
  return std::abs(x - r) < 1e-6 ? r : x;
}

// Bilinear sample of one slice at pixel coordinates (x, y); `padding` outside it.
template <typename T>
double SampleSlice(const T* slice, int columns, int rows, double x, double y, double padding)
{
  x = Snap(x);
  y = Snap(y);
  if (x < 0 || y < 0 || x > columns - 1 || y > rows - 1)
    return padding;
  const int x0 = static_cast<int>(x);
  const int y0 = static_cast<int>(y);
  const double fx = x - x0;
  const double fy = y - y0;
  const int x1 = std::min(x0 + 1, columns - 1);
  const int y1 = std::min(y0 + 1, rows - 1);
  auto at = [&](int xi, int yi)
  { return static_cast<double>(slice[static_cast<std::size_t>(yi) * columns + xi]); };
  const double top = fx == 0.0 ? at(x0, y0) : (1 - fx) * at(x0, y0) + fx * at(x1, y0);
  if (fy == 0.0)
    return top;
  const double bottom = fx == 0.0 ? at(x0, y1) : (1 - fx) * at(x0, y1) + fx * at(x1, y1);
  return (1 - fy) * top + fy * bottom;
}

template <typename T>
T Store(double v)
{
  if (std::is_integral<T>::value)
  {
    v = std::round(v);
    v = std::min<double>(
      std::max<double>(v, std::numeric_limits<T>::lowest()), std::numeric_limits<T>::max());
  }
  return static_cast<T>(v);
}
}

/**
 * Resamples `stack` (geometry.Order.size() slices of columns x rows, in stack order) onto
 * `grid`: each voxel's position is projected into the stack frame, the two slices around it
 * along the normal are sampled bilinearly at its in-plane position (each slice shifted by its own
 * IPP, which undoes a gantry tilt) and blended linearly. Voxels that fall on a slice's pixel get
 * it exactly; integer types are rounded.
 */
template <typename T>
void ResampleSliceStack(const T* stack, int columns, int rows, const DICOMStackGeometry& geometry,
  const DICOMGrid& grid, double padding, T* out, int threads)
{
  const auto& w = geometry.NormalPositions;
  const auto& offsets = geometry.InPlaneOffsets;
  const std::size_t sliceSize = static_cast<std::size_t>(columns) * rows;
  const int nx = grid.Dimensions[0];
  const int ny = grid.Dimensions[1];
  const int nz = grid.Dimensions[2];
  ParallelFor(
    static_cast<std::size_t>(nz), threads,
    [&](std::size_t k)
    {
      const double z = grid.NormalStart + static_cast<double>(k) * grid.Spacing[2];
      std::size_t s =
        static_cast<std::size_t>(std::upper_bound(w.begin(), w.end(), z + 1e-6) - w.begin());
      s = s == 0 ? 0 : s - 1;
      std::size_t s1 = std::min(s + 1, w.size() - 1);
      double t = s1 == s ? 0.0 : (z - w[s]) / (w[s1] - w[s]);
      t = std::min(1.0, std::max(0.0, detail::Snap(t)));
      const T* a = stack + s * sliceSize;
      const T* b = stack + s1 * sliceSize;
      T* plane = out + k * static_cast<std::size_t>(nx) * ny;
      for (int j = 0; j < ny; ++j)
      {
        const double v = grid.ColumnOffset + j * grid.Spacing[1];
        for (int i = 0; i < nx; ++i)
        {
          const double u = grid.RowOffset + i * grid.Spacing[0];
          double value = detail::SampleSlice(a, columns, rows,
            (u - offsets[s][0]) / grid.Spacing[0], (v - offsets[s][1]) / grid.Spacing[1], padding);
          if (t > 0.0)
          {
            const double other =
              detail::SampleSlice(b, columns, rows, (u - offsets[s1][0]) / grid.Spacing[0],
                (v - offsets[s1][1]) / grid.Spacing[1], padding);
            value = t == 1.0 ? other : (1 - t) * value + t * other;
          }
          plane[static_cast<std::size_t>(j) * nx + i] = detail::Store<T>(value);
        }
      }
    },
    {}, "resampling");
}
}

#endif
