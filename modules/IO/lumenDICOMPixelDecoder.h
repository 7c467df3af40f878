#ifndef lumenDICOMPixelDecoder_h
#define lumenDICOMPixelDecoder_h

// Private to the IO module: one file's pixel data, after the structural check of
// lumenDICOMStructureCheck.h: uncompressed little-endian data read straight from the file,
// everything else through gdcm::PixmapReader.

#include "lumenDICOMSeries.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace lumen
{
/** The decoded (uncompressed) pixel data of every frame of one file. */
struct DecodedPixels
{
  std::vector<char> Buffer;
  int BytesPerSample = 2;
  std::size_t FrameSamples = 0; // columns * rows
  int Frames = 0;

  const char* Frame(int f) const
  {
    return this->Buffer.data() +
      static_cast<std::size_t>(f) * this->FrameSamples * this->BytesPerSample;
  }
};

/**
 * Decodes a file of `series`. Throws lumen::Error naming the file when its structure check
 * fails, when its uncompressed pixel data is shorter than one frame, when GDCM cannot read it,
 * cannot decode its transfer syntax, or when its size, frame count or pixel format differ from
 * the series', or when `pixelBytesInFile` (DICOMFrame::PixelBytesInFile; -1: unknown) is
 * less than the uncompressed frames need.
 */
DecodedPixels DecodeDICOMPixels(
  const std::string& file, const DICOMSeries& series, long long pixelBytesInFile);

/**
 * A stored value as the DICOM pixel module defines it: BitsStored bits ending at HighBit of the
 * BitsAllocated-wide sample, sign-extended when the format is signed.
 */
inline std::int64_t StoredValue(std::uint32_t sample, const DICOMPixelFormat& f)
{
  const int shift = f.HighBit + 1 - f.BitsStored;
  const std::uint64_t mask = (std::uint64_t(1) << f.BitsStored) - 1;
  std::int64_t v = static_cast<std::int64_t>((sample >> shift) & mask);
  if (f.Signed && (v & (std::int64_t(1) << (f.BitsStored - 1))))
    v -= std::int64_t(1) << f.BitsStored;
  return v;
}

/** The smallest and largest stored values the format can hold. */
inline void StoredRange(const DICOMPixelFormat& f, std::int64_t& low, std::int64_t& high)
{
  low = f.Signed ? -(std::int64_t(1) << (f.BitsStored - 1)) : 0;
  high =
    f.Signed ? (std::int64_t(1) << (f.BitsStored - 1)) - 1 : (std::int64_t(1) << f.BitsStored) - 1;
}
}

#endif
