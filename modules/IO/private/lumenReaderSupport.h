#ifndef lumenReaderSupport_h
#define lumenReaderSupport_h

#include <array>
#include <string>

class vtkAlgorithm;
class vtkImageData;

namespace lumen
{
/**
 * Runs a VTK reader once its file has passed the header check, with VTK's messages
 * (VTKMessageCapture) and whatever the reader's libraries print on stderr (StderrCapture:
 * MetaIO writes to std::cerr) captured. Throws lumen::Error "<path>: <VTK's first error>
 * (<stderr text, one line>)" when VTK reported an error. With `printedIsError` (MetaImage:
 * MetaIO prints only when it could not read something, a slice file or a field) stderr text
 * alone is an error too: "<path>: <stderr text>". The lines vtkLogger prints for VTK's own
 * messages are left out: VTKMessageCapture has them.
 */
void UpdateReader(const std::string& path, vtkAlgorithm* reader, bool printedIsError = false);

/**
 * Sets a direction whose columns are the given axis vectors, each normalised when its length
 * is finite and positive. A zero or non-finite column is kept as it is, so that the geometry
 * policy sees what the header said instead of a silent identity.
 */
void SetDirectionColumns(vtkImageData* image, const std::array<std::array<double, 3>, 3>& axes);
}

#endif
