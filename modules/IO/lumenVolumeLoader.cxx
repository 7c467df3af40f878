#include "lumenVolumeLoader.h"

#include "lumenDICOMScanner.h"
#include "lumenDICOMSeriesLoader.h"
#include "lumenError.h"
#include "lumenGeometryPolicy.h"
#include "lumenVolumeFileReader.h"
#include "lumenVoxelValueSummary.h"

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

void lumen::CheckLoadedVolume(LoadedVolume& volume, const std::string& source)
{
  for (auto& w : ApplyGeometryPolicy(volume.Image, source))
    volume.Warnings.push_back(w);
  for (auto& w : VoxelValueWarnings(SummarizeVoxelValues(volume.Image), source))
    volume.Warnings.push_back(w);
}

lumen::LoadedVolume lumen::LoadVolumeFile(const std::string& path)
{
  LoadedVolume loaded;
  loaded.Image = ReadVolumeFile(path);
  CheckLoadedVolume(loaded, path);
  return loaded;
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
    return LoadVolumeFile(path);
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
  CheckLoadedVolume(loaded, path);
  return loaded;
}
