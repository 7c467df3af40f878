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

// On the worker thread: waits until the test sets `flag`.
void Await(const std::atomic<bool>& flag)
{
  while (!flag.load())
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

// A task and what its signals said: the runs that ended, the last one's outcome, every progress.
class BackgroundTask : public ::testing::Test
{
protected:
  BackgroundTask()
  {
    QObject::connect(&this->Task, &lumenBackgroundTask::progressed,
      [this](int permille) { this->Progress.push_back(permille); });
    QObject::connect(&this->Task, &lumenBackgroundTask::finished,
      [this](bool ok, bool cancelled, const QString& error)
      {
        ++this->Runs;
        this->Ok = ok;
        this->Cancelled = cancelled;
        this->Error = error;
      });
  }

  /** Starts `work`, expecting the task to take it, and runs the event loop until it ended. */
  void RunToEnd(const lumenBackgroundTask::Work& work, const QString& subject = QString())
  {
    const int runs = this->Runs;
    ASSERT_TRUE(this->Task.start(work, subject));
    ASSERT_TRUE(RunUntil([&] { return this->Runs == runs + 1; }));
  }

  QApplication& App = lumen::test::QtApplication(); // before the task's timer
  lumenBackgroundTask Task;
  int Runs = 0;
  bool Ok = false;
  bool Cancelled = false;
  QString Error;
  std::vector<int> Progress;
};
}

TEST_F(BackgroundTask, ReportsProgressAndSucceeds)
{
  std::atomic<bool> seen{ false };
  ASSERT_TRUE(this->Task.start(
    [&seen](const lumenBackgroundTask::Progress& progress)
    {
      EXPECT_TRUE(progress(0.25));
      Await(seen);
    }));
  EXPECT_TRUE(this->Task.isRunning());
  // One run at a time.
  EXPECT_FALSE(this->Task.start([](const lumenBackgroundTask::Progress&) {}));
  ASSERT_TRUE(RunUntil([&] { return !this->Progress.empty(); }));
  EXPECT_EQ(this->Progress.front(), 250);
  seen = true;
  ASSERT_TRUE(RunUntil([&] { return this->Runs == 1; }));
  EXPECT_TRUE(this->Ok);
  EXPECT_FALSE(this->Cancelled);
  EXPECT_TRUE(this->Error.isEmpty());
  EXPECT_EQ(this->Progress.back(), 1000);
  EXPECT_FALSE(this->Task.isRunning());
}

TEST_F(BackgroundTask, CancelStopsTheWorkThroughItsProgress)
{
  std::atomic<bool> started{ false };
  ASSERT_TRUE(this->Task.start(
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
  this->Task.cancel();
  ASSERT_TRUE(RunUntil([&] { return this->Runs == 1; }));
  EXPECT_FALSE(this->Ok);
  EXPECT_TRUE(this->Cancelled);
  EXPECT_TRUE(this->Error.isEmpty());
  // No closing 1000 for a run that did not succeed.
  EXPECT_TRUE(this->Progress.empty() || this->Progress.back() != 1000);
  EXPECT_FALSE(this->Task.isRunning());
}

TEST_F(BackgroundTask, ReportsErrorsAndOutOfMemoryWithItsSubject)
{
  RunToEnd([](const lumenBackgroundTask::Progress&)
    { throw lumen::Error("volume.mha: not a MetaImage file"); });
  EXPECT_FALSE(this->Ok);
  EXPECT_FALSE(this->Cancelled);
  EXPECT_EQ(this->Error.toStdString(), "volume.mha: not a MetaImage file");

  const auto outOfMemory = [](const lumenBackgroundTask::Progress&) { throw std::bad_alloc(); };
  RunToEnd(outOfMemory);
  EXPECT_FALSE(this->Ok);
  EXPECT_EQ(this->Error.toStdString(), "out of memory");
  RunToEnd(outOfMemory, "/data/ct.nrrd");
  EXPECT_FALSE(this->Ok);
  EXPECT_FALSE(this->Cancelled);
  EXPECT_EQ(this->Error.toStdString(), "/data/ct.nrrd: out of memory");

  // The subject names only the out-of-memory error.
  RunToEnd([](const lumenBackgroundTask::Progress&)
    { throw std::runtime_error("a reader's message"); },
    "/data/ct.nrrd");
  EXPECT_EQ(this->Error.toStdString(), "a reader's message");
}

TEST_F(BackgroundTask, StartsTheNextRunFromItsFinishedSlot)
{
  std::atomic<int> secondRuns{ 0 };
  bool restarted = false;
  QObject::connect(&this->Task, &lumenBackgroundTask::finished,
    [&](bool ok, bool, const QString&)
    {
      if (ok && !restarted)
      {
        restarted = true;
        EXPECT_FALSE(this->Task.isRunning());
        EXPECT_TRUE(
          this->Task.start([&secondRuns](const lumenBackgroundTask::Progress&) { ++secondRuns; }));
      }
    });
  ASSERT_TRUE(this->Task.start([](const lumenBackgroundTask::Progress&) {}));
  ASSERT_TRUE(RunUntil([&] { return this->Runs == 2; }));
  EXPECT_TRUE(restarted);
  EXPECT_EQ(secondRuns.load(), 1);
  EXPECT_TRUE(this->Ok);
  EXPECT_FALSE(this->Task.isRunning());
}

TEST(BackgroundTaskLifetime, DestructorCancelsAndWaits)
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

// Work that cannot stop (a VTK reader) is abandoned: the run ends at once as cancelled, the next
// run may start and ends on its own, and the abandoned thread's end and error are never heard.
TEST_F(BackgroundTask, AbandonEndsTheRunAtOnceAndDropsItsResult)
{
  std::atomic<bool> release{ false };
  std::atomic<bool> ended{ false };
  ASSERT_TRUE(this->Task.start(
    [&](const lumenBackgroundTask::Progress&)
    {
      Await(release);
      ended = true;
      throw std::runtime_error("dropped");
    }));
  this->Task.abandon();
  EXPECT_EQ(this->Runs, 1);
  EXPECT_FALSE(this->Ok);
  EXPECT_TRUE(this->Cancelled);
  EXPECT_TRUE(this->Error.isEmpty());
  EXPECT_FALSE(this->Task.isRunning());
  EXPECT_EQ(this->Task.abandonedRunning(), 1);
  this->RunToEnd([](const lumenBackgroundTask::Progress&) {});
  EXPECT_EQ(this->Runs, 2);
  EXPECT_TRUE(this->Ok);
  release = true;
  ASSERT_TRUE(RunUntil([&] { return this->Task.abandonedRunning() == 0; }));
  EXPECT_TRUE(ended.load());
  EXPECT_EQ(this->Runs, 2);
  EXPECT_TRUE(this->Ok);
  this->Task.abandon(); // idle: nothing happens
  EXPECT_EQ(this->Runs, 2);
}

// The destructor waits for an abandoned thread that is about to end.
TEST_F(BackgroundTask, DestructorWaitsForAnAbandonedRun)
{
  std::atomic<bool> ended{ false };
  {
    lumenBackgroundTask task;
    ASSERT_TRUE(task.start(
      [&](const lumenBackgroundTask::Progress&)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        ended = true;
      }));
    task.abandon();
    EXPECT_FALSE(task.isRunning());
  }
  EXPECT_TRUE(ended.load());
}
