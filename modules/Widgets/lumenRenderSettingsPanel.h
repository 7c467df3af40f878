#ifndef lumenRenderSettingsPanel_h
#define lumenRenderSettingsPanel_h

#include "lumenPreset.h"
#include "lumenRenderSettings.h"

#include <QHash>
#include <QString>
#include <QWidget>

#include <functional>
#include <initializer_list>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QSpinBox;
class vtkImageData;

namespace lumen
{
struct RenderingMethod;
}

/**
 * Edits the 3D view's lumen::RenderSettings: the rendering method (a name of
 * lumen::BuiltinRenderingMethods()) and every setting lumen-render takes for it: blend and
 * iso-value, sample distance, interpolation, classification, shading, gradient, image sample
 * distance, jitter, early-termination opacity and back-to-front compositing, and texture
 * slicing's slice count, pre-integration and opacity correction.
 *
 * Controls, and entries of a list, whose feature the chosen method lacks (its
 * RenderingCapabilities) are disabled, with a tooltip saying so; the iso-value needs the
 * isosurface blend and back-to-front the composite one. Settings that the method cannot render
 * in combination are not caught here: applying them fails, and the owner puts the last working
 * settings back.
 *
 * A change by the user updates settings() and emits settingsChanged. setSettings never emits.
 * Fields without a control (input, preset name, size, camera, background, frames, interactive,
 * output) pass through unchanged.
 */
class lumenRenderSettingsPanel : public QWidget
{
  Q_OBJECT

public:
  explicit lumenRenderSettingsPanel(QWidget* parent = nullptr);
  ~lumenRenderSettingsPanel() override;

  /** Shows these settings; the mapper must be a built-in method (lumen::Error otherwise). */
  void setSettings(const lumen::RenderSettings& settings);
  const lumen::RenderSettings& settings() const;

  /** The preset of the 3D view: what the "preset default" entries stand for. */
  void setPreset(const lumen::Preset& preset);

  /** The volume of the 3D view: its default sample distance and the iso-value's range. */
  void setImage(vtkImageData* image);

  /** Shows why the last change was not applied; an empty message clears it. */
  void setError(const QString& message);

signals:
  /** The user changed a setting; `settings` is the whole new document. */
  void settingsChanged(const lumen::RenderSettings& settings);

private:
  /** Creates the group boxes and the error line, and connects the controls. */
  void CreateControls();
  QGroupBox* CreateMethodBox();
  QGroupBox* CreateBlendingBox();
  QGroupBox* CreateSamplingBox();
  QGroupBox* CreateShadingBox();
  QGroupBox* CreateSlicingBox();
  /** The user's changes of each box's controls, written to Settings. */
  void ConnectBlending();
  void ConnectSampling();
  void ConnectShading();
  void ConnectSlicing();
  /** Shows Settings in every control, with what the mapper supports enabled. */
  void UpdateControls();
  /** Shows Settings in one box's controls; `method` is Settings.Mapper's. */
  void UpdateBlending(const lumen::RenderingMethod& method);
  void UpdateSampling(const lumen::RenderingMethod& method);
  void UpdateShading(const lumen::RenderingMethod& method);
  void UpdateSlicing(const lumen::RenderingMethod& method);
  /**
   * Enables the entries of a list that `supported` accepts; a list that leaves a single choice
   * is disabled as a whole, and one that lacks some entries names them in its tooltip.
   */
  void UpdateList(QLabel* label, QComboBox* combo, const std::function<bool(int)>& supported,
    const QString& option, const QString& mapper);
  /** After a user change to Settings: shows it and emits settingsChanged. */
  void Commit();
  void SetSupported(std::initializer_list<QWidget*> widgets, bool supported, const QString& why);
  /** The blend that is rendered: the override, else the preset's, else composite. */
  lumen::BlendMode EffectiveBlend() const;
  /** Keeps the iso-value present exactly when the effective blend is isosurface. */
  void SyncIsoValue();

  lumen::RenderSettings Settings;
  lumen::Preset Preset;
  double DefaultSampleDistance = 1.0;
  bool HaveScalarRange = false;
  double ScalarRange[2] = { 0.0, 1.0 };
  /** Each widget's tooltip while its feature is supported. */
  QHash<QWidget*, QString> ToolTips;
  /** Set while UpdateControls sets values, so that they are not taken for the user's. */
  bool Updating = false;

  QComboBox* Mapper = nullptr;
  QLabel* MapperDescription = nullptr;
  QLabel* BlendLabel = nullptr;
  QComboBox* Blend = nullptr;
  QLabel* IsoLabel = nullptr;
  QDoubleSpinBox* IsoValue = nullptr;
  QLabel* SampleDistanceLabel = nullptr;
  QCheckBox* SampleDistanceDefault = nullptr;
  QDoubleSpinBox* SampleDistance = nullptr;
  QLabel* InterpolationLabel = nullptr;
  QComboBox* InterpolationMode = nullptr;
  QLabel* ClassificationLabel = nullptr;
  QComboBox* ClassificationMode = nullptr;
  QLabel* ShadeLabel = nullptr;
  QComboBox* Shade = nullptr;
  QLabel* GradientLabel = nullptr;
  QComboBox* Gradient = nullptr;
  QLabel* ImageSampleDistanceLabel = nullptr;
  QSpinBox* ImageSampleDistance = nullptr;
  QCheckBox* Jitter = nullptr;
  QLabel* EarlyTerminationLabel = nullptr;
  QCheckBox* EarlyTerminationDefault = nullptr;
  QDoubleSpinBox* EarlyTermination = nullptr;
  QCheckBox* BackToFront = nullptr;
  QLabel* SlicesLabel = nullptr;
  QCheckBox* SlicesDefault = nullptr;
  QSpinBox* Slices = nullptr;
  QCheckBox* PreIntegration = nullptr;
  QCheckBox* OpacityCorrection = nullptr;
  QLabel* Error = nullptr;
};

#endif
