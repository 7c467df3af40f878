// lumenBackgroundTask, offscreen Qt: progress in thousandths, Cancel through the work's progress
// callback, errors (an exception's message, out of memory with the run's subject), one run at a
// time, and a next run started from the finished slot, as the main window starts a series load
// once its scan has ended. Each work waits for the test where timing would matter, so nothing
// here races.
#include "lumenBackgroundTask.h"
#include "lumenError.h"
#include "lumenImagingProgress.h"
#include "lumenQtTestApplication.h"

#include <QElapsedTimer>
#include <QEventLoop>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <new>
#include <stdexcept>
#include <thread>
#include <vector>

namespace
{
struct Outcome
{
  int Runs = 0;
  bool Ok = false;
  bool Cancelled = false;
  QString Error;
  std::vector<int> Progress;
};

void Record(lumenBackgroundTask& task, Outcome& outcome)
{
  QObject::connect(&task, &lumenBackgroundTask::progressed,
    [&outcome](int permille) { outcome.Progress.push_back(permille); });
  QObject::connect(&task, &lumenBackgroundTask::finished,
    [&outcome](bool ok, bool cancelled, const QString& error)
    {
      ++outcome.Runs;
      outcome.Ok = ok;
      outcome.Cancelled = cancelled;
      outcome.Error = error;
    });
}

// Runs the event loop until `done` (at most 30 s).
bool RunUntil(const std::function<bool()>& done)
{
  QElapsedTimer clock;
  clock.start();
  while (!done() && clock.elapsed() < 30000)
  {
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  }
  return done();
}
}

TEST(BackgroundTask, ReportsProgressAndSucceeds)
{
  lumen::test::QtApplication();
  lumenBackgroundTask task;
  Outcome outcome;
  Record(task, outcome);
  std::atomic<bool> seen{ false };
  ASSERT_TRUE(task.start(
    [&seen](const lumenBackgroundTask::Progress& progress)
    {
      EXPECT_TRUE(progress(0.25));
      while (!seen.load())
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }));
  EXPECT_TRUE(task.isRunning());
  // One run at a time.
  EXPECT_FALSE(task.start([](const lumenBackgroundTask::Progress&) {}));
  ASSERT_TRUE(RunUntil([&] { return !outcome.Progress.empty(); }));
  EXPECT_EQ(outcome.Progress.front(), 250);
  seen = true;
  ASSERT_TRUE(RunUntil([&] { return outcome.Runs == 1; }));
  EXPECT_TRUE(outcome.Ok);
  EXPECT_FALSE(outcome.Cancelled);
  EXPECT_TRUE(outcome.Error.isEmpty());
  EXPECT_EQ(outcome.Progress.back(), 1000);
  EXPECT_FALSE(task.isRunning());
}

TEST(BackgroundTask, CancelStopsTheWorkThroughItsProgress)
{
  lumen::test::QtApplication();
  lumenBackgroundTask task;
  Outcome outcome;
  Record(task, outcome);
  std::atomic<bool> started{ false };
  ASSERT_TRUE(task.start(
    [&started](const lumenBackgroundTask::Progress& progress)
    {
      // As Lumen's operations do: a stage that reports until it is asked to stop.
      const lumen::ProgressStage stage(progress, "the test's work");
      started = true;
      for (;;)
      {
        stage.Report(0.5);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }));
  ASSERT_TRUE(RunUntil([&] { return started.load(); }));
  task.cancel();
  ASSERT_TRUE(RunUntil([&] { return outcome.Runs == 1; }));
  EXPECT_FALSE(outcome.Ok);
  EXPECT_TRUE(outcome.Cancelled);
  EXPECT_TRUE(outcome.Error.isEmpty());
  // No closing 1000 for a run that did not succeed.
  EXPECT_TRUE(outcome.Progress.empty() || outcome.Progress.back() != 1000);
  EXPECT_FALSE(task.isRunning());
}

TEST(BackgroundTask, ReportsErrorsAndOutOfMemoryWithItsSubject)
{
  lumen::test::QtApplication();
  lumenBackgroundTask task;
  Outcome outcome;
  Record(task, outcome);

  ASSERT_TRUE(task.start([](const lumenBackgroundTask::Progress&)
    { throw lumen::Error("volume.mha: not a MetaImage file"); }));
  ASSERT_TRUE(RunUntil([&] { return outcome.Runs == 1; }));
  EXPECT_FALSE(outcome.Ok);
  EXPECT_FALSE(outcome.Cancelled);
  EXPECT_EQ(outcome.Error, "volume.mha: not a MetaImage file");

  ASSERT_TRUE(task.start([](const lumenBackgroundTask::Progress&) { throw std::bad_alloc(); }));
  ASSERT_TRUE(RunUntil([&] { return outcome.Runs == 2; }));
  EXPECT_FALSE(outcome.Ok);
  EXPECT_EQ(outcome.Error, "out of memory");

  ASSERT_TRUE(task.start(
    [](const lumenBackgroundTask::Progress&) { throw std::bad_alloc(); }, "/data/ct.nrrd"));
  ASSERT_TRUE(RunUntil([&] { return outcome.Runs == 3; }));
  EXPECT_FALSE(outcome.Ok);
  EXPECT_FALSE(outcome.Cancelled);
  EXPECT_EQ(outcome.Error, "/data/ct.nrrd: out of memory");
  // The subject names only the out-of-memory error.
  ASSERT_TRUE(task.start([](const lumenBackgroundTask::Progress&)
    { throw std::runtime_error("a reader's message"); },
    "/data/ct.nrrd"));
  ASSERT_TRUE(RunUntil([&] { return outcome.Runs == 4; }));
  EXPECT_EQ(outcome.Error, "a reader's message");
}

TEST(BackgroundTask, StartsTheNextRunFromItsFinishedSlot)
{
  lumen::test::QtApplication();
  lumenBackgroundTask task;
  Outcome outcome;
  Record(task, outcome);
  std::atomic<int> secondRuns{ 0 };
  bool restarted = false;
  QObject::connect(&task, &lumenBackgroundTask::finished,
    [&](bool ok, bool, const QString&)
    {
      if (ok && !restarted)
      {
        restarted = true;
        EXPECT_FALSE(task.isRunning());
        EXPECT_TRUE(
          task.start([&secondRuns](const lumenBackgroundTask::Progress&) { ++secondRuns; }));
      }
    });
  ASSERT_TRUE(task.start([](const lumenBackgroundTask::Progress&) {}));
  ASSERT_TRUE(RunUntil([&] { return outcome.Runs == 2; }));
  EXPECT_TRUE(restarted);
  EXPECT_EQ(secondRuns.load(), 1);
  EXPECT_TRUE(outcome.Ok);
  EXPECT_FALSE(task.isRunning());
}

TEST(BackgroundTask, DestructorCancelsAndWaits)
{
  lumen::test::QtApplication();
  std::atomic<bool> started{ false };
  std::atomic<bool> ended{ false };
  {
    lumenBackgroundTask task;
    ASSERT_TRUE(task.start(
      [&](const lumenBackgroundTask::Progress& progress)
      {
        started = true;
        while (progress(0.5))
        {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        ended = true;
      }));
    ASSERT_TRUE(RunUntil([&] { return started.load(); }));
  }
  EXPECT_TRUE(ended.load());
}
