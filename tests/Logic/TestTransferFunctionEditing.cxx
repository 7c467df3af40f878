// The transfer-function editor's model: point edits keep a valid function (order, clamping,
// replacement, removal limits), picking, interpolation, and the scalar histogram against counts
// the test works out from how it built its volume.
#include "lumenError.h"
#include "lumenPreset.h"
#include "lumenScalarHistogram.h"
#include "lumenTransferFunctionEditing.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
using lumen::TransferFunctionCurve;
namespace Editing = lumen::TransferFunctionEditing;

lumen::Preset ThreePoints()
{
  lumen::Preset p;
  p.Color = { { 0, 0, 0, 0 }, { 100, 1, 0, 0 }, { 200, 1, 1, 1 } };
  p.Opacity = { { 0, 0 }, { 100, 0.5 }, { 200, 1 } };
  return p;
}

void ExpectValid(const lumen::Preset& p)
{
  // What ParsePreset demands, checked by reading the written preset back.
  EXPECT_NO_THROW(lumen::ParsePreset(lumen::WritePreset(p), "edited"));
}
}

TEST(TransferFunctionEditing, AddKeepsTheOrder)
{
  lumen::Preset p = ThreePoints();
  EXPECT_EQ(Editing::AddOpacityPoint(p, TransferFunctionCurve::Opacity, 150, 0.2), 2u);
  EXPECT_EQ(Editing::AddOpacityPoint(p, TransferFunctionCurve::Opacity, -50, 0.1), 0u);
  EXPECT_EQ(Editing::AddOpacityPoint(p, TransferFunctionCurve::Opacity, 500, 0.9), 5u);
  ASSERT_EQ(p.Opacity.size(), 6u);
  const double values[] = { -50, 0, 100, 150, 200, 500 };
  const double alphas[] = { 0.1, 0, 0.5, 0.2, 1, 0.9 };
  for (std::size_t i = 0; i < 6; ++i)
  {
    EXPECT_EQ(p.Opacity[i].Value, values[i]);
    EXPECT_EQ(p.Opacity[i].Alpha, alphas[i]);
  }
  EXPECT_EQ(Editing::AddColorPoint(p, 50, { { 0, 0, 1 } }), 1u);
  ASSERT_EQ(p.Color.size(), 4u);
  EXPECT_EQ(p.Color[1].B, 1.0);
  ExpectValid(p);
}

TEST(TransferFunctionEditing, AddAtAnExistingValueReplaces)
{
  lumen::Preset p = ThreePoints();
  EXPECT_EQ(Editing::AddOpacityPoint(p, TransferFunctionCurve::Opacity, 100, 0.7), 1u);
  ASSERT_EQ(p.Opacity.size(), 3u);
  EXPECT_EQ(p.Opacity[1].Alpha, 0.7);
  EXPECT_EQ(Editing::AddColorPoint(p, 200, { { 0, 1, 0 } }), 2u);
  ASSERT_EQ(p.Color.size(), 3u);
  EXPECT_EQ(p.Color[2].R, 0.0);
  EXPECT_EQ(p.Color[2].G, 1.0);
}

TEST(TransferFunctionEditing, AddClamps)
{
  lumen::Preset p = ThreePoints();
  const std::size_t i = Editing::AddOpacityPoint(p, TransferFunctionCurve::Opacity, 50, 1.5);
  EXPECT_EQ(p.Opacity[i].Alpha, 1.0);
  const std::size_t j = Editing::AddOpacityPoint(p, TransferFunctionCurve::Opacity, 60, -0.5);
  EXPECT_EQ(p.Opacity[j].Alpha, 0.0);
  const std::size_t c = Editing::AddColorPoint(p, 10, { { -1, 0.5, 3 } });
  EXPECT_EQ(p.Color[c].R, 0.0);
  EXPECT_EQ(p.Color[c].G, 0.5);
  EXPECT_EQ(p.Color[c].B, 1.0);
  // Gradient magnitudes are not negative.
  const std::size_t g =
    Editing::AddOpacityPoint(p, TransferFunctionCurve::GradientOpacity, -10, 0.5);
  EXPECT_EQ(p.GradientOpacity[g].Value, 0.0);
  ExpectValid(p);
}

TEST(TransferFunctionEditing, AddedColourIsTheInterpolatedOne)
{
  lumen::Preset p = ThreePoints();
  const std::size_t i = Editing::AddColorPoint(p, 150);
  // Halfway between (1, 0, 0) at 100 and (1, 1, 1) at 200.
  EXPECT_DOUBLE_EQ(p.Color[i].R, 1.0);
  EXPECT_DOUBLE_EQ(p.Color[i].G, 0.5);
  EXPECT_DOUBLE_EQ(p.Color[i].B, 0.5);
  // Beyond the ends: the end colour.
  const std::size_t j = Editing::AddColorPoint(p, 300);
  EXPECT_EQ(p.Color[j].R, 1.0);
  EXPECT_EQ(p.Color[j].G, 1.0);
}

TEST(TransferFunctionEditing, MoveIsClampedBetweenNeighbours)
{
  lumen::Preset p = ThreePoints();
  Editing::MoveOpacityPoint(p, TransferFunctionCurve::Opacity, 1, 150, 0.25);
  EXPECT_EQ(p.Opacity[1].Value, 150.0);
  EXPECT_EQ(p.Opacity[1].Alpha, 0.25);
  Editing::MoveOpacityPoint(p, TransferFunctionCurve::Opacity, 1, 1000, 2.0);
  EXPECT_LT(p.Opacity[1].Value, 200.0);
  EXPECT_GT(p.Opacity[1].Value, 199.9);
  EXPECT_EQ(p.Opacity[1].Alpha, 1.0);
  Editing::MoveOpacityPoint(p, TransferFunctionCurve::Opacity, 1, -1000, -1.0);
  EXPECT_GT(p.Opacity[1].Value, 0.0);
  EXPECT_LT(p.Opacity[1].Value, 0.1);
  EXPECT_EQ(p.Opacity[1].Alpha, 0.0);
  // The end points move freely outwards.
  Editing::MoveOpacityPoint(p, TransferFunctionCurve::Opacity, 0, -300, 0);
  EXPECT_EQ(p.Opacity[0].Value, -300.0);
  Editing::MoveOpacityPoint(p, TransferFunctionCurve::Opacity, 2, 900, 1);
  EXPECT_EQ(p.Opacity[2].Value, 900.0);
  ExpectValid(p);

  Editing::MoveColorPoint(p, 1, 500);
  EXPECT_LT(p.Color[1].Value, 200.0);
  EXPECT_GT(p.Color[1].Value, 199.9);
  Editing::MoveColorPoint(p, 0, 300);
  EXPECT_LT(p.Color[0].Value, p.Color[1].Value);
  ExpectValid(p);
}

TEST(TransferFunctionEditing, SetPointColorClamps)
{
  lumen::Preset p = ThreePoints();
  Editing::SetPointColor(p, 0, { { 0.25, 2, -3 } });
  EXPECT_EQ(p.Color[0].R, 0.25);
  EXPECT_EQ(p.Color[0].G, 1.0);
  EXPECT_EQ(p.Color[0].B, 0.0);
  EXPECT_EQ(p.Color[0].Value, 0.0);
}

TEST(TransferFunctionEditing, RemoveStopsAtTheMinimum)
{
  lumen::Preset p = ThreePoints();
  EXPECT_TRUE(Editing::RemovePoint(p, TransferFunctionCurve::Opacity, 1));
  ASSERT_EQ(p.Opacity.size(), 2u);
  EXPECT_EQ(p.Opacity[1].Value, 200.0);
  EXPECT_TRUE(Editing::RemovePoint(p, TransferFunctionCurve::Opacity, 0));
  ASSERT_EQ(p.Opacity.size(), Editing::MinimumPoints);
  EXPECT_FALSE(Editing::RemovePoint(p, TransferFunctionCurve::Opacity, 0));
  EXPECT_EQ(p.Opacity.size(), Editing::MinimumPoints);
  EXPECT_TRUE(Editing::RemovePoint(p, TransferFunctionCurve::Color, 2));
  EXPECT_TRUE(Editing::RemovePoint(p, TransferFunctionCurve::Color, 0));
  EXPECT_FALSE(Editing::RemovePoint(p, TransferFunctionCurve::Color, 0));
  ASSERT_EQ(p.Color.size(), 1u);
  EXPECT_EQ(p.Color[0].Value, 100.0);
  ExpectValid(p);

  // Gradient opacity may go empty: no modulation.
  p.GradientOpacity = { { 0, 1 } };
  EXPECT_TRUE(Editing::RemovePoint(p, TransferFunctionCurve::GradientOpacity, 0));
  EXPECT_TRUE(p.GradientOpacity.empty());
  EXPECT_THROW(Editing::RemovePoint(p, TransferFunctionCurve::GradientOpacity, 0), lumen::Error);
}

TEST(TransferFunctionEditing, BadInputIsAnErrorAndChangesNothing)
{
  lumen::Preset p = ThreePoints();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Editing::AddOpacityPoint(p, TransferFunctionCurve::Opacity, nan, 0.5), lumen::Error);
  EXPECT_THROW(Editing::AddOpacityPoint(p, TransferFunctionCurve::Opacity, 5, nan), lumen::Error);
  EXPECT_THROW(Editing::AddOpacityPoint(p, TransferFunctionCurve::Color, 5, 0.5), lumen::Error);
  EXPECT_THROW(Editing::AddColorPoint(p, 5, { { nan, 0, 0 } }), lumen::Error);
  EXPECT_THROW(
    Editing::MoveOpacityPoint(p, TransferFunctionCurve::Opacity, 3, 5, 0.5), lumen::Error);
  EXPECT_THROW(Editing::MoveColorPoint(p, 1, HUGE_VAL), lumen::Error);
  EXPECT_THROW(Editing::RemovePoint(p, TransferFunctionCurve::Color, 7), lumen::Error);
  EXPECT_THROW(
    Editing::PickOpacityPoint(p, TransferFunctionCurve::Opacity, 0, 0, 0, 1), lumen::Error);
  EXPECT_EQ(lumen::WritePreset(p), lumen::WritePreset(ThreePoints()));
}

TEST(TransferFunctionEditing, PickFindsTheNearestWithinTolerance)
{
  const lumen::Preset p = ThreePoints();
  const auto curve = TransferFunctionCurve::Opacity;
  EXPECT_EQ(Editing::PickOpacityPoint(p, curve, 104, 0.52, 10, 0.1), std::optional<std::size_t>(1));
  EXPECT_EQ(Editing::PickOpacityPoint(p, curve, 195, 0.97, 10, 0.1), std::optional<std::size_t>(2));
  // Near in value but not in alpha, and the other way round.
  EXPECT_FALSE(Editing::PickOpacityPoint(p, curve, 100, 0.8, 10, 0.1));
  EXPECT_FALSE(Editing::PickOpacityPoint(p, curve, 130, 0.5, 10, 0.1));
  // Inside the ellipse: (6/10)^2 + (0.07/0.1)^2 = 0.85.
  EXPECT_EQ(Editing::PickOpacityPoint(p, curve, 106, 0.57, 10, 0.1), std::optional<std::size_t>(1));
  // Outside it: (8/10)^2 + (0.07/0.1)^2 = 1.13.
  EXPECT_FALSE(Editing::PickOpacityPoint(p, curve, 108, 0.57, 10, 0.1));

  EXPECT_EQ(Editing::PickColorPoint(p, 96, 5), std::optional<std::size_t>(1));
  EXPECT_EQ(Editing::PickColorPoint(p, 160, 50), std::optional<std::size_t>(2));
  EXPECT_FALSE(Editing::PickColorPoint(p, 50, 20));
}

TEST(TransferFunctionEditing, OpacityAtInterpolatesAndClamps)
{
  const lumen::Preset p = ThreePoints();
  EXPECT_DOUBLE_EQ(Editing::OpacityAt(p.Opacity, 50), 0.25);
  EXPECT_DOUBLE_EQ(Editing::OpacityAt(p.Opacity, 175), 0.875);
  EXPECT_EQ(Editing::OpacityAt(p.Opacity, -10), 0.0);
  EXPECT_EQ(Editing::OpacityAt(p.Opacity, 1e6), 1.0);
  EXPECT_EQ(Editing::OpacityAt({}, 3), 1.0);
}

namespace
{
// A float volume of 10 x 6 x 5 voxels: value 10 * (i % 5) + 0.5 * (j % 2), so every value lies
// in [0, 40.5] and, with 9 bins over that range (width 4.5), i % 5 = m puts a voxel in bin
// floor((10 m + 0.5 (j % 2)) / 4.5): bins 0, 2, 4, 6 and 8 (the maximum), never on a boundary.
// Voxel (0, 0, 0) is NaN and (1, 0, 0) infinite (neither counted).
vtkSmartPointer<vtkImageData> SyntheticVolume()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(10, 6, 5);
  image->AllocateScalars(VTK_FLOAT, 1);
  auto* v = static_cast<float*>(image->GetScalarPointer());
  for (int k = 0; k < 5; ++k)
  {
    for (int j = 0; j < 6; ++j)
    {
      for (int i = 0; i < 10; ++i)
      {
        v[i + 10 * (j + 6 * k)] = static_cast<float>(10 * (i % 5) + 0.5 * (j % 2));
      }
    }
  }
  v[0] = std::numeric_limits<float>::quiet_NaN();
  v[1] = std::numeric_limits<float>::infinity();
  return image;
}
}

TEST(ScalarHistogram, CountsOfASyntheticVolume)
{
  const lumen::ScalarHistogram h = lumen::ComputeScalarHistogram(SyntheticVolume(), 9);
  EXPECT_EQ(h.Low, 0.0);
  EXPECT_EQ(h.High, 40.5);
  ASSERT_EQ(h.Counts.size(), 9u);
  // Each residue m = i % 5 covers 2 columns x 6 rows x 5 slices = 60 voxels. Voxel (0, 0, 0)
  // (m = 0) is NaN and (1, 0, 0) (m = 1) infinite.
  const std::size_t expected[9] = { 59, 0, 59, 0, 60, 0, 60, 0, 60 };
  for (int b = 0; b < 9; ++b)
  {
    EXPECT_EQ(h.Counts[b], expected[b]) << "bin " << b;
  }
  EXPECT_EQ(h.Total, 298u);
}

TEST(ScalarHistogram, OnlyTheLabelsVoxelsOverTheWholeRange)
{
  const vtkSmartPointer<vtkImageData> image = SyntheticVolume();
  vtkNew<vtkImageData> labels;
  labels->SetDimensions(10, 6, 5);
  labels->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
  auto* l = static_cast<std::uint16_t*>(labels->GetScalarPointer());
  // Label 300 on slice k = 2, rows j = 1 (odd: +0.5): 10 voxels, two of each residue.
  for (int n = 0; n < 10 * 6 * 5; ++n)
  {
    const int j = (n / 10) % 6, k = n / 60;
    l[n] = (k == 2 && j == 1) ? 300 : 1;
  }
  const lumen::ScalarHistogram h = lumen::ComputeScalarHistogram(image, 9, labels, 300);
  EXPECT_EQ(h.Low, 0.0);
  EXPECT_EQ(h.High, 40.5);
  const std::size_t expected[9] = { 2, 0, 2, 0, 2, 0, 2, 0, 2 };
  for (int b = 0; b < 9; ++b)
  {
    EXPECT_EQ(h.Counts[b], expected[b]) << "bin " << b;
  }
  EXPECT_EQ(h.Total, 10u);
  EXPECT_EQ(lumen::ComputeScalarHistogram(image, 9, labels, 7).Total, 0u);
}

TEST(ScalarHistogram, IntegerScalarsAndAConstantImage)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 1);
  image->AllocateScalars(VTK_SHORT, 1);
  auto* v = static_cast<short*>(image->GetScalarPointer());
  for (int n = 0; n < 16; ++n)
  {
    v[n] = static_cast<short>(-1000 + 100 * n); // -1000 ... 500 in steps of 100
  }
  // 7 bins of 1500 / 7 over [-1000, 500], boundaries at -785.7, -571.4, -357.1, -142.9, 71.4
  // and 285.7 (none on a value): -1000..-800 | -700, -600 | ... | 100, 200 | 300..500.
  const lumen::ScalarHistogram h = lumen::ComputeScalarHistogram(image, 7);
  EXPECT_EQ(h.Low, -1000.0);
  EXPECT_EQ(h.High, 500.0);
  EXPECT_EQ(h.Counts, (std::vector<std::size_t>{ 3, 2, 2, 2, 2, 2, 3 }));

  for (int n = 0; n < 16; ++n)
  {
    v[n] = 7;
  }
  image->Modified();
  const lumen::ScalarHistogram c = lumen::ComputeScalarHistogram(image, 4);
  EXPECT_EQ(c.Low, 7.0);
  EXPECT_EQ(c.High, 7.0);
  EXPECT_EQ(c.Counts, (std::vector<std::size_t>{ 16, 0, 0, 0 }));
}

TEST(ScalarHistogram, BadInputIsAnError)
{
  const vtkSmartPointer<vtkImageData> image = SyntheticVolume();
  EXPECT_THROW(lumen::ComputeScalarHistogram(nullptr, 8), lumen::Error);
  EXPECT_THROW(lumen::ComputeScalarHistogram(image, 0), lumen::Error);
  vtkNew<vtkImageData> small;
  small->SetDimensions(3, 3, 3);
  small->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  EXPECT_THROW(lumen::ComputeScalarHistogram(image, 8, small, 1), lumen::Error);
  vtkNew<vtkImageData> rgb;
  rgb->SetDimensions(3, 3, 3);
  rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  EXPECT_THROW(lumen::ComputeScalarHistogram(rgb, 8), lumen::Error);
}

TEST(GradientMagnitudeHistogram, CentralAndOneSidedDifferencesOverTheSpacing)
{
  // One row of 10 voxels, 0.5 mm apart: values 0 0 0 10 20 30 30 30 30 30. In value per mm,
  // central differences (f[i+1] - f[i-1]) / 1 mm inside and one-sided (f[1] - f[0]) / 0.5 mm,
  // (f[9] - f[8]) / 0.5 mm at the ends: 0 0 10 20 20 10 0 0 0 0.
  vtkNew<vtkImageData> image;
  image->SetDimensions(10, 1, 1);
  image->SetSpacing(0.5, 3, 7);
  image->AllocateScalars(VTK_SHORT, 1);
  const short values[10] = { 0, 0, 0, 10, 20, 30, 30, 30, 30, 30 };
  std::copy(values, values + 10, static_cast<short*>(image->GetScalarPointer()));
  // All of them: [0, 20] in 4 bins of 5; 0 x 6, 10 x 2, 20 x 2 (the top, in the last bin).
  const lumen::ScalarHistogram all = lumen::ComputeGradientMagnitudeHistogram(image, 4, 1.0);
  EXPECT_EQ(all.Low, 0.0);
  EXPECT_EQ(all.High, 20.0);
  EXPECT_EQ(all.Counts, (std::vector<std::size_t>{ 6, 0, 2, 2 }));
  EXPECT_EQ(all.Total, 10u);
  // The 0.8 quantile of 0 0 0 0 0 0 10 10 20 20 is the 8th smallest: 10; the 20s are left out.
  const lumen::ScalarHistogram most = lumen::ComputeGradientMagnitudeHistogram(image, 2, 0.8);
  EXPECT_EQ(most.High, 10.0);
  EXPECT_EQ(most.Counts, (std::vector<std::size_t>{ 6, 2 }));
  EXPECT_EQ(most.Total, 8u);
}

TEST(GradientMagnitudeHistogram, AxesCombineAndNaNIsLeftOut)
{
  // f = 3 x + 4 y (x, y in mm): |grad f| = 5 everywhere, one-sided differences included.
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 5, 3);
  image->SetSpacing(0.5, 2, 1);
  image->AllocateScalars(VTK_FLOAT, 1);
  auto* v = static_cast<float*>(image->GetScalarPointer());
  for (int k = 0; k < 3; ++k)
  {
    for (int j = 0; j < 5; ++j)
    {
      for (int i = 0; i < 4; ++i)
      {
        v[i + 4 * (j + 5 * k)] = static_cast<float>(3 * 0.5 * i + 4 * 2.0 * j);
      }
    }
  }
  const lumen::ScalarHistogram h = lumen::ComputeGradientMagnitudeHistogram(image, 3, 1.0);
  EXPECT_NEAR(h.High, 5.0, 1e-5);
  EXPECT_EQ(h.Counts, (std::vector<std::size_t>{ 0, 0, 60 }));
  // A NaN at the inner voxel (1, 1, 1) spoils the magnitudes of its 6 neighbours, whose
  // differences (central, or one-sided on the faces) reach it; its own central differences do
  // not use it. 54 of 60 are counted.
  v[1 + 4 * (1 + 5 * 1)] = std::numeric_limits<float>::quiet_NaN();
  image->Modified();
  EXPECT_EQ(lumen::ComputeGradientMagnitudeHistogram(image, 3, 1.0).Total, 54u);
  EXPECT_THROW(lumen::ComputeGradientMagnitudeHistogram(image, 3, 0.0), lumen::Error);
  EXPECT_THROW(lumen::ComputeGradientMagnitudeHistogram(image, 3, 1.5), lumen::Error);
  EXPECT_THROW(lumen::ComputeGradientMagnitudeHistogram(nullptr, 3, 1.0), lumen::Error);
}
