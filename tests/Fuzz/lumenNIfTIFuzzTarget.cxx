// The NIfTI fuzz target. An input that starts with gzip's magic bytes is read as a .nii.gz as it
// is; any other input is read as a .nii and then, gzip-compressed, as a .nii.gz, so that the
// mutations reach the header through vtkNIFTIImageReader's gzread path too (mutating compressed
// bytes mostly exercises zlib's checksum). lumenVolumeFuzzInput.h says what is a finding.
#include "lumenVolumeFuzzInput.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size >= 2 && data[0] == 0x1f && data[1] == 0x8b)
  {
    lumen::fuzz::ReadVolumeInput(data, size, "input.nii.gz");
    return 0;
  }
  lumen::fuzz::ReadVolumeInput(data, size, "input.nii");
  lumen::fuzz::ReadGzipVolumeInput(data, size, "input.nii.gz");
  return 0;
}
