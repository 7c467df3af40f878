#ifndef lumenDICOMSeries_h
#define lumenDICOMSeries_h

#include "lumenCancelled.h"

#include <array>
#include <string>
#include <vector>

namespace lumen
{
/**
 * One 2D image of a DICOM series: a single-frame file, or one frame of a multi-frame file (whose
 * position, orientation, pixel spacing and rescale come from the per-frame and shared functional
 * groups of enhanced objects). Plain data, read from the headers by ScanDICOM().
 */
struct DICOMFrame
{
  std::string File;
  int Frame = 0; // index of the frame in its file
  bool HasPosition = false;
  bool HasOrientation = false;
  std::array<double, 3> Position{ { 0, 0, 0 } };             // ImagePositionPatient, mm (LPS)
  std::array<double, 6> Orientation{ { 1, 0, 0, 0, 1, 0 } }; // ImageOrientationPatient
  std::array<double, 2> PixelSpacing{ { 1, 1 } };            // between rows, between columns
  bool HasPixelSpacing = false;
  std::string InvalidPixelSpacing; // a PixelSpacing given but not two positive sizes, as written
  double RescaleSlope = 1.0;
  double RescaleIntercept = 0.0;
  double WindowCenter = 0.0;
  double WindowWidth = 0.0; // 0: none given
  int InstanceNumber = 0;
  // Bytes of the file after the PixelData header, for uncompressed syntaxes (-1: not known);
  // the loader refuses a file whose frames need more.
  long long PixelBytesInFile = -1;
};

/** How the pixels of a series are stored; every file of a series has the same. */
struct DICOMPixelFormat
{
  int SamplesPerPixel = 1;
  int BitsAllocated = 16;
  int BitsStored = 16;
  int HighBit = 15;
  bool Signed = false;
  std::string Photometric = "MONOCHROME2";
};

/**
 * A series as ScanDICOM() groups it: frames that share a SeriesInstanceUID (or, when the UIDs are
 * empty, the other identifying attributes) and one orientation, image size, pixel spacing, frame
 * of reference, stack, echo and temporal position. Frames are in scan order; the loader sorts.
 */
struct DICOMSeries
{
  std::string SeriesUID; // may be empty (real exports do this)
  std::string StudyUID;
  std::string PatientName;
  std::string PatientID;
  std::string StudyDate;
  std::string StudyDescription;
  std::string SeriesNumber;
  std::string SeriesDescription;
  std::string Modality;
  std::string SOPClass;         // the name of the SOP class of the first file
  std::string TransferSyntax;   // the UID of the first file's transfer syntax
  std::string FrameOfReference; // FrameOfReferenceUID
  double SpacingBetweenSlices = 0.0;
  double SliceThickness = 0.0;
  double GantryTilt = 0.0; // GantryDetectorTilt, degrees, as the header states it
  int Columns = 0;
  int Rows = 0;
  DICOMPixelFormat Format;
  std::vector<DICOMFrame> Frames;
  int NumberOfFiles = 0;
  bool Loadable = true;
  std::string NotLoadableReason;  // why not, when !Loadable
  std::vector<std::string> Notes; // what the grouping saw: e.g. a UID split by orientation
};

/** A file the scan did not take as an image of a series, and why. */
struct DICOMSkippedFile
{
  std::string File;
  std::string Reason;
};

/** What ScanDICOM() found under a path. */
struct DICOMScanResult
{
  std::vector<DICOMSeries> Series;
  std::vector<DICOMSkippedFile> Skipped;
  std::vector<std::string> Notes; // about the scan itself, e.g. DICOMDIR references resolved
};

/** What the loader does with stacks that do not fit a regular grid; see docs/dicom.md. */
enum class UnevenSpacingPolicy
{
  Resample, // default: linear interpolation onto a uniform grid at the smallest spacing
  Keep      // the slices as they are, at the mean spacing, with a warning
};

struct DICOMLoadOptions
{
  UnevenSpacingPolicy UnevenSpacing = UnevenSpacingPolicy::Resample;
  /** Gantry tilt: true (default) resamples onto an orthogonal grid; false keeps the sheared
   * grid as a non-orthogonal DirectionMatrix (exact, but only for consumers that honour it). */
  bool ResampleTilt = true;
  int Threads = 0; // decoding threads; 0: one per hardware thread
};

/**
 * Called with the fraction done, in [0, 1], from the thread that called the scan or the load.
 * Return false to cancel: the operation then throws lumen::Cancelled (lumenCancelled.h).
 */
using DICOMProgress = ProgressCallback;
}

#endif
