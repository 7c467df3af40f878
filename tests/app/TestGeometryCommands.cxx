// The geometry policy, non-finite voxels and the logic fixes as users meet them on the command
// line (lumen-info, lumen-render, lumen-segment), on synthetic VTI files the test writes.
#include "lumenSceneVolumes.h"
#include "lumenTestSupport.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkXMLImageDataWriter.h>

#include <algorithm>
#include <functional>
#include <limits>

namespace
{
std::string Out(const std::string& name)
{
  return lumen::test::OutputDirectory() + "/" + name;
}

std::string WriteVTI(const std::string& name, const lumen::scenes::Vec3& spacing, int type,
  const std::function<double(int, int, int)>& value)
{
  const std::string path = Out(name);
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(lumen::scenes::MakeVolume({ { 12, 10, 8 } }, spacing, type, value));
  writer->Write();
  return path;
}

// One line on stderr starting with the program's name, a non-zero exit, no signal.
void ExpectOneLine(
  const lumen::test::ProcessResult& r, const std::string& program, const std::string& what)
{
  EXPECT_EQ(r.Signal, 0);
  EXPECT_GT(r.ExitCode, 0) << r.Out;
  EXPECT_EQ(std::count(r.Err.begin(), r.Err.end(), '\n'), 1) << r.Err;
  EXPECT_EQ(r.Err.rfind(program + ": ", 0), 0u) << r.Err;
  EXPECT_NE(r.Err.find(what), std::string::npos) << r.Err;
  EXPECT_LT(r.Err.size(), 260u) << r.Err;
}

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
}

TEST(GeometryCommands, InfoReportsNonFiniteVoxelsHonestly)
{
  const std::string nan =
    WriteVTI("info-all-nan.vti", { { 1, 1, 1 } }, VTK_FLOAT, [](int, int, int) { return NaN; });
  auto r = lumen::test::RunProgram("lumen-info", { nan });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  EXPECT_NE(r.Out.find("  range: none (no finite voxels)\n"), std::string::npos) << r.Out;
  EXPECT_NE(r.Out.find("  warning: " + nan + ": every voxel is NaN\n"), std::string::npos) << r.Out;
  r = lumen::test::RunProgram("lumen-info", { nan, "--json" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  EXPECT_NE(r.Out.find("\"range\":null"), std::string::npos) << r.Out;

  const std::string some = WriteVTI("info-some-nan.vti", { { 1, 1, 1 } }, VTK_FLOAT,
    [](int i, int, int) { return i == 0 ? NaN : i; });
  r = lumen::test::RunProgram("lumen-info", { some });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  EXPECT_NE(r.Out.find("  range: 1.0 11.0\n"), std::string::npos) << r.Out;
  EXPECT_NE(r.Out.find("80 of 960 voxels are not finite (80 NaN)"), std::string::npos) << r.Out;
}

TEST(GeometryCommands, InfoRepairsNegativeAndRefusesZeroSpacing)
{
  const std::string negative =
    WriteVTI("info-negative.vti", { { 1, 1, -2 } }, VTK_SHORT, [](int i, int, int) { return i; });
  auto r = lumen::test::RunProgram("lumen-info", { negative });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  EXPECT_NE(r.Out.find("  spacing: 1.0 1.0 2.0\n"), std::string::npos) << r.Out;
  EXPECT_NE(r.Out.find("  direction: 1.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 -1.0\n"), std::string::npos)
    << r.Out;
  EXPECT_NE(r.Out.find("warning: " + negative + ": spacing along z is -2 mm; taken as 2 mm"),
    std::string::npos)
    << r.Out;

  const std::string zero =
    WriteVTI("info-zero.vti", { { 1, 0, 1 } }, VTK_SHORT, [](int i, int, int) { return i; });
  r = lumen::test::RunProgram("lumen-info", { zero });
  ExpectOneLine(r, "lumen-info", zero + ": ");
  EXPECT_NE(r.Err.find("spacing"), std::string::npos) << r.Err;

  const std::string huge =
    WriteVTI("info-huge.vti", { { 1, 1e300, 1 } }, VTK_SHORT, [](int i, int, int) { return i; });
  ExpectOneLine(lumen::test::RunProgram("lumen-convert", { huge, Out("huge-out.mha") }),
    "lumen-convert", huge + ": ");
}

TEST(GeometryCommands, RenderNamesTheDefaultSampleDistance)
{
  // A valid but extreme grid: 1e-5 mm along x, so the default step (5e-06 mm) puts 2.2e6
  // samples across the 11 mm diagonal.
  const std::string thin = WriteVTI(
    "render-thin.vti", { { 1e-5, 1, 1.5 } }, VTK_SHORT, [](int i, int, int) { return 100 * i; });
  const auto r =
    lumen::test::RunProgram("lumen-render", { "--input", thin, "--out", Out("thin.png") });
  ExpectOneLine(r, "lumen-render",
    "the default sample distance, half the smallest voxel spacing (5e-06 mm), gives ");
  EXPECT_EQ(r.Err.find("--sample-distance 0.000000"), std::string::npos) << r.Err;
}

TEST(GeometryCommands, RenderWarnsAboutARepairedSpacing)
{
  const std::string negative = WriteVTI("render-negative.vti", { { 1, -1, 1 } }, VTK_SHORT,
    [](int i, int j, int k) { return (i + j + k) % 3 == 0 ? 400 : 0; });
  const auto r = lumen::test::RunProgram("lumen-render",
    { "--input", negative, "--size", "32x32", "--out", Out("render-negative.png") });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  EXPECT_NE(r.Err.find("lumen-render: warning: " + negative + ": spacing along y is -1 mm"),
    std::string::npos)
    << r.Err;
}

TEST(GeometryCommands, RemoveIslandsWithHugeMinimumVolumesRemovesEverything)
{
  const std::string labels = WriteVTI("islands.vti", { { 1, 1, 1 } }, VTK_UNSIGNED_CHAR,
    [](int i, int j, int k) { return (i < 4 && j < 4 && k < 4) || (i == 9 && j == 8) ? 1 : 0; });
  for (const char* volume : { "1e19", "1e300" })
  {
    const auto r = lumen::test::RunProgram("lumen-segment",
      { "remove-islands", "--labels", labels, "--min-volume", volume, "--out",
        Out("islands.mha") });
    ASSERT_EQ(r.ExitCode, 0) << r.Err;
    EXPECT_NE(r.Out.find(": 0 voxels labelled"), std::string::npos) << volume << ": " << r.Out;
  }
  const auto r = lumen::test::RunProgram("lumen-segment",
    { "remove-islands", "--labels", labels, "--min-volume", "10", "--out", Out("islands.mha") });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  EXPECT_NE(r.Out.find(": 64 voxels labelled"), std::string::npos) << r.Out;
}
