#include "lumenMainWindow.h"

#include "lumenBatchRender.h"
#include "lumenError.h"
#include "lumenPresetComboBox.h"
#include "lumenPresetLibrary.h"
#include "lumenRenderSettingsPanel.h"
#include "lumenSliceViewWidget.h"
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
#include <QThread>
#include <QToolBar>

#include <vtkImageData.h>

#include <new>
#include <utility>

struct lumenMainWindow::LoadResult
{
  QString Path; // empty: the phantom
  bool ReportInDialog = true;
  vtkSmartPointer<vtkImageData> Image;
  QString Error;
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
{
  this->setWindowTitle(tr("Lumen"));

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
  // A load cannot be interrupted; its thread must end before the window it reports to.
  if (this->Loader)
  {
    this->Loader->wait();
    delete this->Loader;
  }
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

void lumenMainWindow::CreateActions()
{
  QMenu* file = this->menuBar()->addMenu(tr("&File"));
  this->OpenAction = file->addAction(tr("&Open volume…"), this, &lumenMainWindow::OpenVolume);
  this->OpenAction->setShortcut(QKeySequence::Open);
  QAction* screenshot =
    file->addAction(tr("&Save screenshot…"), this, &lumenMainWindow::SaveScreenshot);
  screenshot->setShortcut(QKeySequence::Save);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* view = this->menuBar()->addMenu(tr("&View"));
  QAction* settings = this->SettingsDock->toggleViewAction();
  settings->setText(tr("3D &rendering settings"));
  view->addAction(settings);

  QToolBar* toolbar = this->addToolBar(tr("Scene"));
  toolbar->setObjectName("SceneToolBar");
  toolbar->addAction(this->OpenAction);
  toolbar->addSeparator();
  toolbar->addWidget(new QLabel(tr("Preset: "), toolbar));
  this->Presets = new lumenPresetComboBox(toolbar);
  toolbar->addWidget(this->Presets);
  connect(this->Presets, &lumenPresetComboBox::presetChosen, this, &lumenMainWindow::ChoosePreset);
}

void lumenMainWindow::LoadVolume(const QString& path, bool reportInDialog)
{
  if (this->Loader)
  {
    return;
  }
  const QString what = path.isEmpty() ? tr("the phantom") : path;
  auto pending = std::make_shared<LoadResult>();
  pending->Path = path;
  pending->ReportInDialog = reportInDialog;
  this->Pending = pending;

  this->OpenAction->setEnabled(false);
  this->statusBar()->showMessage(tr("Loading %1…").arg(what));
  // No cancel button and no percentage: neither the readers nor the phantom report progress.
  this->Progress = new QProgressDialog(tr("Loading %1…").arg(what), QString(), 0, 0, this);
  this->Progress->setWindowModality(Qt::WindowModal);
  this->Progress->setMinimumDuration(0);
  this->Progress->show();

  lumen::RenderSettings settings;
  settings.Input = path.toStdString();
  // The phantom and the readers touch no OpenGL and no widget, so they can run off the GUI
  // thread; the image is handed over only once the thread has finished.
  this->Loader = QThread::create(
    [pending, settings]
    {
      try
      {
        pending->Image = lumen::LoadSceneVolume(settings);
      }
      catch (const std::bad_alloc&)
      {
        pending->Error =
          (settings.Input.empty() ? QString("phantom") : QString::fromStdString(settings.Input)) +
          ": out of memory";
      }
      catch (const std::exception& e)
      {
        pending->Error = QString::fromUtf8(e.what());
      }
    });
  connect(this->Loader, &QThread::finished, this, &lumenMainWindow::FinishLoad);
  this->Loader->start();
}

void lumenMainWindow::FinishLoad()
{
  this->Loader->wait();
  this->Loader->deleteLater();
  this->Loader = nullptr;
  this->Progress->deleteLater();
  this->Progress = nullptr;
  this->OpenAction->setEnabled(true);
  const std::shared_ptr<LoadResult> result = std::move(this->Pending);

  QString error = result->Error;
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
    this->VolumeView->SetImage(image);
  }
  catch (const lumen::Error& e)
  {
    error = QString::fromUtf8(e.what());
    return false;
  }
  for (lumenSliceViewWidget* view : this->SliceViews)
  {
    view->SetImage(image);
  }
  this->SettingsPanel->setImage(image);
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
