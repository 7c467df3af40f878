#include "lumenVolumePropertyBuilder.h"

#include "lumenError.h"

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

void lumen::ApplyPreset(const Preset& preset, vtkVolumeProperty* property)
{
  if (preset.InterpolationMode == Interpolation::Cubic)
  {
    throw lumen::Error("preset " + preset.Name +
      ": cubic interpolation cannot be expressed in vtkVolumeProperty (VTK 9.1)");
  }
  if (!preset.TransferFunction2D.empty())
  {
    throw lumen::Error("preset " + preset.Name +
      ": 2D transfer functions are not supported by this rendering method yet");
  }
  vtkNew<vtkColorTransferFunction> color;
  for (const auto& c : preset.Color)
  {
    color->AddRGBPoint(c.Value, c.R, c.G, c.B);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  for (const auto& o : preset.Opacity)
  {
    opacity->AddPoint(o.Value, o.Alpha);
  }
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  if (preset.GradientOpacity.empty())
  {
    property->DisableGradientOpacityOn();
  }
  else
  {
    vtkNew<vtkPiecewiseFunction> gradient;
    for (const auto& o : preset.GradientOpacity)
    {
      gradient->AddPoint(o.Value, o.Alpha);
    }
    property->SetGradientOpacity(gradient);
    property->DisableGradientOpacityOff();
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
