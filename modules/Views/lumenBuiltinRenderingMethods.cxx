#include "lumenBuiltinRenderingMethods.h"

#include "lumenError.h"
#include "lumenGPULabelMapAdapter.h"
#include "lumenRayCastMapper.h"
#include "lumenSegmentTable.h"
#include "lumenSliceMapper.h"
#include "lumenVolumeMapperBase.h"

#include <vtkContourValues.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkSmartVolumeMapper.h>
#include <vtkVolumeProperty.h>

#include <functional>
#include <string>

namespace
{
// Blend mode and iso-value, common to every mapper.
void ConfigureBlend(vtkVolumeMapper* mapper, vtkVolumeProperty* property,
  const lumen::Preset& preset, const lumen::RenderSettings& settings)
{
  mapper->SetBlendMode(
    lumenVolumeMapperBase::ToVTKBlendMode(preset.Blend.value_or(lumen::BlendMode::Composite)));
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

// A Lumen mapper's settings from the effective preset and the scene's settings; the registry has
// checked them against the mapper's capabilities.
lumen::MapperOptions LumenOptions(const lumen::Preset& preset, const lumen::RenderSettings& s)
{
  lumen::MapperOptions o;
  o.SampleDistance = s.SampleDistance;
  o.Sampling = preset.InterpolationMode.value_or(lumen::Interpolation::Linear);
  o.ClassificationMode = s.ClassificationMode.value_or(lumen::Classification::Post);
  o.Gradient = s.Gradient.value_or(lumen::GradientMode::Central);
  o.PreIntegration = s.PreIntegration;
  o.IsoContour = preset.IsoContour;
  o.ImageSampleDistance = s.ImageSampleDistance;
  o.Interactive = s.Interactive;
  o.Jitter = s.Jitter;
  o.EarlyTermination = s.EarlyTermination;
  o.BackToFront = s.BackToFront;
  o.DoublePrecision = s.DoublePrecision;
  o.Slices = s.Slices;
  o.OpacityCorrection = s.OpacityCorrection;
  return o;
}

/**
 * The registration of a Lumen mapper (a lumenVolumeMapperBase): a new mapper of the class, made
 * into this method's variant; its capabilities as the mapper states them; its settings through
 * lumenVolumeMapperBase::ApplyOptions; its labels through the base's label API.
 */
template <class Mapper>
lumen::RenderingMethod LumenMethod(const std::string& name, const std::string& description,
  const std::function<void(Mapper&)>& variant = {})
{
  lumen::RenderingMethod method;
  method.Name = name;
  method.Description = description;
  method.Create = [variant]
  {
    auto mapper = vtkSmartPointer<Mapper>::New();
    if (variant)
    {
      variant(*mapper);
    }
    return vtkSmartPointer<vtkVolumeMapper>(mapper);
  };
  method.Capabilities = As<Mapper>(method.Create())->GetCapabilities();
  method.Configure = [](vtkVolumeMapper* m, vtkVolumeProperty* property,
                       const lumen::Preset& preset, const lumen::RenderSettings& settings)
  {
    auto* mapper = As<lumenVolumeMapperBase>(m);
    ConfigureBlend(mapper, property, preset, settings);
    mapper->ApplyOptions(LumenOptions(preset, settings));
  };
  method.ConfigureLabels = [](vtkVolumeMapper* m, vtkVolumeProperty*, vtkImageData* labels,
                             const lumen::SegmentTable& table)
  {
    auto* mapper = As<lumenVolumeMapperBase>(m);
    mapper->SetLabelMap(labels);
    mapper->SetSegments(labels ? table : lumen::SegmentTable());
  };
  return method;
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
  registry.Register(LumenMethod<lumenRayCastMapper>(
    "lumen-raycast", "Lumen's CPU ray caster (lumenRayCastMapper)"));
  // Texture slicing (docs/slice-mapper.md): 2D object-aligned stacks, 3D view-aligned slices.
  registry.Register(LumenMethod<lumenSliceMapper>("lumen-slice2d",
    "Lumen's OpenGL texture slicer, object-aligned stacks of 2D textures (lumenSliceMapper)",
    [](lumenSliceMapper& m) { m.SetSliceModeTo2D(); }));
  registry.Register(LumenMethod<lumenSliceMapper>("lumen-slice3d",
    "Lumen's OpenGL texture slicer, view-aligned slices of a 3D texture (lumenSliceMapper)",
    [](lumenSliceMapper& m) { m.SetSliceModeTo3D(); }));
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
