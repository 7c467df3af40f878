// The DICOM fuzz target: one input is one file in a folder of its own, scanned and, where a
// series is found, loaded. Any lumen::Error is a correct answer; a crash, a hang or another
// exception is a finding.
#include "lumenDICOMScanner.h"
#include "lumenDICOMSeriesLoader.h"
#include "lumenFuzzSupport.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  lumen::fuzz::Initialize();
  namespace fs = std::filesystem;
  // ScanDICOM reads a folder: the input's own, inside the process's input folder.
  const fs::path dir = fs::path(lumen::fuzz::InputDirectory()) / "dicom";
  fs::create_directories(dir);
  const std::string file = lumen::fuzz::WriteInput(data, size, "dicom/input.dcm");
  bool skipped = false;
  lumen::fuzz::Guarded(
    [&]
    {
      const lumen::DICOMScanResult scan = lumen::ScanDICOM(dir.string());
      skipped = !scan.Skipped.empty();
      for (const auto& series : scan.Series)
      {
        // A header may promise any size; the target bounds what it decodes (64 Mi voxels).
        const double voxels = static_cast<double>(series.Columns) * series.Rows *
          static_cast<double>(series.Frames.size());
        if (series.Loadable && voxels <= 64.0 * 1024 * 1024)
          lumen::LoadDICOMSeries(series);
      }
    });
  if (skipped && lumen::fuzz::LastOutcome() == lumen::fuzz::Outcome::Accepted)
    lumen::fuzz::Record(lumen::fuzz::Outcome::Skipped);
  lumen::fuzz::RemoveInput(file);
  return 0;
}
