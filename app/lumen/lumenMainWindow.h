#ifndef lumenMainWindow_h
#define lumenMainWindow_h

#include <QMainWindow>
#include <vtkSmartPointer.h>

#include <array>
#include <memory>

class QAction;
class QLabel;
class QProgressDialog;
class QThread;
class lumenPresetComboBox;
class lumenSliceViewWidget;
class lumenVolumeViewWidget;
class vtkImageData;

/**
 * The workstation window: the 3D view and the linked axial, coronal and sagittal views in a 2x2
 * grid, a preset selector, and File > Open volume, Save screenshot and Quit.
 *
 * Volumes load on a worker thread behind a busy progress dialog; a new volume replaces the
 * previous one in all four views, and a failed load leaves what was shown.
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

  /** The whole window with the rendered pixels of every view. */
  QImage GrabWindow();

signals:
  /** A load ended: with the one-line error when `ok` is false. */
  void loadFinished(bool ok, const QString& error);

private:
  struct LoadResult;

  void CreateActions();
  void OpenVolume();
  void SaveScreenshot();
  void ChoosePreset(const QString& name);
  void SetCursor(double x, double y, double z);
  void FinishLoad();
  bool ShowVolume(vtkImageData* image, const QString& source, QString& error);
  void ReportError(const QString& message, bool inDialog);

  lumenVolumeViewWidget* VolumeView = nullptr;
  std::array<lumenSliceViewWidget*, 3> SliceViews{};
  lumenPresetComboBox* Presets = nullptr;
  QLabel* VolumeInfo = nullptr;
  QAction* OpenAction = nullptr;
  QProgressDialog* Progress = nullptr;
  QThread* Loader = nullptr;
  std::shared_ptr<LoadResult> Pending;
  QString CurrentPreset;
  QString LastDirectory;
};

#endif
