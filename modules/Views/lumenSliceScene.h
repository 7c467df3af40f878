#ifndef lumenSliceScene_h
#define lumenSliceScene_h

#include "lumenSegmentTable.h"

#include <vtkSmartPointer.h>

#include <array>
#include <memory>

class vtkImageData;
class vtkImageSlice;
class vtkRenderer;

namespace lumen
{
/** The three MPR orientations, in LPS patient coordinates, shown in radiological convention. */
enum class SliceOrientation
{
  Axial,   // viewed from the feet, anterior up, patient left on screen right
  Coronal, // viewed from the front, superior up, patient left on screen right
  Sagittal // viewed from the patient's left, superior up, anterior on screen left
};

const char* ToString(SliceOrientation orientation);

/**
 * One MPR view's pipeline: the volume resliced through a cursor point (vtkImageResliceMapper,
 * slice at the focal point, facing a parallel camera), with window/level on its image property.
 *
 * Three of these with a shared cursor make the linked axial, coronal and sagittal views. The
 * cursor is in world (patient) coordinates; the image's direction matrix is honoured (VTK 9.1's
 * reslice mapper ignores it, so the slice prop carries it as its user matrix). Without an image,
 * the renderer is empty.
 *
 * A label map on the image's grid can be shown over the image (SetLabels): resliced like the
 * image but with nearest-neighbour sampling, each label in its segment's display colour,
 * label 0, hidden segments and labels without a segment transparent, at one overlay opacity.
 * The overlay and anything else drawn over the slice (the cursor, seeds) live in a second
 * renderer, GetOverlayRenderer(), layer 1 of the render window, sharing the camera; the owner
 * adds both renderers to a window with two layers.
 */
class SliceScene
{
public:
  explicit SliceScene(SliceOrientation orientation);
  ~SliceScene();
  SliceScene(const SliceScene&) = delete;
  SliceScene& operator=(const SliceScene&) = delete;

  /** Shows this image; the camera is reset to fit it and the cursor moves to its centre. */
  void SetImage(vtkImageData* image);

  /** Moves the plane through this world point; the camera keeps its zoom and pan. */
  void SetCursor(const std::array<double, 3>& world);
  std::array<double, 3> GetCursor() const;

  /** The plane normal in world coordinates. */
  std::array<double, 3> GetNormal() const;

  /** Moves the cursor by `steps` voxel spacings along the normal, clamped to the image. */
  void Step(int steps);

  void SetWindowLevel(double window, double level);
  double GetWindow() const;
  double GetLevel() const;
  /** A window/level suited to the data: an angiography window for CT, else the full range. */
  static std::array<double, 2> DefaultWindowLevel(vtkImageData* image);

  /**
   * Shows `labels` (uint8 or uint16 on the image's grid; nullptr removes the overlay) coloured
   * by `table`. Call again after the labels or the table changed.
   */
  void SetLabels(vtkImageData* labels, const SegmentTable& table);
  /** The overlay's opacity in [0, 1] (clamped); default 0.5. */
  void SetLabelOpacity(double opacity);
  double GetLabelOpacity() const;
  /** The RGBA the overlay gives a label (alpha 0 where it shows nothing), before the opacity. */
  std::array<double, 4> GetLabelColor(int label) const;

  SliceOrientation GetOrientation() const;
  vtkRenderer* GetRenderer() const;
  /** Layer 1: the label overlay; the owner's cursor and markers go here too. */
  vtkRenderer* GetOverlayRenderer() const;
  vtkImageSlice* GetSlice() const;

private:
  void UpdateCamera(bool reset);
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
}

#endif
