#ifndef lumenSyntheticVolumes_h
#define lumenSyntheticVolumes_h

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

class vtkImageData;

namespace lumen
{
namespace test
{
/**
 * A volume of `dims` voxels at `spacing` mm and `origin`, scalars of `type`, voxel (i, j, k)
 * set to value(i, j, k) (cast to the type).
 */
vtkSmartPointer<vtkImageData> MakeVolume(const std::array<int, 3>& dims,
  const std::array<double, 3>& spacing, int type, const std::function<double(int, int, int)>& value,
  const std::array<double, 3>& origin = { { 0, 0, 0 } });

/** The scalars of an image, any type, as doubles in point order. */
std::vector<double> Values(vtkImageData* image);

/** Non-zero voxels as 1, in point order. */
std::vector<std::uint8_t> Foreground(vtkImageData* image);

/** A repeatable pseudo-random number in [0, 1) for a voxel (a hash, no state). */
double Hash01(int i, int j, int k, int salt = 0);
}
}

#endif
