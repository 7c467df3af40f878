#include "lumenVolumeViewWidget.h"

#include "lumenBuiltinRenderingMethods.h"
#include "lumenError.h"
#include "lumenVTKMessageCapture.h"
#include "lumenVolumeScene.h"

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <string>

lumenVolumeViewWidget::lumenVolumeViewWidget(QWidget* parent)
  : QVTKOpenGLNativeWidget(parent)
  , Scene(std::make_unique<lumen::VolumeScene>(lumen::BuiltinRenderingMethods()))
{
  this->Settings.Mapper = "lumen-raycast";
  this->Settings.Interactive = true;
  this->Settings.Camera.Elevation = -90.0;
  this->Settings.Camera.Zoom = 1.3;

  vtkNew<vtkGenericOpenGLRenderWindow> window;
  window->AddRenderer(this->Scene->GetRenderer());
  this->setRenderWindow(window);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  this->interactor()->SetInteractorStyle(style);
}

lumenVolumeViewWidget::~lumenVolumeViewWidget() = default;

void lumenVolumeViewWidget::SetImage(vtkImageData* image)
{
  const vtkSmartPointer<vtkImageData> previous = this->Scene->GetImage();
  this->Scene->SetImage(image);
  if (this->CurrentPreset)
  {
    try
    {
      this->Scene->Apply(*this->CurrentPreset, this->Settings);
    }
    catch (...)
    {
      // A failed Apply leaves the mapper and property as they were; only the input changed.
      this->Scene->SetImage(previous);
      throw;
    }
  }
  this->ResetCamera();
}

void lumenVolumeViewWidget::ApplyPreset(const lumen::Preset& preset)
{
  if (this->Scene->GetImage())
  {
    this->ApplyAndRender(preset, this->Settings);
  }
  else
  {
    // A mapper without input reports an error at every render: only check the preset now and
    // configure the mapper with the first volume.
    const lumen::RenderingMethodRegistry& registry = lumen::BuiltinRenderingMethods();
    lumen::RenderingMethodRegistry::Validate(registry.Get(this->Settings.Mapper),
      lumen::EffectivePreset(preset, this->Settings), this->Settings);
    this->renderWindow()->Render();
  }
  this->CurrentPreset = preset;
}

void lumenVolumeViewWidget::SetRenderSettings(const lumen::RenderSettings& settings)
{
  lumen::RenderSettings next = settings;
  next.Interactive = true;
  const lumen::Preset preset = this->CurrentPreset.value_or(lumen::Preset());
  if (this->Scene->GetImage() && this->CurrentPreset)
  {
    this->ApplyAndRender(preset, next);
  }
  else
  {
    // As in ApplyPreset: without a volume (or a preset), only check; the first volume with a
    // preset configures the mapper.
    lumen::RenderingMethodRegistry::Validate(lumen::BuiltinRenderingMethods().Get(next.Mapper),
      lumen::EffectivePreset(preset, next), next);
    this->renderWindow()->Render();
  }
  this->Settings = next;
}

const lumen::RenderSettings& lumenVolumeViewWidget::GetRenderSettings() const
{
  return this->Settings;
}

void lumenVolumeViewWidget::ApplyAndRender(
  const lumen::Preset& preset, const lumen::RenderSettings& settings)
{
  this->Scene->Apply(preset, settings);
  std::string error;
  {
    lumen::VTKMessageCapture capture;
    this->renderWindow()->Render();
    if (!capture.HasError())
    {
      return;
    }
    error = capture.FirstError();
  }
  // Some combinations only the mapper refuses, when it renders (lumen-raycast: pre-classification
  // with cubic interpolation): put back what was shown before.
  if (this->CurrentPreset)
  {
    this->Scene->Apply(*this->CurrentPreset, this->Settings);
    this->renderWindow()->Render();
  }
  throw lumen::Error("mapper " + settings.Mapper + ": " + error);
}

void lumenVolumeViewWidget::SetLabels(vtkImageData* labels, const lumen::SegmentTable& table)
{
  const vtkSmartPointer<vtkImageData> previousLabels = this->Scene->GetLabels();
  const lumen::SegmentTable previousTable = this->Table;
  this->Scene->SetLabels(labels, table);
  this->Table = table;
  if (!this->Scene->GetImage() || !this->CurrentPreset)
  {
    return;
  }
  try
  {
    this->ApplyAndRender(*this->CurrentPreset, this->Settings);
  }
  catch (...)
  {
    this->Scene->SetLabels(previousLabels, previousTable);
    this->Table = previousTable;
    try
    {
      this->Scene->Apply(*this->CurrentPreset, this->Settings);
    }
    catch (const lumen::Error&)
    {
      // The previous labels were rendered with these settings before; nothing else to restore.
    }
    this->renderWindow()->Render();
    throw;
  }
}

vtkImageData* lumenVolumeViewWidget::GetLabels() const
{
  return this->Scene->GetLabels();
}

void lumenVolumeViewWidget::ResetCamera()
{
  // ApplyCamera turns the camera from where it is; start from VTK's default, as lumen-render's
  // fresh renderer does, so that every reset gives the same view.
  vtkCamera* camera = this->Scene->GetRenderer()->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, 1.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  lumen::ApplyCamera(this->Settings.Camera, this->Scene->GetRenderer());
  this->renderWindow()->Render();
}

QImage lumenVolumeViewWidget::GrabImage()
{
  this->renderWindow()->Render();
  return this->grabFramebuffer();
}
