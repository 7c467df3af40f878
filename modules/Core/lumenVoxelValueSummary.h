#ifndef lumenVoxelValueSummary_h
#define lumenVoxelValueSummary_h

#include <cstddef>
#include <string>
#include <vector>

class vtkImageData;

namespace lumen
{
/** What a volume's voxel values hold: their finite range and how many are not finite. */
struct VoxelValueSummary
{
  std::size_t Count = 0;            // values (voxels × components)
  std::size_t NaN = 0;              // NaN values
  std::size_t PositiveInfinity = 0; // +inf values
  std::size_t NegativeInfinity = 0; // -inf values
  bool HasFinite = false;           // any finite value; Minimum/Maximum are theirs
  double Minimum = 0.0;
  double Maximum = 0.0;

  std::size_t NonFinite() const
  {
    return this->NaN + this->PositiveInfinity + this->NegativeInfinity;
  }
};

/**
 * The summary of the image's point scalars. Floating-point values (every component) are counted
 * one by one; integer voxels are all finite, their range the array's first component's. An image
 * without scalars gives an empty summary.
 */
VoxelValueSummary SummarizeVoxelValues(vtkImageData* image);

/**
 * The warnings a summary calls for, each starting "SOURCE: ": "every voxel is NaN", "no finite
 * voxel (...)" or "N of M voxels are not finite (...)"; none when every value is finite.
 */
std::vector<std::string> VoxelValueWarnings(
  const VoxelValueSummary& summary, const std::string& source);
}

#endif
