#ifndef lumenVolumeLoader_h
#define lumenVolumeLoader_h

#include "lumenDICOMSeries.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkImageData;

namespace lumen
{
/** A volume from any path Lumen opens, with what loading it had to say. */
struct LoadedVolume
{
  vtkSmartPointer<vtkImageData> Image;
  std::vector<std::string> Warnings;
  bool HasWindow = false; // a default window (DICOM WindowCenter/Width)
  double WindowCenter = 0.0;
  double WindowWidth = 0.0;
};

/**
 * The one entry point for "open this path": a volume file by extension (LoadVolumeFile()), else
 * DICOM (a folder, a DICOMDIR or a file) through ScanDICOM(), SelectDICOMSeries() with `series`
 * (a SeriesInstanceUID or an index; empty: the only series) and LoadDICOMSeries(), then
 * CheckLoadedVolume(). Skipped files are added to the warnings. Throws lumen::Error naming the
 * path and the problem, including a `series` given for a volume file, which has none, and
 * geometry the policy refuses (docs/geometry-policy.md).
 */
LoadedVolume LoadVolume(const std::string& path, const std::string& series = "",
  const DICOMLoadOptions& options = {}, const DICOMProgress& progress = {});

/**
 * A volume file (ReadVolumeFile()) through CheckLoadedVolume(): the path every reader's output
 * takes, also for label maps (lumen::ReadLabelMap, lumen-segment --labels and --into).
 */
LoadedVolume LoadVolumeFile(const std::string& path);

/**
 * What every loaded volume goes through before anyone sees it: the geometry policy
 * (lumen::ApplyGeometryPolicy: refused geometry throws lumen::Error naming `source`, repairs are
 * made in place with a warning) and the voxel-value warnings (lumen::VoxelValueWarnings: every
 * voxel NaN, no finite voxel, or how many are not finite). Warnings are appended to
 * volume.Warnings. LoadVolume() calls it; code that assembles a LoadedVolume itself calls it too.
 */
void CheckLoadedVolume(LoadedVolume& volume, const std::string& source);

/** The warnings for a scan's skipped files: "<file>: skipped: <reason>", at most `limit`. */
std::vector<std::string> SkippedFileWarnings(const DICOMScanResult& scan, std::size_t limit = 20);
}

#endif
