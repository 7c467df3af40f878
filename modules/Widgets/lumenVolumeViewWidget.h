#ifndef lumenVolumeViewWidget_h
#define lumenVolumeViewWidget_h

#include "lumenPreset.h"
#include "lumenRenderSettings.h"
#include "lumenSegmentTable.h"

#include <QVTKOpenGLNativeWidget.h>

#include <memory>
#include <optional>

class vtkImageData;

namespace lumen
{
class VolumeScene;
}

/**
 * The 3D view: a lumen::VolumeScene, rendered with lumen-raycast unless SetRenderSettings names
 * another method, with trackball camera interaction. The mapper may coarsen its sampling while
 * the camera moves (RenderSettings::Interactive, always on here).
 */
class lumenVolumeViewWidget : public QVTKOpenGLNativeWidget
{
  Q_OBJECT

public:
  explicit lumenVolumeViewWidget(QWidget* parent = nullptr);
  ~lumenVolumeViewWidget() override;

  /**
   * Shows this volume, re-applying the current preset (the default sample distance follows the
   * spacing) and resetting the camera. Throws lumen::Error, and keeps the previous volume, when
   * the preset cannot be applied to it.
   */
  void SetImage(vtkImageData* image);

  /**
   * Applies the preset (before the first volume: checks it, for that volume). Throws
   * lumen::Error and keeps the previous look when it cannot.
   */
  void ApplyPreset(const lumen::Preset& preset);

  /**
   * Renders with these settings (mapper, blend, sampling, ...; Interactive is forced on) from
   * now on, re-applying the current preset; the camera stays where it is. Throws lumen::Error,
   * and keeps the previous settings and what was shown, when the method cannot render them:
   * when Apply refuses them or the mapper reports an error rendering them.
   */
  void SetRenderSettings(const lumen::RenderSettings& settings);
  /** The settings in force, initially lumen-raycast with the preset's choices. */
  const lumen::RenderSettings& GetRenderSettings() const;

  /**
   * Renders with this label map (on the image's grid; nullptr: none) and segment table from
   * now on. Throws lumen::Error, and keeps the previous labels and what was shown, when the
   * current method cannot render labels (lumen-raycast can; vtk-gpu uint8 maps within the
   * limits of docs/label-maps.md; the others cannot).
   */
  void SetLabels(vtkImageData* labels, const lumen::SegmentTable& table);
  vtkImageData* GetLabels() const;

  /** The anterior view, head up, fitted to the volume. */
  void ResetCamera();

  /** Renders now and returns the pixels of the view. */
  QImage GrabImage();

private:
  /**
   * Applies preset and settings and renders. Throws lumen::Error when Apply refuses them, or
   * when VTK reports an error while rendering them; the latter puts the previous preset and
   * settings back first.
   */
  void ApplyAndRender(const lumen::Preset& preset, const lumen::RenderSettings& settings);

  std::unique_ptr<lumen::VolumeScene> Scene;
  lumen::RenderSettings Settings;
  std::optional<lumen::Preset> CurrentPreset;
  lumen::SegmentTable Table;
};

#endif
