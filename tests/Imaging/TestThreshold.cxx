// Threshold and window: exact against masks computed here from the voxel values.
#include "lumenError.h"
#include "lumenSceneVolumes.h"
#include "lumenThreshold.h"
#include "lumenVoxelValues.h"

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using lumen::scenes::Hash01;
using lumen::scenes::MakeVolume;
using lumen::test::Values;

namespace
{
void ExpectThreshold(int type, double scale, double offset, double lower, double upper)
{
  auto image = MakeVolume({ { 17, 13, 9 } }, { { 0.7, 0.9, 2.5 } }, type,
    [&](int i, int j, int k) { return std::floor(offset + scale * Hash01(i, j, k)); });
  const auto values = Values(image);
  auto labels = lumen::Threshold(image, lower, upper, 7);
  ASSERT_EQ(labels->GetScalarType(), VTK_UNSIGNED_CHAR);
  const auto out = Values(labels);
  std::size_t inside = 0;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    const double expected = (values[i] >= lower && values[i] <= upper) ? 7.0 : 0.0;
    ASSERT_EQ(out[i], expected) << "voxel " << i << " value " << values[i];
    inside += expected != 0.0;
  }
  EXPECT_GT(inside, 0u);
  EXPECT_LT(inside, values.size());
  for (int a = 0; a < 3; ++a)
    EXPECT_EQ(labels->GetSpacing()[a], image->GetSpacing()[a]);
}
}

TEST(Threshold, ExactOnInt16)
{
  ExpectThreshold(VTK_SHORT, 2000.0, -1000.0, -200.0, 300.0);
}

TEST(Threshold, ExactOnUInt8AndFloat)
{
  ExpectThreshold(VTK_UNSIGNED_CHAR, 256.0, 0.0, 100.0, 100.0); // a single value, inclusive
  ExpectThreshold(VTK_FLOAT, 10.0, -5.0, -1.0, 2.0);
}

TEST(Threshold, BoundsAreInclusiveAndInfiniteSidesOpen)
{
  auto image = MakeVolume({ { 5, 1, 1 } }, { { 1, 1, 1 } }, VTK_SHORT,
    [](int i, int, int) { return 10.0 * i; }); // 0 10 20 30 40
  EXPECT_EQ(Values(lumen::Threshold(image, 10, 30)), (std::vector<double>{ 0, 1, 1, 1, 0 }));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Values(lumen::Threshold(image, 20, inf)), (std::vector<double>{ 0, 0, 1, 1, 1 }));
}

TEST(Threshold, OutputKeepsOriginAndDirection)
{
  auto image = MakeVolume({ { 4, 4, 4 } }, { { 1, 2, 3 } }, { { -5, 7, 11 } }, VTK_SHORT,
    [](int i, int, int) { return i; });
  const double direction[9] = { 0, 1, 0, -1, 0, 0, 0, 0, 1 };
  image->SetDirectionMatrix(direction);
  auto labels = lumen::Threshold(image, 1, 2);
  for (int a = 0; a < 3; ++a)
    EXPECT_EQ(labels->GetOrigin()[a], image->GetOrigin()[a]);
  for (int e = 0; e < 9; ++e)
    EXPECT_EQ(labels->GetDirectionMatrix()->GetData()[e], direction[e]);
}

TEST(Threshold, WindowIsCentreAndWidthClippedToTheRange)
{
  auto image = MakeVolume(
    { { 11, 1, 1 } }, { { 1, 1, 1 } }, VTK_FLOAT, [](int i, int, int) { return i; }); // 0 .. 10
  // [5 - 2, 5 + 2]
  EXPECT_EQ(Values(lumen::WindowThreshold(image, 5, 4, 0, 10)),
    (std::vector<double>{ 0, 0, 0, 1, 1, 1, 1, 1, 0, 0, 0 }));
  // [9 - 3, 9 + 3] clipped to [0, 8]
  EXPECT_EQ(Values(lumen::WindowThreshold(image, 9, 6, 0, 8)),
    (std::vector<double>{ 0, 0, 0, 0, 0, 0, 1, 1, 1, 0, 0 }));
  EXPECT_THROW(lumen::WindowThreshold(image, 50, 2, 0, 10), lumen::Error);
  EXPECT_THROW(lumen::WindowThreshold(image, 5, -1, 0, 10), lumen::Error);
}

TEST(Threshold, BadParametersAreErrors)
{
  auto image =
    lumen::scenes::ConstantVolume({ { 3, 3, 3 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } }, VTK_SHORT, 0);
  EXPECT_THROW(lumen::Threshold(image, 5, 1), lumen::Error);
  EXPECT_THROW(lumen::Threshold(image, std::nan(""), 1), lumen::Error);
  EXPECT_THROW(lumen::Threshold(image, 0, 1, 0), lumen::Error);
  EXPECT_THROW(lumen::Threshold(image, 0, 1, 256), lumen::Error);
  EXPECT_THROW(lumen::Threshold(nullptr, 0, 1), lumen::Error);
  auto empty = vtkSmartPointer<vtkImageData>::New();
  EXPECT_THROW(lumen::Threshold(empty, 0, 1), lumen::Error);
  // Colour images and a zero spacing are not volumes to segment.
  auto rgb = vtkSmartPointer<vtkImageData>::New();
  rgb->SetDimensions(4, 4, 4);
  rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  EXPECT_THROW(lumen::Threshold(rgb, 0, 1), lumen::Error);
  auto flat =
    lumen::scenes::ConstantVolume({ { 3, 3, 3 } }, { { 1, 0, 1 } }, { { 0, 0, 0 } }, VTK_SHORT, 0);
  EXPECT_THROW(lumen::Threshold(flat, 0, 1), lumen::Error);
}
