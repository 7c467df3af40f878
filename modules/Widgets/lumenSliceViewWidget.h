#ifndef lumenSliceViewWidget_h
#define lumenSliceViewWidget_h

#include "lumenSliceScene.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <array>
#include <memory>

class lumenSliceCursor;
class lumenSliceInteractorStyle;
class vtkCornerAnnotation;
class vtkImageData;

/**
 * One MPR view: a lumen::SliceScene for one orientation, with the linked cursor drawn as a
 * crosshair and an overlay naming the orientation, the slice position in mm, the window/level
 * and, at the edges, the patient directions. Interaction is lumenSliceInteractorStyle's.
 *
 * The view only reports cursor moves (cursorMoved); the owner sets the cursor on every linked
 * view, this one included, with SetCursor.
 */
class lumenSliceViewWidget : public QVTKOpenGLNativeWidget
{
  Q_OBJECT

public:
  explicit lumenSliceViewWidget(lumen::SliceOrientation orientation, QWidget* parent = nullptr);
  ~lumenSliceViewWidget() override;

  /** Shows this image, fitted, with the cursor at its centre and its default window/level. */
  void SetImage(vtkImageData* image);

  /** Sets the window/level (e.g. a DICOM series' WindowWidth/WindowCenter) and renders. */
  void SetWindowLevel(double window, double level);

  /** Moves the plane through this world point (clamped to the image) and renders. */
  void SetCursor(const std::array<double, 3>& world);
  std::array<double, 3> GetCursor() const;

  /** Renders now and returns the pixels of the view. */
  QImage GrabImage();

  lumen::SliceOrientation GetOrientation() const;

signals:
  /** The user moved the cursor to this world point (mm, LPS). */
  void cursorMoved(double x, double y, double z);

private:
  void UpdateOverlay();
  void Render();

  lumen::SliceScene Scene;
  std::unique_ptr<lumenSliceCursor> Cursor;
  vtkNew<lumenSliceInteractorStyle> Style;
  vtkNew<vtkCornerAnnotation> Annotation;
  vtkSmartPointer<vtkImageData> Image;
};

#endif
