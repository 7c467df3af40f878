#ifndef lumenNrrdHeader_h
#define lumenNrrdHeader_h

#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkImageData;

namespace lumen
{
/** The parts of a NRRD header that the reader applies after vtkNrrdReader. */
struct NrrdHeader
{
  std::string Space;                       // lower case
  std::vector<std::array<double, 3>> Axes; // "space directions" vectors ("none" skipped)
  std::vector<double> Origin;              // "space origin"
};

/**
 * Reads a .nrrd/.nhdr header as VTK 9.1's vtkNrrdReader does (the first 4 MiB, up to the first
 * blank line) and refuses, in one lumen::Error naming the file, what that reader loops on,
 * over-allocates on or reads as silently wrong data: a header whose last line has no newline
 * (an endless loop), no blank line before attached data, binary bytes in the header, missing
 * or malformed sizes (0, negative, over 32 bits, a count that is not the dimension), numbers
 * that do not parse, unknown types and encodings, vector axes (more than one component), a
 * product over the memory limit, file-name patterns that would loop or overflow, missing or
 * short data files, ASCII data VTK cannot read (attached, or 8-bit), and gzip data that does not
 * decompress to exactly the promised size (checked under a cap; at most 2 GiB, VTK's limit).
 */
NrrdHeader CheckNrrdHeader(const std::string& path);

/** CheckNrrdHeader, vtkNrrdReader, then "space directions" and "space origin" in LPS. */
vtkSmartPointer<vtkImageData> ReadNrrd(const std::string& path);
}

#endif
