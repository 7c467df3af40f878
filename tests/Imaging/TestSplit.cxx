// Split: a seeded watershed separates touching structures inside one mask, on the intensity
// edge between them, wherever the seeds are put.
#include "lumenError.h"
#include "lumenSceneVolumes.h"
#include "lumenSplit.h"
#include "lumenVoxelValues.h"

#include <vtkImageData.h>

#include <gtest/gtest.h>

using lumen::scenes::Hash01;
using lumen::scenes::MakeVolume;
using lumen::test::Values;

namespace
{
lumen::SeedPoint Seed(int i, int j, int k, int label)
{
  lumen::SeedPoint s;
  s.Position = { { double(i), double(j), double(k) } };
  s.Label = label;
  return s;
}

// A "vessel" (a tube of radius 3 along z, 360 HU) touching a "bone" (a block, 700 HU) along
// the plane i = 12; both inside one mask (as a threshold would give); noise ±10.
const int NX = 24, NY = 16, NZ = 12;
bool InVessel(int i, int j, int)
{
  return (i - 9) * (i - 9) + (j - 8) * (j - 8) <= 9;
}
bool InBone(int i, int j, int)
{
  return i >= 12 && i <= 20 && j >= 3 && j <= 13;
}

vtkSmartPointer<vtkImageData> Image()
{
  return MakeVolume({ { NX, NY, NZ } }, { { 0.8, 0.8, 1.0 } }, VTK_SHORT,
    [](int i, int j, int k)
    {
      const double noise = 20 * Hash01(i, j, k) - 10;
      return (InBone(i, j, k) ? 700 : InVessel(i, j, k) ? 360 : 0) + noise;
    });
}

vtkSmartPointer<vtkImageData> Mask()
{
  return MakeVolume({ { NX, NY, NZ } }, { { 0.8, 0.8, 1.0 } }, VTK_UNSIGNED_CHAR,
    [](int i, int j, int k) { return InBone(i, j, k) || InVessel(i, j, k) ? 1 : 0; });
}
}

TEST(Split, SeparatesTouchingStructuresOnTheirEdge)
{
  auto image = Image();
  auto mask = Mask();
  for (const auto& seeds : { std::vector<lumen::SeedPoint>{ Seed(7, 8, 6, 1), Seed(18, 8, 6, 2) },
         // seeds right beside the contact, and several per structure
         std::vector<lumen::SeedPoint>{
           Seed(11, 8, 2, 1), Seed(12, 8, 9, 2), Seed(13, 4, 1, 2), Seed(8, 6, 10, 1) } })
  {
    lumen::SplitParameters p;
    p.Seeds = seeds;
    p.GradientScale = 0.8;
    auto split = lumen::SplitBySeeds(image, mask, p);
    ASSERT_EQ(split->GetScalarType(), VTK_UNSIGNED_CHAR);
    std::size_t wrong = 0, total = 0;
    for (int k = 0; k < NZ; ++k)
      for (int j = 0; j < NY; ++j)
        for (int i = 0; i < NX; ++i)
        {
          const double expected = InBone(i, j, k) ? 2 : InVessel(i, j, k) ? 1 : 0;
          total += expected != 0;
          wrong += split->GetScalarComponentAsDouble(i, j, k, 0) != expected;
        }
    EXPECT_EQ(wrong, 0u) << "of " << total << " voxels in the mask";
  }
}

TEST(Split, LargeLabelsGiveUInt16)
{
  lumen::SplitParameters p;
  p.Seeds = { Seed(7, 8, 6, 1000), Seed(18, 8, 6, 2) };
  auto split = lumen::SplitBySeeds(Image(), Mask(), p);
  EXPECT_EQ(split->GetScalarType(), VTK_UNSIGNED_SHORT);
  EXPECT_EQ(split->GetScalarComponentAsDouble(9, 8, 6, 0), 1000.0);
}

TEST(Split, BadSeedsAndGridsAreErrors)
{
  auto image = Image();
  auto mask = Mask();
  lumen::SplitParameters p;
  p.Seeds = { Seed(7, 8, 6, 1), Seed(8, 8, 6, 1) };
  EXPECT_THROW(lumen::SplitBySeeds(image, mask, p), lumen::Error); // one label
  p.Seeds = { Seed(7, 8, 6, 1), Seed(0, 0, 0, 2) };
  EXPECT_THROW(lumen::SplitBySeeds(image, mask, p), lumen::Error); // outside the mask
  p.Seeds = { Seed(7, 8, 6, 1), Seed(18, 8, 6, 2) };
  p.GradientScale = 0;
  EXPECT_THROW(lumen::SplitBySeeds(image, mask, p), lumen::Error);
  p.GradientScale = 1;
  auto other = lumen::scenes::ConstantVolume(
    { { NX, NY, NZ + 1 } }, { { 0.8, 0.8, 1.0 } }, { { 0, 0, 0 } }, VTK_UNSIGNED_CHAR, 1);
  EXPECT_THROW(lumen::SplitBySeeds(image, other, p), lumen::Error);
  auto moved = Mask();
  moved->SetOrigin(0, 0, 0.5);
  EXPECT_THROW(lumen::SplitBySeeds(image, moved, p), lumen::Error);
  auto turned = Mask();
  const double flipped[9] = { -1, 0, 0, 0, 1, 0, 0, 0, 1 };
  turned->SetDirectionMatrix(flipped);
  EXPECT_THROW(lumen::SplitBySeeds(image, turned, p), lumen::Error);
}
