#ifndef lumenDICOMSeriesLoader_h
#define lumenDICOMSeriesLoader_h

#include "lumenDICOMSeries.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkImageData;

namespace lumen
{
/** A loaded series: the volume and what the loader had to say about it. */
struct DICOMVolume
{
  vtkSmartPointer<vtkImageData> Image; // LPS, with spacing, origin and DirectionMatrix
  std::vector<std::string> Warnings;   // tilt, uneven spacing, missing/duplicate slices, ...
  bool HasWindow = false;              // WindowCenter/Width given, in output (rescaled) units
  double WindowCenter = 0.0;
  double WindowWidth = 0.0;
};

/**
 * Loads one series found by ScanDICOM() into a scalar vtkImageData.
 *
 * Geometry comes from AnalyzeDICOMStack() and ChooseDICOMGrid() (see lumenDICOMGeometry.h):
 * slices sorted along the normal, spacing from positions, origin and the 3x3 direction matrix
 * (columns: IOP row, IOP column, normal) set on the image; uneven spacing and gantry tilt are
 * resampled by default (options).
 *
 * Pixels: every file is checked structurally (lumenDICOMStructureCheck.h), then read directly
 * (uncompressed little endian) or decoded by gdcm::PixmapReader (every transfer syntax GDCM
 * decodes: implicit/explicit little endian, explicit big endian, RLE, JPEG
 * baseline/extended/lossless, JPEG-LS, JPEG 2000), on options.Threads threads. Stored values are
 * taken from BitsStored bits ending at HighBit and sign-extended when PixelRepresentation is 1;
 * MONOCHROME1 is inverted within the stored range (s -> min + max - s) so that higher means
 * brighter. Each frame's RescaleSlope/Intercept is applied: the output keeps the stored type when
 * no rescale is given, an integer type that holds the rescaled values when slopes and intercepts
 * are integral (int16, else int32), float otherwise. The window is the middle slice's
 * WindowCenter/Width, if any.
 *
 * What GDCM's decoders print to stderr meanwhile (all threads) is captured (lumenStderrCapture.h)
 * and attached as one line to the error, or to Warnings when the series loads.
 *
 * A file of a series of several that fails (its structure check, its read, its decoding, a
 * frame size or pixel format unlike the series', or uncompressed pixel data shorter than its
 * header promises, which is checked before any memory is allocated) is skipped: Warnings gets
 * "FILE: problem; skipped: ..." first, and the series is loaded again from the other files, so
 * that the gap is reported as missing slices are. When every file fails, more than one in ten
 * (at least one may), or fewer than two slices would remain, the load throws instead
 * (docs/dicom.md, "One bad file").
 *
 * Throws lumen::Error naming the file and the problem on a series of one file that cannot be read
 * or decoded, naming the series and the first bad file when too many fail (above), and naming the
 * series when the volume does not fit in memory; Cancelled when progress asks to stop. Nothing
 * partial is ever returned.
 */
DICOMVolume LoadDICOMSeries(const DICOMSeries& series, const DICOMLoadOptions& options = {},
  const DICOMProgress& progress = {});
}

#endif
