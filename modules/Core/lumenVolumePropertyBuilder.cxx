#include "lumenVolumePropertyBuilder.h"

#include "lumenError.h"

#include <algorithm>

#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkVolumeProperty.h>

#include <vector>

namespace
{
// The points into `function` with one sort, where AddPoint sorts every node per point (minutes
// for 10⁵ points): the nodes AddPoint one by one would leave, sorted by value with the last point
// of each value kept, each with AddPoint's midpoint 0.5 and sharpness 0.
void FillPiecewiseFunction(
  const std::vector<lumen::OpacityPoint>& points, vtkPiecewiseFunction* function)
{
  std::vector<lumen::OpacityPoint> sorted(points);
  std::stable_sort(sorted.begin(), sorted.end(),
    [](const lumen::OpacityPoint& a, const lumen::OpacityPoint& b) { return a.Value < b.Value; });
  std::vector<double> xy;
  xy.reserve(2 * sorted.size());
  for (size_t i = 0; i < sorted.size(); ++i)
  {
    if (i + 1 < sorted.size() && sorted[i + 1].Value == sorted[i].Value)
    {
      continue; // AddPoint replaces a node of the same value
    }
    xy.push_back(sorted[i].Value);
    xy.push_back(sorted[i].Alpha);
  }
  function->RemoveAllPoints();
  if (!xy.empty())
  {
    function->FillFromDataPointer(static_cast<int>(xy.size() / 2), xy.data());
  }
}
}

void lumen::ApplyPreset(const Preset& preset, vtkVolumeProperty* property)
{
  if (preset.InterpolationMode == Interpolation::Cubic)
  {
    throw lumen::Error("preset " + preset.Name +
      ": cubic interpolation cannot be expressed in vtkVolumeProperty (VTK 9.1)");
  }
  vtkNew<vtkColorTransferFunction> color;
  for (const auto& c : preset.Color)
  {
    color->AddRGBPoint(c.Value, c.R, c.G, c.B);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  FillPiecewiseFunction(preset.Opacity, opacity);
  if (!preset.TransferFunction2D.empty() && !preset.GradientOpacity.empty())
  {
    throw lumen::Error(TransferFunction2DWithGradientOpacity(preset.Name));
  }
  // VTK 9.1's SetColor, SetScalarOpacity and SetGradientOpacity each reset the property to TF_1D
  // (vtkVolumeProperty.cxx), so the 1D functions go first and the mode is set last.
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  if (preset.GradientOpacity.empty())
  {
    property->DisableGradientOpacityOn();
  }
  else
  {
    vtkNew<vtkPiecewiseFunction> gradient;
    FillPiecewiseFunction(preset.GradientOpacity, gradient);
    property->SetGradientOpacity(gradient);
    property->DisableGradientOpacityOff();
  }
  if (preset.TransferFunction2D.empty())
  {
    property->SetTransferFunctionMode(vtkVolumeProperty::TF_1D);
  }
  else
  {
    property->SetTransferFunction2D(MakeTransferFunction2D(preset.TransferFunction2D));
    property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
  }
  property->SetScalarOpacityUnitDistance(preset.ScalarOpacityUnitDistance);
  property->SetShade(preset.Shade ? 1 : 0);
  property->SetAmbient(preset.Ambient);
  property->SetDiffuse(preset.Diffuse);
  property->SetSpecular(preset.Specular);
  property->SetSpecularPower(preset.SpecularPower);
  if (preset.InterpolationMode)
  {
    property->SetInterpolationType(preset.InterpolationMode == Interpolation::Nearest
        ? VTK_NEAREST_INTERPOLATION
        : VTK_LINEAR_INTERPOLATION);
  }
}

std::string lumen::TransferFunction2DWithGradientOpacity(const std::string& presetName)
{
  return "preset " + presetName +
    ": transfer_function_2d and gradient_opacity exclude each other (the 2D function already "
    "classifies by gradient magnitude; VTK 9.1 renders gradient opacity in 1D mode only)";
}

vtkSmartPointer<vtkImageData> lumen::MakeTransferFunction2D(
  const std::vector<TransferFunction2DRegion>& regions)
{
  constexpr int width = 256, height = 128;
  double lo = regions.front().ValueMin, hi = regions.front().ValueMax, top = 0.0;
  for (const auto& r : regions)
  {
    lo = std::min(lo, r.ValueMin);
    hi = std::max(hi, r.ValueMax);
    top = std::max(top, r.GradientMax);
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->SetOrigin(lo, 0.0, 0.0);
  image->SetSpacing((hi - lo) / (width - 1), std::max(top, 1e-12) / (height - 1), 1.0);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(width * height);
  float* out = rgba->GetPointer(0);
  for (int j = 0; j < height; ++j)
  {
    const double g = image->GetOrigin()[1] + j * image->GetSpacing()[1];
    for (int i = 0; i < width; ++i)
    {
      const double v = lo + i * image->GetSpacing()[0];
      float* texel = out + 4 * (j * width + i);
      texel[0] = texel[1] = texel[2] = texel[3] = 0.f;
      for (const auto& r : regions)
      {
        if (v >= r.ValueMin && v <= r.ValueMax && g >= r.GradientMin && g <= r.GradientMax &&
          r.Alpha >= texel[3])
        {
          texel[0] = static_cast<float>(r.R);
          texel[1] = static_cast<float>(r.G);
          texel[2] = static_cast<float>(r.B);
          texel[3] = static_cast<float>(r.Alpha);
        }
      }
    }
  }
  image->GetPointData()->SetScalars(rgba);
  return image;
}
