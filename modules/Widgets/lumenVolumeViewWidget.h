#ifndef lumenVolumeViewWidget_h
#define lumenVolumeViewWidget_h

#include "lumenPreset.h"
#include "lumenRenderSettings.h"

#include <QVTKOpenGLNativeWidget.h>

#include <memory>
#include <optional>

class vtkImageData;

namespace lumen
{
class VolumeScene;
}

/**
 * The 3D view: a lumen::VolumeScene rendered with vtk-smart, with trackball camera interaction.
 * The mapper may coarsen its sampling while the camera moves (RenderSettings::Interactive).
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

  /** The anterior view, head up, fitted to the volume. */
  void ResetCamera();

  /** Renders now and returns the pixels of the view. */
  QImage GrabImage();

private:
  std::unique_ptr<lumen::VolumeScene> Scene;
  lumen::RenderSettings Settings;
  std::optional<lumen::Preset> CurrentPreset;
};

#endif
