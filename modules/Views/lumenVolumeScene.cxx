#include "lumenVolumeScene.h"

#include "lumenError.h"
#include "lumenVolumePropertyBuilder.h"

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeMapper.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>

struct lumen::VolumeScene::Internals
{
  const RenderingMethodRegistry* Registry = nullptr;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolume> Volume;
  vtkSmartPointer<vtkVolumeMapper> Mapper;
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkImageData> Labels;
  SegmentTable Segments;
  std::string MethodName;
};

lumen::VolumeScene::VolumeScene(const RenderingMethodRegistry& registry)
  : Impl(new Internals)
{
  this->Impl->Registry = &registry;
  this->Impl->Renderer->AddVolume(this->Impl->Volume);
}

lumen::VolumeScene::~VolumeScene() = default;

void lumen::VolumeScene::SetImage(vtkImageData* image)
{
  this->Impl->Image = image;
  if (this->Impl->Mapper)
  {
    this->Impl->Mapper->SetInputData(image);
  }
}

vtkImageData* lumen::VolumeScene::GetImage() const
{
  return this->Impl->Image;
}

void lumen::VolumeScene::SetLabels(vtkImageData* labels, const SegmentTable& table)
{
  this->Impl->Labels = labels;
  this->Impl->Segments = labels ? table : SegmentTable();
}

vtkImageData* lumen::VolumeScene::GetLabels() const
{
  return this->Impl->Labels;
}

double lumen::VolumeScene::DefaultSampleDistance(vtkImageData* image)
{
  if (!image)
  {
    return 1.0;
  }
  const double* s = image->GetSpacing();
  return 0.5 * std::min({ s[0], s[1], s[2] });
}

void lumen::VolumeScene::Apply(const Preset& preset, const RenderSettings& settings)
{
  const RenderingMethod& method = this->Impl->Registry->Get(settings.Mapper);
  const Preset effective = EffectivePreset(preset, settings);
  RenderingMethodRegistry::Validate(method, effective, settings);
  if (this->Impl->Labels)
  {
    RenderingMethodRegistry::ValidateLabels(
      method, effective, settings, this->Impl->Labels->GetScalarType() != VTK_UNSIGNED_CHAR);
  }
  if (!method.Capabilities.DirectionMatrix && this->Impl->Image)
  {
    vtkMatrix3x3* d = this->Impl->Image->GetDirectionMatrix();
    bool identity = true;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        identity = identity && std::abs(d->GetElement(r, c) - (r == c ? 1.0 : 0.0)) < 1e-9;
      }
    }
    if (!identity)
    {
      throw lumen::Error("mapper " + method.Name +
        " ignores the volume's direction matrix (VTK 9.1) and would show it mirrored or "
        "rotated; use lumen-raycast or vtk-gpu");
    }
  }

  vtkNew<vtkVolumeProperty> property;
  // VTK 9.1's property holds nearest or linear only; cubic reaches the mapper through Configure
  // (Validate has checked that the method renders it).
  Preset forProperty = effective;
  if (forProperty.InterpolationMode == Interpolation::Cubic)
  {
    forProperty.InterpolationMode = Interpolation::Linear;
  }
  ApplyPreset(forProperty, property);

  vtkSmartPointer<vtkVolumeMapper> mapper = this->Impl->Mapper;
  if (!mapper || this->Impl->MethodName != method.Name)
  {
    mapper = method.Create();
  }
  RenderSettings resolved = settings;
  if (!resolved.SampleDistance)
  {
    resolved.SampleDistance = DefaultSampleDistance(this->Impl->Image);
  }
  if (this->Impl->Image && resolved.SampleDistance)
  {
    // A ray across the diagonal must stay within a bounded number of samples: a step far below
    // the voxel size would only make a mapper hang.
    const double diagonal = this->Impl->Image->GetLength();
    const double samples = diagonal / *resolved.SampleDistance;
    if (samples > MaximumSamplesPerRay)
    {
      throw lumen::Error("--sample-distance " + std::to_string(*resolved.SampleDistance) +
        " mm gives " + std::to_string(static_cast<long long>(samples)) +
        " samples across the volume; the limit is " +
        std::to_string(static_cast<long long>(MaximumSamplesPerRay)));
    }
  }
  method.Configure(mapper, property, effective, resolved);
  if (method.ConfigureLabels)
  {
    method.ConfigureLabels(mapper, property, this->Impl->Labels, this->Impl->Segments);
  }
  mapper->SetInputData(this->Impl->Image);

  this->Impl->Mapper = mapper;
  this->Impl->MethodName = method.Name;
  this->Impl->Volume->SetMapper(mapper);
  this->Impl->Volume->SetProperty(property);
  this->Impl->Renderer->SetBackground(settings.Background.data());
}

vtkRenderer* lumen::VolumeScene::GetRenderer() const
{
  return this->Impl->Renderer;
}

vtkVolumeMapper* lumen::VolumeScene::GetMapper() const
{
  return this->Impl->Mapper;
}

vtkVolumeProperty* lumen::VolumeScene::GetProperty() const
{
  return this->Impl->Volume->GetProperty();
}

const std::string& lumen::VolumeScene::GetMethodName() const
{
  return this->Impl->MethodName;
}
