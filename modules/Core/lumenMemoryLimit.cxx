#include "lumenMemoryLimit.h"

#include "lumenError.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include <sys/resource.h>
#include <unistd.h>

namespace
{
// "512M" -> 512 MiB; 0 when the text is not a positive number with an optional suffix.
std::uint64_t ParseBytes(const char* text)
{
  if (!text || !std::isdigit(static_cast<unsigned char>(*text)))
    return 0;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text, &end, 10);
  int shift = 0;
  switch (std::toupper(static_cast<unsigned char>(*end)))
  {
    case '\0':
      break;
    case 'K':
      shift = 10;
      break;
    case 'M':
      shift = 20;
      break;
    case 'G':
      shift = 30;
      break;
    case 'T':
      shift = 40;
      break;
    default:
      return 0;
  }
  if (shift != 0 && end[1] != '\0' &&
    !(std::toupper(static_cast<unsigned char>(end[1])) == 'B' && end[2] == '\0'))
    return 0;
  if (value > (std::numeric_limits<std::uint64_t>::max() >> shift))
    return std::numeric_limits<std::uint64_t>::max();
  return static_cast<std::uint64_t>(value) << shift;
}
}

std::uint64_t lumen::VolumeMemoryLimit()
{
  if (const std::uint64_t set = ParseBytes(std::getenv("LUMEN_VOLUME_MEMORY_LIMIT")))
    return set;
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGESIZE);
  std::uint64_t limit = pages > 0 && pageSize > 0
    ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize) / 4
    : (std::uint64_t(1) << 32);
  struct rlimit as;
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY)
  {
    const std::uint64_t half = static_cast<std::uint64_t>(as.rlim_cur) / 2;
    if (half < limit)
      limit = half;
  }
  return limit;
}

std::string lumen::FormatGiB(double bytes)
{
  char text[64];
  std::snprintf(text, sizeof text, "%.2f GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  return text;
}

std::uint64_t lumen::CheckVolumeMemory(const std::string& path, const std::int64_t dims[3],
  std::int64_t components, std::int64_t bytesPerValue)
{
  const std::uint64_t limit = VolumeMemoryLimit();
  // In long double the product cannot overflow and is exact enough for the message.
  const long double voxels = static_cast<long double>(dims[0]) * dims[1] * dims[2];
  const long double bytes = voxels * components * bytesPerValue;
  if (bytes > static_cast<long double>(limit))
  {
    char count[64];
    std::snprintf(count, sizeof count, "%.0Lf", voxels);
    throw Error(path + ": the header claims " + count + " voxels (" +
      FormatGiB(static_cast<double>(bytes)) + "), over the limit of " +
      FormatGiB(static_cast<double>(limit)) + " (LUMEN_VOLUME_MEMORY_LIMIT)");
  }
  return static_cast<std::uint64_t>(bytes);
}
