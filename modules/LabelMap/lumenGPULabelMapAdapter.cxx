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

#include <array>
#include <cmath>
#include <cstdint>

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
  const double unit = property->GetScalarOpacityUnitDistance();
  for (const auto& s : table.Segments)
  {
    if (!s.Visible)
    {
      continue;
    }
    if (s.TransferFunction.Shade != shade)
    {
      throw lumen::Error("mapper vtk-gpu shades every segment as the volume (VTK 9.1); segment " +
        std::to_string(s.Id) + " asks for shading " + (s.TransferFunction.Shade ? "on" : "off"));
    }
    if (std::abs(s.TransferFunction.ScalarOpacityUnitDistance - unit) > 1e-9 * unit)
    {
      throw lumen::Error("mapper vtk-gpu does not correct label opacities for the sample "
                         "distance (VTK 9.1); segment " +
        std::to_string(s.Id) + " needs the volume's scalar_opacity_unit_distance");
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
    opacity->DeepCopy(source->GetScalarOpacity());
    if (segment && !segment->Visible)
    {
      opacity->RemoveAllPoints();
      opacity->AddPoint(0.0, 0.0);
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
