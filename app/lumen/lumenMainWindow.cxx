#include "lumenMainWindow.h"

#include "lumenBatchRender.h"
#include "lumenDICOMScanner.h"
#include "lumenDICOMSeriesBrowser.h"
#include "lumenDICOMSeriesLoader.h"
#include "lumenError.h"
#include "lumenImagingProgress.h"
#include "lumenLabelEditModel.h"
#include "lumenPhantom.h"
#include "lumenPresetComboBox.h"
#include "lumenPresetLibrary.h"
#include "lumenRenderSettingsPanel.h"
#include "lumenSegmentPanel.h"
#include "lumenSegmentationToolPanel.h"
#include "lumenSliceViewWidget.h"
#include "lumenTransferFunctionPanel.h"
#include "lumenVolumeFileReader.h"
#include "lumenVolumeViewWidget.h"

#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QGuiApplication>
#include <QKeySequence>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QProgressDialog>
#include <QScreen>
#include <QScrollArea>
#include <QStatusBar>
#include <QToolBar>

#include <vtkImageData.h>

#include <iostream>
#include <utility>

struct lumenMainWindow::LoadResult
{
  QString Path; // empty: the phantom
  bool ReportInDialog = true;
  vtkSmartPointer<vtkImageData> Image;
  bool HasWindow = false; // a DICOM series' WindowWidth/WindowCenter
  double WindowCenter = 0.0;
  double WindowWidth = 0.0;
  lumen::DICOMScanResult Scan;       // Open DICOM's scan
  std::vector<std::string> Warnings; // the DICOM loader's (tilt, spacing, decoder output, ...)

  void TakeVolume(const lumen::DICOMVolume& volume)
  {
    this->Image = volume.Image;
    this->HasWindow = volume.HasWindow && volume.WindowWidth > 0;
    this->WindowCenter = volume.WindowCenter;
    this->WindowWidth = volume.WindowWidth;
    this->Warnings = volume.Warnings;
  }
};

namespace
{
QString DescribeVolume(vtkImageData* image)
{
  const int* d = image->GetDimensions();
  const double* s = image->GetSpacing();
  double range[2];
  image->GetScalarRange(range);
  return QString("%1 × %2 × %3 voxels   %4 × %5 × %6 mm   %7 … %8 (%9)")
    .arg(d[0])
    .arg(d[1])
    .arg(d[2])
    .arg(s[0], 0, 'g', 4)
    .arg(s[1], 0, 'g', 4)
    .arg(s[2], 0, 'g', 4)
    .arg(range[0], 0, 'g', 6)
    .arg(range[1], 0, 'g', 6)
    .arg(image->GetScalarTypeAsString());
}
}

lumenMainWindow::lumenMainWindow(QWidget* parent)
  : QMainWindow(parent)
  , LabelModel(std::make_unique<lumen::LabelEditModel>())
  , Task(new lumenBackgroundTask(this))
{
  this->setWindowTitle(tr("Lumen"));
  connect(this->Task, &lumenBackgroundTask::progressed, this,
    [this](int permille)
    {
      // Busy (no range) until the work reports a fraction. The task's closing 1000 comes after
      // the run, when the dialog is about to close: a modal dialog's setValue would spin the
      // event loop there.
      if (this->Progress && this->Task->isRunning())
      {
        this->Progress->setMaximum(1000);
        this->Progress->setValue(permille);
      }
    });
  connect(this->Task, &lumenBackgroundTask::finished, this,
    [this](bool, bool cancelled, const QString& error)
    { (this->*this->Finisher)(cancelled, error); });

  auto* central = new QWidget(this);
  auto* grid = new QGridLayout(central);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setSpacing(2);
  this->VolumeView = new lumenVolumeViewWidget(central);
  const lumen::SliceOrientation orientations[3] = { lumen::SliceOrientation::Axial,
    lumen::SliceOrientation::Coronal, lumen::SliceOrientation::Sagittal };
  for (int i = 0; i < 3; ++i)
  {
    this->SliceViews[i] = new lumenSliceViewWidget(orientations[i], central);
    connect(
      this->SliceViews[i], &lumenSliceViewWidget::cursorMoved, this, &lumenMainWindow::SetCursor);
  }
  grid->addWidget(this->VolumeView, 0, 0);
  grid->addWidget(this->SliceViews[0], 0, 1);
  grid->addWidget(this->SliceViews[1], 1, 0);
  grid->addWidget(this->SliceViews[2], 1, 1);
  for (int i = 0; i < 2; ++i)
  {
    grid->setRowStretch(i, 1);
    grid->setColumnStretch(i, 1);
  }
  this->setCentralWidget(central);

  this->VolumeInfo = new QLabel(this);
  this->statusBar()->addPermanentWidget(this->VolumeInfo);
  this->CreateSettingsPanel();
  this->CreateSegmentationDocks();
  this->CreateTransferFunctionDock();
  this->CreateActions();

  this->ChoosePreset("ct-angio");
  // The four views and the settings dock want 1560 x 960; smaller screens get what they have.
  QSize size(1560, 960);
  if (const QScreen* screen = QGuiApplication::primaryScreen())
  {
    size = size.boundedTo(screen->availableSize());
  }
  this->resize(size);
}

lumenMainWindow::~lumenMainWindow()
{
  // A run's thread must end before the window it reports to: the task cancels what can stop
  // (the DICOM loader) and waits for the rest (the file readers, the phantom).
  delete this->Task;
  // The docks observe the label model, a member that goes before the window's children do.
  this->LabelModel->RemoveObserver(this->LabelObserver);
  delete this->SegmentDock;
  delete this->ToolDock;
}

void lumenMainWindow::CreateSettingsPanel()
{
  this->SettingsDock = new QDockWidget(tr("3D rendering"), this);
  this->SettingsDock->setObjectName("RenderSettingsDock");
  this->SettingsDock->setAllowedAreas(Qt::LeftDockWidgetArea | Qt::RightDockWidgetArea);
  auto* scroll = new QScrollArea(this->SettingsDock);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  this->SettingsPanel = new lumenRenderSettingsPanel(scroll);
  this->SettingsPanel->setSettings(this->VolumeView->GetRenderSettings());
  scroll->setWidget(this->SettingsPanel);
  scroll->setMinimumWidth(this->SettingsPanel->sizeHint().width());
  this->SettingsDock->setWidget(scroll);
  this->addDockWidget(Qt::RightDockWidgetArea, this->SettingsDock);
  connect(this->SettingsPanel, &lumenRenderSettingsPanel::settingsChanged, this,
    &lumenMainWindow::ApplyRenderSettings);
}

void lumenMainWindow::CreateTransferFunctionDock()
{
  this->TransferFunctionDock = new QDockWidget(tr("Transfer function"), this);
  this->TransferFunctionDock->setObjectName("TransferFunctionDock");
  this->TransferFunctionDock->setAllowedAreas(
    Qt::LeftDockWidgetArea | Qt::RightDockWidgetArea | Qt::BottomDockWidgetArea);
  this->TransferFunctionPanel = new lumenTransferFunctionPanel(this->TransferFunctionDock);
  this->TransferFunctionDock->setWidget(this->TransferFunctionPanel);
  this->setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea); // the right docks stay tall
  this->addDockWidget(Qt::BottomDockWidgetArea, this->TransferFunctionDock);
  // The preset selector's path: the 3D view applies it (or throws, and the panel goes back).
  this->TransferFunctionPanel->setApplier(
    [this](const lumen::Preset& preset)
    {
      this->VolumeView->ApplyPreset(preset);
      this->SettingsPanel->setPreset(preset);
    });
}

void lumenMainWindow::CreateSegmentationDocks()
{
  const auto makeDock = [this](const QString& title, const char* name, QWidget* panel)
  {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(name);
    dock->setAllowedAreas(Qt::LeftDockWidgetArea | Qt::RightDockWidgetArea);
    auto* scroll = new QScrollArea(dock);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    panel->setParent(scroll);
    scroll->setWidget(panel);
    dock->setWidget(scroll);
    this->addDockWidget(Qt::RightDockWidgetArea, dock);
    this->tabifyDockWidget(this->SettingsDock, dock);
    return dock;
  };
  this->SegmentPanel = new lumenSegmentPanel(*this->LabelModel);
  this->ToolPanel = new lumenSegmentationToolPanel(*this->LabelModel);
  this->SegmentDock = makeDock(tr("Segments"), "SegmentDock", this->SegmentPanel);
  this->ToolDock = makeDock(tr("Segmentation tools"), "SegmentationToolDock", this->ToolPanel);
  this->SettingsDock->raise();
  for (lumenSliceViewWidget* view : this->SliceViews)
  {
    connect(view, &lumenSliceViewWidget::seedPicked, this->ToolPanel,
      &lumenSegmentationToolPanel::addSeed);
  }
  connect(this->SegmentPanel, &lumenSegmentPanel::overlayOpacityChanged, this,
    [this](double opacity)
    {
      for (lumenSliceViewWidget* view : this->SliceViews)
      {
        view->SetLabelOpacity(opacity);
      }
    });
  connect(this->SegmentPanel, &lumenSegmentPanel::errorOccurred, this,
    [this](const QString& message) { this->ReportError(message, false); });
  // One load at a time: no volume is opened while the segment panel reads a file on its worker.
  connect(this->SegmentPanel, &lumenSegmentPanel::loadStarted, this,
    [this]
    {
      this->OpenAction->setEnabled(false);
      this->OpenDICOMAction->setEnabled(false);
    });
  connect(this->SegmentPanel, &lumenSegmentPanel::loadFinished, this,
    [this]
    {
      this->OpenAction->setEnabled(!this->Task->isRunning());
      this->OpenDICOMAction->setEnabled(!this->Task->isRunning());
    });
  connect(this->ToolPanel, &lumenSegmentationToolPanel::toolFinished, this,
    [this](bool, const QString& message) { this->statusBar()->showMessage(message, 8000); });
  this->LabelObserver =
    this->LabelModel->AddObserver([this](unsigned changes) { this->ShowLabels(changes); });
}

QString lumenMainWindow::LoadLabels(const QString& labels, const QString& segments, bool resample)
{
  vtkImageData* image = this->LabelModel->GetImage();
  if (!image)
  {
    return tr("no volume to label");
  }
  try
  {
    lumen::SegmentTable table = this->LabelModel->GetTable();
    if (!segments.isEmpty())
    {
      table = lumen::ReadSegmentTableFile(lumen::SegmentTablePath(segments.toStdString()));
    }
    if (labels.isEmpty() && this->ShowingPhantom)
    {
      this->LabelModel->Reset(image, lumen::MakePhantom().Labels, table, "phantom labels");
      return QString();
    }
    if (!segments.isEmpty())
    {
      this->LabelModel->SetTable(table, "load " + segments.toStdString());
    }
  }
  catch (const lumen::Error& e)
  {
    return QString::fromUtf8(e.what());
  }
  const QString error =
    labels.isEmpty() ? QString() : this->SegmentPanel->loadLabels(labels, resample);
  if (!error.isEmpty() && !segments.isEmpty())
  {
    this->LabelModel->Undo(); // the table loaded above
  }
  return error;
}

void lumenMainWindow::ShowLabels(unsigned changes)
{
  using Model = lumen::LabelEditModel;
  const lumen::LabelEditModel& model = *this->LabelModel;
  if (changes & (Model::SeedsChanged | Model::TableChanged))
  {
    for (lumenSliceViewWidget* view : this->SliceViews)
    {
      view->SetSeeds(model.GetSeeds(), model.GetTable());
    }
  }
  if (!(changes & (Model::LabelsChanged | Model::TableChanged)))
  {
    return;
  }
  for (lumenSliceViewWidget* view : this->SliceViews)
  {
    view->SetLabels(model.GetLabels(), model.GetTable());
  }
  // The 3D view takes the labels once there are segments to render them with; an empty table
  // would give the image without labels at the label lookup's cost.
  const bool render = !model.GetTable().Segments.empty();
  try
  {
    this->VolumeView->SetLabels(render ? model.GetLabels() : nullptr, model.GetTable());
  }
  catch (const lumen::Error& e)
  {
    const QString message = tr("3D view without the labels: %1").arg(QString::fromUtf8(e.what()));
    this->SettingsPanel->setError(message);
    this->ReportError(message, false);
  }
}

void lumenMainWindow::CreateActions()
{
  QMenu* file = this->menuBar()->addMenu(tr("&File"));
  this->OpenAction = file->addAction(tr("&Open volume…"), this, &lumenMainWindow::OpenVolume);
  this->OpenAction->setShortcut(QKeySequence::Open);
  this->OpenDICOMAction = file->addAction(tr("Open &DICOM…"), this, [this] { this->OpenDICOM(); });
  this->OpenDICOMAction->setShortcut(QKeySequence(tr("Ctrl+D")));
  QAction* screenshot =
    file->addAction(tr("&Save screenshot…"), this, &lumenMainWindow::SaveScreenshot);
  screenshot->setShortcut(QKeySequence::Save);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* edit = this->menuBar()->addMenu(tr("&Edit"));
  edit->addAction(this->SegmentPanel->undoAction());
  edit->addAction(this->SegmentPanel->redoAction());

  QMenu* view = this->menuBar()->addMenu(tr("&View"));
  QAction* settings = this->SettingsDock->toggleViewAction();
  settings->setText(tr("3D &rendering settings"));
  view->addAction(settings);
  view->addAction(this->SegmentDock->toggleViewAction());
  view->addAction(this->ToolDock->toggleViewAction());
  view->addAction(this->TransferFunctionDock->toggleViewAction());

  QToolBar* toolbar = this->addToolBar(tr("Scene"));
  toolbar->setObjectName("SceneToolBar");
  toolbar->addAction(this->OpenAction);
  toolbar->addAction(this->OpenDICOMAction);
  toolbar->addSeparator();
  toolbar->addWidget(new QLabel(tr("Preset: "), toolbar));
  this->Presets = new lumenPresetComboBox(toolbar);
  toolbar->addWidget(this->Presets);
  connect(this->Presets, &lumenPresetComboBox::presetChosen, this, &lumenMainWindow::ChoosePreset);
}

void lumenMainWindow::LoadVolume(const QString& path, bool reportInDialog)
{
  if (this->Task->isRunning() || this->SegmentPanel->isLoading())
  {
    return;
  }
  const QString what = path.isEmpty() ? tr("the phantom") : path;
  auto pending = std::make_shared<LoadResult>();
  pending->Path = path;
  pending->ReportInDialog = reportInDialog;
  if (QFileInfo(path).isDir())
  {
    // A folder is DICOM: the one series in it (or an error naming them), with its window.
    const std::string folder = path.toStdString();
    this->StartWork(
      pending, tr("Loading DICOM from %1…").arg(what), true,
      [folder](LoadResult& r, const lumenBackgroundTask::Progress& progress)
      {
        const lumen::DICOMScanResult scan =
          lumen::ScanDICOM(folder, lumen::ProgressStage(progress, folder, 0, 0.2).Callback());
        const lumen::DICOMSeries& series = lumen::SelectDICOMSeries(scan, "", folder);
        r.TakeVolume(lumen::LoadDICOMSeries(
          series, {}, lumen::ProgressStage(progress, folder, 0.2, 0.8).Callback()));
      },
      &lumenMainWindow::FinishLoad);
    return;
  }
  lumen::RenderSettings settings;
  settings.Input = path.toStdString();
  // The phantom and the readers touch no OpenGL and no widget, so they can run off the GUI
  // thread; the image is handed over only once the thread has finished. They report no
  // progress and cannot be stopped: no percentage, and Cancel abandons the run (its thread ends
  // unseen, its volume dropped) while the window goes back to what it showed.
  this->StartWork(
    pending, tr("Loading %1…").arg(what), true,
    [settings](LoadResult& r, const lumenBackgroundTask::Progress&)
    { r.Image = lumen::LoadSceneVolume(settings); },
    &lumenMainWindow::FinishLoad, false);
}

void lumenMainWindow::OpenDICOM(const QString& chosen)
{
  if (this->Task->isRunning() || this->SegmentPanel->isLoading())
  {
    return;
  }
  const QString folder = chosen.isEmpty()
    ? QFileDialog::getExistingDirectory(this, tr("Open DICOM folder"), this->LastDirectory)
    : chosen;
  if (folder.isEmpty())
  {
    return;
  }
  auto pending = std::make_shared<LoadResult>();
  pending->Path = folder;
  const std::string path = folder.toStdString();
  this->StartWork(
    pending, tr("Scanning %1…").arg(folder), true,
    [path](LoadResult& r, const lumenBackgroundTask::Progress& progress)
    { r.Scan = lumen::ScanDICOM(path, progress); },
    &lumenMainWindow::FinishScan);
}

void lumenMainWindow::StartWork(const std::shared_ptr<LoadResult>& pending, const QString& label,
  bool cancellable, Work work, Finish finish, bool stoppable)
{
  this->Pending = pending;
  this->Finisher = finish;
  this->OpenAction->setEnabled(false);
  this->OpenDICOMAction->setEnabled(false);
  this->statusBar()->showMessage(label);
  // Busy (no range) until the work reports a fraction; Cancel only where the work can stop.
  this->Progress = new QProgressDialog(label, cancellable ? tr("Cancel") : QString(), 0, 0, this);
  this->Progress->setWindowModality(Qt::WindowModal);
  this->Progress->setMinimumDuration(0);
  this->Progress->setAutoClose(false);
  this->Progress->setAutoReset(false);
  connect(this->Progress, &QProgressDialog::canceled, this,
    [this, stoppable]
    {
      this->statusBar()->showMessage(tr("Cancelling…"));
      if (stoppable)
      {
        this->Task->cancel();
      }
      else
      {
        this->Task->abandon(); // finishes the run now, as cancelled
      }
    });
  this->Progress->show();
  this->Task->start([pending, work](const lumenBackgroundTask::Progress& progress)
    { work(*pending, progress); },
    pending->Path.isEmpty() ? QString("phantom") : pending->Path);
}

std::shared_ptr<lumenMainWindow::LoadResult> lumenMainWindow::EndWork()
{
  this->Progress->deleteLater();
  this->Progress = nullptr;
  this->OpenAction->setEnabled(true);
  this->OpenDICOMAction->setEnabled(true);
  return std::move(this->Pending);
}

void lumenMainWindow::FinishScan(bool cancelled, const QString& error)
{
  const std::shared_ptr<LoadResult> scan = this->EndWork();
  if (cancelled)
  {
    this->statusBar()->showMessage(tr("Scan of %1 cancelled").arg(scan->Path), 5000);
    return;
  }
  if (!error.isEmpty())
  {
    this->ReportError(error, true);
    return;
  }
  this->LastDirectory = scan->Path;
  lumenDICOMSeriesBrowser browser(scan->Scan, scan->Path, this);
  if (browser.exec() != QDialog::Accepted || browser.selectedSeries() < 0)
  {
    return;
  }
  const lumen::DICOMSeries series =
    scan->Scan.Series[static_cast<std::size_t>(browser.selectedSeries())];
  auto pending = std::make_shared<LoadResult>();
  pending->Path = scan->Path;
  const QString what = QString::fromStdString(
    series.SeriesDescription.empty() ? series.SeriesNumber : series.SeriesDescription);
  this->StartWork(
    pending, tr("Loading series %1…").arg(what), true,
    [series](LoadResult& r, const lumenBackgroundTask::Progress& progress)
    { r.TakeVolume(lumen::LoadDICOMSeries(series, {}, progress)); },
    &lumenMainWindow::FinishLoad);
}

void lumenMainWindow::FinishLoad(bool cancelled, const QString& loadError)
{
  const std::shared_ptr<LoadResult> result = this->EndWork();
  if (cancelled)
  {
    const QString message = tr("Loading %1 cancelled; the previous volume stays").arg(result->Path);
    this->statusBar()->showMessage(message, 5000);
    emit this->loadFinished(false, message);
    return;
  }

  QString error = loadError;
  const QString source = result->Path.isEmpty() ? tr("phantom") : result->Path;
  if (error.isEmpty() && !this->ShowVolume(result->Image, source, error))
  {
    error = source + ": " + error;
  }
  if (!error.isEmpty())
  {
    this->ReportError(error, result->ReportInDialog);
    emit this->loadFinished(false, error);
    return;
  }
  // The loader's warnings (its stderr capture holds what the decoders printed) go to the
  // terminal, one line each, as lumen-convert writes them; the status bar shows the first (a
  // skipped file comes first, docs/dicom.md).
  for (const std::string& warning : result->Warnings)
  {
    std::cerr << "lumen: warning: " << warning << "\n";
  }
  if (!result->Warnings.empty())
  {
    this->statusBar()->showMessage(tr("Loaded %1 with %2 warning(s): %3")
                                     .arg(source)
                                     .arg(result->Warnings.size())
                                     .arg(QString::fromStdString(result->Warnings.front())));
  }
  if (result->HasWindow)
  {
    for (lumenSliceViewWidget* view : this->SliceViews)
    {
      view->SetWindowLevel(result->WindowWidth, result->WindowCenter);
    }
  }
  if (!result->Path.isEmpty())
  {
    this->LastDirectory = QFileInfo(result->Path).absolutePath();
  }
  emit this->loadFinished(true, QString());
}

bool lumenMainWindow::ShowVolume(vtkImageData* image, const QString& source, QString& error)
{
  try
  {
    // The previous label map lies on the previous volume's grid.
    this->VolumeView->SetLabels(nullptr, this->LabelModel->GetTable());
    this->VolumeView->SetImage(image);
  }
  catch (const lumen::Error& e)
  {
    error = QString::fromUtf8(e.what());
    this->ShowLabels(lumen::LabelEditModel::LabelsChanged);
    return false;
  }
  for (lumenSliceViewWidget* view : this->SliceViews)
  {
    view->SetImage(image);
  }
  this->SettingsPanel->setImage(image);
  this->TransferFunctionPanel->setImage(image);
  // A new label map, all 0, with the table kept (a new undo history).
  this->LabelModel->Reset(image, nullptr, this->LabelModel->GetTable(), source.toStdString());
  this->ShowingPhantom = source == tr("phantom");
  this->VolumeInfo->setText(DescribeVolume(image));
  this->setWindowTitle(tr("Lumen — %1").arg(QFileInfo(source).fileName()));
  this->statusBar()->showMessage(tr("Loaded %1").arg(source), 5000);
  return true;
}

void lumenMainWindow::OpenVolume()
{
  const QString filter =
    tr("Volumes (%1);;All files (*)").arg(QString::fromUtf8(lumen::VolumeFilePatterns()));
  const QString path =
    QFileDialog::getOpenFileName(this, tr("Open volume"), this->LastDirectory, filter);
  if (!path.isEmpty())
  {
    this->LoadVolume(path, true);
  }
}

void lumenMainWindow::SaveScreenshot()
{
  QString path = QFileDialog::getSaveFileName(
    this, tr("Save screenshot of the 3D view"), this->LastDirectory, tr("PNG images (*.png)"));
  if (path.isEmpty())
  {
    return;
  }
  if (QFileInfo(path).suffix().isEmpty())
  {
    path += ".png";
  }
  if (!this->VolumeView->GrabImage().save(path, "PNG"))
  {
    this->ReportError(tr("%1: cannot write the screenshot").arg(path), true);
    return;
  }
  this->statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
}

void lumenMainWindow::ChoosePreset(const QString& name)
{
  try
  {
    const lumen::Preset preset = lumen::PresetLibrary().Load(name.toStdString());
    this->VolumeView->ApplyPreset(preset);
    this->SettingsPanel->setPreset(preset);
    this->TransferFunctionPanel->setPreset(preset);
    this->CurrentPreset = name;
    this->statusBar()->showMessage(tr("Preset %1").arg(name), 3000);
  }
  catch (const lumen::Error& e)
  {
    this->ReportError(QString::fromUtf8(e.what()), this->isVisible());
  }
  this->Presets->setCurrentPreset(this->CurrentPreset);
}

void lumenMainWindow::SetMapper(const QString& name)
{
  lumen::RenderSettings settings = this->VolumeView->GetRenderSettings();
  settings.Mapper = name.toStdString();
  this->VolumeView->SetRenderSettings(settings);
  this->SettingsPanel->setSettings(this->VolumeView->GetRenderSettings());
  this->SettingsPanel->setError(QString());
}

void lumenMainWindow::ApplyRenderSettings(const lumen::RenderSettings& settings)
{
  try
  {
    this->VolumeView->SetRenderSettings(settings);
  }
  catch (const lumen::Error& e)
  {
    // The view still shows the last settings that worked; so does the panel from now on. A
    // panel edit is reported without a dialog: the panel shows the message itself.
    const QString message = tr("Not applied: %1").arg(QString::fromUtf8(e.what()));
    this->SettingsPanel->setSettings(this->VolumeView->GetRenderSettings());
    this->SettingsPanel->setError(message);
    this->ReportError(message, false);
    return;
  }
  this->SettingsPanel->setError(QString());
  if (!this->VolumeView->GetLabels() && !this->LabelModel->GetTable().Segments.empty())
  {
    // A method that refused the labels before may take them now.
    this->ShowLabels(lumen::LabelEditModel::LabelsChanged);
    if (!this->VolumeView->GetLabels())
    {
      return;
    }
  }
  this->statusBar()->showMessage(
    tr("3D view: %1").arg(QString::fromStdString(this->VolumeView->GetRenderSettings().Mapper)),
    3000);
}

void lumenMainWindow::SetCursor(double x, double y, double z)
{
  for (lumenSliceViewWidget* view : this->SliceViews)
  {
    view->SetCursor({ { x, y, z } });
  }
}

void lumenMainWindow::ReportError(const QString& message, bool inDialog)
{
  this->statusBar()->showMessage(message);
  if (inDialog)
  {
    QMessageBox::warning(this, tr("Lumen"), message);
  }
}

QImage lumenMainWindow::GrabWindow()
{
  // QWidget::grab() is not guaranteed to contain the OpenGL views' pixels, so each view's own
  // framebuffer is painted over its place in the grabbed window.
  QImage image = this->grab().toImage().convertToFormat(QImage::Format_RGB32);
  QPainter painter(&image);
  const auto paintView = [this, &painter](QWidget* view, const QImage& pixels)
  { painter.drawImage(QRect(view->mapTo(this, QPoint(0, 0)), view->size()), pixels); };
  paintView(this->VolumeView, this->VolumeView->GrabImage());
  for (lumenSliceViewWidget* view : this->SliceViews)
  {
    paintView(view, view->GrabImage());
  }
  return image;
}
