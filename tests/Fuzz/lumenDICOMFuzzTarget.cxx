// The fuzz target: one input is one file in a folder of its own, scanned and, where a series is
// found, loaded. Any lumen::Error is a correct answer; a crash, a hang or another exception is
// a finding.
#include "lumenDICOMScanner.h"
#include "lumenDICOMSeriesLoader.h"
#include "lumenError.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace
{
long long Volumes = 0, Skipped = 0, Errors = 0;
}

/** What the inputs so far ended in (for the replay driver's summary). */
void LumenDICOMFuzzOutcomes(long long& volumes, long long& skipped, long long& errors)
{
  volumes = Volumes;
  skipped = Skipped;
  errors = Errors;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  // The loader's stderr capture off: AddressSanitizer's reports end the process without a
  // signal, so they must go to stderr directly.
  static const bool captureOff = setenv("LUMEN_STDERR_CAPTURE", "0", 0) == 0;
  (void)captureOff;
  namespace fs = std::filesystem;
  const fs::path dir =
    fs::temp_directory_path() / ("lumen-dicom-fuzz-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "input.dcm";
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try
  {
    const lumen::DICOMScanResult scan = lumen::ScanDICOM(dir.string());
    Skipped += static_cast<long long>(scan.Skipped.size());
    for (const auto& series : scan.Series)
    {
      // A header may promise any size; the target bounds what it decodes (64 Mi voxels).
      const double voxels = static_cast<double>(series.Columns) * series.Rows *
        static_cast<double>(series.Frames.size());
      if (series.Loadable && voxels <= 64.0 * 1024 * 1024)
      {
        const lumen::DICOMVolume volume = lumen::LoadDICOMSeries(series);
        Volumes += volume.Image != nullptr;
      }
    }
  }
  catch (const lumen::Error&)
  {
    ++Errors;
  }
  return 0;
}
