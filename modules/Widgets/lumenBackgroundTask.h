#ifndef lumenBackgroundTask_h
#define lumenBackgroundTask_h

#include <QList>
#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>

class QThread;
class QTimer;

/**
 * One piece of work on a worker thread with progress and Cancel (QThread::create, the fraction
 * kept in an atomic and polled by a timer on the GUI thread, a cancel flag the work's progress
 * callback returns, lumen::Cancelled caught): the main window's volume and DICOM loading and the
 * segmentation tools run through it.
 *
 * The work gets a progress callback (the signature of lumen::ImagingProgress and
 * lumen::DICOMProgress): it records the fraction and returns false once cancel() was called,
 * after which Lumen's operations throw lumen::Cancelled. Any other exception ends the run with
 * its message as the error; std::bad_alloc with "out of memory" (prefixed by the run's subject,
 * when it has one). `finished` comes on the GUI thread after the thread has ended (isRunning()
 * is already false then, and start() may begin the next run from the slot); the destructor
 * cancels and waits.
 *
 * Work that cannot stop (VTK's volume file readers report no progress) is abandoned instead:
 * abandon() ends the run for the caller at once (`finished` as cancelled, isRunning() false, a new
 * run may start) while its thread goes on to its end unseen, its result and error dropped. The
 * destructor waits for such threads too, at most 5 s each, and leaves one still running to the
 * process's exit rather than block the window's closing (the readers' own limits bound them).
 */
class lumenBackgroundTask : public QObject
{
  Q_OBJECT

public:
  using Progress = std::function<bool(double)>;
  using Work = std::function<void(const Progress& progress)>;

  explicit lumenBackgroundTask(QObject* parent = nullptr);
  ~lumenBackgroundTask() override;

  /**
   * Starts `work` on a new thread; false (nothing started) while another run is going. A
   * non-empty `subject` (what the work is about: a file, "phantom") names it in the
   * out-of-memory error: "SUBJECT: out of memory".
   */
  bool start(Work work, const QString& subject = QString());
  bool isRunning() const;
  /** Asks the work to stop: its progress callback returns false from now on. */
  void cancel();
  /**
   * Cancels the run and stops waiting for it: `finished(false, true, "")` is emitted now, the
   * thread ends on its own later and nothing more is heard of it. Nothing happens when idle.
   */
  void abandon();
  /** Threads of abandoned runs that have not ended yet. */
  int abandonedRunning() const;
  /** Blocks until the thread has ended (finished is still delivered through the event loop). */
  void wait();

signals:
  /**
   * The work's progress in thousandths, at most every 50 ms while it changes, and 1000 once a
   * run has succeeded (just before `finished`).
   */
  void progressed(int permille);
  /** The run ended: ok, or cancelled, or failed with the one-line error. */
  void finished(bool ok, bool cancelled, const QString& error);

private:
  struct State;
  /** A run's thread has ended: the current run's (Finish), or an abandoned one's. */
  void Ended(QThread* thread);
  void Finish();

  std::shared_ptr<State> Current;
  QThread* Thread = nullptr;
  QList<QThread*> Abandoned;
  QTimer* Timer = nullptr;
  int LastPermille = -1;
};

#endif
