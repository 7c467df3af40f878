#ifndef lumenCancelled_h
#define lumenCancelled_h

#include "lumenError.h"

#include <functional>
#include <string>

namespace lumen
{
/**
 * Progress of a long operation (a DICOM scan or load, a segmentation, a ParallelFor): called
 * with the fraction done, in [0, 1], from the thread that called the operation. Return false to
 * cancel: the operation then throws lumen::Cancelled and returns nothing partial.
 * DICOMProgress (IO) and ImagingProgress (Imaging) are this type.
 */
using ProgressCallback = std::function<bool(double fraction)>;

/**
 * Thrown when a progress callback asked to stop; nothing partial is returned. One type for
 * loading and segmenting, so that a caller (the main window's worker threads) catches one
 * exception for both. The message is "<what>: cancelled".
 */
class Cancelled : public Error
{
public:
  explicit Cancelled(const std::string& what)
    : Error(what + ": cancelled")
  {
  }
};
}

#endif
