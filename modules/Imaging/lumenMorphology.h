#ifndef lumenMorphology_h
#define lumenMorphology_h

#include "lumenImagingProgress.h"
#include "lumenVoxelGrid.h"

#include <vtkSmartPointer.h>

#include <cstdint>
#include <vector>

class vtkImageData;

namespace lumen
{
enum class MorphologyOperation
{
  Dilate,
  Erode,
  Open, // erode, then dilate
  Close // dilate, then erode
};

/** The structuring element, centred on the voxel, of a radius in mm. */
enum class StructuringElement
{
  /** Every offset of length <= radius mm (physical, so anisotropic spacing is honoured). */
  Ball,
  /** floor(radius / spacing) voxels either side along each axis. */
  Box
};

/**
 * Binary morphology on a mask (non-zero is foreground) in place. The ball is exact, through the
 * Euclidean distance transform (a voxel joins under dilation when a foreground voxel centre
 * lies within the radius; it stays under erosion when no background voxel centre does); the
 * box is separable running counts. The outside of the image is neither foreground nor
 * background: dilation brings nothing in from it and erosion does not eat from it.
 * Throws lumen::Error for a negative or non-finite radius.
 */
void Morphology(std::vector<std::uint8_t>& mask, const VoxelGrid& grid,
  MorphologyOperation operation, StructuringElement element, double radius,
  const ProgressStage& stage);

/**
 * Morphology on a label map: foreground is `label` (or every non-zero voxel when negative);
 * the result is a uint8 mask with `outputLabel` (1..255) on the grid of `labels`.
 */
vtkSmartPointer<vtkImageData> Morphology(vtkImageData* labels, MorphologyOperation operation,
  StructuringElement element, double radius, int label = -1, int outputLabel = 1,
  const ImagingProgress& progress = {});

/**
 * Fills holes: background voxels that no 6-connected path of background voxels joins to the
 * image border become foreground (so the foreground is taken as 26-connected). In place.
 */
void FillHoles(std::vector<std::uint8_t>& mask, const VoxelGrid& grid, const ProgressStage& stage);

/** FillHoles on a label map (foreground as for Morphology), a uint8 mask with `outputLabel`. */
vtkSmartPointer<vtkImageData> FillHoles(
  vtkImageData* labels, int label = -1, int outputLabel = 1, const ImagingProgress& progress = {});
}

#endif
