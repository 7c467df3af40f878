// Region growing: exact regions on constructed volumes, 6- against 26-connectivity, index and
// world seeds, and ITK-style confidence intervals.
#include "lumenError.h"
#include "lumenRegionGrowing.h"
#include "lumenSceneVolumes.h"
#include "lumenVoxelValues.h"

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>

#include <gtest/gtest.h>

#include <cmath>

using lumen::scenes::Hash01;
using lumen::scenes::MakeVolume;
using lumen::test::Foreground;

namespace
{
bool InBox(int i, int j, int k, int lo, int hi)
{
  return i >= lo && i <= hi && j >= lo && j <= hi && k >= lo && k <= hi;
}

// A 20³ volume: a cube [2, 8]³ of value 100; a second cube [12, 17]³ of 100, apart from it;
// a diagonal chain (9,9,9), (10,10,10), (11,11,11) of 100 that touches both cubes only at
// corners.
double Scene(int i, int j, int k)
{
  if (InBox(i, j, k, 2, 8) || InBox(i, j, k, 12, 17))
    return 100;
  if (i == j && j == k && i >= 9 && i <= 11)
    return 100;
  return 0;
}

lumen::SeedPoint Index(int i, int j, int k)
{
  lumen::SeedPoint s;
  s.Position = { { double(i), double(j), double(k) } };
  return s;
}

std::vector<std::uint8_t> Expected(const std::function<bool(int, int, int)>& inside)
{
  std::vector<std::uint8_t> m;
  for (int k = 0; k < 20; ++k)
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 20; ++i)
        m.push_back(inside(i, j, k));
  return m;
}

// The scene's cubes at [50, 150] from one seed.
lumen::RegionGrowingParameters SceneRange(const lumen::SeedPoint& seed)
{
  lumen::RegionGrowingParameters p;
  p.Seeds = { seed };
  p.Lower = 50;
  p.Upper = 150;
  return p;
}
}

TEST(RegionGrowing, SixConnectedStopsAtCorners)
{
  auto image = MakeVolume({ { 20, 20, 20 } }, { { 1, 1, 1 } }, VTK_SHORT, Scene);
  const auto r = lumen::GrowRegion(image, SceneRange(Index(5, 5, 5)));
  EXPECT_EQ(
    Foreground(r.Labels), Expected([](int i, int j, int k) { return InBox(i, j, k, 2, 8); }));
  EXPECT_EQ(r.Voxels, 343u);
}

TEST(RegionGrowing, TwentySixConnectedCrossesCorners)
{
  auto image = MakeVolume({ { 20, 20, 20 } }, { { 1, 1, 1 } }, VTK_SHORT, Scene);
  auto p = SceneRange(Index(5, 5, 5));
  p.Neighbours = lumen::Connectivity::Full26;
  const auto r = lumen::GrowRegion(image, p);
  EXPECT_EQ(Foreground(r.Labels), Expected([](int i, int j, int k) { return Scene(i, j, k) > 0; }));
}

TEST(RegionGrowing, RangeExcludesOutsideValues)
{
  // A gradient along i: value = i; growing [3, 6] from i = 4 gives exactly the slab 3..6.
  auto image =
    MakeVolume({ { 20, 20, 20 } }, { { 1, 1, 1 } }, VTK_FLOAT, [](int i, int, int) { return i; });
  lumen::RegionGrowingParameters p;
  p.Seeds = { Index(4, 0, 19) };
  p.Lower = 3;
  p.Upper = 6;
  p.Label = 9;
  const auto r = lumen::GrowRegion(image, p);
  EXPECT_EQ(Foreground(r.Labels), Expected([](int i, int, int) { return i >= 3 && i <= 6; }));
  EXPECT_EQ(r.Labels->GetScalarComponentAsDouble(4, 0, 19, 0), 9.0);
}

TEST(RegionGrowing, WorldSeedsMapThroughOriginSpacingAndDirection)
{
  auto image =
    MakeVolume({ { 20, 20, 20 } }, { { 0.5, 0.8, 2.0 } }, { { 10, -20, 30 } }, VTK_SHORT, Scene);
  const double direction[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 }; // i along +y, j along -x
  image->SetDirectionMatrix(direction);
  // Voxel (14, 15, 13) is in the second cube: world = origin + D (i s_i, j s_j, k s_k).
  lumen::SeedPoint world;
  world.World = true;
  world.Position = { { 10 - 15 * 0.8, -20 + 14 * 0.5, 30 + 13 * 2.0 } };
  const auto r = lumen::GrowRegion(image, SceneRange(world));
  EXPECT_EQ(
    Foreground(r.Labels), Expected([](int i, int j, int k) { return InBox(i, j, k, 12, 17); }));
  EXPECT_EQ(lumen::SeedIndex(image, world), (std::array<int, 3>{ { 14, 15, 13 } }));
}

TEST(RegionGrowing, ConfidenceIntervalGrowsTheNoisyRegionOnly)
{
  // A noisy cube (100 ± 5) touching a brighter block (160 ± 5) on a dark background (0 ± 5).
  auto value = [](int i, int j, int k)
  {
    const double noise = 10.0 * Hash01(i, j, k) - 5.0;
    if (InBox(i, j, k, 3, 11))
      return 100.0 + noise;
    if (i >= 12 && i <= 17 && j >= 3 && j <= 11 && k >= 3 && k <= 11)
      return 160.0 + noise;
    return noise;
  };
  auto image = MakeVolume({ { 20, 20, 20 } }, { { 1, 1, 1 } }, VTK_FLOAT, value);
  lumen::RegionGrowingParameters p;
  p.Criterion = lumen::GrowingCriterion::Confidence;
  p.Seeds = { Index(7, 7, 7) };
  p.Multiplier = 2.5;
  p.Iterations = 4;
  const auto r = lumen::GrowRegion(image, p);
  EXPECT_EQ(
    Foreground(r.Labels), Expected([](int i, int j, int k) { return InBox(i, j, k, 3, 11); }));
  // Uniform noise of width 10 has σ = 10 / sqrt(12): the interval is about 100 ± 7.2.
  EXPECT_NEAR(r.Lower, 100 - 2.5 * 10 / std::sqrt(12.0), 1.0);
  EXPECT_NEAR(r.Upper, 100 + 2.5 * 10 / std::sqrt(12.0), 1.0);
}

TEST(RegionGrowing, BadParametersAreErrors)
{
  auto image = MakeVolume({ { 20, 20, 20 } }, { { 1, 1, 1 } }, VTK_SHORT, Scene);
  lumen::RegionGrowingParameters p;
  p.Lower = 50;
  p.Upper = 150;
  EXPECT_THROW(lumen::GrowRegion(image, p), lumen::Error); // no seed
  p.Seeds = { Index(25, 5, 5) };
  EXPECT_THROW(lumen::GrowRegion(image, p), lumen::Error); // outside
  p.Seeds = { Index(0, 0, 0) };
  EXPECT_THROW(lumen::GrowRegion(image, p), lumen::Error); // seed value 0 outside the range
  p.Seeds = { Index(5, 5, 5) };
  p.Lower = 200;
  EXPECT_THROW(lumen::GrowRegion(image, p), lumen::Error); // empty range
  p.Criterion = lumen::GrowingCriterion::Confidence;
  p.Multiplier = -1;
  EXPECT_THROW(lumen::GrowRegion(image, p), lumen::Error);
  p.Multiplier = 2;
  p.Iterations = 1000;
  EXPECT_THROW(lumen::GrowRegion(image, p), lumen::Error);
}
