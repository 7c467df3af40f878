#include "lumenDICOMCodestreamCheck.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace
{
std::string MarkerText(std::uint8_t marker)
{
  char text[8];
  std::snprintf(text, sizeof(text), "FF%02X", marker);
  return text;
}

std::uint32_t BE32(const std::uint8_t* p)
{
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
    p[3];
}
}

std::string lumen::CheckJPEG2000(
  const std::uint8_t* data, const DICOMFragments& fragments, const DICOMExpectedImage& image)
{
  int codestreams = 0;
  for (std::size_t i = 1; i < fragments.size(); ++i)
  {
    const auto& fragment = fragments[i];
    const std::uint8_t* f = data + fragment.first;
    std::size_t n = fragment.second;
    const std::string where =
      "the JPEG 2000 codestream at offset " + std::to_string(fragment.first);
    if (n >= 12 && std::memcmp(f + 4, "jP  ", 4) == 0)
    {
      const std::uint8_t* box = nullptr;
      for (std::size_t k = 0; k + 6 <= std::min<std::size_t>(n, 4096) && !box; ++k)
        if (std::memcmp(f + k, "jp2c", 4) == 0)
          box = f + k + 4;
      if (!box)
        continue;
      n -= static_cast<std::size_t>(box - f);
      f = box;
    }
    if (n < 2 || f[0] != 0xFF || f[1] != 0x4F)
      continue;
    if (n < 44 || f[2] != 0xFF || f[3] != 0x51)
      return where + " has no SIZ marker after its start";
    const std::size_t lsiz = static_cast<std::size_t>((f[4] << 8) | f[5]);
    const unsigned components = static_cast<unsigned>((f[40] << 8) | f[41]);
    if (lsiz != 38 + 3 * std::size_t(components) || n < 4 + lsiz)
      return where + " has a SIZ marker of length " + std::to_string(lsiz) + " for " +
        std::to_string(components) + " components";
    const std::uint32_t xsiz = BE32(f + 8), ysiz = BE32(f + 12);
    const std::uint32_t xo = BE32(f + 16), yo = BE32(f + 20);
    const long long width = static_cast<long long>(xsiz) - xo;
    const long long height = static_cast<long long>(ysiz) - yo;
    if (width != image.Columns || height != image.Rows)
      return where + " is " + std::to_string(width) + " x " + std::to_string(height) +
        " pixels where the header says " + std::to_string(image.Columns) + " x " +
        std::to_string(image.Rows);
    if (static_cast<int>(components) != image.SamplesPerPixel)
      return where + " has " + std::to_string(components) +
        " components where SamplesPerPixel is " + std::to_string(image.SamplesPerPixel);
    for (unsigned c = 0; c < components; ++c)
    {
      const std::uint8_t* siz = f + 42 + 3 * c;
      const int precision = (siz[0] & 0x7F) + 1;
      if (precision > image.BitsAllocated || siz[1] != 1 || siz[2] != 1)
        return where + ": component " + std::to_string(c) + " has " + std::to_string(precision) +
          " bits, subsampling " + std::to_string(siz[1]) + " x " + std::to_string(siz[2]) +
          ", where BitsAllocated is " + std::to_string(image.BitsAllocated) +
          " and nothing is subsampled";
    }
    ++codestreams;
  }
  return codestreams > 0 ? "" : "no JPEG 2000 codestream in the pixel data";
}

std::string lumen::CheckJPEG(
  const std::uint8_t* data, const DICOMFragments& fragments, const DICOMExpectedImage& image)
{
  int codestreams = 0;
  for (std::size_t i = 1; i < fragments.size(); ++i)
  {
    const auto& fragment = fragments[i];
    const std::uint8_t* f = data + fragment.first;
    const std::size_t n = std::min<std::size_t>(fragment.second, 1 << 20);
    const std::string where = "the JPEG codestream at offset " + std::to_string(fragment.first);
    if (n < 4 || f[0] != 0xFF || f[1] != 0xD8)
      continue;
    std::size_t at = 2;
    bool frame = false;
    for (;;)
    {
      while (at + 1 < n && f[at] == 0xFF && f[at + 1] == 0xFF)
        ++at; // fill bytes
      if (at + 4 > n || f[at] != 0xFF)
        return where + " has bytes outside marker segments at offset " + std::to_string(at) +
          " before its scan";
      const std::uint8_t marker = f[at + 1];
      if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8) || marker == 0xD9)
        return where + " has marker " + MarkerText(marker) + " before its scan";
      const std::size_t length = static_cast<std::size_t>((f[at + 2] << 8) | f[at + 3]);
      if (length < 2 || at + 2 + length > n)
        return where + ": marker segment " + MarkerText(marker) + " of length " +
          std::to_string(length) + " runs past the end";
      const std::uint8_t* h = f + at + 4;
      if (marker == 0xDA)
      {
        if (!frame)
          return where + " has no frame header (SOF) before its scan";
        break;
      }
      // JFIF with a major version other than 1 makes libjpeg warn, and GDCM asserts on warnings.
      if (marker == 0xE0 && length >= 9 && std::memcmp(h, "JFIF\0", 5) == 0 && h[5] != 1)
        return where + " has JFIF version " + std::to_string(h[5]);
      const bool sof = marker == 0xF7 ||
        (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC);
      if (sof)
      {
        // Baseline, extended, progressive, lossless (libjpeg) or JPEG-LS (CharLS): the others
        // (hierarchical, arithmetic) reach GDCM paths that assert.
        if (frame || !(marker <= 0xC3 || marker == 0xF7))
          return where + " has " + (frame ? "a second" : "an unsupported") + " frame header " +
            MarkerText(marker);
        if (length < 8)
          return where + " has a frame header of length " + std::to_string(length);
        const int precision = h[0];
        const int rows = (h[1] << 8) | h[2];
        const int columns = (h[3] << 8) | h[4];
        const int components = h[5];
        if (columns != image.Columns || rows != image.Rows)
          return where + " is " + std::to_string(columns) + " x " + std::to_string(rows) +
            " pixels where the header says " + std::to_string(image.Columns) + " x " +
            std::to_string(image.Rows);
        if (components != image.SamplesPerPixel || precision < 2 || precision > 16 ||
          precision > image.BitsAllocated)
          return where + " has " + std::to_string(components) + " components of " +
            std::to_string(precision) + " bits where the header says " +
            std::to_string(image.SamplesPerPixel) + " of at most " +
            std::to_string(image.BitsAllocated);
        frame = true;
      }
      at += 2 + length;
    }
    ++codestreams;
  }
  return codestreams > 0 ? "" : "no JPEG codestream in the pixel data";
}

std::string lumen::CheckRLE(
  const std::uint8_t* data, const DICOMFragments& fragments, const DICOMExpectedImage& image)
{
  const std::uint32_t segments =
    static_cast<std::uint32_t>(image.SamplesPerPixel * ((image.BitsAllocated + 7) / 8));
  if (fragments.size() < 2)
    return "no RLE frame in the pixel data";
  for (std::size_t i = 1; i < fragments.size(); ++i)
  {
    const std::uint8_t* f = data + fragments[i].first;
    const std::size_t n = fragments[i].second;
    const std::string where = "the RLE frame at offset " + std::to_string(fragments[i].first);
    if (n < 64)
      return where + " is " + std::to_string(n) + " bytes, shorter than its 64-byte header";
    const auto le32 = [f](std::size_t k)
    {
      return std::uint32_t(f[k]) | (std::uint32_t(f[k + 1]) << 8) |
        (std::uint32_t(f[k + 2]) << 16) | (std::uint32_t(f[k + 3]) << 24);
    };
    if (le32(0) != segments)
      return where + " has " + std::to_string(le32(0)) + " segments where " +
        std::to_string(segments) + " belong";
    std::uint32_t previous = 63;
    for (std::uint32_t k = 0; k < segments; ++k)
    {
      const std::uint32_t offset = le32(4 + 4 * k);
      if (offset <= previous || offset >= n || (k == 0 && offset != 64))
        return where + ": segment " + std::to_string(k) + " starts at " + std::to_string(offset) +
          ", outside the frame or out of order";
      previous = offset;
    }
  }
  return "";
}
