#ifndef lumenVoxelValues_h
#define lumenVoxelValues_h

// Reading a volume back in the segmentation tests (the volumes themselves come from
// lumen::Scenes, lumenSceneVolumes.h).

#include <cstdint>
#include <vector>

class vtkImageData;

namespace lumen
{
namespace test
{
/** The scalars of an image, any type, as doubles in point order. */
std::vector<double> Values(vtkImageData* image);

/** Non-zero voxels as 1, in point order. */
std::vector<std::uint8_t> Foreground(vtkImageData* image);
}
}

#endif
