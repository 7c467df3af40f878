#include "lumenThreshold.h"

#include "lumenVoxelGrid.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <cmath>
#include <sstream>

vtkSmartPointer<vtkImageData> lumen::Threshold(
  vtkImageData* image, double lower, double upper, int label, const ImagingProgress& progress)
{
  RequireLabel(label, 255, "threshold: label");
  if (std::isnan(lower) || std::isnan(upper) || lower > upper)
  {
    std::ostringstream s;
    s << "threshold: the lower bound " << lower << " is not at most the upper bound " << upper;
    throw Error(s.str());
  }
  const VoxelGrid grid = GridOf(image, "threshold");
  const ProgressStage stage(progress, "threshold");
  stage.Report(0.0);
  auto out = MakeImageLike(image, VTK_UNSIGNED_CHAR);
  auto* o = static_cast<unsigned char*>(out->GetScalarPointer());
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const std::size_t count = grid.Count();
  const std::size_t block = std::size_t(1) << 20;
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro({
      const VTK_TT* in = static_cast<const VTK_TT*>(scalars->GetVoidPointer(0));
      for (std::size_t start = 0; start < count; start += block)
      {
        const std::size_t end = std::min(count, start + block);
        for (std::size_t i = start; i < end; ++i)
        {
          const double v = static_cast<double>(in[i]);
          o[i] = (v >= lower && v <= upper) ? static_cast<unsigned char>(label) : 0;
        }
        stage.Report(static_cast<double>(end) / static_cast<double>(count));
      }
    });
    default:
      throw Error(
        std::string("threshold: unsupported scalar type ") + scalars->GetDataTypeAsString());
  }
  return out;
}

vtkSmartPointer<vtkImageData> lumen::WindowThreshold(vtkImageData* image, double centre,
  double width, double rangeLow, double rangeHigh, int label, const ImagingProgress& progress)
{
  if (!std::isfinite(centre) || !std::isfinite(width) || width < 0.0)
  {
    throw Error("window: the centre must be finite and the width finite and not negative");
  }
  const double lower = std::max(centre - 0.5 * width, rangeLow);
  const double upper = std::min(centre + 0.5 * width, rangeHigh);
  if (lower > upper)
  {
    std::ostringstream s;
    s << "window: centre " << centre << " width " << width << " lies outside the range ["
      << rangeLow << ", " << rangeHigh << "]";
    throw Error(s.str());
  }
  return Threshold(image, lower, upper, label, progress);
}
