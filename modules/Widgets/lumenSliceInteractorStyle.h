#ifndef lumenSliceInteractorStyle_h
#define lumenSliceInteractorStyle_h

#include <vtkInteractorStyleImage.h>
#include <vtkNew.h>

#include <array>
#include <functional>

class vtkCellPicker;

namespace lumen
{
class SliceScene;
}

/**
 * Mouse and keys of an MPR view, as radiology viewers bind them:
 * - left drag: window (horizontal) and level (vertical), a full drag spanning the scalar range;
 * - left click without drag, or shift + left (click or drag): the cursor to the picked point;
 * - ctrl + left click: a seed at the picked point (SetSeedPickedCallback), the cursor stays;
 * - wheel, Up/Down, Page Up/Page Down: one slice away from / towards the viewer;
 * - right drag: zoom; middle drag: pan;
 * - R: the default window/level of the image.
 * The camera never turns, so the radiological orientation that SliceScene sets stays in force.
 */
class lumenSliceInteractorStyle : public vtkInteractorStyleImage
{
public:
  static lumenSliceInteractorStyle* New();
  vtkTypeMacro(lumenSliceInteractorStyle, vtkInteractorStyleImage)

  /** The scene this style drives; it must outlive the style's use. */
  void SetScene(lumen::SliceScene* scene);

  /** Called with the scene's new cursor after a pick or a slice step. */
  void SetCursorMovedCallback(std::function<void(const std::array<double, 3>&)> callback);
  /** Called with the world point of a ctrl + left click on the slice. */
  void SetSeedPickedCallback(std::function<void(const std::array<double, 3>&)> callback);
  /** Called after the window or level changed. */
  void SetWindowLevelChangedCallback(std::function<void()> callback);

  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnRightButtonDown() override;
  void OnMouseMove() override;
  void OnMouseWheelForward() override;
  void OnMouseWheelBackward() override;
  void OnKeyPress() override;
  void OnChar() override;
  void WindowLevel() override;

protected:
  lumenSliceInteractorStyle();
  ~lumenSliceInteractorStyle() override;

private:
  lumenSliceInteractorStyle(const lumenSliceInteractorStyle&) = delete;
  void operator=(const lumenSliceInteractorStyle&) = delete;

  /** Moves the cursor to the slice point under display position (x, y), if any. */
  void PickCursor(int x, int y);
  /** The slice point under display position (x, y), on the cursor's plane; false if none. */
  bool PickSlicePoint(int x, int y, std::array<double, 3>& world);
  /** Steps the slice; positive is away from the viewer. */
  void StepAwayFromViewer(int steps);
  void NotifyCursorMoved();
  void NotifyWindowLevelChanged();

  lumen::SliceScene* Scene = nullptr;
  vtkNew<vtkCellPicker> Picker;
  std::function<void(const std::array<double, 3>&)> CursorMoved;
  std::function<void()> WindowLevelChanged;
  std::function<void(const std::array<double, 3>&)> SeedPicked;
  int PressPosition[2] = { 0, 0 };
  bool Dragged = false;
};

#endif
