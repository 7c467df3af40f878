#ifndef lumenVTIHeader_h
#define lumenVTIHeader_h

#include <string>

namespace lumen
{
/**
 * Scans a .vti (VTK XML ImageData) file once, streaming, before vtkXMLImageDataReader sees
 * it, and refuses in one lumen::Error naming the file what that reader reads as silently wrong
 * data or over-allocates on:
 * - the XML: a file type other than ImageData, a tag over 64 KiB, numbers that do not parse
 *   in WholeExtent, Extent, Origin, Spacing or Direction;
 * - the grid: an inverted or malformed extent, a product over the memory limit, pieces outside
 *   WholeExtent or not covering it (VTK zero-fills the rest), an active scalars array with
 *   more than one component or an unknown type;
 * - the data of every array: ASCII values that are too few or not numbers; base64 (inline or
 *   appended) with characters outside the alphabet (VTK decodes them as garbage); sizes in the
 *   binary headers that differ from what the extent and type need; appended raw data past the
 *   end of the file; zlib blocks (appended raw) that do not inflate to exactly their size,
 *   checked under a cap (InflateCapped).
 */
void CheckVTIFile(const std::string& path);
}

#endif
