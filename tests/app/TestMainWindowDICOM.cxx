// File > Open DICOM and LoadVolume in the main window, driven headless (offscreen Qt, as ctest
// sets it): the series' WindowCenter/Width becomes the MPR views' window, and a failed load, a
// cancelled series browser, a cancelled load or a cancelled scan keeps the volume shown before.
#include "lumenDICOMSeriesBrowser.h"
#include "lumenDICOMTestSupport.h"
#include "lumenMainWindow.h"
#include "lumenQtTestApplication.h"
#include "lumenSliceScene.h"
#include "lumenSliceViewWidget.h"
#include "lumenStderrCapture.h"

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
#include <vtkImageData.h>

#include <cstdio>
#include <filesystem>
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
