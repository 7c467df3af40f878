#ifndef lumenImagingProgress_h
#define lumenImagingProgress_h

#include "lumenCancelled.h"

#include <string>

namespace lumen
{
/**
 * Progress of an Imaging operation: called with the fraction done in [0, 1] from the calling
 * thread; returning false cancels, and the operation then throws lumen::Cancelled (Core's, the
 * type IO's loaders throw too) and returns nothing partial. Core's ProgressCallback, like
 * DICOMProgress.
 */
using ImagingProgress = ProgressCallback;

/**
 * A stage of an operation: maps the stage's own fractions in [0, 1] onto [start, start + span]
 * of the whole and throws Cancelled(what) when the callback asks to stop. Without a callback it
 * does nothing.
 */
class ProgressStage
{
public:
  ProgressStage(
    const ImagingProgress& progress, std::string what, double start = 0.0, double span = 1.0);
  /** Reports `fraction` of this stage; throws lumen::Cancelled when asked to stop. */
  void Report(double fraction) const;
  /** A sub-stage covering [from, from + span] of this one. */
  ProgressStage Sub(double from, double span) const;
  /** A callback for code that takes an ImagingProgress (it returns false rather than throw). */
  ImagingProgress Callback() const;
  const std::string& What() const { return this->Name; }

private:
  ImagingProgress Progress;
  std::string Name;
  double Start;
  double Span;
};
}

#endif
