#ifndef lumenVolumeFileWriters_h
#define lumenVolumeFileWriters_h

// Tiny writers of volume-file headers and data for the header-check tests: every bad input is
// written by the test itself (no binary fixtures).
#include <cstdint>
#include <string>
#include <vector>

namespace lumen
{
namespace test
{
/** A path in the test output folder, under a folder for these tests. */
std::string VolumePath(const std::string& name);

void WriteBytes(const std::string& path, const std::string& bytes);

/** `bytes` as a zlib stream (MetaImage, VTI) or a gzip stream (NIfTI, NRRD). */
std::string Zlib(const std::string& bytes);
std::string Gzip(const std::string& bytes);

/** A gzip file of `zeros` zero bytes after `prefix`, written streaming (a small bomb). */
void WriteGzipWithZeros(const std::string& path, const std::string& prefix, std::uint64_t zeros);

/** `count` int16 values 0, 1, 2, ... as little-endian bytes. */
std::string Int16Ramp(std::size_t count);

/** A NIfTI-1 header (348 bytes, then the 4-byte extension flag): little endian. */
struct Nifti1
{
  std::int16_t Dim[8] = { 3, 4, 3, 2, 1, 1, 1, 1 };
  std::int16_t DataType = 4; // INT16
  std::int16_t BitPix = 16;
  float PixDim[8] = { 1, 1, 1, 1, 1, 1, 1, 1 };
  float VoxOffset = 352;
  float Slope = 1;
  float Intercept = 0;
  std::string Bytes() const;
};

/** A NIfTI-2 header (540 bytes, then the extension flag). */
struct Nifti2
{
  std::int64_t Dim[8] = { 3, 4, 3, 2, 1, 1, 1, 1 };
  std::int16_t DataType = 4;
  std::int16_t BitPix = 16;
  double PixDim[8] = { 1, 1, 1, 1, 1, 1, 1, 1 };
  std::int64_t VoxOffset = 544;
  double Slope = 1;
  double Intercept = 0;
  std::string Bytes() const;
};

/** The text of a file, read back (for editing a VTK-written file). */
std::string ReadBytes(const std::string& path);

/**
 * The lumen::Error that ReadVolumeFile throws for `path`, or "" when it loads; fails the test
 * when the message spans more than one line.
 */
std::string ReadError(const std::string& path);

/** Sets LUMEN_VOLUME_MEMORY_LIMIT while it lives. */
struct ScopedMemoryLimit
{
  explicit ScopedMemoryLimit(const char* value);
  ~ScopedMemoryLimit();
  ScopedMemoryLimit(const ScopedMemoryLimit&) = delete;
  ScopedMemoryLimit& operator=(const ScopedMemoryLimit&) = delete;
  std::string Previous;
  bool HadPrevious = false;
};

/** `text` with the first `from` replaced by `to` (the test fails when `from` is absent). */
std::string ReplaceFirst(std::string text, const std::string& from, const std::string& to);
}
}

#endif
