#include "lumenSliceTestSupport.h"

#include "lumenBatchRender.h"
#include "lumenBuiltinRenderingMethods.h"
#include "lumenTestSupport.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>

#include <algorithm>
#include <cmath>

vtkSmartPointer<vtkImageData> lumen::test::RenderVolume(
  vtkImageData* volume, const Preset& preset, const RenderSettings& settings)
{
  EnsureDisplay();
  return lumen::RenderScene(volume, preset, settings, lumen::BuiltinRenderingMethods()).Image;
}

lumen::RenderSettings lumen::test::SmallParallel(const std::string& mapper, int size)
{
  RenderSettings s;
  s.Mapper = mapper;
  s.Size = { { size, size } };
  s.Camera.Parallel = true;
  s.Camera.Zoom = 1.0;
  return s;
}

void lumen::test::Pixel(vtkImageData* image, int i, int j, double rgb[3])
{
  const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer(i, j, 0));
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = p[c] / 255.0;
  }
}

lumen::test::RGBDifference lumen::test::Difference(vtkImageData* a, vtkImageData* b)
{
  RGBDifference d;
  d.Mean = MeanAbsoluteDifference(a, b, &d.Max);
  return d;
}

int lumen::test::ChannelsOffBy(vtkImageData* a, vtkImageData* b, int steps)
{
  const auto* p = static_cast<const unsigned char*>(a->GetScalarPointer());
  const auto* q = static_cast<const unsigned char*>(b->GetScalarPointer());
  int off = 0;
  for (vtkIdType i = 0; i < 3 * std::min(a->GetNumberOfPoints(), b->GetNumberOfPoints()); ++i)
  {
    off += std::abs(p[i] - q[i]) > steps ? 1 : 0;
  }
  return off;
}

namespace
{
void CollectError(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* errors = static_cast<std::vector<std::string>*>(clientData);
  errors->emplace_back(callData ? static_cast<const char*>(callData) : "");
}
}

lumen::test::SliceScene::SliceScene(vtkImageData* volume, int size)
{
  EnsureDisplay();
  this->Mapper->SetInputData(volume);
  this->Property->SetColor(this->Color);
  this->Property->SetScalarOpacity(this->Opacity);
  this->Property->SetInterpolationTypeToLinear();
  this->Property->ShadeOff();
  this->Volume->SetMapper(this->Mapper);
  this->Volume->SetProperty(this->Property);
  this->Renderer->AddVolume(this->Volume);
  this->Renderer->SetBackground(0, 0, 0);
  this->Window->SetOffScreenRendering(1);
  this->Window->SetMultiSamples(0);
  this->Window->SetSize(size, size);
  this->Window->AddRenderer(this->Renderer);
  this->Renderer->GetActiveCamera()->ParallelProjectionOn();
  this->Renderer->ResetCamera();
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(CollectError);
  callback->SetClientData(&this->Errors);
  this->Observer = this->Mapper->AddObserver(vtkCommand::ErrorEvent, callback);
}

lumen::test::SliceScene::~SliceScene()
{
  this->Mapper->RemoveObserver(this->Observer);
  this->Mapper->ReleaseGraphicsResources(this->Window);
}

vtkSmartPointer<vtkImageData> lumen::test::SliceScene::Render()
{
  this->Renderer->ResetCameraClippingRange();
  this->Window->Render();
  return lumen::CaptureWindow(this->Window);
}
