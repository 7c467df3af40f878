// The MetaImage fuzz target: the input is a mha file, loaded with lumen::LoadVolumeFile (reader and geometry policy)
// (lumenVolumeFuzzInput.h says what is a pass and what is a finding).
#include "lumenVolumeFuzzInput.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  lumen::fuzz::ReadVolumeInput(data, size, "input.mha");
  return 0;
}
