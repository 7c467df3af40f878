#ifndef lumenTextFile_h
#define lumenTextFile_h

#include <cstddef>
#include <string>

namespace lumen
{
/**
 * The size limit of the small text inputs Lumen reads whole (presets, segment tables): 16 MiB.
 * The shipped ones are a few KB; a preset at its control-point limits (lumenPreset.h) is about
 * 10 MB as WritePreset writes it.
 */
constexpr std::size_t MaximumTextFileBytes = std::size_t(16) << 20;

/**
 * Reads a small text input whole, within `maximumBytes`: a regular file only (a FIFO, a device
 * such as /dev/zero, a directory or a socket is refused before anything is read), its size
 * checked before reading and the limit enforced while reading (files such as those of /proc
 * report size 0). Throws lumen::Error "<what> <path>: <reason>" in one line.
 */
std::string ReadTextFile(const std::string& path, const std::string& what,
  std::size_t maximumBytes = MaximumTextFileBytes);

/** "16 MiB", "512 KiB" or "100 bytes": a byte count for messages. */
std::string DescribeBytes(std::size_t bytes);
}

#endif
