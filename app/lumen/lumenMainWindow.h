#ifndef lumenMainWindow_h
#define lumenMainWindow_h

#include <QMainWindow>
#include <vtkSmartPointer.h>

#include <array>
#include <functional>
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
 * (View > 3D rendering), and File > Open volume, Open DICOM, Save screenshot and Quit.
 *
 * Volumes load on a worker thread behind a progress dialog; a new volume replaces the previous
 * one in all four views, and a failed or cancelled load leaves what was shown. Open DICOM asks
 * for a folder, scans it on the worker thread (progress bar, Cancel), shows the series browser
 * (lumenDICOMSeriesBrowser) and loads the chosen series the same way, with a percentage and
 * Cancel, which stops the loader (lumen::Cancelled). A folder given as PATH loads through the
 * same DICOM loader without the browser (one series, or an error naming them). A DICOM series'
 * WindowWidth/WindowCenter becomes the MPR views' window. Rendering settings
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
   * File > Open DICOM: scans `folder` (empty: asks for one) on the worker thread, then shows the
   * series browser; the chosen series loads as LoadVolume does. loadFinished follows a load.
   */
  void OpenDICOM(const QString& folder = QString());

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
  using Work = std::function<void(LoadResult&)>;

  void CreateSettingsPanel();
  void CreateActions();
  void OpenVolume();
  void SaveScreenshot();
  void ChoosePreset(const QString& name);
  void SetCursor(double x, double y, double z);
  void FinishLoad();
  /**
   * Runs `work` on the worker thread behind a progress dialog (with Cancel when `cancellable`:
   * the work's lumen::DICOMProgress callbacks then ask it to stop), then `finish` on this one.
   */
  void StartWork(const std::shared_ptr<LoadResult>& pending, const QString& label, bool cancellable,
    Work work, void (lumenMainWindow::*finish)());
  /** Joins the worker thread, closes the progress dialog; the work's result. */
  std::shared_ptr<LoadResult> EndWork();
  void FinishScan();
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
  QAction* OpenDICOMAction = nullptr;
  QProgressDialog* Progress = nullptr;
  QThread* Loader = nullptr;
  std::shared_ptr<LoadResult> Pending;
  QString CurrentPreset;
  QString LastDirectory;
};

#endif
