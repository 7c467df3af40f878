#ifndef lumenVolumeFileReader_h
#define lumenVolumeFileReader_h

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;

namespace lumen
{
/**
 * Reads a volume file through VTK's readers, chosen by extension: .vti (vtkXMLImageDataReader),
 * .mha/.mhd (vtkMetaImageReader), .nrrd/.nhdr (vtkNrrdReader), .nii/.nii.gz
 * (vtkNIFTIImageReader).
 *
 * The result is in LPS patient coordinates with spacing, origin and DirectionMatrix set:
 * - MetaImage: TransformMatrix (or Rotation/Orientation) and Offset from the header, which
 *   vtkMetaImageReader does not carry into the image;
 * - NRRD: "space directions" and "space origin", RAS spaces converted to LPS;
 * - NIfTI: the qform (else the sform), RAS converted to LPS; scl_slope/scl_inter are applied,
 *   giving float voxels unless both are integral and the type can hold the result.
 * Only single-component scalar volumes are accepted.
 * Throws lumen::Error naming the file on a missing file, an unknown extension, a reader error,
 * or an empty or multi-component volume.
 */
vtkSmartPointer<vtkImageData> ReadVolumeFile(const std::string& path);

/** True when the path has one of the extensions ReadVolumeFile accepts. */
bool IsVolumeFileName(const std::string& path);

/** The file-dialog filter for the supported formats, e.g. "*.vti *.mha ...". */
const char* VolumeFilePatterns();
}

#endif
