// The proxy geometry of texture slicing (lumenSliceGeometry.h), checked against the box it cuts:
// every vertex on its plane and inside the box, polygons of 3 to 6 vertices, the planes' count
// and order, bricks that tile the volume, and the 2D stack facing the view.
#include "lumenSliceGeometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace
{
// Row-major 4x4: spacing, a rotation about z by `degrees`, an origin.
void IndexToWorld(const double spacing[3], double degrees, const double origin[3], double m[16])
{
  const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
  const double r[3][3] = { { c, -s, 0 }, { s, c, 0 }, { 0, 0, 1 } };
  std::fill(m, m + 16, 0.0);
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      m[4 * i + j] = r[i][j] * spacing[j];
    }
    m[4 * i + 3] = origin[i];
  }
  m[15] = 1;
}

double Dot(const double* a, const float* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The area of a draw's triangles.
double Area(const lumen::SliceStack& s, const lumen::SliceDraw& d);

// The area of every draw's triangles.
double TotalArea(const lumen::SliceStack& s)
{
  double area = 0;
  for (const auto& d : s.Draws)
  {
    area += Area(s, d);
  }
  return area;
}

double Area(const lumen::SliceStack& s, const lumen::SliceDraw& d)
{
  double area = 0;
  for (int t = 0; t < d.Count; t += 3)
  {
    const float* a = &s.Vertices[6 * (d.First + t)];
    const float* b = a + 6;
    const float* c = b + 6;
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double x[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    area += 0.5 * std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  }
  return area;
}
}

TEST(SliceGeometry, BricksTileTheVolumeAndShareOnePlane)
{
  const int dims[3] = { 100, 37, 64 };
  const auto bricks = lumen::PartitionBricks(dims, 40, 20000);
  ASSERT_GT(bricks.size(), 1u);
  for (const auto& b : bricks)
  {
    EXPECT_LE(static_cast<long long>(b.Size(0)) * b.Size(1) * b.Size(2), 20000);
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_LE(b.Size(a), 40);
      EXPECT_GE(b.Lo[a], 0);
      EXPECT_LE(b.Hi[a], dims[a] - 1);
    }
  }
  // Along each axis, the distinct [Lo, Hi] ranges chain: 0 .. dims − 1, each Lo the last Hi.
  for (int a = 0; a < 3; ++a)
  {
    std::vector<std::pair<int, int>> ranges;
    for (const auto& b : bricks)
    {
      ranges.emplace_back(b.Lo[a], b.Hi[a]);
    }
    std::sort(ranges.begin(), ranges.end());
    ranges.erase(std::unique(ranges.begin(), ranges.end()), ranges.end());
    EXPECT_EQ(ranges.front().first, 0);
    EXPECT_EQ(ranges.back().second, dims[a] - 1);
    for (size_t i = 1; i < ranges.size(); ++i)
    {
      EXPECT_EQ(ranges[i].first, ranges[i - 1].second) << "axis " << a;
    }
  }
  EXPECT_EQ(lumen::PartitionBricks(dims, 1000, 1LL << 40).size(), 1u);
  EXPECT_TRUE(lumen::PartitionBricks(dims, 1, 1000).empty()); // 2 voxels per axis do not fit
}

TEST(SliceGeometry, ViewAlignedPolygonsLieOnTheirPlanesInsideTheBox)
{
  const int dims[3] = { 30, 20, 10 };
  const double spacing[3] = { 0.7, 0.9, 2.0 }, origin[3] = { -5, 3, 11 };
  double m[16];
  IndexToWorld(spacing, 25.0, origin, m);
  const double view[3] = { 0.3, -0.5, -0.8 };
  const double length = std::sqrt(0.09 + 0.25 + 0.64);
  const double dir[3] = { view[0] / length, view[1] / length, view[2] / length };
  const std::vector<lumen::SliceBrick> whole = lumen::PartitionBricks(dims, 1000, 1LL << 40);
  const auto stack = lumen::CutViewAlignedSlices(m, dims, whole, view, 0.5, 0);
  ASSERT_GT(stack.Polygons, 10);
  EXPECT_DOUBLE_EQ(stack.Spacing, 0.5);
  double previous = std::numeric_limits<double>::infinity();
  for (const auto& d : stack.Draws)
  {
    EXPECT_GE(d.Count, 3);     // a triangle
    EXPECT_LE(d.Count, 4 * 3); // a hexagon is four triangles
    const float* first = &stack.Vertices[6 * d.First];
    const double depth = Dot(dir, first);
    EXPECT_LT(depth, previous + 1e-9) << "back to front";
    previous = depth;
    for (int v = 0; v < d.Count; ++v)
    {
      const float* p = &stack.Vertices[6 * (d.First + v)];
      EXPECT_NEAR(Dot(dir, p), depth, 1e-4) << "on the plane";
      for (int a = 0; a < 3; ++a)
      {
        // Texture coordinates of voxel centres: [0.5/n, (n − 0.5)/n].
        EXPECT_GE(p[3 + a], 0.5 / dims[a] - 1e-5);
        EXPECT_LE(p[3 + a], (dims[a] - 0.5) / dims[a] + 1e-5);
      }
    }
  }
  // Consecutive planes are 0.5 mm apart.
  const float* a = &stack.Vertices[6 * stack.Draws[0].First];
  const float* b = &stack.Vertices[6 * stack.Draws[1].First];
  EXPECT_NEAR(Dot(dir, a) - Dot(dir, b), 0.5, 1e-4);
}

TEST(SliceGeometry, BrickedPlanesCoverTheSameArea)
{
  const int dims[3] = { 33, 21, 17 };
  const double spacing[3] = { 1, 1, 1 }, origin[3] = { 0, 0, 0 };
  double m[16];
  IndexToWorld(spacing, 10.0, origin, m);
  const double view[3] = { 0.2, 0.3, -1.0 };
  const auto one = lumen::CutViewAlignedSlices(
    m, dims, lumen::PartitionBricks(dims, 1000, 1LL << 40), view, 0, 24);
  const auto bricks = lumen::PartitionBricks(dims, 12, 1LL << 40);
  ASSERT_GT(bricks.size(), 4u);
  const auto many = lumen::CutViewAlignedSlices(m, dims, bricks, view, 0, 24);
  EXPECT_EQ(one.Slices, 24);
  EXPECT_EQ(many.Slices, 24);
  EXPECT_EQ(one.Polygons, many.Polygons);
  for (const auto& d : many.Draws)
  {
    EXPECT_GE(d.Texture, 0);
    EXPECT_LT(d.Texture, static_cast<int>(bricks.size()));
  }
  EXPECT_NEAR(TotalArea(many), TotalArea(one), 1e-4 * TotalArea(one));
}

TEST(SliceGeometry, TheStackFacingTheViewIsChosen)
{
  const int dims[3] = { 8, 9, 10 };
  const double spacing[3] = { 1, 1, 3 }, origin[3] = { 0, 0, 0 };
  double m[16];
  IndexToWorld(spacing, 0.0, origin, m);
  const double alongZ[3] = { 0.1, 0.2, -1 };
  const auto z = lumen::ObjectAlignedSlices(m, dims, alongZ);
  EXPECT_EQ(z.Axis, 2);
  EXPECT_EQ(static_cast<int>(z.Draws.size()), dims[2]);
  EXPECT_DOUBLE_EQ(z.Spacing, 3.0);
  // Looking down −z, the far plane is k = 0: drawn first.
  EXPECT_EQ(z.Draws.front().Texture, 0);
  EXPECT_EQ(z.Draws.back().Texture, dims[2] - 1);
  const double alongX[3] = { 1, 0.3, 0.2 };
  const auto x = lumen::ObjectAlignedSlices(m, dims, alongX);
  EXPECT_EQ(x.Axis, 0);
  EXPECT_EQ(x.Draws.front().Texture, dims[0] - 1); // looking along +x, i = 7 is farthest
  // A rotation by 60 degrees about z turns the i planes' normal 60 degrees away from x.
  IndexToWorld(spacing, 60.0, origin, m);
  const double oblique[3] = { 1, -0.3, 0.2 };
  const auto turned = lumen::ObjectAlignedSlices(m, dims, oblique);
  EXPECT_EQ(turned.Axis, 1);
}

TEST(SliceGeometry, TiledPlanesCoverThePlane)
{
  const int dims[3] = { 30, 20, 9 };
  const double spacing[3] = { 1, 1, 2 }, origin[3] = { 0, 0, 0 };
  double m[16];
  IndexToWorld(spacing, 0.0, origin, m);
  const double view[3] = { 0.1, 0.1, -1 };
  const auto tiles = lumen::PartitionPlaneTiles(dims, 2, 12, 1LL << 40);
  ASSERT_EQ(tiles.size(), 6u); // 3 x 2 tiles of at most 12 voxels a side
  for (const auto& t : tiles)
  {
    EXPECT_EQ(t.Lo[2], 0);
    EXPECT_EQ(t.Hi[2], dims[2] - 1);
  }
  const auto one = lumen::ObjectAlignedSlices(m, dims, view);
  const auto many = lumen::ObjectAlignedSlices(m, dims, view, tiles);
  ASSERT_EQ(many.Draws.size(), one.Draws.size() * tiles.size());
  for (const auto& d : many.Draws)
  {
    // Back: the next plane away from the eye in the same tile (-1 for the farthest plane).
    if (d.Back >= 0)
    {
      EXPECT_EQ(d.Back / dims[2], d.Texture / dims[2]);
      EXPECT_EQ(d.Back % dims[2], d.Texture % dims[2] - 1); // looking down -z: k - 1 is behind
    }
    else
    {
      EXPECT_EQ(d.Texture % dims[2], 0);
    }
  }
  EXPECT_NEAR(TotalArea(many), TotalArea(one), 1e-4 * TotalArea(one));
}
