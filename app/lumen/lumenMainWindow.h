#ifndef lumenMainWindow_h
#define lumenMainWindow_h

#include <QMainWindow>
#include <vtkSmartPointer.h>

#include <array>
#include <memory>

class QAction;
class QDockWidget;
class QLabel;
class QProgressDialog;
class QThread;
class lumenPresetComboBox;
class lumenRenderSettingsPanel;
class lumenSliceViewWidget;
class lumenVolumeViewWidget;
class vtkImageData;

namespace lumen
{
struct RenderSettings;
}

/**
 * The workstation window: the 3D view and the linked axial, coronal and sagittal views in a 2x2
 * grid, a preset selector, the 3D view's rendering method and settings in a dock
 * (View > 3D rendering), and File > Open volume, Save screenshot and Quit.
 *
 * Volumes load on a worker thread behind a busy progress dialog; a new volume replaces the
 * previous one in all four views, and a failed load leaves what was shown. Rendering settings
 * that the 3D view cannot apply are reported in the status bar and the panel, which returns to
 * the last settings that worked; the view keeps showing them.
 */
class lumenMainWindow : public QMainWindow
{
  Q_OBJECT

public:
  explicit lumenMainWindow(QWidget* parent = nullptr);
  ~lumenMainWindow() override;

  /**
   * Starts loading a volume file, or the phantom when `path` is empty; loadFinished follows.
   * With `reportInDialog`, a failure is also shown in a message box (the command line reports
   * it itself instead).
   */
  void LoadVolume(const QString& path, bool reportInDialog);

  /**
   * Renders the 3D view with this rendering method (a name of lumen::BuiltinRenderingMethods()),
   * as if chosen in the settings panel. Throws lumen::Error, changing nothing, when the name is
   * unknown or the method cannot render the current settings and preset.
   */
  void SetMapper(const QString& name);

  /** The whole window with the rendered pixels of every view. */
  QImage GrabWindow();

signals:
  /** A load ended: with the one-line error when `ok` is false. */
  void loadFinished(bool ok, const QString& error);

private:
  struct LoadResult;

  void CreateSettingsPanel();
  void CreateActions();
  void OpenVolume();
  void SaveScreenshot();
  void ChoosePreset(const QString& name);
  void SetCursor(double x, double y, double z);
  void FinishLoad();
  bool ShowVolume(vtkImageData* image, const QString& source, QString& error);
  void ReportError(const QString& message, bool inDialog);
  /** Applies the panel's settings to the 3D view; on failure puts the panel back. */
  void ApplyRenderSettings(const lumen::RenderSettings& settings);

  lumenVolumeViewWidget* VolumeView = nullptr;
  std::array<lumenSliceViewWidget*, 3> SliceViews{};
  lumenPresetComboBox* Presets = nullptr;
  lumenRenderSettingsPanel* SettingsPanel = nullptr;
  QDockWidget* SettingsDock = nullptr;
  QLabel* VolumeInfo = nullptr;
  QAction* OpenAction = nullptr;
  QProgressDialog* Progress = nullptr;
  QThread* Loader = nullptr;
  std::shared_ptr<LoadResult> Pending;
  QString CurrentPreset;
  QString LastDirectory;
};

#endif
