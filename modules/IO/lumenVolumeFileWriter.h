#ifndef lumenVolumeFileWriter_h
#define lumenVolumeFileWriter_h

#include <string>

class vtkImageData;

namespace lumen
{
/**
 * Writes a scalar volume with its spacing, origin and DirectionMatrix, chosen by extension:
 * - .mha: MetaImage with the data inline (uncompressed, little endian), Offset = origin and
 *   TransformMatrix = the direction's columns one after another (the i axis first), as ITK and
 *   ReadVolumeFile() read it;
 * - .vti: VTK XML image data (vtkXMLImageDataWriter, zlib), whose Direction attribute carries
 *   the matrix.
 * Throws lumen::Error naming the file on another extension, an unsupported scalar type or a
 * failed write.
 */
void WriteVolumeFile(vtkImageData* image, const std::string& path);
}

#endif
