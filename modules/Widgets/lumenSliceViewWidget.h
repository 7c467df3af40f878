#ifndef lumenSliceViewWidget_h
#define lumenSliceViewWidget_h

#include "lumenLabelEditModel.h"
#include "lumenSliceScene.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <array>
#include <memory>

class lumenSeedMarkers;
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
 * view, this one included, with SetCursor. A label map can be overlaid (SetLabels: coloured by
 * the segment table, hidden segments not shown, SetLabelOpacity) and the segmentation tools'
 * seeds marked (SetSeeds); ctrl + left click reports a seed at that point (seedPicked).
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

  /** Overlays this label map (nullptr: none) coloured by `table`, and renders. */
  void SetLabels(vtkImageData* labels, const lumen::SegmentTable& table);
  /** The overlay's opacity in [0, 1], and renders. */
  void SetLabelOpacity(double opacity);
  /** Marks these seeds where they lie within half a slice of the plane, and renders. */
  void SetSeeds(const std::vector<lumen::EditSeed>& seeds, const lumen::SegmentTable& table);
  const lumen::SliceScene& GetScene() const { return this->Scene; }

  /** Renders now and returns the pixels of the view. */
  QImage GrabImage();

  lumen::SliceOrientation GetOrientation() const;

signals:
  /** The user moved the cursor to this world point (mm, LPS). */
  void cursorMoved(double x, double y, double z);
  /** Ctrl + left click on the slice at this world point (mm, LPS). */
  void seedPicked(double x, double y, double z);

private:
  void UpdateOverlay();
  void UpdateSeeds();
  void Render();

  lumen::SliceScene Scene;
  std::unique_ptr<lumenSliceCursor> Cursor;
  std::unique_ptr<lumenSeedMarkers> Seeds;
  vtkNew<lumenSliceInteractorStyle> Style;
  vtkNew<vtkCornerAnnotation> Annotation;
  vtkSmartPointer<vtkImageData> Image;
};

#endif
