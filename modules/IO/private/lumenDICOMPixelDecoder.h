#ifndef lumenDICOMPixelDecoder_h
#define lumenDICOMPixelDecoder_h

// Private to the IO module: where one file's pixels are, after the structural check of
// lumenDICOMStructureCheck.h; uncompressed little-endian frames read straight from the file,
// everything else decoded through gdcm::PixmapReader.

#include "lumenDICOMSeries.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace lumen
{
/**
 * Asks the kernel to start reading bytes [offset, offset + length) of a file (length 0: to its
 * end) into its cache, without waiting (posix_fadvise POSIX_FADV_WILLNEED): with a cold cache the
 * reads of many files then overlap instead of waiting on each other. Only a hint; errors are
 * ignored.
 */
void PrefetchDICOMFile(const std::string& file, long long offset, long long length);

/** What InspectDICOMPixels() found out about one file of a series. */
struct DICOMPixelSource
{
  // Uncompressed little endian with 8, 16 or 32 bits allocated: frame f is FrameBytes bytes at
  // Offset + f * FrameBytes, and the pixel data holds NativeFrames frames. Otherwise (Native
  // false) the pixels go through DecodeDICOMPixels().
  bool Native = false;
  long long Offset = -1;
  long long FrameBytes = 0;
  int NativeFrames = 0;
  long long PaddingOffset = -1; // where trailing zero padding begins (-1: none)
};

/**
 * Checks a file of `series` that holds `framesInFile` of its frames (CheckDICOMStructure with the
 * series' image attributes: the file may have changed since the scan, and GDCM aborts on corrupt
 * files) and says where its pixels are: in `contents` (the whole file, as ReadDICOMFile() read
 * it) when given, else in the file, which is then memory-mapped for the check. Throws
 * lumen::Error naming the file when the check fails or when its uncompressed pixel data is
 * shorter than one frame.
 */
DICOMPixelSource InspectDICOMPixels(const std::string& file, const DICOMSeries& series,
  int framesInFile, const std::vector<char>* contents = nullptr);

/**
 * Reads a whole file into `out` (whose capacity is reused) and returns true, or returns false
 * without reading when it is larger than `limit` bytes. Throws lumen::Error naming the file when
 * it cannot be opened or read.
 */
bool ReadDICOMFile(const std::string& file, std::size_t limit, std::vector<char>& out);

/** Throws lumen::Error naming the file when a Native source does not hold frame `frame`. */
void CheckNativeDICOMFrame(const std::string& file, const DICOMPixelSource& source, int frame);

/**
 * Reads frame `frame` of a Native source into `out` (source.FrameBytes bytes). Throws
 * lumen::Error naming the file when the pixel data does not hold that frame or cannot be read.
 */
void ReadNativeDICOMFrame(
  const std::string& file, const DICOMPixelSource& source, int frame, char* out);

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
 * Decodes a file of `series` that InspectDICOMPixels() has checked with gdcm::PixmapReader
 * (every transfer syntax GDCM decodes) into `out`, whose buffer is reused. Throws lumen::Error
 * naming the file when GDCM cannot read it or decode its transfer syntax, when its size, frame
 * count or pixel format differ from the series', or when `pixelBytesInFile`
 * (DICOMFrame::PixelBytesInFile; -1: unknown) is less than the uncompressed frames need.
 * With `paddingOffset` (DICOMPixelSource::PaddingOffset) GDCM reads only the bytes before it.
 */
void DecodeDICOMPixels(const std::string& file, const DICOMSeries& series,
  long long pixelBytesInFile, DecodedPixels& out, long long paddingOffset = -1);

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
