#ifndef lumenVoxelGrid_h
#define lumenVoxelGrid_h

#include <vtkSmartPointer.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

class vtkImageData;

namespace lumen
{
/**
 * The index space of a volume as the segmentation operations see it: dimensions and spacing in
 * mm. Voxel (i, j, k) is element i + nx (j + ny k), VTK's point order. The direction matrix and
 * origin do not enter the operations; they are copied to every output.
 */
struct VoxelGrid
{
  std::array<int, 3> Dimensions{ { 0, 0, 0 } };
  std::array<double, 3> Spacing{ { 1, 1, 1 } };

  std::size_t Count() const
  {
    return static_cast<std::size_t>(this->Dimensions[0]) * this->Dimensions[1] *
      this->Dimensions[2];
  }
  std::size_t Index(int i, int j, int k) const
  {
    return static_cast<std::size_t>(i) +
      static_cast<std::size_t>(this->Dimensions[0]) *
      (static_cast<std::size_t>(j) + static_cast<std::size_t>(this->Dimensions[1]) * k);
  }
  bool Contains(int i, int j, int k) const
  {
    return i >= 0 && j >= 0 && k >= 0 && i < this->Dimensions[0] && j < this->Dimensions[1] &&
      k < this->Dimensions[2];
  }
  /** The volume of one voxel in mm³. */
  double VoxelVolume() const { return this->Spacing[0] * this->Spacing[1] * this->Spacing[2]; }
};

/**
 * The grid of a volume, checked: a non-empty image with single-component point scalars and
 * positive spacing. Throws lumen::Error naming `what` otherwise.
 */
VoxelGrid GridOf(vtkImageData* image, const std::string& what);

/** The scalars of any numeric type as float, in point order (after GridOf's checks). */
std::vector<float> ScalarsAsFloat(vtkImageData* image, const std::string& what);

/**
 * A binary mask from a label map of integer type: voxels equal to `label`, or every non-zero
 * voxel when `label` is negative. Throws lumen::Error for float scalars or a missing image.
 */
std::vector<std::uint8_t> MaskOf(vtkImageData* labels, int label, const std::string& what);

/** Throws lumen::Error ("<what> <label> is not in [1, <highest>]") for a label out of range. */
void RequireLabel(int label, int highest, const std::string& what);

/**
 * Throws lumen::Error unless `b` lies on the grid of `a`: the same dimensions, spacing (to 1e-6
 * relative), origin (to 1e-3 of the smallest spacing) and direction (to 1e-6 per element).
 */
void RequireSameGrid(vtkImageData* a, vtkImageData* b, const std::string& what);

/**
 * A new image with the dimensions, spacing, origin and direction of `reference` and zeroed
 * single-component scalars of `vtkType`.
 */
vtkSmartPointer<vtkImageData> MakeImageLike(vtkImageData* reference, int vtkType);

/** A uint8 image on the grid of `reference` holding `mask` (values copied as they are). */
vtkSmartPointer<vtkImageData> MaskImage(
  vtkImageData* reference, const std::vector<std::uint8_t>& mask);

/** A seed point: a voxel index, or a world position in mm that is rounded to the nearest voxel. */
struct SeedPoint
{
  std::array<double, 3> Position{ { 0, 0, 0 } };
  bool World = false; // Position is in mm (patient coordinates), through the direction matrix
  int Label = 1;      // for operations that take labelled seeds (SplitBySeeds)
};

/**
 * The voxel index of a seed: an index as given, or the nearest voxel of a world position through
 * the image's origin, spacing and direction. Throws lumen::Error when it falls outside the image.
 */
std::array<int, 3> SeedIndex(vtkImageData* image, const SeedPoint& seed);
}

#endif
