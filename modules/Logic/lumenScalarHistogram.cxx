#include "lumenScalarHistogram.h"

#include "lumenError.h"

#include <vtkImageData.h>
#include <vtkType.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
template <typename T>
void FiniteRange(const T* values, vtkIdType n, double& low, double& high)
{
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double v = static_cast<double>(values[i]);
    if (std::isfinite(v))
    {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
}

// Counts values[i] for the voxels that `keep(i)` accepts.
template <typename T, typename Keep>
void Count(const T* values, vtkIdType n, lumen::ScalarHistogram& h, Keep keep)
{
  const std::size_t bins = h.Counts.size();
  const double width = h.High - h.Low;
  const double scale = width > 0.0 ? static_cast<double>(bins) / width : 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double v = static_cast<double>(values[i]);
    if (!std::isfinite(v) || !keep(i))
    {
      continue;
    }
    auto bin = static_cast<std::size_t>((v - h.Low) * scale);
    ++h.Counts[std::min(bin, bins - 1)];
    ++h.Total;
  }
}

template <typename T>
void Fill(const T* values, vtkIdType n, lumen::ScalarHistogram& h, vtkImageData* labels,
  std::uint16_t label)
{
  if (!labels)
  {
    Count(values, n, h, [](vtkIdType) { return true; });
  }
  else if (labels->GetScalarType() == VTK_UNSIGNED_CHAR)
  {
    const auto* l = static_cast<const std::uint8_t*>(labels->GetScalarPointer());
    Count(values, n, h, [l, label](vtkIdType i) { return l[i] == label; });
  }
  else
  {
    const auto* l = static_cast<const std::uint16_t*>(labels->GetScalarPointer());
    Count(values, n, h, [l, label](vtkIdType i) { return l[i] == label; });
  }
}
}

lumen::ScalarHistogram lumen::ComputeScalarHistogram(
  vtkImageData* image, int bins, vtkImageData* labels, std::uint16_t label)
{
  if (!image || !image->GetPointData() || !image->GetScalarPointer())
  {
    throw lumen::Error("histogram: no image scalars");
  }
  if (bins < 1)
  {
    throw lumen::Error("histogram: " + std::to_string(bins) + " bins (at least 1)");
  }
  if (image->GetNumberOfScalarComponents() != 1)
  {
    throw lumen::Error("histogram: the image has " +
      std::to_string(image->GetNumberOfScalarComponents()) + " components (1 expected)");
  }
  if (labels)
  {
    const int* d = image->GetDimensions();
    const int* ld = labels->GetDimensions();
    if (ld[0] != d[0] || ld[1] != d[1] || ld[2] != d[2])
    {
      throw lumen::Error("histogram: the label map's dimensions differ from the image's");
    }
    if ((labels->GetScalarType() != VTK_UNSIGNED_CHAR &&
          labels->GetScalarType() != VTK_UNSIGNED_SHORT) ||
      labels->GetNumberOfScalarComponents() != 1)
    {
      throw lumen::Error("histogram: the label map must be one uint8 or uint16 component");
    }
  }
  const vtkIdType n = image->GetNumberOfPoints();
  ScalarHistogram h;
  h.Counts.assign(static_cast<std::size_t>(bins), 0);
  double low = HUGE_VAL, high = -HUGE_VAL;
  switch (image->GetScalarType())
  {
    vtkTemplateMacro(
      FiniteRange(static_cast<const VTK_TT*>(image->GetScalarPointer()), n, low, high));
    default:
      throw lumen::Error(
        std::string("histogram: unsupported scalar type ") + image->GetScalarTypeAsString());
  }
  if (low > high)
  {
    return h; // no finite value: nothing counted
  }
  h.Low = low;
  h.High = high;
  switch (image->GetScalarType())
  {
    vtkTemplateMacro(
      Fill(static_cast<const VTK_TT*>(image->GetScalarPointer()), n, h, labels, label));
  }
  return h;
}
