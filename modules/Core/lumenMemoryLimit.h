#ifndef lumenMemoryLimit_h
#define lumenMemoryLimit_h

#include <cstdint>
#include <string>

namespace lumen
{
/**
 * The most bytes of voxel data one volume may claim: a quarter of physical memory (the
 * renderers keep a float copy of the voxels, and a gradient or label copy besides), and no more
 * than half of the process's address-space limit (RLIMIT_AS) when one is set.
 *
 * Override: the environment variable LUMEN_VOLUME_MEMORY_LIMIT, a number of bytes with an
 * optional K, M, G or T suffix (powers of 1024), e.g. "512M" or "8G"; a value that does not
 * parse, or 0, is ignored. Read on every call, so a test or a command can set it at any time.
 */
std::uint64_t VolumeMemoryLimit();

/** `bytes` in GiB with two decimals, e.g. "4.00 GiB", for messages. */
std::string FormatGiB(double bytes);

/**
 * Throws lumen::Error("<path>: the header claims N voxels (X GiB), over the limit of Y GiB")
 * when dims[0] x dims[1] x dims[2] x components x bytesPerValue overflows 64 bits or exceeds
 * VolumeMemoryLimit(). Each count must be positive (callers refuse zero or negative sizes with
 * their own message first); returns the number of bytes.
 */
std::uint64_t CheckVolumeMemory(const std::string& path, const std::int64_t dims[3],
  std::int64_t components, std::int64_t bytesPerValue);
}

#endif
