#include "lumenGPULabelMapAdapter.h"

#include "lumenError.h"
#include "lumenSegmentTable.h"
#include "lumenVolumePropertyBuilder.h"

#include <vtkColorTransferFunction.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace
{
// VTK 9.1 uses label opacities per sample as they are: the function corrected for the sample
// distance, α' = 1 − (1 − α)^ratio, sampled at 2048 points over its points' range (and at the
// points themselves), as VTK's own opacity table corrects the volume's function.
void CorrectedOpacity(vtkPiecewiseFunction* in, double ratio, vtkPiecewiseFunction* out)
{
  auto correct = [ratio](double alpha)
  {
    alpha = std::clamp(alpha, 0.0, 1.0);
    return alpha >= 1.0 ? 1.0 : -std::expm1(ratio * std::log1p(-alpha));
  };
  out->RemoveAllPoints();
  double range[2];
  in->GetRange(range);
  const int n = 2048;
  for (int i = 0; i < n; ++i)
  {
    const double x = range[0] + (range[1] - range[0]) * i / (n - 1);
    out->AddPoint(x, correct(in->GetValue(x)));
  }
  for (int i = 0; i < in->GetSize(); ++i)
  {
    double node[4];
    in->GetNodeValue(i, node);
    out->AddPoint(node[0], correct(node[1]));
  }
}
}

void lumen::ConfigureGPULabelMap(vtkGPUVolumeRayCastMapper* mapper, vtkVolumeProperty* property,
  vtkImageData* labels, const SegmentTable& table)
{
  if (!labels || labels->GetScalarType() != VTK_UNSIGNED_CHAR ||
    labels->GetNumberOfScalarComponents() != 1)
  {
    throw lumen::Error("mapper vtk-gpu renders uint8 label maps only (VTK 9.1); this one is " +
      std::string(labels ? labels->GetScalarTypeAsString() : "missing"));
  }
  const bool shade = property->GetShade() != 0;
  for (const auto& s : table.Segments)
  {
    if (s.Visible && s.TransferFunction.Shade != shade)
    {
      throw lumen::Error("mapper vtk-gpu shades every segment as the volume (VTK 9.1); segment " +
        std::to_string(s.Id) + " asks for shading " + (s.TransferFunction.Shade ? "on" : "off"));
    }
  }
  // Which labels occur: those without a segment take the volume's own functions.
  std::array<bool, 256> present{};
  const auto* voxels = static_cast<const std::uint8_t*>(labels->GetScalarPointer());
  const vtkIdType n = labels->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    present[voxels[i]] = true;
  }
  if (!present[0])
  {
    throw lumen::Error("mapper vtk-gpu (VTK 9.1) looks labels up through the mask's value range, "
                       "which is right only when the label map holds unlabelled (0) voxels; this "
                       "one has none");
  }
  ClearGPULabelMap(mapper, property);
  for (int label = 1; label < 256; ++label)
  {
    const Segment* segment = table.Find(static_cast<std::uint16_t>(label));
    if (!segment && !present[label])
    {
      continue;
    }
    vtkNew<vtkVolumeProperty> own;
    if (segment)
    {
      ApplyPreset(segment->TransferFunction, own);
    }
    vtkVolumeProperty* source = segment ? own.Get() : property;
    vtkNew<vtkColorTransferFunction> color;
    color->DeepCopy(source->GetRGBTransferFunction());
    vtkNew<vtkPiecewiseFunction> opacity;
    if (segment && !segment->Visible)
    {
      opacity->AddPoint(0.0, 0.0);
    }
    else
    {
      CorrectedOpacity(source->GetScalarOpacity(),
        mapper->GetSampleDistance() / source->GetScalarOpacityUnitDistance(), opacity);
    }
    property->SetLabelColor(label, color);
    property->SetLabelScalarOpacity(label, opacity);
    if (!source->GetDisableGradientOpacity())
    {
      vtkNew<vtkPiecewiseFunction> gradient;
      gradient->DeepCopy(source->GetGradientOpacity());
      property->SetLabelGradientOpacity(label, gradient);
    }
  }
  mapper->SetMaskInput(labels);
  mapper->SetMaskTypeToLabelMap();
  mapper->SetMaskBlendFactor(1.0f);
}

void lumen::ClearGPULabelMap(vtkGPUVolumeRayCastMapper* mapper, vtkVolumeProperty* property)
{
  for (int label : property->GetLabelMapLabels())
  {
    property->SetLabelColor(label, nullptr);
    property->SetLabelScalarOpacity(label, nullptr);
    property->SetLabelGradientOpacity(label, nullptr);
  }
  mapper->SetMaskInput(nullptr);
}
