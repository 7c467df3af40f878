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
#include <cstdio>

namespace
{
std::string Number(double v)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g", v);
  return text;
}
}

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

void lumen::VolumeScene::CheckSampling(
  vtkImageData* image, const RenderSettings& settings, double distance)
{
  // Where the distance came from, so that the message names what the user can change.
  const std::string from = settings.SampleDistance
    ? "--sample-distance " + Number(distance) + " mm"
    : "the default sample distance, half the smallest voxel spacing (" + Number(distance) + " mm),";
  if (!(distance > 0.0) || !std::isfinite(distance))
  {
    throw lumen::Error(from + " is not a positive length");
  }
  // A ray across the diagonal must stay within a bounded number of samples: a step far below
  // the voxel size would only make a mapper hang.
  const double diagonal = image->GetLength();
  if (!std::isfinite(diagonal))
  {
    throw lumen::Error("the volume's diagonal is not finite (its spacing or extent is absurd)");
  }
  const double perRay = diagonal / distance;
  if (perRay > MaximumSamplesPerRay)
  {
    throw lumen::Error(from + " gives " + Number(perRay) + " samples across the volume's " +
      Number(diagonal) + " mm diagonal; the limit is " + Number(MaximumSamplesPerRay) +
      (settings.SampleDistance ? "" : " (give a larger --sample-distance)"));
  }
  // And a frame within a bounded number of samples: rays (one per pixel, or per N x N pixels
  // with --image-sample-distance N) times samples per ray (the slices with --slices).
  const double n = settings.ImageSampleDistance.value_or(1);
  const double rays = std::ceil(settings.Size[0] / n) * std::ceil(settings.Size[1] / n);
  const double samples = settings.Slices ? static_cast<double>(*settings.Slices) : perRay;
  if (rays * samples > MaximumSamplesPerFrame)
  {
    const std::string size =
      std::to_string(settings.Size[0]) + "x" + std::to_string(settings.Size[1]);
    const std::string step =
      settings.Slices ? "--slices " + std::to_string(*settings.Slices) : from;
    throw lumen::Error("--size " + size + " with " + step + " gives " + Number(rays * samples) +
      " samples per frame (" + Number(rays) + " rays x " + Number(samples) + "); the limit is " +
      Number(MaximumSamplesPerFrame) + ": lower --size or the sampling");
  }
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
    CheckSampling(this->Impl->Image, settings, *resolved.SampleDistance);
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
