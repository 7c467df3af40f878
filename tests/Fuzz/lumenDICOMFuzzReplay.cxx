// Without libFuzzer (GCC builds): replays every file of the given folders through the fuzz
// target, each as it is and in a fixed number of deterministic mutations (byte flips, runs of
// "interesting" bytes such as 0xFFFFFFFF lengths, truncations, insertions, deletions), so that
// the ctest run is short, bounded and the same every time. The process must not abort: each
// input ends in a volume, a file listed as skipped with its reason, or a lumen::Error.
//
//   lumenDICOMFuzzer [--seeds-only] [--mutations N] [--seed S] [--keep FILE] DIR...
//
// --mutations: per seed file (default 200); --seed: of the generator (default 1); --keep: each
// input is written there first, so that the one that aborted the process stays for replay.
#include <algorithm>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
void LumenDICOMFuzzOutcomes(long long& volumes, long long& skipped, long long& errors);

namespace
{
using Bytes = std::vector<std::uint8_t>;

char Current[1024] = "";

void OnSignal(int signal)
{
  const char prefix[] = "lumenDICOMFuzzer: died of a signal on ";
  (void)!::write(2, prefix, sizeof(prefix) - 1);
  (void)!::write(2, Current, std::strlen(Current));
  (void)!::write(2, "\n", 1);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

/** One mutation of `seed`; the kind and its place come from `random`. */
Bytes Mutate(const Bytes& seed, std::mt19937& random, std::string& what)
{
  Bytes v = seed;
  if (v.empty())
    return v;
  // Half of the places fall in the first 2 KiB, where the meta group and the headers are.
  const auto place = [&](std::size_t size)
  {
    const std::size_t head = std::min<std::size_t>(size, 2048);
    return random() % 2 ? random() % head : random() % size;
  };
  const unsigned kind = random() % 6;
  const std::size_t at = place(v.size());
  if (kind == 0)
  {
    const int flips = 1 + static_cast<int>(random() % 4);
    for (int f = 0; f < flips; ++f)
      v[place(v.size())] ^= static_cast<std::uint8_t>(1u << (random() % 8));
    what = std::to_string(flips) + " bit flips";
  }
  else if (kind == 1)
  {
    static const std::uint8_t runs[][4] = { { 0xFF, 0xFF, 0xFF, 0xFF }, { 0, 0, 0, 0 },
      { 0xFE, 0xFF, 0x00, 0xE0 }, { 0xFE, 0xFF, 0xDD, 0xE0 }, { 0xFE, 0xFF, 0x0D, 0xE0 },
      { 0x00, 0x00, 0x00, 0x80 }, { 0xFF, 0x7F, 0, 0 }, { 'S', 'Q', 0, 0 }, { 'U', 'N', 0, 0 },
      { 'O', 'B', 0, 0 } };
    const auto& run = runs[random() % std::size(runs)];
    for (std::size_t i = 0; i < 4 && at + i < v.size(); ++i)
      v[at + i] = run[i];
    what = "4 bytes overwritten at " + std::to_string(at);
  }
  else if (kind == 2)
  {
    v.resize(at);
    what = "cut to " + std::to_string(at) + " bytes";
  }
  else if (kind == 3)
  {
    const std::size_t n = 1 + random() % 16;
    Bytes insert(n);
    for (auto& b : insert)
      b = static_cast<std::uint8_t>(random());
    v.insert(v.begin() + static_cast<std::ptrdiff_t>(at), insert.begin(), insert.end());
    what = std::to_string(n) + " bytes inserted at " + std::to_string(at);
  }
  else if (kind == 4)
  {
    const std::size_t n = std::min<std::size_t>(1 + random() % 16, v.size() - at);
    v.erase(
      v.begin() + static_cast<std::ptrdiff_t>(at), v.begin() + static_cast<std::ptrdiff_t>(at + n));
    what = std::to_string(n) + " bytes deleted at " + std::to_string(at);
  }
  else
  {
    v[at] = static_cast<std::uint8_t>(random());
    what = "byte " + std::to_string(at) + " replaced";
  }
  return v;
}
}

int main(int argc, char* argv[])
{
  std::size_t mutations = 200;
  std::uint32_t generatorSeed = 1;
  std::string keep;
  std::vector<std::filesystem::path> dirs;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--seeds-only")
      mutations = 0;
    else if ((arg == "--mutations" || arg == "--seed" || arg == "--keep") && a + 1 < argc)
    {
      const std::string value = argv[++a];
      if (arg == "--keep")
        keep = value;
      else if (value.empty() || value.find_first_not_of("0123456789") != std::string::npos ||
        value.size() > 9)
      {
        std::cerr << "lumenDICOMFuzzer: " << arg << " takes a number, not '" << value << "'\n";
        return 2;
      }
      else if (arg == "--mutations")
        mutations = std::stoul(value);
      else
        generatorSeed = static_cast<std::uint32_t>(std::stoul(value));
    }
    else if (!arg.empty() && arg[0] == '-')
    {
      std::cerr << "lumenDICOMFuzzer: unknown option " << arg << "\n";
      return 2;
    }
    else
      dirs.emplace_back(arg);
  }
  for (const int signal : { SIGABRT, SIGSEGV, SIGBUS, SIGFPE })
    std::signal(signal, OnSignal);
  std::size_t inputs = 0;
  std::mt19937 random(generatorSeed);
  for (const auto& dir : dirs)
  {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.is_regular_file())
        files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& path : files)
    {
      std::ifstream in(path, std::ios::binary);
      const Bytes seed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      for (std::size_t m = 0; m <= mutations; ++m)
      {
        std::string what = "unmutated";
        const Bytes v = m == 0 ? seed : Mutate(seed, random, what);
        const std::string name = path.filename().string() + " mutation " + std::to_string(m) +
          " (" + what + ", generator seed " + std::to_string(generatorSeed) + ")";
        std::strncpy(Current, name.c_str(), sizeof(Current) - 1);
        if (!keep.empty())
          std::ofstream(keep, std::ios::binary)
            .write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size()));
        LLVMFuzzerTestOneInput(v.data(), v.size());
        ++inputs;
      }
    }
  }
  long long volumes = 0, skipped = 0, errors = 0;
  LumenDICOMFuzzOutcomes(volumes, skipped, errors);
  std::cout << "replayed " << inputs << " inputs: " << volumes << " volumes, " << skipped
            << " files skipped with a reason, " << errors << " lumen::Error\n";
  return inputs > 0 ? 0 : 1;
}
