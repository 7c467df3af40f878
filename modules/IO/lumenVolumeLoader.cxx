#include "lumenVolumeLoader.h"

#include "lumenDICOMScanner.h"
#include "lumenDICOMSeriesLoader.h"
#include "lumenError.h"
#include "lumenVolumeFileReader.h"

#include <vtkImageData.h>

#include <filesystem>

std::vector<std::string> lumen::SkippedFileWarnings(const DICOMScanResult& scan, std::size_t limit)
{
  std::vector<std::string> warnings;
  for (const auto& s : scan.Skipped)
  {
    if (warnings.size() == limit)
    {
      warnings.push_back(std::to_string(scan.Skipped.size() - limit) + " more files skipped");
      break;
    }
    warnings.push_back(s.File + ": skipped: " + s.Reason);
  }
  return warnings;
}

lumen::LoadedVolume lumen::LoadVolume(const std::string& path, const std::string& series,
  const DICOMLoadOptions& options, const DICOMProgress& progress)
{
  LoadedVolume loaded;
  std::error_code ec;
  if (IsVolumeFileName(path) && !std::filesystem::is_directory(path, ec))
  {
    if (!series.empty())
      throw Error(path + ": --series '" + series + "' applies to DICOM input, not volume files");
    loaded.Image = ReadVolumeFile(path);
    return loaded;
  }
  // Scanning is the first tenth of the progress, loading the rest.
  const DICOMScanResult scan =
    ScanDICOM(path, [&](double f) { return !progress || progress(0.1 * f); });
  const DICOMSeries& chosen = SelectDICOMSeries(scan, series, path);
  DICOMVolume volume = LoadDICOMSeries(
    chosen, options, [&](double f) { return !progress || progress(0.1 + 0.9 * f); });
  loaded.Image = volume.Image;
  loaded.Warnings = volume.Warnings;
  for (auto& w : SkippedFileWarnings(scan))
    loaded.Warnings.push_back(w);
  loaded.HasWindow = volume.HasWindow;
  loaded.WindowCenter = volume.WindowCenter;
  loaded.WindowWidth = volume.WindowWidth;
  return loaded;
}
