// lumen-segment: results read back against masks computed here; usage errors exit 2 and other
// failures 1, each with one line on stderr naming the problem.
#include "lumenSceneVolumes.h"
#include "lumenSyntheticDICOM.h"
#include "lumenTestSupport.h"
#include "lumenVolumeFileReader.h"
#include "lumenVolumeFileWriter.h"
#include "lumenVoxelValues.h"

#include <vtkImageData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

using lumen::scenes::MakeVolume;
using lumen::test::RunProgram;
using lumen::test::Values;

namespace
{
// A folder of this test's own under the output directory (tests run in parallel).
std::string Folder()
{
  const std::string dir =
    lumen::test::OutputDirectory() + "/segment/" + lumen::test::CurrentTestName();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// value = i + 10 j + 100 k on a 10³ grid at 0.5 × 0.5 × 2 mm.
std::string WriteRamp(const std::string& dir)
{
  const std::string path = dir + "/ramp.mha";
  lumen::WriteVolumeFile(MakeVolume({ { 10, 10, 10 } }, { { 0.5, 0.5, 2.0 } }, VTK_SHORT,
                           [](int i, int j, int k) { return i + 10 * j + 100 * k; }),
    path);
  return path;
}

int Lines(const std::string& text)
{
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

void ExpectUsageError(const std::vector<std::string>& args, const std::string& names)
{
  const auto r = RunProgram("lumen-segment", args);
  EXPECT_EQ(r.ExitCode, 2) << r.Err;
  EXPECT_EQ(Lines(r.Err), 1) << r.Err;
  EXPECT_NE(r.Err.find(names), std::string::npos) << r.Err;
}
}

TEST(LumenSegmentCommand, Help)
{
  const auto r = RunProgram("lumen-segment", { "--help" });
  EXPECT_EQ(r.ExitCode, 0);
  for (const char* op : { "threshold", "window", "grow", "vesselness", "dilate", "erode", "open",
         "close", "fill-holes", "components", "keep-largest", "remove-islands", "split" })
    EXPECT_NE(r.Out.find(op), std::string::npos) << op;
}

TEST(LumenSegmentCommand, ThresholdWritesTheExpectedMask)
{
  const std::string dir = Folder();
  const std::string in = WriteRamp(dir), out = dir + "/mask.mha";
  const auto r = RunProgram("lumen-segment",
    { "threshold", "--input", in, "--lower", "250", "--upper", "449", "--label", "3", "--out",
      out });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  auto mask = lumen::ReadVolumeFile(out);
  ASSERT_EQ(mask->GetScalarType(), VTK_UNSIGNED_CHAR);
  EXPECT_DOUBLE_EQ(mask->GetSpacing()[2], 2.0);
  const auto v = Values(mask);
  for (std::size_t n = 0; n < v.size(); ++n)
    ASSERT_EQ(v[n], (n >= 250 && n <= 449) ? 3.0 : 0.0) << n;
}

TEST(LumenSegmentCommand, GrowThenDilateThenComponents)
{
  const std::string dir = Folder();
  const std::string in = WriteRamp(dir);
  // Values 0..99 are slice k = 0: growing [0, 99] from a seed in it gives exactly that slice.
  auto r = RunProgram("lumen-segment",
    { "grow", "--input", in, "--seed", "3,4,0", "--lower", "0", "--upper", "99", "--out",
      dir + "/grown.mha" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  auto grown = Values(lumen::ReadVolumeFile(dir + "/grown.mha"));
  for (std::size_t n = 0; n < grown.size(); ++n)
    ASSERT_EQ(grown[n], n < 100 ? 1.0 : 0.0) << n;
  // A 2 mm ball reaches exactly one slice further along k (spacing 2 mm).
  r = RunProgram("lumen-segment",
    { "dilate", "--labels", dir + "/grown.mha", "--radius", "2", "--out", dir + "/dilated.vti" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  auto dilated = Values(lumen::ReadVolumeFile(dir + "/dilated.vti"));
  for (std::size_t n = 0; n < dilated.size(); ++n)
    ASSERT_EQ(dilated[n], n < 200 ? 1.0 : 0.0) << n;
  r = RunProgram("lumen-segment",
    { "components", "--labels", dir + "/dilated.vti", "--out", dir + "/components.mha" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  EXPECT_NE(r.Out.find("in 1 components"), std::string::npos) << r.Out;
}

TEST(LumenSegmentCommand, VesselnessSplitAndIslands)
{
  const std::string dir = Folder();
  // A bright tube (radius 2 mm) along k at 0.5 mm spacing: the vesselness is high on its axis
  // and nothing far from it.
  const std::string alone = dir + "/tube.mha";
  auto tube = [](int i, int j, int)
  {
    const double x = (i - 10) * 0.5, y = (j - 16) * 0.5;
    return x * x + y * y <= 4.0 ? 300.0 : 0.0;
  };
  lumen::WriteVolumeFile(
    MakeVolume({ { 32, 32, 8 } }, { { 0.5, 0.5, 0.5 } }, VTK_SHORT, tube), alone);
  auto r = RunProgram("lumen-segment",
    { "vesselness", "--input", alone, "--scales", "1,1.5,2", "--c", "50", "--out", dir + "/v.mha",
      "--scale-out", dir + "/s.mha" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  auto v = lumen::ReadVolumeFile(dir + "/v.mha");
  ASSERT_EQ(v->GetScalarType(), VTK_FLOAT);
  EXPECT_GT(v->GetScalarComponentAsDouble(10, 16, 4, 0), 0.5);
  EXPECT_LT(v->GetScalarComponentAsDouble(25, 16, 4, 0), 0.01);
  // sqrt(2) σ nearest the radius 2 mm: σ = 1.5.
  EXPECT_EQ(lumen::ReadVolumeFile(dir + "/s.mha")->GetScalarComponentAsDouble(10, 16, 4, 0), 1.5);
  // The tube touching a brighter block: threshold both, then split them by one seed each.
  const std::string in = dir + "/touching.mha";
  lumen::WriteVolumeFile(MakeVolume({ { 32, 32, 8 } }, { { 0.5, 0.5, 0.5 } }, VTK_SHORT,
                           [&](int i, int j, int k) {
                             return i >= 14 && i <= 24 && j >= 8 && j <= 24 ? 600.0 : tube(i, j, k);
                           }),
    in);
  // Threshold both, then split them by one seed each.
  r = RunProgram("lumen-segment",
    { "threshold", "--input", in, "--lower", "100", "--upper", "1000", "--out",
      dir + "/mask.mha" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  r = RunProgram("lumen-segment",
    { "split", "--input", in, "--labels", dir + "/mask.mha", "--seed", "9,16,4:1", "--seed-mm",
      "10,8,2:2", "--out", dir + "/split.mha" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  auto split = lumen::ReadVolumeFile(dir + "/split.mha");
  EXPECT_EQ(split->GetScalarComponentAsDouble(8, 16, 4, 0), 1.0);
  EXPECT_EQ(split->GetScalarComponentAsDouble(13, 16, 4, 0), 1.0);
  EXPECT_EQ(split->GetScalarComponentAsDouble(14, 16, 4, 0), 2.0);
  EXPECT_EQ(split->GetScalarComponentAsDouble(24, 24, 7, 0), 2.0);
  EXPECT_EQ(split->GetScalarComponentAsDouble(0, 0, 0, 0), 0.0);
  // Islands: the mask is one component of 0.125 mm³ voxels; a minimum volume above its volume
  // removes it, one below keeps it.
  const auto mask = Values(lumen::ReadVolumeFile(dir + "/mask.mha"));
  const double volume = 0.125 * static_cast<double>(std::count(mask.begin(), mask.end(), 1.0));
  for (const double minimum : { volume - 1, volume + 1 })
  {
    r = RunProgram("lumen-segment",
      { "remove-islands", "--labels", dir + "/mask.mha", "--min-volume", std::to_string(minimum),
        "--out", dir + "/kept.mha" });
    ASSERT_EQ(r.ExitCode, 0) << r.Err;
    const auto kept = Values(lumen::ReadVolumeFile(dir + "/kept.mha"));
    EXPECT_EQ(std::count(kept.begin(), kept.end(), 1.0),
      minimum < volume ? std::count(mask.begin(), mask.end(), 1.0) : 0)
      << minimum;
  }
}

TEST(LumenSegmentCommand, DICOMInputAndSeriesChoice)
{
  // Two synthetic series in one folder, told apart by --series.
  const std::string dir = Folder();
  lumen::test::SyntheticSeries a, b;
  a.Directory = b.Directory = dir + "/dicom";
  a.SeriesUID = lumen::test::NewUID();
  b.SeriesUID = lumen::test::NewUID();
  a.Prefix = "a";
  b.Prefix = "b";
  b.ValueSeed = 3;
  b.SeriesNumber = 2;
  lumen::test::WriteSyntheticSeries(a);
  lumen::test::WriteSyntheticSeries(b);
  const std::string out = dir + "/mask.mha";
  auto r = RunProgram("lumen-segment",
    { "threshold", "--input", a.Directory, "--lower", "-1000", "--upper", "1000", "--out", out });
  EXPECT_EQ(r.ExitCode, 1) << "two series need --series";
  EXPECT_EQ(Lines(r.Err), 1) << r.Err;
  for (const auto* s : { &a, &b })
  {
    r = RunProgram("lumen-segment",
      { "threshold", "--input", a.Directory, "--series", s->SeriesUID, "--lower", "-10000",
        "--upper", "10000", "--out", out });
    ASSERT_EQ(r.ExitCode, 0) << r.Err;
    auto mask = lumen::ReadVolumeFile(out);
    int dims[3];
    mask->GetDimensions(dims);
    ASSERT_EQ(dims[0], s->Columns);
    ASSERT_EQ(dims[1], s->Rows);
    ASSERT_EQ(dims[2], 3);
    EXPECT_DOUBLE_EQ(mask->GetSpacing()[0], s->ColumnSpacing);
    EXPECT_DOUBLE_EQ(mask->GetSpacing()[2], 2.0);
    std::size_t inside = 0;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < s->Rows; ++j)
        for (int i = 0; i < s->Columns; ++i)
        {
          const auto v = lumen::test::SyntheticValue(*s, k, i, j);
          const double expected = (v >= -10000 && v <= 10000) ? 1.0 : 0.0;
          inside += expected != 0.0;
          ASSERT_EQ(mask->GetScalarComponentAsDouble(i, j, k, 0), expected)
            << i << "," << j << "," << k;
        }
    EXPECT_GT(inside, 0u);
  }
}

TEST(LumenSegmentCommand, BadOptionsAndValuesAreUsageErrors)
{
  const std::string dir = Folder();
  const std::string in = WriteRamp(dir), out = dir + "/x.mha";
  ExpectUsageError({}, "OPERATION");
  ExpectUsageError({ "segment-everything", "--out", out }, "segment-everything");
  ExpectUsageError(
    { "threshold", "--input", in, "--lower", "1", "--upper", "2", "--radius", "3", "--out", out },
    "--radius");
  ExpectUsageError(
    { "threshold", "--input", in, "--lower", "abc", "--upper", "2", "--out", out }, "--lower");
  ExpectUsageError(
    { "threshold", "--input", in, "--lower", "5", "--upper", "2", "--out", out }, "--lower");
  ExpectUsageError({ "threshold", "--input", in, "--lower", "1", "--out", out }, "--upper");
  ExpectUsageError({ "threshold", "--input", in, "--lower", "1", "--upper", "2" }, "--out");
  ExpectUsageError({ "threshold", "--lower", "1", "--upper", "2", "--out", out }, "--input");
  ExpectUsageError({ "dilate", "--radius", "1", "--out", out }, "--labels");
  ExpectUsageError({ "split", "--input", in, "--seed", "1,1,1:1", "--out", out }, "--labels");
  ExpectUsageError(
    { "grow", "--input", in, "--seed", "1,2", "--lower", "0", "--upper", "1", "--out", out },
    "--seed");
  ExpectUsageError({ "grow", "--input", in, "--seed", "1,2,3", "--out", out }, "--confidence");
  ExpectUsageError({ "dilate", "--labels", in, "--radius", "-1", "--out", out }, "--radius");
  ExpectUsageError(
    { "dilate", "--labels", in, "--radius", "1", "--shape", "star", "--out", out }, "--shape");
  ExpectUsageError(
    { "components", "--labels", in, "--connectivity", "8", "--out", out }, "--connectivity");
  ExpectUsageError(
    { "split", "--input", in, "--labels", in, "--seed", "1,1,1", "--out", out }, "LABEL");
  ExpectUsageError({ "threshold", "--input", in, "--input", in, "--out", out }, "--input");
}

TEST(LumenSegmentCommand, FailuresExitOneNamingTheProblem)
{
  const std::string dir = Folder();
  const std::string in = WriteRamp(dir), out = dir + "/x.mha";
  auto r = RunProgram("lumen-segment",
    { "threshold", "--input", dir + "/missing.mha", "--lower", "0", "--upper", "1", "--out", out });
  EXPECT_EQ(r.ExitCode, 1);
  EXPECT_EQ(Lines(r.Err), 1) << r.Err;
  EXPECT_NE(r.Err.find("missing.mha"), std::string::npos) << r.Err;
  // A seed outside the image.
  r = RunProgram("lumen-segment",
    { "grow", "--input", in, "--seed", "30,0,0", "--lower", "0", "--upper", "1", "--out", out });
  EXPECT_EQ(r.ExitCode, 1);
  EXPECT_NE(r.Err.find("outside the image"), std::string::npos) << r.Err;
  // A float volume is not a label map.
  const std::string real = dir + "/real.mha";
  lumen::WriteVolumeFile(lumen::scenes::ConstantVolume(
                           { { 4, 4, 4 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } }, VTK_FLOAT, 1.5),
    real);
  r = RunProgram("lumen-segment", { "fill-holes", "--labels", real, "--out", out });
  EXPECT_EQ(r.ExitCode, 1);
  EXPECT_NE(r.Err.find("integer"), std::string::npos) << r.Err;
  // An output format the writer does not have.
  r = RunProgram("lumen-segment",
    { "threshold", "--input", in, "--lower", "0", "--upper", "1", "--out", dir + "/mask.png" });
  EXPECT_EQ(r.ExitCode, 1);
  EXPECT_NE(r.Err.find("mask.png"), std::string::npos) << r.Err;
  EXPECT_EQ(Lines(r.Err), 1) << r.Err;
}

TEST(LumenSegmentCommand, IntoAppliesTheResultIntoALabelMap)
{
  const std::string dir = Folder();
  const std::string in = WriteRamp(dir);
  // A map with label 5 on slices k = 0..2 and label 3 on k = 9.
  const std::string base = dir + "/base.mha";
  lumen::WriteVolumeFile(MakeVolume({ { 10, 10, 10 } }, { { 0.5, 0.5, 2.0 } }, VTK_UNSIGNED_CHAR,
                           [](int, int, int k) { return k <= 2 ? 5.0 : (k == 9 ? 3.0 : 0.0); }),
    base);
  // Threshold [150, 449] (slices 1.5 .. 4) added into label 3: it takes those voxels from 5.
  auto r = RunProgram("lumen-segment",
    { "threshold", "--input", in, "--lower", "150", "--upper", "449", "--label", "3", "--into",
      base, "--out", dir + "/added.mha" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  auto v = Values(lumen::ReadVolumeFile(dir + "/added.mha"));
  for (std::size_t n = 0; n < v.size(); ++n)
  {
    const double before = n < 300 ? 5.0 : (n >= 900 ? 3.0 : 0.0);
    ASSERT_EQ(v[n], (n >= 150 && n <= 449) ? 3.0 : before) << n;
  }
  // Replace: label 3 becomes exactly the result, its slice k = 9 cleared.
  r = RunProgram("lumen-segment",
    { "threshold", "--input", in, "--lower", "150", "--upper", "449", "--label", "3", "--into",
      base, "--mode", "replace", "--out", dir + "/replaced.mha" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  v = Values(lumen::ReadVolumeFile(dir + "/replaced.mha"));
  for (std::size_t n = 0; n < v.size(); ++n)
  {
    const double before = n < 300 ? 5.0 : 0.0;
    ASSERT_EQ(v[n], (n >= 150 && n <= 449) ? 3.0 : before) << n;
  }
  // Remove: label 5's voxels in [0, 199] become 0.
  r = RunProgram("lumen-segment",
    { "threshold", "--input", in, "--lower", "0", "--upper", "199", "--label", "5", "--into", base,
      "--mode", "remove", "--out", dir + "/removed.mha" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  v = Values(lumen::ReadVolumeFile(dir + "/removed.mha"));
  for (std::size_t n = 0; n < v.size(); ++n)
  {
    const double expected = n < 200 ? 0.0 : n < 300 ? 5.0 : (n >= 900 ? 3.0 : 0.0);
    ASSERT_EQ(v[n], expected) << n;
  }
  ExpectUsageError({ "threshold", "--input", in, "--lower", "0", "--upper", "1", "--into", base,
                     "--mode", "merge", "--out", dir + "/x.mha" },
    "--mode");
  ExpectUsageError({ "threshold", "--input", in, "--lower", "0", "--upper", "1", "--mode", "add",
                     "--out", dir + "/x.mha" },
    "--into");
  ExpectUsageError(
    { "vesselness", "--input", in, "--into", base, "--out", dir + "/x.mha" }, "--into");
  // A map on another grid: exit 1 naming it.
  const std::string small = dir + "/small.mha";
  lumen::WriteVolumeFile(lumen::scenes::ConstantVolume({ { 4, 4, 4 } }, { { 0.5, 0.5, 2.0 } },
                           { { 0, 0, 0 } }, VTK_UNSIGNED_CHAR, 0.0),
    small);
  r = RunProgram("lumen-segment",
    { "threshold", "--input", in, "--lower", "0", "--upper", "1", "--into", small, "--out",
      dir + "/x.mha" });
  EXPECT_EQ(r.ExitCode, 1);
  EXPECT_NE(r.Err.find("small.mha"), std::string::npos) << r.Err;
}

TEST(LumenSegmentCommand, PhantomInput)
{
  const std::string dir = Folder();
  // The phantom's vessel pipeline's first step (docs/segmentation.md): 122822 voxels.
  auto r = RunProgram("lumen-segment",
    { "grow", "--phantom", "--seed", "128,130,136", "--lower", "250", "--upper", "600", "--out",
      dir + "/grown.mha" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  EXPECT_NE(r.Out.find("122822 voxels"), std::string::npos) << r.Out;
  ExpectUsageError({ "threshold", "--phantom", "--input", dir + "/grown.mha", "--lower", "0",
                     "--upper", "1", "--out", dir + "/x.mha" },
    "--phantom");
  ExpectUsageError(
    { "fill-holes", "--phantom", "--labels", dir + "/grown.mha", "--out", dir + "/x.mha" },
    "--phantom");
}
