// Without libFuzzer (GCC builds): replays every file of the given folders through the fuzz
// target, each as it is and in a fixed set of mutations, so that the ctest run is short, bounded
// and the same every time. --seeds-only (what ctest runs) replays the seeds without mutations:
// Debian's GDCM 3.0.21 aborts on some mutations (assertions in gdcmExplicitDataElement.txx
// ReadPreValue and gdcmFileMetaInformation.cxx on corrupt or cut elements), which Lumen cannot
// catch; see docs/dicom.md, "Known limits".
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char* argv[])
{
  std::size_t inputs = 0;
  bool flips = true;
  for (int a = 1; a < argc; ++a)
  {
    if (std::string(argv[a]) == "--seeds-only")
    {
      flips = false;
      continue;
    }
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(argv[a]))
      if (e.is_regular_file())
        files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& path : files)
    {
      std::ifstream in(path, std::ios::binary);
      const std::vector<std::uint8_t> seed(
        (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      std::vector<std::vector<std::uint8_t>> variants{ seed };
      for (const double keep : { 0.1, 0.5, 0.9, 0.99 })
        if (flips)
          variants.emplace_back(
            seed.begin(), seed.begin() + static_cast<std::ptrdiff_t>(keep * seed.size()));
      // Flip bytes in the header (where lengths, VRs and tags are) and in the data.
      for (std::size_t step = 0; flips && step < 24; ++step)
      {
        std::vector<std::uint8_t> v = seed;
        if (v.empty())
          break;
        const std::size_t at = (132 + step * 37 + step * step * 11) % v.size();
        v[at] ^= static_cast<std::uint8_t>(0x5A + step);
        variants.push_back(std::move(v));
      }
      for (const auto& v : variants)
      {
        LLVMFuzzerTestOneInput(v.data(), v.size());
        ++inputs;
      }
    }
  }
  std::cout << "replayed " << inputs << " inputs\n";
  return inputs > 0 ? 0 : 1;
}
