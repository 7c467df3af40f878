#include "lumenVoxelValueSummary.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>

namespace
{
template <typename T>
void Count(const T* values, std::size_t n, lumen::VoxelValueSummary& s)
{
  double lo = 0.0, hi = 0.0;
  bool any = false;
  for (std::size_t i = 0; i < n; ++i)
  {
    const T v = values[i];
    if (std::isnan(v))
    {
      ++s.NaN;
    }
    else if (std::isinf(v))
    {
      ++(v > 0 ? s.PositiveInfinity : s.NegativeInfinity);
    }
    else
    {
      const double d = static_cast<double>(v);
      lo = any ? std::min(lo, d) : d;
      hi = any ? std::max(hi, d) : d;
      any = true;
    }
  }
  s.HasFinite = any;
  s.Minimum = lo;
  s.Maximum = hi;
}

std::string Details(const lumen::VoxelValueSummary& s)
{
  std::string text;
  auto add = [&](std::size_t n, const char* what)
  {
    if (n > 0)
    {
      text += (text.empty() ? "" : ", ") + std::to_string(n) + " " + what;
    }
  };
  add(s.NaN, "NaN");
  add(s.PositiveInfinity, "+inf");
  add(s.NegativeInfinity, "-inf");
  return text;
}
}

lumen::VoxelValueSummary lumen::SummarizeVoxelValues(vtkImageData* image)
{
  VoxelValueSummary s;
  vtkDataArray* scalars =
    image && image->GetPointData() ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    return s;
  }
  const vtkIdType values = scalars->GetNumberOfValues();
  s.Count = static_cast<std::size_t>(std::max<vtkIdType>(values, 0));
  if (s.Count == 0)
  {
    return s;
  }
  if (auto* f = vtkFloatArray::FastDownCast(scalars))
  {
    Count(f->GetPointer(0), s.Count, s);
  }
  else if (auto* d = vtkDoubleArray::FastDownCast(scalars))
  {
    Count(d->GetPointer(0), s.Count, s);
  }
  else
  {
    double range[2];
    scalars->GetRange(range, 0); // Lumen's volumes have one component
    s.HasFinite = true;
    s.Minimum = range[0];
    s.Maximum = range[1];
  }
  return s;
}

std::vector<std::string> lumen::VoxelValueWarnings(
  const VoxelValueSummary& s, const std::string& source)
{
  std::vector<std::string> warnings;
  if (s.NonFinite() == 0)
  {
    return warnings;
  }
  if (s.NaN == s.Count)
  {
    warnings.push_back(source + ": every voxel is NaN");
  }
  else if (!s.HasFinite)
  {
    warnings.push_back(source + ": no finite voxel (" + Details(s) + ")");
  }
  else
  {
    warnings.push_back(source + ": " + std::to_string(s.NonFinite()) + " of " +
      std::to_string(s.Count) + " voxels are not finite (" + Details(s) + ")");
  }
  return warnings;
}
