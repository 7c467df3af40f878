#ifndef lumenStderrCapture_h
#define lumenStderrCapture_h

#include <cstddef>
#include <string>

namespace lumen
{
/**
 * Captures what is written to the process's standard error (file descriptor 2) while it lives.
 *
 * Decoders inside GDCM (OpenJPEG, libjpeg, CharLS) print their own lines on corrupt input; the
 * loader wraps a whole load in one capture, so that those lines become part of its one-line error
 * or its warnings instead of extra lines on the terminal. The capture is at the descriptor
 * level (stdio and iostreams are flushed, fd 2 is dup2'd onto an unlinked temporary file and put
 * back by Finish() or the destructor), so it spans every thread of a parallel decode.
 *
 * Limits: one capture at a time per process; a capture started while another is active does
 * nothing (its text goes to the active one). Whatever any thread writes to stderr meanwhile is
 * captured too, so the owner must hand the text on (Lumen's loader attaches it to its message or
 * warnings) rather than drop it. At most MaxBytes are kept. When the descriptors cannot be set up,
 * or the environment variable LUMEN_STDERR_CAPTURE is "0" (for sanitizer runs, whose reports end
 * the process without a signal), the capture is inactive and stderr is left alone. While active,
 * a handler for SIGABRT, SIGSEGV, SIGBUS, SIGFPE and SIGILL puts stderr back and writes the
 * captured text there before the previous handler runs, so a crash's message is not lost.
 */
class StderrCapture
{
public:
  static constexpr std::size_t MaxBytes = 64 * 1024;

  StderrCapture();
  ~StderrCapture();
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  /** Whether this object redirected stderr. */
  bool Active() const { return this->Saved >= 0; }

  /** Puts stderr back and returns what was written meanwhile ("" when inactive or repeated). */
  std::string Finish();

private:
  int Saved = -1;   // the original fd 2
  int Capture = -1; // the temporary file
};

/**
 * `text` as one line of at most `maxChars` characters: lines trimmed, empty lines and repeats of
 * the previous line dropped, the rest joined with "; ", cut with "..." when longer.
 */
std::string OneLine(const std::string& text, std::size_t maxChars = 300);
}

#endif
