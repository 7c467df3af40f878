#include "lumenVolumeGrid.h"

#include <atomic>

#include <vtkDataArray.h>
#include <vtkSMPTools.h>

#include <limits>

namespace
{
template <typename T>
void ConvertVoxels(
  const T* in, vtkIdType count, int components, std::vector<float>& out, double range[2])
{
  out.resize(count);
  double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
  for (vtkIdType i = 0; i < count; ++i)
  {
    const double v = static_cast<double>(in[i * components]);
    if (std::isfinite(v))
    {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (lo > hi)
  {
    lo = hi = 0.0;
  }
  const float flo = static_cast<float>(lo), fhi = static_cast<float>(hi);
  for (vtkIdType i = 0; i < count; ++i)
  {
    const double v = static_cast<double>(in[i * components]);
    out[i] = std::isfinite(v) ? static_cast<float>(v) : (v > 0 ? fhi : flo);
  }
  range[0] = lo;
  range[1] = hi;
}
}

bool lumen::ConvertScalars(vtkDataArray* scalars, std::vector<float>& out, double range[2])
{
  const vtkIdType count = scalars->GetNumberOfTuples();
  const int components = scalars->GetNumberOfComponents();
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(ConvertVoxels(
      static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)), count, components, out, range));
    default:
      return false;
  }
  return true;
}

bool lumen::MakeCompact(const float* voxels, size_t count, const double range[2],
  std::vector<std::uint16_t>& out, float& offset)
{
  out.clear();
  constexpr double exact = 16777216.0; // 2^24: floats hold every whole number below it
  if (!(range[0] == std::floor(range[0]) && range[1] - range[0] <= 65535.0 &&
        std::abs(range[0]) < exact && std::abs(range[1]) < exact))
  {
    return false;
  }
  offset = static_cast<float>(range[0]);
  out.resize(count);
  std::atomic<bool> whole(true);
  vtkSMPTools::For(0, static_cast<vtkIdType>(count),
    [&](vtkIdType begin, vtkIdType end)
    {
      bool ok = true;
      for (vtkIdType i = begin; i < end; ++i)
      {
        const float u = voxels[i] - offset;
        ok = ok && u >= 0.f && u <= 65535.f && u == std::floor(u);
        out[i] = static_cast<std::uint16_t>(ok ? u : 0.f);
      }
      if (!ok)
      {
        whole = false;
      }
    });
  if (!whole)
  {
    out.clear();
    return false;
  }
  return true;
}

namespace
{
// Calls visit(v, here, d) for every voxel of slice k: v its index in the lattice (4 per voxel),
// `here` its value and d its differences along x, y and z, not halved: central f[i+1] − f[i−1]
// or forward f[i+1] − f[i], neighbours clamped to the grid by VolumeGrid::At.
template <typename Visit>
void VisitDifferences(const lumen::VolumeGrid& grid, bool central, int k, Visit&& visit)
{
  for (int j = 0; j < grid.Dims[1]; ++j)
  {
    for (int i = 0; i < grid.Dims[0]; ++i)
    {
      const vtkIdType v = 4 * (i * grid.Stride[0] + j * grid.Stride[1] + k * grid.Stride[2]);
      const float here = grid.At(i, j, k);
      float d[3];
      if (central)
      {
        d[0] = grid.At(i + 1, j, k) - grid.At(i - 1, j, k);
        d[1] = grid.At(i, j + 1, k) - grid.At(i, j - 1, k);
        d[2] = grid.At(i, j, k + 1) - grid.At(i, j, k - 1);
      }
      else
      {
        d[0] = grid.At(i + 1, j, k) - here;
        d[1] = grid.At(i, j + 1, k) - here;
        d[2] = grid.At(i, j, k + 1) - here;
      }
      visit(v, here, d);
    }
  }
}
}

bool lumen::ComputeCompactLattice(
  const VolumeGrid& grid, bool central, std::vector<std::int16_t>& out, float& scale)
{
  out.clear();
  if (!grid.Compact)
  {
    return false;
  }
  out.resize(4 * static_cast<size_t>(grid.Dims[0]) * grid.Dims[1] * grid.Dims[2]);
  // The compact voxels are whole numbers below 2^24 in magnitude, so At's values and their
  // differences are exact in float.
  std::atomic<bool> fits(true);
  vtkSMPTools::For(0, grid.Dims[2],
    [&](vtkIdType k0, vtkIdType k1)
    {
      bool ok = true;
      for (int k = static_cast<int>(k0); k < k1 && ok; ++k)
      {
        VisitDifferences(grid, central, k,
          [&](vtkIdType v, float, const float d[3])
          {
            for (int a = 0; a < 3; ++a)
            {
              ok = ok && d[a] >= -32768.f && d[a] <= 32767.f;
              out[v + a] = static_cast<std::int16_t>(ok ? d[a] : 0.f);
            }
            out[v + 3] = 0;
          });
      }
      if (!ok)
      {
        fits = false;
      }
    });
  if (!fits)
  {
    out.clear();
    return false;
  }
  scale = central ? 0.5f : 1.f;
  return true;
}

void lumen::ComputeLattice(const VolumeGrid& grid, bool central, std::vector<float>& out)
{
  out.resize(4 * static_cast<size_t>(grid.Dims[0]) * grid.Dims[1] * grid.Dims[2]);
  const float scale = central ? 0.5f : 1.f;
  vtkSMPTools::For(0, grid.Dims[2],
    [&](vtkIdType k0, vtkIdType k1)
    {
      for (int k = static_cast<int>(k0); k < k1; ++k)
      {
        VisitDifferences(grid, central, k,
          [&](vtkIdType v, float here, const float d[3])
          {
            out[v] = here;
            for (int a = 0; a < 3; ++a)
            {
              out[v + 1 + a] = scale * d[a];
            }
          });
      }
    });
}
