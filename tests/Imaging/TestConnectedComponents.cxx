// Connected components, keep largest and island removal on constructed cases whose components
// are known: three cubes of 27, 8 and 1 voxels and a pair touching only at a corner.
#include "lumenConnectedComponents.h"
#include "lumenError.h"
#include "lumenSceneVolumes.h"
#include "lumenVoxelValues.h"

#include <vtkImageData.h>

#include <gtest/gtest.h>

#include <map>

using lumen::scenes::MakeVolume;
using lumen::test::Foreground;
using lumen::test::Values;

namespace
{
bool Cube(int i, int j, int k, int i0, int j0, int k0, int size)
{
  return i >= i0 && i < i0 + size && j >= j0 && j < j0 + size && k >= k0 && k < k0 + size;
}

// 27-voxel cube at (1,1,1), 8-voxel cube at (8,1,1), a voxel at (1,8,1), and two voxels
// (6,8,6) and (7,9,7) that touch only at a corner.
bool Scene(int i, int j, int k)
{
  return Cube(i, j, k, 1, 1, 1, 3) || Cube(i, j, k, 8, 1, 1, 2) || (i == 1 && j == 8 && k == 1) ||
    (i == 6 && j == 8 && k == 6) || (i == 7 && j == 9 && k == 7);
}

vtkSmartPointer<vtkImageData> SceneImage(double spacing = 1.0)
{
  return MakeVolume({ { 12, 12, 10 } }, { { spacing, spacing, spacing } }, VTK_UNSIGNED_CHAR,
    [](int i, int j, int k) { return Scene(i, j, k) ? 4 : 0; });
}

std::map<double, int> Histogram(vtkImageData* image)
{
  std::map<double, int> h;
  for (double v : Values(image))
    ++h[v];
  return h;
}
}

TEST(ConnectedComponents, SixConnectedRanksBySize)
{
  auto labels = lumen::ConnectedComponents(SceneImage(), lumen::Connectivity::Faces6);
  ASSERT_EQ(labels->GetScalarType(), VTK_UNSIGNED_SHORT);
  const auto h = Histogram(labels);
  // 27, 8, then three single voxels (ranked by their first voxel in point order).
  EXPECT_EQ(h,
    (std::map<double, int>{
      { 0, 12 * 12 * 10 - 38 }, { 1, 27 }, { 2, 8 }, { 3, 1 }, { 4, 1 }, { 5, 1 } }));
  EXPECT_EQ(labels->GetScalarComponentAsDouble(2, 2, 2, 0), 1.0);
  EXPECT_EQ(labels->GetScalarComponentAsDouble(9, 2, 2, 0), 2.0);
  EXPECT_EQ(labels->GetScalarComponentAsDouble(1, 8, 1, 0), 3.0);
  EXPECT_EQ(labels->GetScalarComponentAsDouble(6, 8, 6, 0), 4.0);
  EXPECT_EQ(labels->GetScalarComponentAsDouble(7, 9, 7, 0), 5.0);
}

TEST(ConnectedComponents, TwentySixConnectedJoinsTheCornerPair)
{
  auto labels = lumen::ConnectedComponents(SceneImage(), lumen::Connectivity::Full26);
  const auto h = Histogram(labels);
  EXPECT_EQ(h,
    (std::map<double, int>{ { 0, 12 * 12 * 10 - 38 }, { 1, 27 }, { 2, 8 }, { 3, 2 }, { 4, 1 } }));
  EXPECT_EQ(labels->GetScalarComponentAsDouble(6, 8, 6, 0), 3.0);
  EXPECT_EQ(labels->GetScalarComponentAsDouble(7, 9, 7, 0), 3.0);
}

TEST(ConnectedComponents, KeepLargest)
{
  auto one = lumen::KeepLargestComponents(SceneImage(), lumen::Connectivity::Faces6);
  EXPECT_EQ(Foreground(one),
    Foreground(MakeVolume({ { 12, 12, 10 } }, { { 1, 1, 1 } }, VTK_UNSIGNED_CHAR,
      [](int i, int j, int k) { return Cube(i, j, k, 1, 1, 1, 3); })));
  auto two = lumen::KeepLargestComponents(SceneImage(), lumen::Connectivity::Faces6, 2, -1, 9);
  EXPECT_EQ(Histogram(two), (std::map<double, int>{ { 0, 12 * 12 * 10 - 35 }, { 9, 35 } }));
  EXPECT_THROW(
    lumen::KeepLargestComponents(SceneImage(), lumen::Connectivity::Faces6, 0), lumen::Error);
}

TEST(ConnectedComponents, RemoveIslandsByVoxelsAndByVolume)
{
  auto kept = lumen::RemoveIslands(SceneImage(), lumen::Connectivity::Faces6, 2);
  EXPECT_EQ(Histogram(kept), (std::map<double, int>{ { 0, 12 * 12 * 10 - 35 }, { 1, 35 } }));
  // With 26-connectivity the corner pair (2 voxels) survives a minimum of 2.
  auto kept26 = lumen::RemoveIslands(SceneImage(), lumen::Connectivity::Full26, 2);
  EXPECT_EQ(Histogram(kept26), (std::map<double, int>{ { 0, 12 * 12 * 10 - 37 }, { 1, 37 } }));
  // At 2 mm spacing a voxel is 8 mm³: 64 mm³ is 8 voxels, 65 mm³ needs 9.
  auto coarse = SceneImage(2.0);
  EXPECT_EQ(lumen::MinimumVoxelsForVolume(coarse, 64.0), 8u);
  EXPECT_EQ(lumen::MinimumVoxelsForVolume(coarse, 65.0), 9u);
  auto big = lumen::RemoveIslands(
    coarse, lumen::Connectivity::Faces6, lumen::MinimumVoxelsForVolume(coarse, 65.0));
  EXPECT_EQ(Histogram(big), (std::map<double, int>{ { 0, 12 * 12 * 10 - 27 }, { 1, 27 } }));
  EXPECT_THROW(lumen::MinimumVoxelsForVolume(coarse, -1.0), lumen::Error);
}

TEST(ConnectedComponents, HugeMinimumVolumesRemoveEverything)
{
  // 1e19 and 1e300 mm³ exceed every component: both remove all (1e300 used to remove nothing,
  // an out-of-range double-to-integer conversion). The count is clamped to the voxels plus one.
  auto image = SceneImage(2.0);
  const std::size_t voxels = 12 * 12 * 10;
  for (double volume : { 1e19, 1e300, 1e308 })
  {
    EXPECT_EQ(lumen::MinimumVoxelsForVolume(image, volume), voxels + 1) << volume;
    auto none = lumen::RemoveIslands(
      image, lumen::Connectivity::Faces6, lumen::MinimumVoxelsForVolume(image, volume));
    EXPECT_EQ(Histogram(none), (std::map<double, int>{ { 0, 12 * 12 * 10 } })) << volume;
  }
  // The largest island (27 voxels of 8 mm³, 216 mm³) stays at 216 mm³ and goes just above it.
  EXPECT_EQ(lumen::MinimumVoxelsForVolume(image, 216.0), 27u);
  EXPECT_EQ(lumen::MinimumVoxelsForVolume(image, 216.5), 28u);
  EXPECT_EQ(lumen::MinimumVoxelsForVolume(image, 0.0), 0u);
}

TEST(ConnectedComponents, SelectsOneLabelOfAMap)
{
  auto map = MakeVolume({ { 10, 1, 1 } }, { { 1, 1, 1 } }, VTK_UNSIGNED_CHAR,
    [](int i, int, int) {
      return i < 3 ? 2 : i < 5 ? 5 : i < 6 ? 0 : 2;
    }); // 2 2 2 5 5 0 2 2 2 2
  auto labels = lumen::ConnectedComponents(map, lumen::Connectivity::Faces6, 2);
  EXPECT_EQ(Values(labels), (std::vector<double>{ 2, 2, 2, 0, 0, 0, 1, 1, 1, 1 }));
}
