// The geometry policy (docs/geometry-policy.md) on images built in memory, and through the loader
// on synthetic VTI files the test writes: what is refused, what is repaired, and that a repair
// keeps every voxel where it was. The voxel-value summary (NaN, infinities) beside it.
#include "lumenError.h"
#include "lumenGeometryPolicy.h"
#include "lumenLabelMap.h"
#include "lumenSceneVolumes.h"
#include "lumenTestSupport.h"
#include "lumenVolumeLoader.h"
#include "lumenVoxelValueSummary.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkXMLImageDataWriter.h>

#include <cmath>
#include <functional>
#include <limits>

namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double Inf = std::numeric_limits<double>::infinity();

vtkSmartPointer<vtkImageData> Grid(
  const lumen::scenes::Vec3& spacing, int type = VTK_SHORT,
  const std::function<double(int, int, int)>& value = [](int i, int j, int k)
  { return i + 10 * j + 100 * k; })
{
  return lumen::scenes::MakeVolume({ { 4, 3, 2 } }, spacing, { { 1.0, 2.0, 3.0 } }, type, value);
}

void SetDirection(vtkImageData* image, const double d[9])
{
  vtkNew<vtkMatrix3x3> m;
  m->DeepCopy(d);
  image->SetDirectionMatrix(m);
}

// The physical position of every voxel corner of the grid's index box.
std::vector<double> Positions(vtkImageData* image)
{
  std::vector<double> p;
  for (int k : { 0, 1 })
    for (int j : { 0, 2 })
      for (int i : { 0, 3 })
      {
        double x[3];
        image->TransformIndexToPhysicalPoint(i, j, k, x);
        p.insert(p.end(), x, x + 3);
      }
  return p;
}

std::string Refusal(vtkImageData* image)
{
  try
  {
    lumen::ApplyGeometryPolicy(image, "src.vti");
  }
  catch (const lumen::Error& e)
  {
    return e.what();
  }
  return "";
}

std::string WriteVTI(vtkImageData* image, const std::string& name)
{
  const std::string path = lumen::test::OutputDirectory() + "/" + name;
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  return path;
}
}

TEST(GeometryPolicy, NegativeSpacingIsTheSamePositionsWithTheColumnNegated)
{
  auto image = Grid({ { 1.0, -0.5, 2.0 } });
  const auto before = Positions(image);
  const auto warnings = lumen::ApplyGeometryPolicy(image, "src.vti");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("src.vti: spacing along y is -0.5 mm; taken as 0.5 mm", 0), 0u)
    << warnings[0];
  EXPECT_EQ(image->GetSpacing()[1], 0.5);
  EXPECT_EQ(image->GetDirectionMatrix()->GetElement(1, 1), -1.0);
  const auto after = Positions(image);
  for (std::size_t i = 0; i < before.size(); ++i)
    EXPECT_DOUBLE_EQ(after[i], before[i]) << i;
}

TEST(GeometryPolicy, NonUnitColumnIsNormalisedIntoTheSpacing)
{
  auto image = Grid({ { 1.0, 1.0, 1.0 } });
  const double d[9] = { 2, 0, 0, 0, 1, 0, 0, 0, 1 };
  SetDirection(image, d);
  const auto before = Positions(image);
  const auto warnings = lumen::ApplyGeometryPolicy(image, "src.vti");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("direction column x has length 2"), std::string::npos);
  EXPECT_EQ(image->GetSpacing()[0], 2.0);
  const auto after = Positions(image);
  for (std::size_t i = 0; i < before.size(); ++i)
    EXPECT_DOUBLE_EQ(after[i], before[i]) << i;
}

TEST(GeometryPolicy, ZeroNonFiniteAndAbsurdSpacingAreRefused)
{
  const struct
  {
    double Spacing;
    const char* Message;
  } cases[] = {
    { 0.0, "src.vti: spacing along z is 0 mm; " },
    { -0.0, "src.vti: spacing along z is -0 mm; " },
    { NaN, "src.vti: spacing along z is nan mm; " },
    { Inf, "src.vti: spacing along z is inf mm; " },
    { 1e-300,
      "src.vti: spacing along z is 1e-300 mm; Lumen takes spacings from 1e-06 to 1e+06 mm" },
    { -1e300, "src.vti: spacing along z is 1e+300 mm; Lumen takes spacings" },
    { 5e-7, "src.vti: spacing along z is 5e-07 mm; " },
    { 2e6, "src.vti: spacing along z is 2e+06 mm; " },
  };
  for (const auto& c : cases)
  {
    auto image = Grid({ { 1.0, 1.0, c.Spacing } });
    const std::string e = Refusal(image);
    EXPECT_EQ(e.rfind(c.Message, 0), 0u) << c.Spacing << ": " << e;
    EXPECT_LT(e.size(), 200u) << e;
    // Nothing changes when the policy refuses (a negative absurd spacing is not flipped).
    EXPECT_TRUE(image->GetSpacing()[2] == c.Spacing || std::isnan(c.Spacing));
  }
  for (double edge : { 1e-6, 1e6 })
  {
    auto image = Grid({ { 1.0, 1.0, edge } });
    EXPECT_EQ(Refusal(image), "") << edge;
  }
}

TEST(GeometryPolicy, SingularOrNonFiniteDirectionIsRefused)
{
  const double zeroColumn[9] = { 1, 0, 0, 0, 0, 0, 0, 0, 1 };
  const double parallel[9] = { 1, 1, 0, 0, 0, 0, 0, 0, 1 };
  const double nearlyFlat[9] = { 1, 0.9999999, 0, 0, 0.0004472, 0, 0, 0, 1 };
  const double notFinite[9] = { 1, 0, 0, 0, NaN, 0, 0, 0, 1 };
  const std::pair<const double*, const char*> cases[] = {
    { zeroColumn, "src.vti: direction column y has no usable length" },
    { parallel, "src.vti: the direction matrix is singular (determinant " },
    { nearlyFlat, "src.vti: the direction matrix is singular" },
    { notFinite, "src.vti: direction column y holds nan" },
  };
  for (const auto& c : cases)
  {
    auto image = Grid({ { 1.0, -1.0, 1.0 } });
    SetDirection(image, c.first);
    const std::string e = Refusal(image);
    EXPECT_EQ(e.rfind(c.second, 0), 0u) << e;
    EXPECT_EQ(image->GetSpacing()[1], -1.0) << "refused, so not repaired";
  }
}

TEST(GeometryPolicy, NonFiniteOrFarOriginIsRefused)
{
  for (double o : { NaN, Inf, -1e300, 2e9 })
  {
    auto image = Grid({ { 1.0, 1.0, 1.0 } });
    image->SetOrigin(0.0, o, 0.0);
    const std::string e = Refusal(image);
    EXPECT_EQ(e.rfind("src.vti: origin along y is ", 0), 0u) << e;
  }
}

TEST(GeometryPolicy, ValidGeometryIsLeftAlone)
{
  // Mirrored axes (the vmtk aorta's diag(-1, -1, 1)) and a 30-degree shear (DICOM's kept tilt).
  const double mirrored[9] = { -1, 0, 0, 0, -1, 0, 0, 0, 1 };
  const double c = std::cos(0.5235987755982988), s = std::sin(0.5235987755982988);
  const double sheared[9] = { 1, 0, 0, 0, 1, s, 0, 0, c };
  for (const double* d : { mirrored, sheared })
  {
    auto image = Grid({ { 0.7, 0.7, 2.5 } });
    SetDirection(image, d);
    const auto before = Positions(image);
    EXPECT_TRUE(lumen::ApplyGeometryPolicy(image, "src.vti").empty());
    EXPECT_EQ(Positions(image), before);
  }
}

TEST(GeometryPolicy, VoxelValueSummaryCountsWhatIsNotFinite)
{
  auto allNaN = Grid({ { 1, 1, 1 } }, VTK_FLOAT, [](int, int, int) { return NaN; });
  auto s = lumen::SummarizeVoxelValues(allNaN);
  EXPECT_FALSE(s.HasFinite);
  EXPECT_EQ(s.NaN, 24u);
  EXPECT_EQ(
    lumen::VoxelValueWarnings(s, "f.vti"), std::vector<std::string>{ "f.vti: every voxel is NaN" });

  auto infinite = Grid({ { 1, 1, 1 } }, VTK_DOUBLE, [](int i, int, int) { return i ? Inf : NaN; });
  s = lumen::SummarizeVoxelValues(infinite);
  EXPECT_FALSE(s.HasFinite);
  EXPECT_EQ(lumen::VoxelValueWarnings(s, "f.vti"),
    std::vector<std::string>{ "f.vti: no finite voxel (6 NaN, 18 +inf)" });

  auto partly = Grid({ { 1, 1, 1 } }, VTK_FLOAT,
    [](int i, int j, int k) { return i == 0 && j == 0 ? (k ? -Inf : NaN) : i - 5.0 * j; });
  s = lumen::SummarizeVoxelValues(partly);
  EXPECT_TRUE(s.HasFinite);
  EXPECT_EQ(s.Minimum, -10.0);
  EXPECT_EQ(s.Maximum, 3.0);
  EXPECT_EQ(lumen::VoxelValueWarnings(s, "f.vti"),
    std::vector<std::string>{ "f.vti: 2 of 24 voxels are not finite (1 NaN, 1 -inf)" });

  s = lumen::SummarizeVoxelValues(Grid({ { 1, 1, 1 } }));
  EXPECT_TRUE(s.HasFinite);
  EXPECT_EQ(s.Minimum, 0.0);
  EXPECT_EQ(s.Maximum, 123.0);
  EXPECT_TRUE(lumen::VoxelValueWarnings(s, "f.vti").empty());
}

TEST(GeometryPolicy, LoadVolumeAppliesIt)
{
  const std::string negative = WriteVTI(Grid({ { 1.0, 1.0, -2.0 } }), "policy-negative.vti");
  const lumen::LoadedVolume v = lumen::LoadVolume(negative);
  EXPECT_EQ(v.Image->GetSpacing()[2], 2.0);
  EXPECT_EQ(v.Image->GetDirectionMatrix()->GetElement(2, 2), -1.0);
  ASSERT_EQ(v.Warnings.size(), 1u);
  EXPECT_EQ(v.Warnings[0].rfind(negative + ": spacing along z is -2 mm", 0), 0u) << v.Warnings[0];

  const std::string zero = WriteVTI(Grid({ { 1.0, 0.0, 1.0 } }), "policy-zero.vti");
  try
  {
    lumen::LoadVolume(zero);
    ADD_FAILURE() << "zero spacing loaded";
  }
  catch (const lumen::Error& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind(zero + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("spacing"), std::string::npos) << e.what();
  }

  const std::string nan =
    WriteVTI(Grid({ { 1, 1, 1 } }, VTK_FLOAT, [](int, int, int) { return NaN; }), "policy-nan.vti");
  const auto n = lumen::LoadVolume(nan);
  EXPECT_EQ(n.Warnings, std::vector<std::string>{ nan + ": every voxel is NaN" });
}

TEST(GeometryPolicy, LabelMapsFollowIt)
{
  // Labels stored with a negative y spacing label the image whose y axis is mirrored: after the
  // repair the grids match exactly, and the warning reaches the caller.
  auto image = Grid({ { 1.0, 1.0, 1.0 } });
  const double mirrored[9] = { 1, 0, 0, 0, -1, 0, 0, 0, 1 };
  SetDirection(image, mirrored);
  const std::string path =
    WriteVTI(Grid({ { 1.0, -1.0, 1.0 } }, VTK_UNSIGNED_CHAR, [](int i, int, int) { return i % 2; }),
      "policy-labels-negative.vti");
  std::vector<std::string> warnings;
  auto labels = lumen::ReadLabelMap(path, image, {}, &warnings);
  ASSERT_TRUE(labels);
  EXPECT_EQ(warnings.size(), 1u);

  // A zero spacing is refused at load, with or without resampling.
  const std::string zero =
    WriteVTI(Grid({ { 0.0, 1.0, 1.0 } }, VTK_UNSIGNED_CHAR, [](int, int, int) { return 1; }),
      "policy-labels-zero.vti");
  lumen::LabelMapOptions resample;
  resample.Resample = true;
  EXPECT_THROW(lumen::ReadLabelMap(zero, image, resample), lumen::Error);
}

TEST(GeometryPolicy, ResamplingRefusesSingularLabelGeometry)
{
  // In memory (past the policy): vtkMatrix3x3::Invert leaves a singular matrix's inverse unset,
  // which used to drop every label; now it is an error.
  auto image = Grid({ { 1.0, 1.0, 1.0 } });
  auto labels = Grid({ { 0.0, 1.0, 1.0 } }, VTK_UNSIGNED_CHAR, [](int, int, int) { return 1; });
  EXPECT_THROW(lumen::ResampleLabelsNearest(labels, image), lumen::Error);
  labels = Grid({ { 1.0, 1.0, 1.0 } }, VTK_UNSIGNED_CHAR, [](int, int, int) { return 1; });
  image->SetOrigin(NaN, 0.0, 0.0);
  EXPECT_THROW(lumen::ResampleLabelsNearest(labels, image), lumen::Error);
  // A far-away grid resamples to 0 everywhere instead of overflowing an int index.
  image->SetOrigin(1e12, 0.0, 0.0);
  auto far = lumen::ResampleLabelsNearest(labels, image);
  double range[2];
  far->GetScalarRange(range);
  EXPECT_EQ(range[1], 0.0);
}
