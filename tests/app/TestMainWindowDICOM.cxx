// File > Open DICOM in the main window, driven headless (offscreen Qt, as ctest sets it): the
// series' WindowCenter/Width becomes the MPR views' window, and a failed load or a cancelled
// series browser keeps the volume shown before.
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
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <gtest/gtest.h>
#include <vtkImageData.h>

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
}

TEST(MainWindowDICOM, OpenDICOMSetsTheWindowAndKeepsTheVolumeOnFailureOrCancel)
{
  Application();
  SyntheticSeries a;
  a.Directory = FreshDirectory("mainwindow-series");
  a.WindowCenter = 40;
  a.WindowWidth = 350;
  WriteSyntheticSeries(a);
  // A folder whose only file is cut inside its pixel data: the scan lists it, the load fails.
  SyntheticSeries b;
  b.Directory = FreshDirectory("mainwindow-truncated");
  b.Columns = 64;
  b.Rows = 64;
  b.Positions = { { { 0, 0, 0 } } };
  const std::string truncated = WriteSyntheticSeries(b).front();
  std::filesystem::resize_file(truncated, std::filesystem::file_size(truncated) - 3000);

  lumenMainWindow window;
  window.show();
  int finished = 0;
  bool lastOk = false;
  QString lastError;
  QObject::connect(&window, &lumenMainWindow::loadFinished,
    [&](bool ok, const QString& error)
    {
      ++finished;
      lastOk = ok;
      lastError = error;
    });
  DialogAnswers answers;

  window.OpenDICOM(QString::fromStdString(a.Directory));
  ASSERT_TRUE(RunUntil([&] { return finished == 1; }, answers)) << "the series did not load";
  ASSERT_TRUE(lastOk) << lastError.toStdString();
  EXPECT_EQ(answers.Browsers, 1);
  vtkImageData* first = window.GetLabelModel().GetImage();
  ASSERT_NE(first, nullptr);
  ASSERT_EQ(first->GetDimensions()[2], 3);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(CompareSlice(first, k, a, k), "");
  // The series' window is not what the views would choose themselves.
  const auto own = lumen::SliceScene::DefaultWindowLevel(first);
  EXPECT_FALSE(own[0] == 350 && own[1] == 40);
  const auto views = window.findChildren<lumenSliceViewWidget*>();
  ASSERT_EQ(views.size(), 3);
  for (const lumenSliceViewWidget* view : views)
  {
    EXPECT_DOUBLE_EQ(view->GetScene().GetWindow(), 350);
    EXPECT_DOUBLE_EQ(view->GetScene().GetLevel(), 40);
  }
  const QString title = window.windowTitle();

  // The truncated file: the error is reported (status bar and message box) and names the file;
  // the first volume and its window stay.
  window.OpenDICOM(QString::fromStdString(b.Directory));
  ASSERT_TRUE(RunUntil([&] { return finished == 2; }, answers)) << "the failed load never ended";
  EXPECT_FALSE(lastOk);
  EXPECT_NE(lastError.indexOf(QString::fromStdString(truncated)), -1) << lastError.toStdString();
  EXPECT_EQ(lastError.count('\n'), 0) << lastError.toStdString();
  ASSERT_EQ(answers.Messages.size(), 1);
  EXPECT_EQ(answers.Messages[0], lastError);
  EXPECT_EQ(answers.Browsers, 2);
  EXPECT_EQ(window.GetLabelModel().GetImage(), first);
  EXPECT_EQ(window.windowTitle(), title);
  for (const lumenSliceViewWidget* view : views)
  {
    EXPECT_DOUBLE_EQ(view->GetScene().GetWindow(), 350);
    EXPECT_DOUBLE_EQ(view->GetScene().GetLevel(), 40);
  }

  // Cancel in the series browser: nothing loads, nothing changes.
  answers.Choice = -1;
  window.OpenDICOM(QString::fromStdString(b.Directory));
  ASSERT_TRUE(RunUntil([&] { return answers.Browsers == 3; }, answers));
  QElapsedTimer settle;
  settle.start();
  while (settle.elapsed() < 300)
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  EXPECT_EQ(finished, 2);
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
    const bool ended = RunUntil([&] { return finished == 3; }, answers);
    terminal = capture.Finish();
    ASSERT_TRUE(ended) << terminal;
  }
  EXPECT_TRUE(lastOk) << lastError.toStdString();
  EXPECT_NE(window.GetLabelModel().GetImage(), first);
  EXPECT_NE(terminal.find("lumen: warning: sheared stack"), std::string::npos) << terminal;
}
