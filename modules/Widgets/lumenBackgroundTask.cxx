#include "lumenBackgroundTask.h"

#include "lumenCancelled.h"
#include "lumenError.h"

#include <QThread>
#include <QTimer>

#include <new>

struct lumenBackgroundTask::State
{
  std::atomic<bool> Cancel{ false };
  std::atomic<int> Permille{ -1 };
  bool Cancelled = false;
  QString Error;
};

lumenBackgroundTask::lumenBackgroundTask(QObject* parent)
  : QObject(parent)
  , Timer(new QTimer(this))
{
  this->Timer->setInterval(50);
  connect(this->Timer, &QTimer::timeout, this,
    [this]
    {
      const int permille = this->Current ? this->Current->Permille.load() : -1;
      if (permille >= 0 && permille != this->LastPermille)
      {
        this->LastPermille = permille;
        emit this->progressed(permille);
      }
    });
}

lumenBackgroundTask::~lumenBackgroundTask()
{
  if (this->Thread)
  {
    this->cancel();
    this->Thread->wait();
    delete this->Thread;
  }
  for (QThread* thread : this->Abandoned)
  {
    thread->disconnect(this);
    if (thread->wait(5000))
    {
      delete thread;
    }
    else
    {
      // Deleting a running QThread aborts the process: this one is left to the process's exit.
      thread->setParent(nullptr);
    }
  }
}

bool lumenBackgroundTask::start(Work work, const QString& subject)
{
  if (this->Thread)
  {
    return false;
  }
  auto state = std::make_shared<State>();
  this->Current = state;
  this->LastPermille = -1;
  this->Thread = QThread::create(
    [state, work, subject]
    {
      const Progress progress = [state](double fraction)
      {
        state->Permille = static_cast<int>(1000 * fraction);
        return !state->Cancel.load();
      };
      try
      {
        work(progress);
      }
      catch (const lumen::Cancelled&)
      {
        state->Cancelled = true;
      }
      catch (const std::bad_alloc&)
      {
        state->Error = subject.isEmpty() ? QString("out of memory") : subject + ": out of memory";
      }
      catch (const std::exception& e)
      {
        state->Error = QString::fromUtf8(e.what());
      }
    });
  // One connection for the run's end whether or not it was abandoned meanwhile: a queued
  // `finished` may already be posted when abandon() is called.
  QThread* thread = this->Thread;
  connect(thread, &QThread::finished, this, [this, thread] { this->Ended(thread); });
  this->Thread->start();
  this->Timer->start();
  return true;
}

bool lumenBackgroundTask::isRunning() const
{
  return this->Thread != nullptr;
}

void lumenBackgroundTask::cancel()
{
  if (this->Current)
  {
    this->Current->Cancel = true;
  }
}

void lumenBackgroundTask::abandon()
{
  if (!this->Thread)
  {
    return;
  }
  this->cancel();
  this->Abandoned.append(this->Thread);
  this->Thread = nullptr;
  this->Timer->stop();
  this->Current.reset();
  emit this->finished(false, true, QString());
}

int lumenBackgroundTask::abandonedRunning() const
{
  return static_cast<int>(this->Abandoned.size());
}

void lumenBackgroundTask::wait()
{
  if (this->Thread)
  {
    this->Thread->wait();
  }
}

void lumenBackgroundTask::Ended(QThread* thread)
{
  if (thread == this->Thread)
  {
    this->Finish();
  }
  else if (this->Abandoned.removeOne(thread))
  {
    thread->wait();
    thread->deleteLater();
  }
}

void lumenBackgroundTask::Finish()
{
  this->Timer->stop();
  this->Thread->wait();
  this->Thread->deleteLater();
  this->Thread = nullptr;
  const std::shared_ptr<State> state = std::move(this->Current);
  const bool ok = !state->Cancelled && state->Error.isEmpty();
  if (ok)
  {
    emit this->progressed(1000);
  }
  emit this->finished(ok, state->Cancelled, state->Error);
}
