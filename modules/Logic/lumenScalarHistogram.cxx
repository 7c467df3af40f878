#include "lumenScalarHistogram.h"

#include "lumenError.h"

#include <vtkImageData.h>
#include <vtkType.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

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

// |grad f| at every voxel in value per mm (NaN where a neighbour used is not finite).
template <typename T>
void GradientMagnitudes(
  const T* f, const int d[3], const double spacing[3], std::vector<float>& out)
{
  const vtkIdType stride[3] = { 1, d[0], static_cast<vtkIdType>(d[0]) * d[1] };
  out.resize(static_cast<std::size_t>(stride[2]) * static_cast<std::size_t>(d[2]));
  for (int k = 0; k < d[2]; ++k)
  {
    for (int j = 0; j < d[1]; ++j)
    {
      for (int i = 0; i < d[0]; ++i)
      {
        const int at[3] = { i, j, k };
        const vtkIdType n = i + j * stride[1] + k * stride[2];
        double sum = 0.0;
        for (int a = 0; a < 3; ++a)
        {
          if (d[a] < 2)
          {
            continue;
          }
          const int lo = at[a] > 0 ? at[a] - 1 : at[a];
          const int hi = at[a] + 1 < d[a] ? at[a] + 1 : at[a];
          const double g = (static_cast<double>(f[n + (hi - at[a]) * stride[a]]) -
                             static_cast<double>(f[n + (lo - at[a]) * stride[a]])) /
            ((hi - lo) * spacing[a]);
          sum += g * g;
        }
        out[static_cast<std::size_t>(n)] = static_cast<float>(std::sqrt(sum));
      }
    }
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

// Throws lumen::Error naming what is wrong with the histogram's input.
void Check(vtkImageData* image, int bins, vtkImageData* labels)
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
}
}

lumen::ScalarHistogram lumen::ComputeScalarHistogram(
  vtkImageData* image, int bins, vtkImageData* labels, std::uint16_t label)
{
  Check(image, bins, labels);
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

lumen::ScalarHistogram lumen::ComputeGradientMagnitudeHistogram(
  vtkImageData* image, int bins, double quantile)
{
  if (!(quantile > 0.0 && quantile <= 1.0))
  {
    throw lumen::Error(
      "gradient histogram: quantile " + std::to_string(quantile) + " is outside (0, 1]");
  }
  Check(image, bins, nullptr);
  int d[3];
  image->GetDimensions(d);
  double spacing[3];
  image->GetSpacing(spacing);
  std::vector<float> magnitudes;
  switch (image->GetScalarType())
  {
    vtkTemplateMacro(GradientMagnitudes(
      static_cast<const VTK_TT*>(image->GetScalarPointer()), d, spacing, magnitudes));
    default:
      throw lumen::Error(std::string("gradient histogram: unsupported scalar type ") +
        image->GetScalarTypeAsString());
  }
  magnitudes.erase(
    std::remove_if(magnitudes.begin(), magnitudes.end(), [](float m) { return !std::isfinite(m); }),
    magnitudes.end());
  ScalarHistogram h;
  h.Counts.assign(static_cast<std::size_t>(bins), 0);
  if (magnitudes.empty())
  {
    return h;
  }
  const auto rank = static_cast<std::size_t>(
    std::max(0.0, std::ceil(quantile * static_cast<double>(magnitudes.size())) - 1.0));
  // The order does not matter for the counts below: select in place.
  std::nth_element(
    magnitudes.begin(), magnitudes.begin() + static_cast<std::ptrdiff_t>(rank), magnitudes.end());
  h.High = magnitudes[rank];
  const double scale = h.High > 0.0 ? bins / h.High : 0.0;
  for (float m : magnitudes)
  {
    if (m > h.High)
    {
      continue;
    }
    const auto bin = static_cast<std::size_t>(m * scale);
    ++h.Counts[std::min(bin, h.Counts.size() - 1)];
    ++h.Total;
  }
  return h;
}
