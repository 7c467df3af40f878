#ifndef lumenDICOMCodestreamCheck_h
#define lumenDICOMCodestreamCheck_h

// Private to the IO module: the checks of compressed pixel data against the image attributes that
// CheckDICOMStructure() (lumenDICOMStructureCheck.h) runs once a file's elements are sound. Each
// returns "" when every frame agrees, else one line naming the first problem.

#include "lumenDICOMStructureCheck.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace lumen
{
/**
 * The items of encapsulated pixel data as offset and length in the file's bytes, the basic
 * offset table first (which the checks skip).
 */
using DICOMFragments = std::vector<std::pair<std::size_t, std::size_t>>;

/**
 * The SIZ marker of every JPEG 2000 codestream that begins a fragment (also inside a JP2
 * wrapper) against the image attributes: GDCM copies OpenJPEG's output into a buffer sized by
 * the attributes, so a codestream larger than they say overruns the heap.
 */
std::string CheckJPEG2000(
  const std::uint8_t* data, const DICOMFragments& fragments, const DICOMExpectedImage& image);

/**
 * The frame header (SOFn, or SOF55 for JPEG-LS) of every JPEG codestream that begins a
 * fragment against the image attributes: CharLS and libjpeg write as many rows as the
 * codestream says into a buffer sized by the attributes (gdcmBitmap.cxx asserts, or the heap is
 * overrun).
 */
std::string CheckJPEG(
  const std::uint8_t* data, const DICOMFragments& fragments, const DICOMExpectedImage& image);

/**
 * The header of every RLE frame (each fragment after the offset table): as many segments as
 * bytes per pixel (GDCM reads the count as given and walks off its buffers), offsets from 64
 * upwards inside the fragment.
 */
std::string CheckRLE(
  const std::uint8_t* data, const DICOMFragments& fragments, const DICOMExpectedImage& image);
}

#endif
