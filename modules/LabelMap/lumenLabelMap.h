#ifndef lumenLabelMap_h
#define lumenLabelMap_h

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkImageData;

namespace lumen
{
/** How a label map is fitted to the image it labels. */
struct LabelMapOptions
{
  /**
   * Resample a label map on another grid onto the image grid by nearest label (voxels of the
   * image outside the label map get 0). Off: a different grid is an error.
   */
  bool Resample = false;
};

/**
 * What differs between the grids of two images, or "" when they match: dimensions exactly;
 * spacing within 1e-4 of it (relative); origin within 1e-3 of the smallest spacing; direction
 * elements within 1e-5. The text names each difference with both values.
 */
std::string CompareGrids(vtkImageData* labels, vtkImageData* image);

/**
 * A label volume ready for the image: one-component integer voxels in 0..65535, as uint8 or
 * uint16 (other integer types are converted: to uint8 when every label fits, else uint16), on
 * the image's grid (checked by CompareGrids, or resampled when options.Resample). Throws
 * lumen::Error naming `source` and the problem: floating-point or multi-component voxels,
 * labels outside 0..65535, a grid that differs.
 */
vtkSmartPointer<vtkImageData> PrepareLabelMap(vtkImageData* labels, vtkImageData* image,
  const LabelMapOptions& options, const std::string& source);

/**
 * Nearest-label resampling of `labels` onto the grid of `image` (spacing, origin, direction and
 * extent honoured; outside the label map: 0). The result has the labels' scalar type. Throws
 * lumen::Error when the label map's index-to-physical matrix is singular or either grid's
 * geometry is not finite (no label position can be computed).
 */
vtkSmartPointer<vtkImageData> ResampleLabelsNearest(vtkImageData* labels, vtkImageData* image);

/**
 * Reads a label map (NRRD, MHA/MHD, NIfTI or VTI, through lumen::LoadVolumeFile, so under the
 * geometry policy of docs/geometry-policy.md) and prepares it for `image` (PrepareLabelMap). The
 * policy's repairs are reported in `warnings` when given. Throws lumen::Error naming the file.
 */
vtkSmartPointer<vtkImageData> ReadLabelMap(const std::string& path, vtkImageData* image,
  const LabelMapOptions& options = {}, std::vector<std::string>* warnings = nullptr);

/**
 * Writes a uint8 or uint16 label map with its geometry: .mha and .vti through
 * lumen::WriteVolumeFile, .nii and .nii.gz with vtkNIFTIImageWriter (qform and sform in RAS,
 * as ReadVolumeFile reads them back). Throws lumen::Error naming the file.
 */
void WriteLabelMap(vtkImageData* labels, const std::string& path);
}

#endif
