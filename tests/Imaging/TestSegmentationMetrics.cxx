// Dice and surface distances on shapes whose answers are known.
#include "lumenSegmentationMetrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
lumen::VoxelGrid Grid(double spacing)
{
  lumen::VoxelGrid g;
  g.Dimensions = { { 30, 30, 30 } };
  g.Spacing = { { spacing, spacing, spacing } };
  return g;
}

std::vector<std::uint8_t> Box(int lo, int hi, int shift = 0)
{
  std::vector<std::uint8_t> m;
  for (int k = 0; k < 30; ++k)
    for (int j = 0; j < 30; ++j)
      for (int i = 0; i < 30; ++i)
        m.push_back(i >= lo + shift && i <= hi + shift && j >= lo && j <= hi && k >= lo && k <= hi);
  return m;
}
}

TEST(SegmentationMetrics, IdenticalMasks)
{
  const auto a = Box(5, 14);
  const auto r = lumen::CompareSegmentations(a, a, Grid(0.7));
  EXPECT_EQ(r.Dice, 1.0);
  EXPECT_EQ(r.MeanSurfaceDistance, 0.0);
  EXPECT_EQ(r.HausdorffDistance, 0.0);
  EXPECT_EQ(r.Voxels, 1000u);
}

TEST(SegmentationMetrics, ShiftedCube)
{
  // Two 10³ cubes one voxel apart along i: overlap 9 × 10 × 10.
  const auto r = lumen::CompareSegmentations(Box(5, 14), Box(5, 14, 1), Grid(2.0));
  EXPECT_DOUBLE_EQ(r.Dice, 2.0 * 900 / 2000);
  // Each surface voxel is at most one voxel (2 mm) from the other surface.
  EXPECT_DOUBLE_EQ(r.HausdorffDistance, 2.0);
  EXPECT_GT(r.MeanSurfaceDistance, 0.0);
  EXPECT_LT(r.MeanSurfaceDistance, 2.0);
}

TEST(SegmentationMetrics, NestedCubesAreTheirGapApart)
{
  // Cubes [5, 24]³ and [8, 21]³: every surface voxel of the inner one is 3 voxels from the
  // outer surface, along a face normal; the outer surface's voxels are 3 or more away.
  const auto r = lumen::CompareSegmentations(Box(8, 21), Box(5, 24), Grid(1.0));
  EXPECT_DOUBLE_EQ(r.Dice, 2.0 * 14 * 14 * 14 / (14.0 * 14 * 14 + 20.0 * 20 * 20));
  EXPECT_GE(r.MeanSurfaceDistance, 3.0);
  EXPECT_DOUBLE_EQ(r.HausdorffDistance, std::sqrt(27.0)); // outer corner to inner corner
}

TEST(SegmentationMetrics, EmptyMasks)
{
  const std::vector<std::uint8_t> empty(27000, 0);
  EXPECT_EQ(lumen::CompareSegmentations(empty, empty, Grid(1)).Dice, 1.0);
  const auto r = lumen::CompareSegmentations(empty, Box(5, 14), Grid(1));
  EXPECT_EQ(r.Dice, 0.0);
  EXPECT_TRUE(std::isinf(r.MeanSurfaceDistance));
}
