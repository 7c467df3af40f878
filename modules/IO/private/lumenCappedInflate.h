#ifndef lumenCappedInflate_h
#define lumenCappedInflate_h

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace lumen
{
/** What InflateCapped read and produced. */
struct InflateCount
{
  std::uint64_t Consumed = 0; // compressed bytes read from the file
  std::uint64_t Produced = 0; // bytes the stream decompressed to
};

/**
 * Decompresses `length` bytes of `path` from `offset` (length < 0: to the end of the file), a
 * zlib or gzip stream (told apart by its first bytes, as zlib's inflateInit2(47) does;
 * concatenated gzip members are followed, as gzread does), in 256 KiB steps without keeping
 * the output (`sink`, when given, sees each piece), and checks it against `expected`, the size
 * the header promises:
 * - more output than `expected`: stops as soon as the stream passes it and throws
 *   "<path>: <what> decompresses to more than the N bytes the header promises";
 * - less: "<path>: <what> ends after M of the N bytes the header promises";
 * - a corrupt stream: "<path>: <what> is corrupt after M bytes (zlib: reason)".
 * So a bomb costs at most `expected` bytes of decompression and no memory beyond two buffers.
 */
InflateCount InflateCapped(const std::string& path, std::uint64_t offset, std::int64_t length,
  std::uint64_t expected, const std::string& what,
  const std::function<void(const unsigned char*, std::size_t)>& sink = {});
}

#endif
