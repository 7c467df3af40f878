#ifndef lumenDICOMScanner_h
#define lumenDICOMScanner_h

#include "lumenDICOMSeries.h"

#include <string>

namespace lumen
{
/**
 * Finds the DICOM image series under a path: a directory (scanned recursively, files in name
 * order), a DICOMDIR file (the IMAGE records it references), or one DICOM file.
 *
 * Each file's header is read with GDCM up to the pixel data, on several threads. Frames are
 * grouped by SeriesInstanceUID; when a file's UIDs are empty or missing, by StudyInstanceUID,
 * PatientID, StudyDate, SeriesNumber, SeriesDescription and Modality instead. A group is then
 * split where it holds several volumes: a different ImageOrientationPatient (to 1e-4), image
 * size, pixel spacing (to 1e-4 mm), FrameOfReferenceUID, localizer (ImageType LOCALIZER),
 * StackID, EchoNumbers or effective echo time, TemporalPositionIdentifier or index, pixel format,
 * or frames without ImagePositionPatient in different multi-frame files; each part gets a note
 * saying what split it. Series are ordered by series number, then description, then UID.
 *
 * Files that are not DICOM, DICOMDIRs found inside a directory, and objects that are not images
 * (SR, RTSTRUCT, presentation states, ...) are listed in Skipped with the reason. A series that
 * cannot become a scalar volume (colour, palette, unusual bit depth) is listed with Loadable
 * false and the reason. Throws lumen::Error when the path does not exist or holds no file, and
 * Cancelled when progress asks to stop.
 */
DICOMScanResult ScanDICOM(const std::string& path, const DICOMProgress& progress = {});

/**
 * The series of a scan that `selector` names: a SeriesInstanceUID, or an index into
 * result.Series (0-based). An empty selector names the only series. Throws lumen::Error naming
 * `path` when nothing matches, or when the selector is empty and there are several series (or
 * none: the message then gives the first skipped file's reason).
 */
const DICOMSeries& SelectDICOMSeries(
  const DICOMScanResult& result, const std::string& selector, const std::string& path);
}

#endif
