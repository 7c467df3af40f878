#include "lumenBuiltinRenderingMethods.h"

#include "lumenError.h"
#include "lumenGPULabelMapAdapter.h"
#include "lumenRayCastMapper.h"
#include "lumenSegmentTable.h"
#include "lumenSliceMapper.h"

#include <vtkContourValues.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkSmartVolumeMapper.h>
#include <vtkVolumeProperty.h>

namespace
{
int VTKBlend(lumen::BlendMode mode)
{
  switch (mode)
  {
    case lumen::BlendMode::Composite:
      return vtkVolumeMapper::COMPOSITE_BLEND;
    case lumen::BlendMode::MaximumIntensity:
      return vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
    case lumen::BlendMode::MinimumIntensity:
      return vtkVolumeMapper::MINIMUM_INTENSITY_BLEND;
    case lumen::BlendMode::AverageIntensity:
      return vtkVolumeMapper::AVERAGE_INTENSITY_BLEND;
    case lumen::BlendMode::Additive:
      return vtkVolumeMapper::ADDITIVE_BLEND;
    case lumen::BlendMode::IsoSurface:
      return vtkVolumeMapper::ISOSURFACE_BLEND;
  }
  return vtkVolumeMapper::COMPOSITE_BLEND;
}

// Blend mode and iso-value, common to the three VTK mappers.
void ConfigureBlend(vtkVolumeMapper* mapper, vtkVolumeProperty* property,
  const lumen::Preset& preset, const lumen::RenderSettings& settings)
{
  mapper->SetBlendMode(VTKBlend(preset.Blend.value_or(lumen::BlendMode::Composite)));
  property->GetIsoSurfaceValues()->SetNumberOfContours(0);
  if (settings.IsoValue)
  {
    property->GetIsoSurfaceValues()->SetValue(0, *settings.IsoValue);
  }
}

// The mapper Configure receives is the one its method's Create made.
template <class T>
T* As(vtkVolumeMapper* mapper)
{
  T* typed = T::SafeDownCast(mapper);
  if (!typed)
  {
    throw lumen::Error("internal: Configure received a mapper its method did not create");
  }
  return typed;
}

const std::set<lumen::BlendMode> FixedBlends = { lumen::BlendMode::Composite,
  lumen::BlendMode::MaximumIntensity, lumen::BlendMode::MinimumIntensity,
  lumen::BlendMode::Additive };
}

void lumen::RegisterVTKRenderingMethods(RenderingMethodRegistry& registry)
{
  RenderingMethod gpu;
  gpu.Name = "vtk-gpu";
  gpu.Description = "VTK's GPU ray caster (vtkGPUVolumeRayCastMapper)";
  gpu.Capabilities.Blends = { BlendMode::Composite, BlendMode::MaximumIntensity,
    BlendMode::MinimumIntensity, BlendMode::AverageIntensity, BlendMode::Additive,
    BlendMode::IsoSurface };
  gpu.Capabilities.ImageSampleDistance = true;
  gpu.Capabilities.Jitter = true;
  gpu.Create = []
  { return vtkSmartPointer<vtkVolumeMapper>(vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New()); };
  gpu.Configure = [](vtkVolumeMapper* m, vtkVolumeProperty* property, const Preset& preset,
                    const RenderSettings& settings)
  {
    auto* mapper = As<vtkGPUVolumeRayCastMapper>(m);
    ConfigureBlend(mapper, property, preset, settings);
    mapper->SetAutoAdjustSampleDistances(settings.Interactive ? 1 : 0);
    mapper->SetLockSampleDistanceToInputSpacing(0);
    mapper->SetUseJittering(settings.Jitter ? 1 : 0);
    mapper->SetImageSampleDistance(static_cast<float>(settings.ImageSampleDistance.value_or(1)));
    if (settings.SampleDistance)
    {
      mapper->SetSampleDistance(static_cast<float>(*settings.SampleDistance));
    }
  };
  // The reference for label maps (lumenGPULabelMapAdapter): uint8 maps, composite only (VTK
  // 9.1's label-map shader code sits in the composite path).
  gpu.Capabilities.LabelBlends = { BlendMode::Composite };
  gpu.ConfigureLabels = [](vtkVolumeMapper* m, vtkVolumeProperty* property, vtkImageData* labels,
                          const SegmentTable& table)
  {
    auto* mapper = As<vtkGPUVolumeRayCastMapper>(m);
    if (labels)
    {
      ConfigureGPULabelMap(mapper, property, labels, table);
    }
    else
    {
      ClearGPULabelMap(mapper, property);
    }
  };
  registry.Register(gpu);

  RenderingMethod fixed;
  fixed.Name = "vtk-fixed";
  fixed.Description = "VTK's CPU fixed-point ray caster (vtkFixedPointVolumeRayCastMapper)";
  fixed.Capabilities.Blends = FixedBlends;
  fixed.Capabilities.ImageSampleDistance = true;
  // VTK 9.1's fixed-point mapper ignores the direction matrix: it would show such a volume
  // mirrored or rotated.
  fixed.Capabilities.DirectionMatrix = false;
  fixed.Create = []
  {
    return vtkSmartPointer<vtkVolumeMapper>(
      vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New());
  };
  fixed.Configure = [](vtkVolumeMapper* m, vtkVolumeProperty* property, const Preset& preset,
                      const RenderSettings& settings)
  {
    auto* mapper = As<vtkFixedPointVolumeRayCastMapper>(m);
    ConfigureBlend(mapper, property, preset, settings);
    mapper->SetAutoAdjustSampleDistances(settings.Interactive ? 1 : 0);
    mapper->SetLockSampleDistanceToInputSpacing(0);
    mapper->SetImageSampleDistance(static_cast<float>(settings.ImageSampleDistance.value_or(1)));
    if (settings.SampleDistance)
    {
      mapper->SetSampleDistance(static_cast<float>(*settings.SampleDistance));
    }
  };
  registry.Register(fixed);

  RenderingMethod smart;
  smart.Name = "vtk-smart";
  smart.Description = "VTK's smart mapper (vtkSmartVolumeMapper), GPU when available";
  smart.Capabilities.Blends = FixedBlends;
  smart.Capabilities.DirectionMatrix = false; // it may fall back to the fixed-point mapper
  smart.Create = []
  { return vtkSmartPointer<vtkVolumeMapper>(vtkSmartPointer<vtkSmartVolumeMapper>::New()); };
  smart.Configure = [](vtkVolumeMapper* m, vtkVolumeProperty* property, const Preset& preset,
                      const RenderSettings& settings)
  {
    auto* mapper = As<vtkSmartVolumeMapper>(m);
    ConfigureBlend(mapper, property, preset, settings);
    mapper->SetRequestedRenderModeToDefault();
    mapper->SetAutoAdjustSampleDistances(0);
    mapper->SetInteractiveAdjustSampleDistances(settings.Interactive ? 1 : 0);
    if (settings.SampleDistance)
    {
      mapper->SetSampleDistance(static_cast<float>(*settings.SampleDistance));
    }
  };
  registry.Register(smart);
}

void lumen::RegisterLumenRenderingMethods(RenderingMethodRegistry& registry)
{
  RenderingMethod raycast;
  raycast.Name = "lumen-raycast";
  raycast.Description = "Lumen's CPU ray caster (lumenRayCastMapper)";
  raycast.Capabilities.Blends = { BlendMode::Composite, BlendMode::MaximumIntensity,
    BlendMode::MinimumIntensity, BlendMode::AverageIntensity, BlendMode::Additive,
    BlendMode::IsoSurface };
  raycast.Capabilities.Interpolations = { Interpolation::Nearest, Interpolation::Linear,
    Interpolation::Cubic };
  raycast.Capabilities.Classifications = { Classification::Pre, Classification::Post };
  raycast.Capabilities.Gradients = { GradientMode::Central, GradientMode::Forward };
  raycast.Capabilities.IsoContourOpacity = true;
  raycast.Capabilities.TransferFunction2D = true;
  raycast.Capabilities.ImageSampleDistance = true;
  raycast.Capabilities.Jitter = true;
  raycast.Capabilities.EarlyTermination = true;
  raycast.Capabilities.BackToFront = true;
  raycast.Capabilities.PreIntegration = true;
  raycast.Capabilities.LabelBlends = { BlendMode::Composite, BlendMode::Additive };
  raycast.Capabilities.WideLabels = true;
  raycast.Create = []
  { return vtkSmartPointer<vtkVolumeMapper>(vtkSmartPointer<lumenRayCastMapper>::New()); };
  raycast.ConfigureLabels =
    [](vtkVolumeMapper* m, vtkVolumeProperty*, vtkImageData* labels, const SegmentTable& table)
  {
    auto* mapper = As<lumenRayCastMapper>(m);
    mapper->SetLabelMap(labels);
    mapper->SetSegments(labels ? table : SegmentTable());
  };
  raycast.Configure = [](vtkVolumeMapper* m, vtkVolumeProperty* property, const Preset& preset,
                        const RenderSettings& settings)
  {
    auto* mapper = As<lumenRayCastMapper>(m);
    ConfigureBlend(mapper, property, preset, settings);
    if (settings.SampleDistance)
    {
      mapper->SetSampleDistance(*settings.SampleDistance);
    }
    mapper->SetCubicInterpolation(preset.InterpolationMode == Interpolation::Cubic);
    mapper->SetPreClassification(settings.ClassificationMode == Classification::Pre);
    mapper->SetPreIntegration(settings.PreIntegration);
    mapper->SetGradientMode(settings.Gradient == GradientMode::Forward
        ? lumenRayCastMapper::FORWARD_DIFFERENCES
        : lumenRayCastMapper::CENTRAL_DIFFERENCES);
    mapper->SetAutoAdjustSampleDistances(settings.Interactive);
    mapper->SetImageSampleDistance(settings.ImageSampleDistance.value_or(1));
    mapper->SetJittering(settings.Jitter);
    mapper->SetBackToFront(settings.BackToFront);
    mapper->SetEarlyRayTerminationOpacity(settings.EarlyTermination.value_or(1.0 - 1.0 / 512.0));
    if (preset.IsoContour)
    {
      mapper->SetIsoContourOpacity(
        true, preset.IsoContour->Value, preset.IsoContour->Opacity, preset.IsoContour->Radius);
    }
    else
    {
      mapper->SetIsoContourOpacity(false, 0.0, 1.0, 1.0);
    }
  };
  registry.Register(raycast);

  // Texture slicing (lumenSliceMapper, docs/slice-mapper.md): 2D object-aligned stacks and 3D
  // view-aligned slices.
  for (const bool threeD : { false, true })
  {
    RenderingMethod slice;
    slice.Name = threeD ? "lumen-slice3d" : "lumen-slice2d";
    slice.Description = threeD
      ? "Lumen's OpenGL texture slicer, view-aligned slices of a 3D texture (lumenSliceMapper)"
      : "Lumen's OpenGL texture slicer, object-aligned stacks of 2D textures (lumenSliceMapper)";
    slice.Capabilities.Blends = { BlendMode::Composite, BlendMode::MaximumIntensity,
      BlendMode::MinimumIntensity, BlendMode::AverageIntensity, BlendMode::Additive };
    slice.Capabilities.Classifications = { Classification::Pre, Classification::Post };
    slice.Capabilities.Gradients = { GradientMode::Central, GradientMode::Forward };
    slice.Capabilities.SampleDistance = threeD; // 2D: the slices are the voxel planes
    slice.Capabilities.Slices = threeD;
    slice.Capabilities.PreIntegration = true;
    slice.Capabilities.OpacityCorrectionSwitch = true;
    slice.Capabilities.LabelBlends = { BlendMode::Composite, BlendMode::Additive };
    slice.Capabilities.WideLabels = true;
    slice.Create = []
    { return vtkSmartPointer<vtkVolumeMapper>(vtkSmartPointer<lumenSliceMapper>::New()); };
    slice.ConfigureLabels =
      [](vtkVolumeMapper* m, vtkVolumeProperty*, vtkImageData* labels, const SegmentTable& table)
    {
      auto* mapper = As<lumenSliceMapper>(m);
      mapper->SetLabelMap(labels);
      mapper->SetSegments(labels ? table : SegmentTable());
    };
    slice.Configure = [threeD](vtkVolumeMapper* m, vtkVolumeProperty* property,
                        const Preset& preset, const RenderSettings& settings)
    {
      auto* mapper = As<lumenSliceMapper>(m);
      ConfigureBlend(mapper, property, preset, settings);
      mapper->SetSliceMode(threeD ? lumenSliceMapper::SLICES_3D : lumenSliceMapper::SLICES_2D);
      if (settings.SampleDistance)
      {
        mapper->SetSampleDistance(*settings.SampleDistance);
      }
      mapper->SetNumberOfSlices(settings.Slices.value_or(0));
      mapper->SetPreClassification(settings.ClassificationMode == Classification::Pre);
      mapper->SetPreIntegration(settings.PreIntegration);
      mapper->SetOpacityCorrection(settings.OpacityCorrection);
      mapper->SetGradientMode(settings.Gradient == GradientMode::Forward
          ? lumenSliceMapper::FORWARD_DIFFERENCES
          : lumenSliceMapper::CENTRAL_DIFFERENCES);
    };
    registry.Register(slice);
  }
}

const lumen::RenderingMethodRegistry& lumen::BuiltinRenderingMethods()
{
  static const RenderingMethodRegistry registry = []
  {
    RenderingMethodRegistry r;
    RegisterLumenRenderingMethods(r);
    RegisterVTKRenderingMethods(r);
    return r;
  }();
  return registry;
}
