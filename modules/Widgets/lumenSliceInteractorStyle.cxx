#include "lumenSliceInteractorStyle.h"

#include "lumenSliceScene.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkImageSlice.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>

namespace
{
// Movement below this many pixels between press and release is a click, not a drag.
constexpr int DragThreshold = 3;
}

vtkStandardNewMacro(lumenSliceInteractorStyle);

lumenSliceInteractorStyle::lumenSliceInteractorStyle()
{
  this->Picker->SetTolerance(0.0);
  this->Picker->PickFromListOn();
}

lumenSliceInteractorStyle::~lumenSliceInteractorStyle() = default;

void lumenSliceInteractorStyle::SetScene(lumen::SliceScene* scene)
{
  this->Scene = scene;
  this->Picker->InitializePickList();
  if (scene)
  {
    this->Picker->AddPickList(scene->GetSlice());
  }
}

void lumenSliceInteractorStyle::SetCursorMovedCallback(
  std::function<void(const std::array<double, 3>&)> callback)
{
  this->CursorMoved = std::move(callback);
}

void lumenSliceInteractorStyle::SetSeedPickedCallback(
  std::function<void(const std::array<double, 3>&)> callback)
{
  this->SeedPicked = std::move(callback);
}

void lumenSliceInteractorStyle::SetWindowLevelChangedCallback(std::function<void()> callback)
{
  this->WindowLevelChanged = std::move(callback);
}

void lumenSliceInteractorStyle::OnLeftButtonDown()
{
  const int* position = this->Interactor->GetEventPosition();
  this->FindPokedRenderer(position[0], position[1]);
  if (!this->CurrentRenderer || !this->Scene || this->State != VTKIS_NONE)
  {
    return;
  }
  if (this->Interactor->GetControlKey() && !this->Interactor->GetShiftKey())
  {
    std::array<double, 3> world;
    if (this->SeedPicked && this->PickSlicePoint(position[0], position[1], world))
    {
      this->SeedPicked(world);
    }
    return;
  }
  this->GrabFocus(this->EventCallbackCommand);
  this->PressPosition[0] = position[0];
  this->PressPosition[1] = position[1];
  if (this->Interactor->GetShiftKey())
  {
    this->StartState(VTKIS_PICK);
    this->PickCursor(position[0], position[1]);
    return;
  }
  this->Dragged = false;
  this->WindowLevelStartPosition[0] = position[0];
  this->WindowLevelStartPosition[1] = position[1];
  this->WindowLevelInitial[0] = this->Scene->GetWindow();
  this->WindowLevelInitial[1] = this->Scene->GetLevel();
  this->StartState(VTKIS_WINDOW_LEVEL);
}

void lumenSliceInteractorStyle::OnLeftButtonUp()
{
  if (this->State == VTKIS_WINDOW_LEVEL && !this->Dragged)
  {
    this->PickCursor(this->PressPosition[0], this->PressPosition[1]);
  }
  if (this->State == VTKIS_WINDOW_LEVEL || this->State == VTKIS_PICK)
  {
    this->StopState();
    this->ReleaseFocus();
  }
}

void lumenSliceInteractorStyle::OnRightButtonDown()
{
  // Always zoom: vtkInteractorStyleImage would start a pick (shift) or a spin (ctrl) instead.
  const int* position = this->Interactor->GetEventPosition();
  this->FindPokedRenderer(position[0], position[1]);
  if (!this->CurrentRenderer)
  {
    return;
  }
  this->GrabFocus(this->EventCallbackCommand);
  this->StartDolly();
}

void lumenSliceInteractorStyle::OnMouseMove()
{
  const int* position = this->Interactor->GetEventPosition();
  switch (this->State)
  {
    case VTKIS_WINDOW_LEVEL:
      if (!this->Dragged && std::abs(position[0] - this->PressPosition[0]) <= DragThreshold &&
        std::abs(position[1] - this->PressPosition[1]) <= DragThreshold)
      {
        return;
      }
      this->Dragged = true;
      this->WindowLevel();
      return;
    case VTKIS_PICK:
      this->PickCursor(position[0], position[1]);
      return;
    default:
      this->Superclass::OnMouseMove();
  }
}

void lumenSliceInteractorStyle::OnMouseWheelForward()
{
  this->StepAwayFromViewer(1);
}

void lumenSliceInteractorStyle::OnMouseWheelBackward()
{
  this->StepAwayFromViewer(-1);
}

void lumenSliceInteractorStyle::OnKeyPress()
{
  const std::string key = this->Interactor->GetKeySym() ? this->Interactor->GetKeySym() : "";
  if (key == "Up" || key == "Prior")
  {
    this->StepAwayFromViewer(1);
  }
  else if (key == "Down" || key == "Next")
  {
    this->StepAwayFromViewer(-1);
  }
}

void lumenSliceInteractorStyle::OnChar()
{
  // Only R: VTK's other keys turn or refit the camera (x, y, z, f, shift+r), which would move
  // the plane away from the linked cursor, or act on surfaces this view does not have.
  const char key = this->Interactor->GetKeyCode();
  if ((key == 'r' || key == 'R') && this->Scene)
  {
    const auto defaults =
      lumen::SliceScene::DefaultWindowLevel(this->Scene->GetSlice()->GetMapper()->GetInput());
    this->Scene->SetWindowLevel(defaults[0], defaults[1]);
    this->NotifyWindowLevelChanged();
  }
}

void lumenSliceInteractorStyle::WindowLevel()
{
  vtkImageData* image = this->Scene ? this->Scene->GetSlice()->GetMapper()->GetInput() : nullptr;
  if (!image || !this->CurrentRenderer)
  {
    return;
  }
  const int* position = this->Interactor->GetEventPosition();
  const int* size = this->CurrentRenderer->GetSize();
  double range[2];
  image->GetScalarRange(range);
  const double span = std::max(range[1] - range[0], 1e-6);
  // Proportional to the scalar range rather than to the current values (as VTK does), so that
  // a level near zero or a very narrow window can still be changed.
  const double dx =
    static_cast<double>(position[0] - this->WindowLevelStartPosition[0]) / std::max(size[0], 1);
  const double dy =
    static_cast<double>(position[1] - this->WindowLevelStartPosition[1]) / std::max(size[1], 1);
  const double window = std::max(this->WindowLevelInitial[0] + dx * span, 1e-3 * span);
  const double level = this->WindowLevelInitial[1] + dy * span;
  this->Scene->SetWindowLevel(window, level);
  this->NotifyWindowLevelChanged();
}

void lumenSliceInteractorStyle::PickCursor(int x, int y)
{
  std::array<double, 3> world;
  if (this->PickSlicePoint(x, y, world))
  {
    this->Scene->SetCursor(world);
    this->NotifyCursorMoved();
  }
}

bool lumenSliceInteractorStyle::PickSlicePoint(int x, int y, std::array<double, 3>& world)
{
  if (!this->Scene || !this->CurrentRenderer ||
    !this->Picker->Pick(x, y, 0.0, this->CurrentRenderer))
  {
    return false;
  }
  const double* picked = this->Picker->GetPickPosition();
  const auto cursor = this->Scene->GetCursor();
  const auto n = this->Scene->GetNormal();
  // The pick lies on the plane up to rounding; keep the plane exactly where it is.
  double along = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    along += (cursor[i] - picked[i]) * n[i];
  }
  for (int i = 0; i < 3; ++i)
  {
    world[i] = picked[i] + along * n[i];
  }
  return true;
}

void lumenSliceInteractorStyle::StepAwayFromViewer(int steps)
{
  if (!this->Scene)
  {
    return;
  }
  double projection[3];
  this->Scene->GetRenderer()->GetActiveCamera()->GetDirectionOfProjection(projection);
  const auto n = this->Scene->GetNormal();
  const double facing = projection[0] * n[0] + projection[1] * n[1] + projection[2] * n[2];
  this->Scene->Step(facing < 0.0 ? -steps : steps);
  this->NotifyCursorMoved();
}

void lumenSliceInteractorStyle::NotifyCursorMoved()
{
  if (this->CursorMoved)
  {
    this->CursorMoved(this->Scene->GetCursor());
  }
}

void lumenSliceInteractorStyle::NotifyWindowLevelChanged()
{
  if (this->WindowLevelChanged)
  {
    this->WindowLevelChanged();
  }
}
