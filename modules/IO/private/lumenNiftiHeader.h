#ifndef lumenNiftiHeader_h
#define lumenNiftiHeader_h

#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>

class vtkImageData;

namespace lumen
{
/** The fields of a NIfTI-1 or NIfTI-2 header that the check and the reader use. */
struct NiftiHeader
{
  int Version = 0;   // 1 or 2
  bool Gzip = false; // the file is a gzip stream (told by its first bytes, as gzread does)
  std::int64_t Dim[8] = { 0, 1, 1, 1, 1, 1, 1, 1 };
  double PixDim[8] = { 0, 1, 1, 1, 1, 1, 1, 1 };
  int DataType = 0;
  int BytesPerVoxel = 0;
  double VoxOffset = 0;
  double Slope = 0;     // scl_slope as stored
  double Intercept = 0; // scl_inter as stored
};

/**
 * Reads the 348- or 540-byte header of a .nii or .nii.gz (either byte order) and refuses, in one
 * lumen::Error naming the file, what VTK 9.1's vtkNIFTIImageReader crashes on, loops on or
 * reads wrongly: a header that is neither NIfTI-1 nor NIfTI-2 single-file, dim[0] outside
 * 1..7 (0 was read as 1 x 1 x 1), a dimension below 1 (gzread loops forever on 0), vector
 * dimensions or multi-component datatypes, unknown datatypes (a segfault), a vox_offset that
 * is not an integer inside the file, a size over the memory limit, and data shorter than the
 * header promises; a .nii.gz is decompressed once under a cap (InflateCapped) and must hold
 * exactly vox_offset plus the voxel data.
 */
NiftiHeader CheckNiftiHeader(const std::string& path);

/**
 * CheckNiftiHeader, vtkNIFTIImageReader, then scl_slope/scl_inter (a slope of 0 or a
 * non-finite one means no scaling, as the standard and nifti1_io say; a non-finite intercept
 * is 0), the qform (else sform) as LPS direction and origin, and pixdim 0 kept as 0 (VTK makes
 * it 1) so that the geometry policy sees it.
 */
vtkSmartPointer<vtkImageData> ReadNifti(const std::string& path);
}

#endif
