// 16-bit voxels for sampling (lumen::MakeCompact): taken only when every value is a whole number
// of a range up to 65535 wide, and sampled to the same values as the float voxels.
#include "lumenRayCastTestScene.h"
#include "lumenTestSupport.h"
#include "lumenVolumeGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace
{
constexpr int N = 9;

std::vector<float> Voxels(float lo, float step)
{
  std::vector<float> v(static_cast<size_t>(N) * N * N);
  for (size_t i = 0; i < v.size(); ++i)
  {
    v[i] = lo + step * static_cast<float>((i * 7919u) % 1000u);
  }
  return v;
}

// CT numbers in [-1024, 2972] as float voxels, and the same grid with their 16-bit copies.
struct CompactCT
{
  std::vector<float> Values = Voxels(-1024.f, 4.f);
  std::vector<std::uint16_t> Compact;
  lumen::VolumeGrid Floats = lumen::test::CubeGrid(this->Values, N);
  lumen::VolumeGrid Both = this->Floats;
  bool Made = false;

  CompactCT()
  {
    const double range[2] = { -1024.0, 2972.0 };
    this->Made = lumen::MakeCompact(
      this->Values.data(), this->Values.size(), range, this->Compact, this->Both.CompactOffset);
    this->Both.Compact = this->Compact.data();
  }
};

// A pseudo-random position in and around the grid (one voxel beyond each face).
void RandomPosition(std::uint32_t& state, float p[3])
{
  for (int a = 0; a < 3; ++a)
  {
    state = state * 1664525u + 1013904223u;
    p[a] = -1.f + (N + 1.f) * static_cast<float>(state >> 8) / 16777216.f;
  }
}
}

TEST(CompactVoxels, OnlyWholeNumbersOfA16BitRange)
{
  std::vector<std::uint16_t> out;
  float offset = 0;
  const auto ct = Voxels(-1024.f, 4.f); // [-1024, 2972]: CT numbers
  const double ctRange[2] = { -1024.0, 2972.0 };
  EXPECT_TRUE(lumen::MakeCompact(ct.data(), ct.size(), ctRange, out, offset));
  EXPECT_EQ(out.size(), ct.size());
  EXPECT_EQ(offset, -1024.f);

  const auto halves = Voxels(0.f, 0.5f);
  const double halvesRange[2] = { 0.0, 499.5 };
  EXPECT_FALSE(lumen::MakeCompact(halves.data(), halves.size(), halvesRange, out, offset));
  EXPECT_TRUE(out.empty());

  const auto wide = Voxels(0.f, 70.f); // 0 .. 69930: wider than 16 bits
  const double wideRange[2] = { 0.0, 69930.0 };
  EXPECT_FALSE(lumen::MakeCompact(wide.data(), wide.size(), wideRange, out, offset));

  const auto far = Voxels(3.0e7f, 4.f); // whole, narrow, but beyond what floats hold exactly
  const double farRange[2] = { 3.0e7, 3.0e7 + 3996.0 };
  EXPECT_FALSE(lumen::MakeCompact(far.data(), far.size(), farRange, out, offset));
}

TEST(CompactVoxels, SampleAsTheFloatVoxels)
{
  CompactCT ct;
  ASSERT_TRUE(ct.Made);
  lumen::VolumeGrid& floats = ct.Floats;
  lumen::VolumeGrid& both = ct.Both;
  // Voxel centres: exactly the voxels.
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i)
      {
        ASSERT_EQ(both.At(i, j, k), floats.At(i, j, k));
        const float p[3] = { static_cast<float>(i), static_cast<float>(j), static_cast<float>(k) };
        ASSERT_EQ(both.Sample(p, lumen::Interpolation::Linear),
          floats.Sample(p, lumen::Interpolation::Linear));
      }
  // Between them: the same up to float rounding (values up to 3000: an ulp is 2.4e-4), for
  // every interpolation, and positions outside clamped alike.
  double worst = 0;
  std::uint32_t state = 7u;
  for (int n = 0; n < 20000; ++n)
  {
    float p[3];
    RandomPosition(state, p);
    for (auto mode :
      { lumen::Interpolation::Nearest, lumen::Interpolation::Linear, lumen::Interpolation::Cubic })
    {
      worst = std::max(
        worst, std::abs(static_cast<double>(both.Sample(p, mode)) - floats.Sample(p, mode)));
    }
  }
  lumen::test::ReportMeasured("16-bit against float voxels, max |sample difference|", worst);
  EXPECT_LE(worst, 2e-3);
}

// 16-bit lattice differences (lumen::ComputeCompactLattice): the gradients of the float lattice,
// read from half the memory.
TEST(CompactVoxels, LatticeGradientsAsTheFloatLattice)
{
  CompactCT ct;
  ASSERT_TRUE(ct.Made);
  lumen::VolumeGrid& floats = ct.Floats;
  lumen::VolumeGrid& both = ct.Both;
  for (const bool central : { true, false })
  {
    std::vector<float> lattice;
    lumen::ComputeLattice(floats, central, lattice);
    floats.Lattice = lattice.data();
    std::vector<std::int16_t> small;
    ASSERT_TRUE(lumen::ComputeCompactLattice(both, central, small, both.CompactLatticeScale));
    ASSERT_EQ(small.size(), lattice.size());
    EXPECT_EQ(both.CompactLatticeScale, central ? 0.5f : 1.f);
    both.CompactLattice = small.data();
    ASSERT_TRUE(both.HasLattice());
    double worst = 0;
    std::uint32_t state = 11u;
    for (int n = 0; n < 20000; ++n)
    {
      float p[3];
      RandomPosition(state, p);
      for (auto mode : { lumen::Interpolation::Nearest, lumen::Interpolation::Linear })
      {
        float expected[3], actual[3];
        floats.LatticeSample(p, mode, expected);
        both.LatticeGradient(p, mode, actual);
        for (int a = 0; a < 3; ++a)
        {
          worst = std::max(worst, std::abs(static_cast<double>(actual[a]) - expected[a]));
        }
      }
    }
    lumen::test::ReportMeasured(std::string("16-bit against float lattice, ") +
        (central ? "central" : "forward") + ", max |gradient difference|",
      worst);
    // Halving (central) is exact and commutes with the interpolation's rounding.
    EXPECT_EQ(worst, 0.0);
  }
}

TEST(CompactVoxels, LatticeOnlyWhenTheDifferencesFit16Bits)
{
  std::vector<std::int16_t> out(5, 1);
  float scale = 0;
  // No compact voxels: nothing to difference as integers.
  const auto ct = Voxels(-1024.f, 4.f);
  lumen::VolumeGrid floats = lumen::test::CubeGrid(ct, N);
  EXPECT_FALSE(lumen::ComputeCompactLattice(floats, true, out, scale));
  EXPECT_TRUE(out.empty());
  // 0 and 65535 side by side along x: the forward difference 65535 does not fit, nor does the
  // central one (f[i+1] − f[i−1], not halved) across them.
  std::vector<float> steps(static_cast<size_t>(N) * N * N, 0.f);
  for (size_t i = 0; i < steps.size(); ++i)
  {
    steps[i] = (i % N) >= N / 2 ? 65535.f : 0.f;
  }
  const double range[2] = { 0.0, 65535.0 };
  std::vector<std::uint16_t> compact;
  lumen::VolumeGrid grid = lumen::test::CubeGrid(steps, N);
  ASSERT_TRUE(lumen::MakeCompact(steps.data(), steps.size(), range, compact, grid.CompactOffset));
  grid.Compact = compact.data();
  EXPECT_FALSE(lumen::ComputeCompactLattice(grid, false, out, scale));
  EXPECT_TRUE(out.empty());
  EXPECT_FALSE(lumen::ComputeCompactLattice(grid, true, out, scale));
  EXPECT_TRUE(out.empty());
  // Steps of 32767 fit both: forward 32767 at the step, central 32767 across it.
  for (float& v : steps)
  {
    v = v > 0.f ? 32767.f : 0.f;
  }
  ASSERT_TRUE(lumen::MakeCompact(steps.data(), steps.size(), range, compact, grid.CompactOffset));
  grid.Compact = compact.data();
  EXPECT_TRUE(lumen::ComputeCompactLattice(grid, false, out, scale));
  EXPECT_EQ(scale, 1.f);
  EXPECT_TRUE(lumen::ComputeCompactLattice(grid, true, out, scale));
  EXPECT_EQ(scale, 0.5f);
  EXPECT_EQ(out.size(), 4 * steps.size());
}
