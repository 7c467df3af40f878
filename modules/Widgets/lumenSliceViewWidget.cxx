#include "lumenSliceViewWidget.h"

#include "lumenSeedMarkers.h"
#include "lumenSliceCursor.h"
#include "lumenSliceInteractorStyle.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCornerAnnotation.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <QString>

#include <cmath>

namespace
{
// The patient direction a world vector points to, in LPS: +x left, +y posterior, +z superior.
const char* PatientDirection(const double v[3])
{
  int axis = 0;
  for (int i = 1; i < 3; ++i)
  {
    if (std::abs(v[i]) > std::abs(v[axis]))
    {
      axis = i;
    }
  }
  static const char* const positive[3] = { "L", "P", "S" };
  static const char* const negative[3] = { "R", "A", "I" };
  return v[axis] >= 0.0 ? positive[axis] : negative[axis];
}
}

lumenSliceViewWidget::lumenSliceViewWidget(lumen::SliceOrientation orientation, QWidget* parent)
  : QVTKOpenGLNativeWidget(parent)
  , Scene(orientation)
  , Cursor(std::make_unique<lumenSliceCursor>())
  , Seeds(std::make_unique<lumenSeedMarkers>())
{
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  window->SetNumberOfLayers(2);
  window->AddRenderer(this->Scene.GetRenderer());
  window->AddRenderer(this->Scene.GetOverlayRenderer());
  this->setRenderWindow(window);

  this->Annotation->SetMaximumFontSize(14);
  this->Annotation->SetLinearFontScaleFactor(2.0);
  this->Annotation->SetNonlinearFontScaleFactor(1.0);
  this->Annotation->GetTextProperty()->SetColor(0.9, 0.9, 0.6);
  this->Scene.GetRenderer()->AddViewProp(this->Annotation);

  this->Style->SetScene(&this->Scene);
  this->Style->SetCursorMovedCallback([this](const std::array<double, 3>& world)
    { emit this->cursorMoved(world[0], world[1], world[2]); });
  this->Style->SetSeedPickedCallback([this](const std::array<double, 3>& world)
    { emit this->seedPicked(world[0], world[1], world[2]); });
  this->Style->SetWindowLevelChangedCallback(
    [this]
    {
      this->UpdateOverlay();
      this->Render();
    });
  this->interactor()->SetInteractorStyle(this->Style);
  this->UpdateOverlay();
}

lumenSliceViewWidget::~lumenSliceViewWidget()
{
  // The interactor, and with it the style, outlives these members: leave it nothing to call.
  this->Style->SetScene(nullptr);
  this->Style->SetCursorMovedCallback(nullptr);
  this->Style->SetSeedPickedCallback(nullptr);
  this->Style->SetWindowLevelChangedCallback(nullptr);
}

void lumenSliceViewWidget::SetImage(vtkImageData* image)
{
  this->Image = image;
  this->Scene.SetImage(image);
  vtkRenderer* renderer = this->Scene.GetOverlayRenderer();
  renderer->RemoveActor(this->Cursor->GetActor());
  renderer->RemoveActor(this->Seeds->GetActor());
  this->Seeds->SetSeeds({}, {});
  if (image)
  {
    renderer->AddActor(this->Cursor->GetActor());
    renderer->AddActor(this->Seeds->GetActor());
  }
  this->SetCursor(this->Scene.GetCursor());
}

void lumenSliceViewWidget::SetWindowLevel(double window, double level)
{
  this->Scene.SetWindowLevel(window, level);
  this->UpdateOverlay();
  this->Render();
}

void lumenSliceViewWidget::SetCursor(const std::array<double, 3>& world)
{
  this->Scene.SetCursor(world);
  if (this->Image)
  {
    double bounds[6];
    this->Image->GetBounds(bounds);
    this->Cursor->Update(this->Scene.GetCursor(), this->Scene.GetNormal(), bounds,
      this->Scene.GetRenderer()->GetActiveCamera());
    this->UpdateSeeds();
    this->Scene.GetRenderer()->ResetCameraClippingRange();
  }
  this->UpdateOverlay();
  this->Render();
}

std::array<double, 3> lumenSliceViewWidget::GetCursor() const
{
  return this->Scene.GetCursor();
}

void lumenSliceViewWidget::SetLabels(vtkImageData* labels, const lumen::SegmentTable& table)
{
  this->Scene.SetLabels(this->Image ? labels : nullptr, table);
  this->Render();
}

void lumenSliceViewWidget::SetLabelOpacity(double opacity)
{
  this->Scene.SetLabelOpacity(opacity);
  this->Render();
}

void lumenSliceViewWidget::SetSeeds(
  const std::vector<lumen::EditSeed>& seeds, const lumen::SegmentTable& table)
{
  this->Seeds->SetSeeds(seeds, table);
  this->UpdateSeeds();
  this->Render();
}

void lumenSliceViewWidget::UpdateSeeds()
{
  if (!this->Image)
  {
    return;
  }
  const auto n = this->Scene.GetNormal();
  const double* s = this->Image->GetSpacing();
  const double half = 0.5 * (std::abs(n[0]) * s[0] + std::abs(n[1]) * s[1] + std::abs(n[2]) * s[2]);
  this->Seeds->Update(
    this->Scene.GetCursor(), n, half, this->Scene.GetRenderer()->GetActiveCamera());
}

QImage lumenSliceViewWidget::GrabImage()
{
  this->Render();
  return this->grabFramebuffer();
}

lumen::SliceOrientation lumenSliceViewWidget::GetOrientation() const
{
  return this->Scene.GetOrientation();
}

void lumenSliceViewWidget::UpdateOverlay()
{
  QString title = lumen::ToString(this->Scene.GetOrientation());
  title[0] = title[0].toUpper();
  this->Annotation->SetText(vtkCornerAnnotation::UpperLeft, title.toUtf8().constData());
  if (!this->Image)
  {
    return;
  }
  const auto cursor = this->Scene.GetCursor();
  const auto n = this->Scene.GetNormal();
  const double position = cursor[0] * n[0] + cursor[1] * n[1] + cursor[2] * n[2];
  static const char* const axisNames[3] = { "x", "y", "z" };
  const int axis = std::abs(n[0]) > 0.5 ? 0 : std::abs(n[1]) > 0.5 ? 1 : 2;
  const QString slice = QString("%1 = %2 mm").arg(axisNames[axis]).arg(position, 0, 'f', 1);
  const QString windowLevel = QString("W %1  L %2")
                                .arg(this->Scene.GetWindow(), 0, 'f', 0)
                                .arg(this->Scene.GetLevel(), 0, 'f', 0);
  this->Annotation->SetText(vtkCornerAnnotation::LowerLeft, slice.toUtf8().constData());
  this->Annotation->SetText(vtkCornerAnnotation::LowerRight, windowLevel.toUtf8().constData());

  // The edge labels come from the camera, so they show what the screen really shows.
  vtkCamera* camera = this->Scene.GetRenderer()->GetActiveCamera();
  double up[3], projection[3], right[3], down[3], left[3];
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(projection);
  vtkMath::Cross(projection, up, right);
  for (int i = 0; i < 3; ++i)
  {
    down[i] = -up[i];
    left[i] = -right[i];
  }
  this->Annotation->SetText(vtkCornerAnnotation::UpperEdge, PatientDirection(up));
  this->Annotation->SetText(vtkCornerAnnotation::LowerEdge, PatientDirection(down));
  this->Annotation->SetText(vtkCornerAnnotation::RightEdge, PatientDirection(right));
  this->Annotation->SetText(vtkCornerAnnotation::LeftEdge, PatientDirection(left));
}

void lumenSliceViewWidget::Render()
{
  this->renderWindow()->Render();
}
