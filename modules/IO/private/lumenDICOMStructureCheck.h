#ifndef lumenDICOMStructureCheck_h
#define lumenDICOMStructureCheck_h

// Private to the IO module: a structural check of a DICOM file that runs before GDCM reads it.

#include <cstddef>
#include <cstdint>
#include <string>

namespace lumen
{
/** The image attributes a file's compressed frames must agree with (see below). */
struct DICOMExpectedImage
{
  int Columns = 0;
  int Rows = 0;
  int SamplesPerPixel = 1;
  int BitsAllocated = 16;
  int Frames = 1; // in this file
};

/** Where a file's uncompressed little-endian pixel data lies (-1: not such a file). */
struct DICOMNativePixels
{
  long long Offset = -1; // of the outermost (7FE0,0010) value
  long long Length = -1;
  // Where trailing zero padding begins (any sound file, any syntax but deflated; -1: none). GDCM
  // must not be given the padding: it reads it as elements, slowly, and fails on big endian.
  long long PaddingOffset = -1;
};

/**
 * Walks the encoding of a whole DICOM file without GDCM and returns "" when it is sound, else
 * one line naming the problem (without the file name).
 *
 * Debian's GDCM 3.0.21 is built with assertions and aborts the process on some corrupt elements
 * (gdcmExplicitDataElement.txx, gdcmFileMetaInformation.cxx), so every file goes through this
 * check before GDCM sees it.
 *
 * Algorithm: an optional 128-byte preamble with "DICM"; the file meta group (group 0002,
 * explicit VR little endian, also without a preamble); then the data set in the syntax that
 * (0002,0010) names: implicit VR little endian, explicit VR big endian, deflated explicit VR
 * little endian (inflated with zlib, at most 512 MiB, and walked) or, for every other syntax,
 * explicit VR little endian. With no meta group, or a meta group naming an explicit syntax whose
 * first element has no valid VR, the data set is read as explicit when its first element has a
 * known two-letter VR and as implicit otherwise, as GDCM does. Checked for every element, in
 * every nested data set: a complete header; tags in strictly ascending order; a known VR
 * (explicit syntaxes) and its 2- or 4-byte length form; a defined length inside the enclosing
 * item, sequence or file; an undefined length only for SQ, UN (whose value is then implicit VR
 * little endian) and encapsulated pixel data (OB/OW). Sequences of defined or undefined length
 * hold only items of defined or undefined length, ended by their delimiters (whose length is 0);
 * an implicit VR value of defined length that begins with an item tag is walked as a sequence;
 * encapsulated pixel data holds items of defined length ended by a sequence delimiter.
 * Sequences nest at most 32 deep. Each step advances at least 8 bytes, so the walk ends.
 * Trailing padding: once the outermost pixel data element has been walked whole, bytes that are
 * all zero from the end of an outermost element to the end of the data end the data set (real
 * exports append megabytes of zeros; GDCM and pydicom read such files). Zeros anywhere else, or
 * before the pixel data, are still an element (0000,0000) out of order or cut.
 *
 * With `image` (what the loader is about to decode), the SIZ marker of every JPEG 2000
 * codestream (syntaxes 1.2.840.10008.1.2.4.90 to .93) that begins a fragment must give its
 * columns, rows and samples, a precision within BitsAllocated and no subsampling: GDCM copies
 * OpenJPEG's output into a buffer sized by the attributes, and a codestream larger than they say
 * (found by the fuzz target: one flipped bit in Ysiz) corrupts the heap.
 *
 * JPEG and JPEG-LS codestreams are checked likewise up to their first scan (frame header size,
 * components and precision, a process libjpeg or CharLS decodes, marker segments inside the
 * fragment, JFIF version 1; GDCM asserts on libjpeg's header warnings), RLE frames for their
 * segment count and offsets, and packed 12-bit native data for its exact length.
 *
 * Values are checked only where GDCM asserts on them: the VR of the image attributes that
 * gdcm::Attribute reads (explicit syntaxes), and ImageOrientationPatient and
 * ImagePositionPatient, which must be 6 and 3 decimal numbers.
 *
 * `headerSound` (optional) tells whether everything before the outermost pixel data element is
 * sound, so that GDCM may read the header up to it even when the problem lies in the pixel data
 * (a truncated file, say): its series can then name the file when it is loaded.
 *
 * `native` (optional) receives where the outermost pixel data lies when the file is sound and
 * its syntax is implicit or explicit VR little endian (uncompressed), so that the loader can
 * read those bytes itself.
 *
 * Not checked: other values themselves (a wrong number inside a sound element is left to the
 * loader), the group length elements, and padding of odd lengths.
 */
std::string CheckDICOMStructure(const std::uint8_t* data, std::size_t size,
  const DICOMExpectedImage* image = nullptr, bool* headerSound = nullptr,
  DICOMNativePixels* native = nullptr);

/**
 * The same for a file, which is memory-mapped: only the pages holding element headers are read,
 * so pixel data and other long values cost nothing. Returns the problem, also when the file
 * cannot be opened.
 */
std::string CheckDICOMFileStructure(const std::string& path,
  const DICOMExpectedImage* image = nullptr, bool* headerSound = nullptr,
  DICOMNativePixels* native = nullptr);

/**
 * Whether everything before the outermost pixel data element of a file is sound (`headerSound`
 * of CheckDICOMFileStructure()), which is all a header read needs, and the problem found. Reads
 * the file's first 64 KiB and walks them; only when they do not settle it (a header longer than
 * that, or no pixel data in them) is the whole file checked with CheckDICOMFileStructure(). With
 * headerSound true the problem returned, if any, lies at or after the pixel data, and may be only
 * the cut at 64 KiB: the loader checks the whole file again before it decodes.
 */
std::string CheckDICOMHeaderStructure(const std::string& path, bool& headerSound);
}

#endif
