#ifndef lumenMainWindow_h
#define lumenMainWindow_h

#include "lumenBackgroundTask.h"

#include <QMainWindow>
#include <vtkSmartPointer.h>

#include <array>
#include <functional>
#include <memory>

class QAction;
class QDockWidget;
class QLabel;
class QProgressDialog;
class lumenPresetComboBox;
class lumenRenderSettingsPanel;
class lumenSegmentPanel;
class lumenSegmentationToolPanel;
class lumenSliceViewWidget;
class lumenTransferFunctionPanel;
class lumenVolumeViewWidget;
class vtkImageData;

namespace lumen
{
class LabelEditModel;
struct RenderSettings;
}

/**
 * The workstation window: the 3D view and the linked axial, coronal and sagittal views in a 2x2
 * grid, a preset selector, the 3D view's rendering method and settings in a dock
 * (View > 3D rendering), the 3D view's transfer function in an editor over the volume's
 * histogram (View > Transfer function; lumenTransferFunctionPanel: the preset selector sets it,
 * each edit re-renders the 3D view, Save preset… writes it), and File > Open volume, Open
 * DICOM, Save screenshot and Quit.
 *
 * Volumes load on a worker thread (lumenBackgroundTask) behind a progress dialog with Cancel; a
 * new volume replaces the previous one in all four views, and a failed or cancelled load leaves
 * what was shown (volume, labels, transfer function). Volume files and the phantom cannot stop
 * (VTK's readers): their Cancel abandons the run, whose thread ends unseen. Open DICOM asks for a
 * folder, scans it on the worker thread (progress bar, Cancel), shows the series browser
 * (lumenDICOMSeriesBrowser) and loads the chosen series the same way, with a percentage and Cancel,
 * which stops the loader (lumen::Cancelled). A folder given as PATH loads through the same DICOM
 * loader without the browser (one series, or an error naming them). A DICOM series'
 * WindowWidth/WindowCenter becomes the MPR views' window. Rendering settings that the 3D view
 * cannot apply are reported in the status bar and the panel, which returns to the last settings
 * that worked; the view keeps showing them.
 *
 * Label maps (docs/segmentation.md, "In the main window"): a lumen::LabelEditModel holds the
 * label map being edited and its segment table; the "Segments" dock (lumenSegmentPanel) and the
 * "Segmentation tools" dock (lumenSegmentationToolPanel) drive it, Edit > Undo/Redo walk its
 * history, ctrl + click in an MPR view adds a seed. Every change of the model is shown at once:
 * as a coloured overlay in the MPR views and, once the table has segments, in the 3D view
 * (lumen-raycast, lumen-slice3d, lumen-slice2d, or vtk-gpu for what its adapter supports). A
 * method that cannot render the labels is reported in the status bar and the settings panel, and
 * the 3D view keeps what it showed. A new volume starts a new label map (all 0) with the same
 * table.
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

  /**
   * Starts editing these labels and segments of the shown volume (lumen --labels, --segments):
   * `segments` a table file or shipped name (lumen::SegmentTablePath), `labels` a label map file
   * (labels the table lacks get segments); with the phantom shown and no `labels`, its
   * ground-truth labels; `resample` takes a map on another grid by nearest label. Returns "" or
   * the one-line error, changing nothing.
   */
  QString LoadLabels(const QString& labels, const QString& segments, bool resample = false);

  /** The label map being edited and its segments (the docks drive it). */
  lumen::LabelEditModel& GetLabelModel() const { return *this->LabelModel; }

  /** The whole window with the rendered pixels of every view. */
  QImage GrabWindow();

signals:
  /** A load ended: with the one-line error when `ok` is false. */
  void loadFinished(bool ok, const QString& error);

private:
  struct LoadResult;
  /** Work on the worker thread: fills the result, reporting through the task's progress. */
  using Work = std::function<void(LoadResult&, const lumenBackgroundTask::Progress& progress)>;
  /** What ends a run on this thread: FinishScan or FinishLoad. */
  using Finish = void (lumenMainWindow::*)(bool cancelled, const QString& error);

  void CreateSettingsPanel();
  /** The "Transfer function" dock: edits of the 3D view's preset go to the 3D view. */
  void CreateTransferFunctionDock();
  void CreateSegmentationDocks();
  /** Shows the model's labels, table and seeds in the views after a change. */
  void ShowLabels(unsigned changes);
  void CreateActions();
  void OpenVolume();
  void SaveScreenshot();
  void ChoosePreset(const QString& name);
  void SetCursor(double x, double y, double z);
  void FinishLoad(bool cancelled, const QString& error);
  /**
   * Runs `work` on the worker thread behind a progress dialog (with Cancel when `cancellable`:
   * the work's progress callbacks then ask it to stop, or, for work that cannot stop
   * (`stoppable` false: VTK's readers), the run is abandoned), then `finish` on this one with
   * whether it was cancelled and its one-line error.
   */
  void StartWork(const std::shared_ptr<LoadResult>& pending, const QString& label, bool cancellable,
    Work work, Finish finish, bool stoppable = true);
  /** Closes the progress dialog after a run; the work's result. */
  std::shared_ptr<LoadResult> EndWork();
  void FinishScan(bool cancelled, const QString& error);
  bool ShowVolume(vtkImageData* image, const QString& source, QString& error);
  void ReportError(const QString& message, bool inDialog);
  /** Applies the panel's settings to the 3D view; on failure puts the panel back. */
  void ApplyRenderSettings(const lumen::RenderSettings& settings);

  lumenVolumeViewWidget* VolumeView = nullptr;
  std::array<lumenSliceViewWidget*, 3> SliceViews{};
  lumenPresetComboBox* Presets = nullptr;
  lumenRenderSettingsPanel* SettingsPanel = nullptr;
  QDockWidget* SettingsDock = nullptr;
  lumenTransferFunctionPanel* TransferFunctionPanel = nullptr;
  QDockWidget* TransferFunctionDock = nullptr;
  std::unique_ptr<lumen::LabelEditModel> LabelModel;
  int LabelObserver = 0;
  lumenSegmentPanel* SegmentPanel = nullptr;
  lumenSegmentationToolPanel* ToolPanel = nullptr;
  QDockWidget* SegmentDock = nullptr;
  QDockWidget* ToolDock = nullptr;
  QLabel* VolumeInfo = nullptr;
  QAction* OpenAction = nullptr;
  QAction* OpenDICOMAction = nullptr;
  QProgressDialog* Progress = nullptr;
  lumenBackgroundTask* Task = nullptr;
  Finish Finisher = nullptr;
  std::shared_ptr<LoadResult> Pending;
  QString CurrentPreset;
  bool ShowingPhantom = false;
  QString LastDirectory;
};

#endif
