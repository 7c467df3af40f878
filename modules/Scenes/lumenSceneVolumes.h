#ifndef lumenSceneVolumes_h
#define lumenSceneVolumes_h

// Synthetic volumes of the scene library: a volume from a function of the voxel index, and the
// named analytic volumes that more than one test or benchmark renders.

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <array>
#include <functional>

class vtkImageData;

namespace lumen
{
namespace scenes
{
using Vec3 = std::array<double, 3>;

/**
 * A one-component volume of `dims` voxels at `spacing` mm and `origin`, scalars of the VTK type
 * `type`, voxel (i, j, k) set to value(i, j, k) cast to the type (x fastest).
 */
vtkSmartPointer<vtkImageData> MakeVolume(const std::array<int, 3>& dims, const Vec3& spacing,
  const Vec3& origin, int type, const std::function<double(int, int, int)>& value);

/** MakeVolume with the origin at 0. */
vtkSmartPointer<vtkImageData> MakeVolume(const std::array<int, 3>& dims, const Vec3& spacing,
  int type, const std::function<double(int, int, int)>& value);

/** An analytic box: every voxel `value`. */
vtkSmartPointer<vtkImageData> ConstantVolume(
  const std::array<int, 3>& dims, const Vec3& spacing, const Vec3& origin, int type, double value);

/** Distance from voxel (i, j, k) to c, in voxels. */
double VoxelDistance(double i, double j, double k, const Vec3& c);

/**
 * A thin spherical shell for the pre-integration tests: 64³ float voxels of 0.5 mm, the value 10 ×
 * the distance from the centre in mm (SteepShellPreset is opaque only near r = 10 mm).
 */
vtkSmartPointer<vtkImageData> SteepShellVolume();

/** A repeatable pseudo-random number in [0, 1) for a voxel (a hash, no state): scene noise. */
double Hash01(int i, int j, int k, int salt = 0);
}
}

#endif
