// File > Open DICOM and LoadVolume in the main window, driven headless (offscreen Qt, as ctest
// sets it): the series' WindowCenter/Width becomes the MPR views' window, and a failed load, a
// cancelled series browser, a cancelled load or a cancelled scan keeps the volume shown before.
#include "lumenDICOMSeriesBrowser.h"
#include "lumenDICOMTestSupport.h"
#include "lumenLabelEditModel.h"
#include "lumenLabelMap.h"
#include "lumenMainWindow.h"
#include "lumenPreset.h"
#include "lumenQtTestApplication.h"
#include "lumenSegmentPanel.h"
#include "lumenSegmentTransferFunction.h"
#include "lumenSliceScene.h"
#include "lumenSliceViewWidget.h"
#include "lumenStderrCapture.h"
#include "lumenTransferFunctionPanel.h"
#include "lumenVolumeFileWriter.h"

#include <QAction>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

using namespace lumen::test;

namespace
{
QApplication& Application()
{
  // As the lumen executable does: before QApplication, for every OpenGL context.
  static const bool formatSet =
    (QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat()), true);
  (void)formatSet;
  return QtApplication();
}

// How the modal dialogs the window opens are answered: the series browser with row `Choice`
// (-1: its Cancel), a message box with OK, its text recorded.
struct DialogAnswers
{
  int Choice = 0;
  int Browsers = 0;
  QStringList Messages;
};

// Runs the event loop until `done` (at most 60 s), answering modal dialogs meanwhile.
bool RunUntil(const std::function<bool()>& done, DialogAnswers& answers)
{
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout,
    [&answers]()
    {
      QWidget* modal = QApplication::activeModalWidget();
      if (auto* browser = qobject_cast<lumenDICOMSeriesBrowser*>(modal))
      {
        ++answers.Browsers;
        if (answers.Choice < 0)
          browser->reject();
        else
        {
          browser->selectSeries(answers.Choice);
          browser->accept();
        }
      }
      else if (auto* box = qobject_cast<QMessageBox*>(modal))
      {
        answers.Messages << box->text();
        box->accept();
      }
    });
  timer.start(20);
  QElapsedTimer clock;
  clock.start();
  while (!done() && clock.elapsed() < 60000)
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  return done();
}

// What the window's loadFinished said: how many loads ended, and the last one's outcome.
struct Loads
{
  int Finished = 0;
  bool Ok = false;
  QString Error;

  explicit Loads(lumenMainWindow& window)
  {
    QObject::connect(&window, &lumenMainWindow::loadFinished,
      [this](bool ok, const QString& error)
      {
        ++this->Finished;
        this->Ok = ok;
        this->Error = error;
      });
  }
};

// A three-slice series with this WindowCenter/Width, in a fresh folder.
SyntheticSeries WindowedSeries(const std::string& name, double center, double width)
{
  SyntheticSeries series;
  series.Directory = FreshDirectory(name);
  series.WindowCenter = center;
  series.WindowWidth = width;
  WriteSyntheticSeries(series);
  return series;
}

// `slices` slices of 64 x 64 pixels, 1.5 mm apart, in a fresh folder (not written yet).
SyntheticSeries SquareSeries(const std::string& name, int slices)
{
  SyntheticSeries series;
  series.Directory = FreshDirectory(name);
  series.Columns = 64;
  series.Rows = 64;
  series.Positions.clear();
  for (int k = 0; k < slices; ++k)
    series.Positions.push_back({ { 0, 0, 1.5 * k } });
  return series;
}

// The three MPR views show this window and level.
void ExpectWindowLevel(const lumenMainWindow& window, double width, double level)
{
  const auto views = window.findChildren<lumenSliceViewWidget*>();
  ASSERT_EQ(views.size(), 3);
  for (const lumenSliceViewWidget* view : views)
  {
    EXPECT_DOUBLE_EQ(view->GetScene().GetWindow(), width);
    EXPECT_DOUBLE_EQ(view->GetScene().GetLevel(), level);
  }
}

// The last load failed with one line naming `file`, also the text of the `messages`th message box.
void ExpectReportedError(
  const Loads& loads, const DialogAnswers& answers, int messages, const std::string& file)
{
  EXPECT_FALSE(loads.Ok);
  EXPECT_NE(loads.Error.indexOf(QString::fromStdString(file)), -1) << loads.Error.toStdString();
  EXPECT_EQ(loads.Error.count('\n'), 0) << loads.Error.toStdString();
  ASSERT_EQ(answers.Messages.size(), messages);
  EXPECT_EQ(answers.Messages.back(), loads.Error);
}

// The real window, shown, with its loads recorded and its modal dialogs answered.
class MainWindowDICOM : public ::testing::Test
{
protected:
  /** Runs the event loop until the `n`th load has ended; whether it ended, and well. */
  ::testing::AssertionResult LoadsWell(int n)
  {
    if (!RunUntil([&] { return this->Loaded.Finished == n; }, this->Answers))
      return ::testing::AssertionFailure() << "load " << n << " did not end";
    if (!this->Loaded.Ok)
      return ::testing::AssertionFailure() << this->Loaded.Error.toStdString();
    return ::testing::AssertionSuccess();
  }

  QApplication& App = Application(); // before the window
  lumenMainWindow Window;
  Loads Loaded{ Window };
  DialogAnswers Answers;
};
}

TEST_F(MainWindowDICOM, OpenDICOMSetsTheWindowAndKeepsTheVolumeOnFailureOrCancel)
{
  const SyntheticSeries a = WindowedSeries("mainwindow-series", 40, 350);
  // A folder whose only file is cut inside its pixel data: the scan lists it, the load fails.
  const SyntheticSeries b = SquareSeries("mainwindow-truncated", 1);
  const std::string truncated = WriteSyntheticSeries(b).front();
  std::filesystem::resize_file(truncated, std::filesystem::file_size(truncated) - 3000);

  lumenMainWindow& window = this->Window;
  window.show();
  const Loads& loads = this->Loaded;
  DialogAnswers& answers = this->Answers;

  window.OpenDICOM(QString::fromStdString(a.Directory));
  ASSERT_TRUE(this->LoadsWell(1));
  EXPECT_EQ(answers.Browsers, 1);
  vtkImageData* first = window.GetLabelModel().GetImage();
  ASSERT_NE(first, nullptr);
  ASSERT_EQ(first->GetDimensions()[2], 3);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(CompareSlice(first, k, a, k), "");
  // The series' window is not what the views would choose themselves.
  const auto own = lumen::SliceScene::DefaultWindowLevel(first);
  EXPECT_FALSE(own[0] == 350 && own[1] == 40);
  ExpectWindowLevel(window, 350, 40);
  const QString title = window.windowTitle();

  // The truncated file: the error is reported (status bar and message box) and names the file;
  // the first volume and its window stay.
  window.OpenDICOM(QString::fromStdString(b.Directory));
  ASSERT_TRUE(RunUntil([&] { return loads.Finished == 2; }, answers))
    << "the failed load never ended";
  ExpectReportedError(loads, answers, 1, truncated);
  EXPECT_EQ(answers.Browsers, 2);
  EXPECT_EQ(window.GetLabelModel().GetImage(), first);
  EXPECT_EQ(window.windowTitle(), title);
  ExpectWindowLevel(window, 350, 40);

  // Cancel in the series browser: nothing loads, nothing changes.
  answers.Choice = -1;
  window.OpenDICOM(QString::fromStdString(b.Directory));
  ASSERT_TRUE(RunUntil([&] { return answers.Browsers == 3; }, answers));
  QElapsedTimer settle;
  settle.start();
  while (settle.elapsed() < 300)
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  EXPECT_EQ(loads.Finished, 2);
  EXPECT_EQ(answers.Messages.size(), 1);
  EXPECT_EQ(window.GetLabelModel().GetImage(), first);
  EXPECT_EQ(window.windowTitle(), title);

  // A tilted series loads with the loader's warning on the terminal, one line.
  SyntheticSeries tilted;
  tilted.Directory = FreshDirectory("mainwindow-tilted");
  tilted.Positions = { { { 0, 0, 0 } }, { { 0, 0.5, 2 } }, { { 0, 1.0, 4 } } };
  WriteSyntheticSeries(tilted);
  answers.Choice = 0;
  std::string terminal;
  {
    lumen::StderrCapture capture;
    ASSERT_TRUE(capture.Active());
    window.OpenDICOM(QString::fromStdString(tilted.Directory));
    const bool ended = RunUntil([&] { return loads.Finished == 3; }, answers);
    terminal = capture.Finish();
    ASSERT_TRUE(ended) << terminal;
  }
  EXPECT_TRUE(loads.Ok) << loads.Error.toStdString();
  EXPECT_NE(window.GetLabelModel().GetImage(), first);
  EXPECT_NE(terminal.find("lumen: warning: sheared stack"), std::string::npos) << terminal;
}

TEST_F(MainWindowDICOM, FailedAndCancelledLoadsKeepTheVolume)
{
  // A DICOM folder given as PATH (lumen PATH): its one series loads with its window, scanned
  // and loaded on the worker thread.
  const SyntheticSeries a = WindowedSeries("mainwindow-path", 60, 500);
  // Enough files that Cancel, pressed as soon as the work has started, comes long before the
  // scan or the load could have ended.
  const SyntheticSeries big = SquareSeries("mainwindow-big", 300);
  WriteSyntheticSeries(big);
  const std::string broken = FreshDirectory("mainwindow-broken") + "/broken.mha";
  {
    std::FILE* file = std::fopen(broken.c_str(), "wb");
    ASSERT_NE(file, nullptr);
    std::fputs("ObjectType = Image\nNDims = 3\nDimSize = 4 4\nElementDataFile = LOCAL\n", file);
    std::fclose(file);
  }

  lumenMainWindow& window = this->Window;
  window.show();
  const Loads& loads = this->Loaded;
  DialogAnswers& answers = this->Answers;

  window.LoadVolume(QString::fromStdString(a.Directory), false);
  ASSERT_TRUE(this->LoadsWell(1));
  EXPECT_EQ(answers.Browsers, 0);
  vtkImageData* first = window.GetLabelModel().GetImage();
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->GetDimensions()[2], 3);
  ExpectWindowLevel(window, 500, 60);
  const QString title = window.windowTitle();

  // A volume file whose reader throws: the one-line error names the file, in the status bar and
  // a message box; the volume stays.
  window.LoadVolume(QString::fromStdString(broken), true);
  ASSERT_TRUE(RunUntil([&] { return loads.Finished == 2; }, answers))
    << "the failed load never ended";
  ExpectReportedError(loads, answers, 1, broken);
  EXPECT_EQ(window.statusBar()->currentMessage(), loads.Error);
  EXPECT_EQ(window.GetLabelModel().GetImage(), first);
  EXPECT_EQ(window.windowTitle(), title);

  // The progress dialog's Cancel button, as a user presses it.
  const auto pressCancel = []
  {
    auto* progress = qobject_cast<QProgressDialog*>(QApplication::activeModalWidget());
    ASSERT_NE(progress, nullptr) << "no progress dialog";
    auto* button = progress->findChild<QPushButton*>();
    ASSERT_NE(button, nullptr) << "no Cancel button";
    button->click();
  };
  // Cancel while a folder loads: reported as cancelled, no message box, the volume stays.
  const QString bigFolder = QString::fromStdString(big.Directory);
  window.LoadVolume(bigFolder, true);
  pressCancel();
  ASSERT_TRUE(RunUntil([&] { return loads.Finished == 3; }, answers)) << "the cancel never ended";
  EXPECT_FALSE(loads.Ok);
  EXPECT_EQ(loads.Error.toStdString(),
    ("Loading " + bigFolder + " cancelled; the previous volume stays").toStdString());
  EXPECT_EQ(answers.Messages.size(), 1);
  EXPECT_EQ(window.GetLabelModel().GetImage(), first);
  EXPECT_EQ(window.windowTitle(), title);
  ExpectWindowLevel(window, 500, 60);

  // Cancel while File > Open DICOM scans: no series browser, no load, the status bar says so.
  window.OpenDICOM(bigFolder);
  pressCancel();
  const QString scanCancelled = "Scan of " + bigFolder + " cancelled";
  ASSERT_TRUE(
    RunUntil([&] { return window.statusBar()->currentMessage() == scanCancelled; }, answers))
    << window.statusBar()->currentMessage().toStdString();
  EXPECT_EQ(answers.Browsers, 0);
  EXPECT_EQ(answers.Messages.size(), 1);
  EXPECT_EQ(loads.Finished, 3);
  EXPECT_EQ(window.GetLabelModel().GetImage(), first);

  // And the window loads again afterwards: the whole folder this time, through the browser.
  window.OpenDICOM(bigFolder);
  ASSERT_TRUE(this->LoadsWell(4));
  EXPECT_EQ(answers.Browsers, 1);
  ASSERT_NE(window.GetLabelModel().GetImage(), first);
  EXPECT_EQ(window.GetLabelModel().GetImage()->GetDimensions()[2], 300);
}

namespace
{
// A 20 x 18 x 16 int16 volume with a value per voxel, as a MetaImage file.
std::string WriteGoodVolume(const std::string& path)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(20, 18, 16);
  image->SetSpacing(0.8, 0.9, 1.1);
  image->AllocateScalars(VTK_SHORT, 1);
  auto* p = static_cast<short*>(image->GetScalarPointer());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
    p[i] = static_cast<short>((i * 37) % 2000 - 1000);
  lumen::WriteVolumeFile(image.Get(), path);
  return path;
}

// The sum of a volume's scalars, and its dimensions: what "the same volume" is checked by.
std::string Fingerprint(vtkImageData* image)
{
  if (!image)
    return "none";
  const int* d = image->GetDimensions();
  vtkDataArray* a = image->GetPointData()->GetScalars();
  double sum = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    sum += a->GetComponent(
      i / a->GetNumberOfComponents(), static_cast<int>(i % a->GetNumberOfComponents()));
  return std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]) + " " +
    a->GetDataTypeAsString() + " sum " + std::to_string(sum);
}
}

// A good volume file, then bad input of every kind the window loads: a truncated and a malformed
// MetaImage, a DICOM folder whose every file is cut (as PATH and through Open DICOM), each
// reported in one line naming the file or folder while the volume (pointer, dimensions,
// scalars), the label map, the segment table and the transfer function stay; a DICOM series
// with one cut file of five loads with the skipped file named in the status bar; Cancel on a
// volume file (whose reader cannot stop) abandons it at once, and the window loads again.
TEST_F(MainWindowDICOM, BadInputAfterAGoodVolumeKeepsItLoaded)
{
  const std::string dir = FreshDirectory("mainwindow-bad");
  const std::string good = WriteGoodVolume(dir + "/good.mha");
  const std::string truncated = dir + "/truncated.mha";
  {
    std::ofstream out(truncated, std::ios::binary);
    out << "ObjectType = Image\nNDims = 3\nDimSize = 64 64 64\nElementType = MET_SHORT\n"
           "ElementDataFile = LOCAL\n"
        << std::string(100, '\x01');
  }
  const std::string malformed = dir + "/malformed.mha";
  std::ofstream(malformed)
    << "ObjectType = Image\nNDims = 3\nDimSize = 4 4\nElementDataFile = LOCAL\n";
  SyntheticSeries cut = SquareSeries("mainwindow-all-cut", 3);
  for (const std::string& file : WriteSyntheticSeries(cut))
    std::filesystem::resize_file(file, std::filesystem::file_size(file) - 3000);
  SyntheticSeries oneCut = SquareSeries("mainwindow-one-cut", 5);
  const std::string cutFile = WriteSyntheticSeries(oneCut)[2];
  std::filesystem::resize_file(cutFile, std::filesystem::file_size(cutFile) - 3000);

  lumenMainWindow& window = this->Window;
  window.show();
  const Loads& loads = this->Loaded;
  DialogAnswers& answers = this->Answers;
  window.LoadVolume(QString::fromStdString(good), true);
  ASSERT_TRUE(this->LoadsWell(1));
  lumen::LabelEditModel& model = window.GetLabelModel();
  vtkImageData* first = model.GetImage();
  const std::string fingerprint = Fingerprint(first);
  EXPECT_EQ(fingerprint.rfind("20x18x16 short", 0), 0u) << fingerprint;
  lumen::SegmentTable table;
  lumen::Segment segment;
  segment.Id = 3;
  segment.Name = "kept";
  segment.TransferFunction = lumen::DefaultSegmentFunction(-1000, 1000, segment.Color);
  table.Segments.push_back(segment);
  model.SetTable(table, "test table");
  vtkImageData* labels = model.GetLabels();
  ASSERT_NE(labels, nullptr);
  auto* functions = window.findChild<lumenTransferFunctionPanel*>();
  ASSERT_NE(functions, nullptr);
  const std::string preset = lumen::WritePreset(functions->preset());
  const QString title = window.windowTitle();
  const auto expectKept = [&](const std::string& what)
  {
    EXPECT_EQ(model.GetImage(), first) << what;
    EXPECT_EQ(Fingerprint(model.GetImage()), fingerprint) << what;
    EXPECT_EQ(model.GetLabels(), labels) << what;
    ASSERT_EQ(model.GetTable().Segments.size(), 1u) << what;
    EXPECT_EQ(model.GetTable().Segments.front().Name, "kept") << what;
    EXPECT_EQ(lumen::WritePreset(functions->preset()), preset) << what;
    EXPECT_EQ(window.windowTitle(), title) << what;
  };

  int n = 1, messages = 0;
  for (const std::string& bad : { truncated, malformed, cut.Directory })
  {
    window.LoadVolume(QString::fromStdString(bad), true);
    ASSERT_TRUE(RunUntil([&] { return loads.Finished == n + 1; }, answers)) << bad;
    ++n;
    ExpectReportedError(loads, answers, ++messages, bad);
    EXPECT_EQ(window.statusBar()->currentMessage(), loads.Error);
    expectKept(bad);
  }
  EXPECT_NE(loads.Error.indexOf("none of its 3 files can be loaded"), -1)
    << loads.Error.toStdString();
  // The same folder through File > Open DICOM and its series browser.
  answers.Choice = 0;
  window.OpenDICOM(QString::fromStdString(cut.Directory));
  ASSERT_TRUE(RunUntil([&] { return loads.Finished == n + 1; }, answers));
  ++n;
  ExpectReportedError(loads, answers, ++messages, cut.Directory);
  expectKept("Open DICOM");

  // Cancel on a volume file: abandoned at once, reported as cancelled, nothing changes.
  auto* task = window.findChild<lumenBackgroundTask*>();
  ASSERT_NE(task, nullptr);
  window.LoadVolume(QString::fromStdString(good), true);
  auto* progress = qobject_cast<QProgressDialog*>(QApplication::activeModalWidget());
  ASSERT_NE(progress, nullptr);
  auto* cancel = progress->findChild<QPushButton*>();
  ASSERT_NE(cancel, nullptr) << "a volume file's load has no Cancel";
  cancel->click();
  EXPECT_EQ(loads.Finished, n + 1) << "Cancel did not end the run at once";
  ++n;
  EXPECT_FALSE(loads.Ok);
  EXPECT_NE(loads.Error.indexOf("cancelled; the previous volume stays"), -1)
    << loads.Error.toStdString();
  EXPECT_FALSE(task->isRunning());
  ASSERT_TRUE(RunUntil([&] { return task->abandonedRunning() == 0; }, answers));
  expectKept("cancelled");
  EXPECT_EQ(answers.Messages.size(), messages);

  // One cut file of five: the series loads, the status bar names the skipped file.
  window.LoadVolume(QString::fromStdString(oneCut.Directory), true);
  ASSERT_TRUE(this->LoadsWell(n + 1));
  ++n;
  EXPECT_NE(model.GetImage(), first);
  ASSERT_EQ(model.GetImage()->GetDimensions()[2], 5);
  const QString status = window.statusBar()->currentMessage();
  EXPECT_NE(status.indexOf(QString::fromStdString(cutFile)), -1) << status.toStdString();
  EXPECT_NE(status.indexOf("skipped"), -1) << status.toStdString();
}

// The Segments dock reads a label map on its worker: the window opens no volume meanwhile, the
// labels are applied when the read ends, and a bad map read after them leaves them and the volume.
TEST_F(MainWindowDICOM, LabelMapsLoadOnTheDockWorkerAndBadOnesKeepTheLabels)
{
  const std::string dir = FreshDirectory("mainwindow-labels");
  const std::string good = WriteGoodVolume(dir + "/good.mha");
  lumenMainWindow& window = this->Window;
  window.show();
  window.LoadVolume(QString::fromStdString(good), true);
  ASSERT_TRUE(this->LoadsWell(1));
  lumen::LabelEditModel& model = window.GetLabelModel();
  vtkImageData* image = model.GetImage();
  ASSERT_NE(image, nullptr);
  vtkNew<vtkImageData> labels;
  labels->CopyStructure(image);
  labels->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* voxels = static_cast<unsigned char*>(labels->GetScalarPointer());
  const vtkIdType n = labels->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
    voxels[i] = i < n / 2 ? 5 : 0;
  const std::string map = dir + "/labels.mha";
  lumen::WriteLabelMap(labels, map);
  auto* panel = window.findChild<lumenSegmentPanel*>();
  ASSERT_NE(panel, nullptr);
  QAction* open = nullptr;
  for (QAction* action : window.findChildren<QAction*>())
    open = action->text() == "&Open volume…" ? action : open;
  ASSERT_NE(open, nullptr);

  int ended = 0;
  bool applied = false;
  QString message;
  QObject::connect(panel, &lumenSegmentPanel::loadFinished,
    [&](bool ok, const QString& text)
    {
      ++ended;
      applied = ok;
      message = text;
    });
  ASSERT_EQ(panel->startLoadLabels(QString::fromStdString(map)), "");
  EXPECT_FALSE(open->isEnabled());
  window.LoadVolume(QString::fromStdString(good), true); // refused while the dock reads
  ASSERT_TRUE(RunUntil([&] { return ended == 1; }, this->Answers));
  EXPECT_TRUE(applied) << message.toStdString();
  EXPECT_TRUE(open->isEnabled());
  EXPECT_EQ(this->Loaded.Finished, 1);
  EXPECT_EQ(model.GetImage(), image);
  EXPECT_EQ(model.CountVoxels(5), static_cast<std::size_t>(n / 2));
  vtkImageData* loaded = model.GetLabels();

  const std::string truncated = dir + "/truncated-labels.mha";
  {
    const int* d = image->GetDimensions();
    std::ofstream out(truncated, std::ios::binary);
    out << "ObjectType = Image\nNDims = 3\nDimSize = " << d[0] << " " << d[1] << " " << d[2]
        << "\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"
        << std::string(10, '\x02');
  }
  ASSERT_EQ(panel->startLoadLabels(QString::fromStdString(truncated)), "");
  ASSERT_TRUE(RunUntil([&] { return ended == 2; }, this->Answers));
  EXPECT_FALSE(applied);
  EXPECT_NE(message.indexOf(QString::fromStdString(truncated)), -1) << message.toStdString();
  EXPECT_EQ(model.GetImage(), image);
  EXPECT_EQ(model.GetLabels(), loaded);
  EXPECT_EQ(model.CountVoxels(5), static_cast<std::size_t>(n / 2));
  EXPECT_EQ(model.CountVoxels(2), 0u);
}
