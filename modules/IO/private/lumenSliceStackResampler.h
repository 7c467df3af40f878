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
#include <vector>

namespace lumen
{
namespace detail
{
inline double Snap(double x)
{
  const double r = std::round(x);
  return std::abs(x - r) < 1e-6 ? r : x;
}

// Where one grid line samples a slice along one axis: for each grid index, the pixel below its
// position, the fraction towards the next pixel, and whether it lies inside the slice (the
// position is snapped to a pixel within 1e-6, as SampleSlice did per voxel).
struct AxisSamples
{
  std::vector<int> Index0, Index1;
  std::vector<double> Fraction;
  std::vector<char> Inside;
  // Indices [Begin, End) lie inside on whole pixels Index0 = i + Shift (the usual case: in-plane
  // grid steps are the pixel spacing), so that their rows are plain shifted copies.
  int Begin = 0, End = 0, Shift = 0;

  void Compute(int count, double start, double step, double offset, int pixels)
  {
    this->Index0.resize(static_cast<std::size_t>(count));
    this->Index1.resize(static_cast<std::size_t>(count));
    this->Fraction.resize(static_cast<std::size_t>(count));
    this->Inside.resize(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i)
    {
      const double x = Snap((start + i * step - offset) / step);
      const bool inside = !(x < 0 || x > pixels - 1);
      const int x0 = inside ? static_cast<int>(x) : 0;
      this->Inside[i] = inside;
      this->Index0[i] = x0;
      this->Index1[i] = std::min(x0 + 1, pixels - 1);
      this->Fraction[i] = inside ? x - x0 : 0.0;
    }
    auto whole = [this](int i, int shift)
    { return this->Inside[i] && this->Fraction[i] == 0.0 && this->Index0[i] == i + shift; };
    this->Begin = this->End = 0;
    for (int i = 0; i < count; ++i)
      if (whole(i, this->Index0[i] - i))
      {
        this->Shift = this->Index0[i] - i;
        this->Begin = i;
        this->End = i + 1;
        while (this->End < count && whole(this->End, this->Shift))
          ++this->End;
        break;
      }
  }
};

// One grid row's view of one slice: the two pixel rows around it and the fraction between them.
template <typename T>
struct SliceRow
{
  const T* Row0;
  const T* Row1;
  double Fraction;
  bool Inside;

  SliceRow(const T* slice, int columns, const AxisSamples& ys, int j)
    : Row0(slice + static_cast<std::size_t>(ys.Index0[j]) * columns)
    , Row1(slice + static_cast<std::size_t>(ys.Index1[j]) * columns)
    , Fraction(ys.Fraction[j])
    , Inside(ys.Inside[j] != 0)
  {
  }

  // Bilinear sample at column sample i of xs; `padding` outside the slice. The same arithmetic
  // as interpolating each voxel from scratch, so a voxel on a pixel gets it exactly.
  double Sample(const AxisSamples& xs, int i, double padding) const
  {
    const int x0 = xs.Index0[i], x1 = xs.Index1[i];
    const double fx = xs.Fraction[i];
    const double a0 = static_cast<double>(this->Row0[x0]);
    const double top = fx == 0.0 ? a0 : (1 - fx) * a0 + fx * static_cast<double>(this->Row0[x1]);
    double value = top;
    if (this->Fraction != 0.0)
    {
      const double fy = this->Fraction;
      const double b0 = static_cast<double>(this->Row1[x0]);
      const double bottom =
        fx == 0.0 ? b0 : (1 - fx) * b0 + fx * static_cast<double>(this->Row1[x1]);
      value = (1 - fy) * top + fy * bottom;
    }
    return this->Inside && xs.Inside[i] ? value : padding;
  }
};

// std::round (half away from zero) and a clamp to T for integer T, without a libm call per voxel:
// v - trunc(v) is exact, so the comparison with 0.5 is too.
template <typename T>
inline T Store(double v)
{
  if (!std::is_integral<T>::value)
    return static_cast<T>(v);
  v = std::min<double>(
    std::max<double>(v, std::numeric_limits<T>::lowest()), std::numeric_limits<T>::max());
  const long long r = static_cast<long long>(v);
  const double rest = v - static_cast<double>(r);
  return static_cast<T>(
    r + static_cast<long long>(rest >= 0.5) - static_cast<long long>(rest <= -0.5));
}
// One grid row from one slice (b null) or blended between two at t.
template <typename T>
void ResampleRow(T* line, int nx, const SliceRow<T>& a, const AxisSamples& xa, const SliceRow<T>* b,
  const AxisSamples* xb, double t, double padding)
{
  int begin = xa.Begin, end = xa.End;
  if (b)
  {
    begin = std::max(begin, xb->Begin);
    end = std::min(end, xb->End);
  }
  if (end <= begin)
    begin = end = 0;
  auto sample = [&](int i)
  {
    const double value = a.Sample(xa, i, padding);
    if (!b)
      return Store<T>(value);
    const double other = b->Sample(*xb, i, padding);
    return Store<T>(t == 1.0 ? other : (1 - t) * value + t * other);
  };
  for (int i = 0; i < begin; ++i)
    line[i] = sample(i);
  // Whole pixels in x: the same arithmetic as Sample() with fx = 0, in a loop the compiler
  // vectorizes.
  const T* a0 = a.Row0 + xa.Shift;
  const T* a1 = a.Row1 + xa.Shift;
  const double fa = a.Fraction;
  const double pa = a.Inside ? 0.0 : 1.0;
  if (!b)
  {
    for (int i = begin; i < end; ++i)
    {
      const double v0 = static_cast<double>(a0[i]);
      const double va = fa == 0.0 ? v0 : (1 - fa) * v0 + fa * static_cast<double>(a1[i]);
      line[i] = Store<T>(pa != 0.0 ? padding : va);
    }
  }
  else
  {
    const T* b0 = b->Row0 + xb->Shift;
    const T* b1 = b->Row1 + xb->Shift;
    const double fb = b->Fraction;
    const double pb = b->Inside ? 0.0 : 1.0;
    for (int i = begin; i < end; ++i)
    {
      const double v0 = static_cast<double>(a0[i]);
      double va = fa == 0.0 ? v0 : (1 - fa) * v0 + fa * static_cast<double>(a1[i]);
      va = pa != 0.0 ? padding : va;
      const double w0 = static_cast<double>(b0[i]);
      double vb = fb == 0.0 ? w0 : (1 - fb) * w0 + fb * static_cast<double>(b1[i]);
      vb = pb != 0.0 ? padding : vb;
      line[i] = Store<T>(t == 1.0 ? vb : (1 - t) * va + t * vb);
    }
  }
  for (int i = std::max(end, begin); i < nx; ++i)
    line[i] = sample(i);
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
      // The in-plane sample positions of both slices, once per plane (each slice is shifted by
      // its own IPP offset, which undoes a gantry tilt).
      detail::AxisSamples xa, ya, xb, yb;
      xa.Compute(nx, grid.RowOffset, grid.Spacing[0], offsets[s][0], columns);
      ya.Compute(ny, grid.ColumnOffset, grid.Spacing[1], offsets[s][1], rows);
      if (t > 0.0)
      {
        xb.Compute(nx, grid.RowOffset, grid.Spacing[0], offsets[s1][0], columns);
        yb.Compute(ny, grid.ColumnOffset, grid.Spacing[1], offsets[s1][1], rows);
      }
      T* plane = out + k * static_cast<std::size_t>(nx) * ny;
      for (int j = 0; j < ny; ++j)
      {
        T* line = plane + static_cast<std::size_t>(j) * nx;
        const detail::SliceRow<T> rowA(a, columns, ya, j);
        if (t == 0.0)
          detail::ResampleRow<T>(line, nx, rowA, xa, nullptr, nullptr, t, padding);
        else
        {
          const detail::SliceRow<T> rowB(b, columns, yb, j);
          detail::ResampleRow<T>(line, nx, rowA, xa, &rowB, &xb, t, padding);
        }
      }
    },
    {}, "resampling");
}
}

#endif
