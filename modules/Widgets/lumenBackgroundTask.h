#ifndef lumenBackgroundTask_h
#define lumenBackgroundTask_h

#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>

class QThread;
class QTimer;

/**
 * One piece of work on a worker thread with progress and Cancel: the main window's pattern for
 * DICOM loading (QThread::create, the fraction kept in an atomic and polled by a timer on the
 * GUI thread, a cancel flag the work's progress callback returns, lumen::Cancelled caught), as
 * a reusable object for the segmentation tools.
 *
 * The work gets a progress callback (the signature of lumen::ImagingProgress and
 * lumen::DICOMProgress): it records the fraction and returns false once cancel() was called,
 * after which Lumen's operations throw lumen::Cancelled. `finished` comes on the GUI thread
 * after the thread has ended; the destructor cancels and waits.
 */
class lumenBackgroundTask : public QObject
{
  Q_OBJECT

public:
  using Progress = std::function<bool(double)>;
  using Work = std::function<void(const Progress& progress)>;

  explicit lumenBackgroundTask(QObject* parent = nullptr);
  ~lumenBackgroundTask() override;

  /** Starts `work` on a new thread; false (nothing started) while another run is going. */
  bool start(Work work);
  bool isRunning() const;
  /** Asks the work to stop: its progress callback returns false from now on. */
  void cancel();
  /** Blocks until the thread has ended (finished is still delivered through the event loop). */
  void wait();

signals:
  /** The work's progress in thousandths, at most every 50 ms while it changes. */
  void progressed(int permille);
  /** The run ended: ok, or cancelled, or failed with the one-line error. */
  void finished(bool ok, bool cancelled, const QString& error);

private:
  struct State;
  void Finish();

  std::shared_ptr<State> Current;
  QThread* Thread = nullptr;
  QTimer* Timer = nullptr;
  int LastPermille = -1;
};

#endif
