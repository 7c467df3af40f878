#ifndef lumenConnectedComponents_h
#define lumenConnectedComponents_h

#include "lumenImagingProgress.h"
#include "lumenNeighbourhood.h"
#include "lumenVoxelGrid.h"

#include <vtkSmartPointer.h>

#include <cstddef>
#include <cstdint>
#include <vector>

class vtkImageData;

namespace lumen
{
/** The connected components of a mask, largest first. */
struct Components
{
  /** Per voxel: 0 for background, else 1 + the component's rank by size (1 is the largest). */
  std::vector<std::uint32_t> Labels;
  /** Voxels per component, in rank order (Sizes[0] is component 1). */
  std::vector<std::size_t> Sizes;
};

/**
 * Labels the components of the non-zero voxels of `mask` by breadth-first flood fill, 6- or
 * 26-connected. Components of equal size are ranked by their first voxel in point order, so the
 * labelling is deterministic.
 */
Components LabelComponents(const std::vector<std::uint8_t>& mask, const VoxelGrid& grid,
  Connectivity connectivity, const ProgressStage& stage);

/**
 * The components of a label map's foreground (`label`, or every non-zero voxel when negative)
 * as a uint16 label map, 1 for the largest. Throws lumen::Error when there are more than 65535.
 */
vtkSmartPointer<vtkImageData> ConnectedComponents(vtkImageData* labels, Connectivity connectivity,
  int label = -1, const ImagingProgress& progress = {});

/** The `count` largest components (count >= 1) as a uint8 mask with `outputLabel`. */
vtkSmartPointer<vtkImageData> KeepLargestComponents(vtkImageData* labels, Connectivity connectivity,
  int count = 1, int label = -1, int outputLabel = 1, const ImagingProgress& progress = {});

/**
 * Removes islands: components with fewer than `minimumVoxels` voxels are dropped (set to 0);
 * the rest keeps `outputLabel`. For a size in mm³ pass
 * ceil(volume / VoxelGrid::VoxelVolume()), which MinimumVoxelsForVolume() computes.
 */
vtkSmartPointer<vtkImageData> RemoveIslands(vtkImageData* labels, Connectivity connectivity,
  std::size_t minimumVoxels, int label = -1, int outputLabel = 1,
  const ImagingProgress& progress = {});

/**
 * The smallest voxel count whose volume reaches `cubicMillimetres` on the grid of `image`,
 * computed in doubles and at most the grid's voxel count plus one (a size no component reaches:
 * every island goes), so that 1e19 and 1e300 mm³ both remove everything.
 */
std::size_t MinimumVoxelsForVolume(vtkImageData* image, double cubicMillimetres);
}

#endif
