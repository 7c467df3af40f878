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
  connect(this->Thread, &QThread::finished, this, &lumenBackgroundTask::Finish);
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

void lumenBackgroundTask::wait()
{
  if (this->Thread)
  {
    this->Thread->wait();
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
