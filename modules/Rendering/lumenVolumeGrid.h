#ifndef lumenVolumeGrid_h
#define lumenVolumeGrid_h

#include "lumenAlwaysInline.h"
#include "lumenPreset.h"

#include <vtkType.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

class vtkDataArray;

namespace lumen
{
/**
 * The sampling part of the shared integration core: a scalar volume as float voxels, sampled at
 * continuous index positions (voxel centres at integers) by nearest neighbour, trilinear, or
 * tricubic Catmull-Rom interpolation. Catmull-Rom interpolates (it passes through the voxel
 * values, unlike the smoothing cubic B-spline), which keeps measured values true at the voxels at
 * the cost of small overshoots next to steps. Positions outside the grid are clamped to its edge.
 * Gradients are finite differences of the interpolated field one voxel apart: central,
 * (f(p+e) − f(p−e))/2, or forward, f(p+e) − f(p), per index step. Trilinear interpolation is
 * linear in the voxels and a shift by one voxel keeps its weights, so for nearest and trilinear
 * sampling that equals interpolating the differences taken on the lattice (up to the clamping at
 * the grid's faces). When Lattice holds them (ComputeLattice), each voxel's value and
 * differences sit together in 16 bytes, and one trilinear interpolation of those 4-vectors gives
 * the value and the gradient of a sample: one cache line per pair of x-neighbours instead of
 * separate reads of the values and six further samples.
 */
struct VolumeGrid
{
  const float* Data = nullptr;
  /**
   * Value and index-space lattice differences, (f, ∂x, ∂y, ∂z) per voxel with the same strides
   * times 4, or nullptr to difference on the fly.
   */
  const float* Lattice = nullptr;
  /**
   * The same voxels as 16-bit offsets from CompactOffset (MakeCompact), or nullptr. Sampling
   * reads these when present: half (2-byte data) or a quarter (1-byte data) of the memory
   * traffic of a sample. Values are the same up to the float rounding of adding the offset back,
   * exactly the same at voxel centres.
   */
  const std::uint16_t* Compact = nullptr;
  float CompactOffset = 0.f;
  /**
   * The lattice differences as 16-bit integers (ComputeCompactLattice), (d_x, d_y, d_z, 0) per
   * voxel with the same strides times 4, each the difference divided by CompactLatticeScale, or
   * nullptr. Gradients read these instead of Lattice when present: half its memory and its
   * traffic, and the same gradients (the scale, ½ or 1, commutes with the interpolation's
   * rounding).
   */
  const std::int16_t* CompactLattice = nullptr;
  float CompactLatticeScale = 1.f;

  /** Whether gradients come from a precomputed lattice (Lattice or CompactLattice). */
  bool HasLattice() const { return this->Lattice || this->CompactLattice; }
  int Dims[3] = { 0, 0, 0 };
  vtkIdType Stride[3] = { 0, 0, 0 };

  LUMEN_ALWAYS_INLINE float At(int i, int j, int k) const
  {
    i = std::clamp(i, 0, this->Dims[0] - 1);
    j = std::clamp(j, 0, this->Dims[1] - 1);
    k = std::clamp(k, 0, this->Dims[2] - 1);
    const vtkIdType at = i * this->Stride[0] + j * this->Stride[1] + k * this->Stride[2];
    return this->Compact ? this->CompactOffset + static_cast<float>(this->Compact[at])
                         : this->Data[at];
  }

  template <typename Real>
  LUMEN_ALWAYS_INLINE float Sample(const Real p[3], Interpolation mode) const
  {
    switch (mode)
    {
      case Interpolation::Nearest:
        return this->At(static_cast<int>(std::floor(p[0] + Real(0.5))),
          static_cast<int>(std::floor(p[1] + Real(0.5))),
          static_cast<int>(std::floor(p[2] + Real(0.5))));
      case Interpolation::Linear:
        return this->Trilinear(p);
      case Interpolation::Cubic:
        return this->Cubic(p);
    }
    return 0.f;
  }

  template <typename Real>
  LUMEN_ALWAYS_INLINE float Trilinear(const Real p[3]) const
  {
    return this->Compact ? this->CompactOffset + this->TrilinearOf(this->Compact, p)
                         : this->TrilinearOf(this->Data, p);
  }

  template <typename Real, typename Voxel>
  LUMEN_ALWAYS_INLINE float TrilinearOf(const Voxel* data, const Real p[3]) const
  {
    int base[3];
    Real f[3];
    for (int a = 0; a < 3; ++a)
    {
      const Real x = std::clamp(p[a], Real(0), static_cast<Real>(this->Dims[a] - 1));
      base[a] = std::min(static_cast<int>(x), std::max(this->Dims[a] - 2, 0));
      f[a] = x - static_cast<Real>(base[a]);
    }
    const int i1 = std::min(base[0] + 1, this->Dims[0] - 1) - base[0];
    const int j1 = std::min(base[1] + 1, this->Dims[1] - 1) - base[1];
    const int k1 = std::min(base[2] + 1, this->Dims[2] - 1) - base[2];
    const Voxel* v =
      data + base[0] * this->Stride[0] + base[1] * this->Stride[1] + base[2] * this->Stride[2];
    const vtkIdType di = i1 * this->Stride[0], dj = j1 * this->Stride[1], dk = k1 * this->Stride[2];
    const auto c = [v](vtkIdType at) { return static_cast<Real>(v[at]); };
    const Real c00 = c(0) + f[0] * (c(di) - c(0));
    const Real c10 = c(dj) + f[0] * (c(dj + di) - c(dj));
    const Real c01 = c(dk) + f[0] * (c(dk + di) - c(dk));
    const Real c11 = c(dk + dj) + f[0] * (c(dk + dj + di) - c(dk + dj));
    const Real c0 = c00 + f[1] * (c10 - c00);
    const Real c1 = c01 + f[1] * (c11 - c01);
    return static_cast<float>(c0 + f[2] * (c1 - c0));
  }

  template <typename Real>
  inline float Cubic(const Real p[3]) const
  {
    int base[3];
    Real w[3][4];
    for (int a = 0; a < 3; ++a)
    {
      const Real x = std::clamp(p[a], Real(0), static_cast<Real>(this->Dims[a] - 1));
      base[a] = static_cast<int>(std::floor(x));
      const Real t = x - static_cast<Real>(base[a]);
      const Real t2 = t * t, t3 = t2 * t;
      w[a][0] = Real(0.5) * (-t3 + Real(2) * t2 - t);
      w[a][1] = Real(0.5) * (Real(3) * t3 - Real(5) * t2 + Real(2));
      w[a][2] = Real(0.5) * (Real(-3) * t3 + Real(4) * t2 + t);
      w[a][3] = Real(0.5) * (t3 - t2);
    }
    // Relative to the base voxel: the weights sum to 1 only up to rounding, and a constant
    // neighbourhood must give its value exactly (and so a zero gradient, i.e. no normal).
    const Real reference = this->At(base[0], base[1], base[2]);
    Real sum = 0;
    for (int k = 0; k < 4; ++k)
    {
      for (int j = 0; j < 4; ++j)
      {
        Real row = 0;
        for (int i = 0; i < 4; ++i)
        {
          row +=
            w[0][i] * (this->At(base[0] - 1 + i, base[1] - 1 + j, base[2] - 1 + k) - reference);
        }
        sum += w[1][j] * w[2][k] * row;
      }
    }
    return static_cast<float>(reference + sum);
  }

  /** Gradient per index step at p; `center` is the already sampled f(p) (forward differences). */
  template <typename Real>
  inline void IndexGradient(
    const Real p[3], Interpolation mode, bool central, float center, Real g[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      Real q[3] = { p[0], p[1], p[2] };
      q[a] += Real(1);
      const Real ahead = this->Sample(q, mode);
      if (central)
      {
        q[a] -= Real(2);
        g[a] = Real(0.5) * (ahead - static_cast<Real>(this->Sample(q, mode)));
      }
      else
      {
        g[a] = ahead - static_cast<Real>(center);
      }
    }
  }

  /**
   * Value and index-space gradient at p from the interleaved lattice (nearest or trilinear; the
   * value equals Sample's up to rounding).
   */
  template <typename Real>
  LUMEN_ALWAYS_INLINE float LatticeSample(const Real p[3], Interpolation mode, Real g[3]) const
  {
    float r[4];
    this->LatticeLanes(this->Lattice, p, mode, r);
    g[0] = r[1];
    g[1] = r[2];
    g[2] = r[3];
    return r[0];
  }

  /** Index-space gradient at p from CompactLattice or else Lattice (one must be set). */
  template <typename Real>
  LUMEN_ALWAYS_INLINE void LatticeGradient(const Real p[3], Interpolation mode, Real g[3]) const
  {
    if (!this->CompactLattice)
    {
      this->LatticeSample(p, mode, g);
      return;
    }
    float r[4];
    this->LatticeLanes(this->CompactLattice, p, mode, r);
    for (int a = 0; a < 3; ++a)
    {
      g[a] = this->CompactLatticeScale * r[a];
    }
  }

  /**
   * The four lanes of a lattice with this grid's strides times 4 (Lattice or CompactLattice) at
   * p: the nearest voxel's, or the trilinear interpolation of the eight around p (the same nested
   * linear interpolations as Trilinear, four lanes at once).
   */
  template <typename Lane, typename Real>
  LUMEN_ALWAYS_INLINE void LatticeLanes(
    const Lane* lattice, const Real p[3], Interpolation mode, float r[4]) const
  {
    if (mode == Interpolation::Nearest)
    {
      int n[3];
      for (int a = 0; a < 3; ++a)
      {
        n[a] = std::clamp(static_cast<int>(std::floor(p[a] + Real(0.5))), 0, this->Dims[a] - 1);
      }
      const Lane* v =
        lattice + 4 * (n[0] * this->Stride[0] + n[1] * this->Stride[1] + n[2] * this->Stride[2]);
      for (int l = 0; l < 4; ++l)
      {
        r[l] = static_cast<float>(v[l]);
      }
      return;
    }
    int base[3];
    float f[3];
    for (int a = 0; a < 3; ++a)
    {
      const Real x = std::clamp(p[a], Real(0), static_cast<Real>(this->Dims[a] - 1));
      base[a] = std::min(static_cast<int>(x), std::max(this->Dims[a] - 2, 0));
      f[a] = static_cast<float>(x - static_cast<Real>(base[a]));
    }
    const vtkIdType di = 4 * ((base[0] + 1 < this->Dims[0]) ? this->Stride[0] : 0);
    const vtkIdType dj = 4 * ((base[1] + 1 < this->Dims[1]) ? this->Stride[1] : 0);
    const vtkIdType dk = 4 * ((base[2] + 1 < this->Dims[2]) ? this->Stride[2] : 0);
    const Lane* c = lattice +
      4 * (base[0] * this->Stride[0] + base[1] * this->Stride[1] + base[2] * this->Stride[2]);
    const auto at = [c](vtkIdType i) { return static_cast<float>(c[i]); };
    for (int l = 0; l < 4; ++l)
    {
      const float c00 = at(l) + f[0] * (at(di + l) - at(l));
      const float c10 = at(dj + l) + f[0] * (at(dj + di + l) - at(dj + l));
      const float c01 = at(dk + l) + f[0] * (at(dk + di + l) - at(dk + l));
      const float c11 = at(dk + dj + l) + f[0] * (at(dk + dj + di + l) - at(dk + dj + l));
      const float c0 = c00 + f[1] * (c10 - c00);
      const float c1 = c01 + f[1] * (c11 - c01);
      r[l] = c0 + f[2] * (c1 - c0);
    }
  }
};

/**
 * The lattice differences of grid.Compact's whole numbers as 16-bit integers, four per voxel
 * (d_x, d_y, d_z, 0): central f[i+1] − f[i−1] with `scale` ½, or forward f[i+1] − f[i] with
 * `scale` 1, neighbours clamped as in ComputeLattice. False (and `out` emptied) when the grid has
 * no compact voxels or a difference does not fit 16 bits (values more than 32767 apart).
 */
bool ComputeCompactLattice(
  const VolumeGrid& grid, bool central, std::vector<std::int16_t>& out, float& scale);

/**
 * The interleaved lattice, four floats per voxel: the value, then its differences along x, y and
 * z, central (f[i+1] − f[i−1])/2 or forward f[i+1] − f[i], each with the neighbour clamped to the
 * grid as on-the-fly sampling does.
 */
void ComputeLattice(const VolumeGrid& grid, bool central, std::vector<float>& out);

/**
 * Fills `out` with the voxels as 16-bit offsets from `offset` when they are whole numbers whose
 * range spans at most 65535 (and whose magnitude floats hold exactly), as every integer scalar
 * type up to 16 bits gives; false (and `out` emptied) otherwise.
 */
bool MakeCompact(const float* voxels, size_t count, const double range[2],
  std::vector<std::uint16_t>& out, float& offset);

/**
 * The first component of `scalars` as float voxels, for every mapper of the core. NaN reads as
 * the lowest finite value and ±Inf as the extreme finite values, so no sample is ever NaN;
 * `range` is that of the finite values ([0, 0] when there are none). False for a scalar type
 * VTK's template macro does not cover.
 */
bool ConvertScalars(vtkDataArray* scalars, std::vector<float>& out, double range[2]);
}

#endif
