// lumen-render as users drive it: exit status, the one-line error, and the image it writes.
#include "lumenTestSupport.h"

#include "lumenLabelMap.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <fstream>

namespace
{
std::string Out(const std::string& name)
{
  return lumen::test::OutputDirectory() + "/" + name;
}

// An error run: non-zero exit (not a signal) and exactly one line on stderr mentioning `what`.
void ExpectOneLineError(const std::vector<std::string>& args, const std::string& what,
  const std::vector<std::string>& env = {})
{
  const auto r = lumen::test::RunProgram("lumen-render", args, env);
  std::string joined;
  for (const auto& a : args)
  {
    joined += a + " ";
  }
  EXPECT_EQ(r.Signal, 0) << joined;
  EXPECT_GT(r.ExitCode, 0) << joined;
  EXPECT_EQ(std::count(r.Err.begin(), r.Err.end(), '\n'), 1) << joined << "\n" << r.Err;
  EXPECT_EQ(r.Err.rfind("lumen-render: ", 0), 0u) << r.Err;
  EXPECT_NE(r.Err.find(what), std::string::npos) << joined << "\n" << r.Err;
}
}

TEST(LumenRender, HelpExitsZero)
{
  const auto r = lumen::test::RunProgram("lumen-render", { "--help" });
  EXPECT_EQ(r.ExitCode, 0);
  EXPECT_NE(r.Out.find("Usage: lumen-render"), std::string::npos);
  EXPECT_NE(r.Out.find("--frames"), std::string::npos);
}

TEST(LumenRender, ListsMappersAndPresets)
{
  const auto r = lumen::test::RunProgram("lumen-render", { "--list-mappers", "--list-presets" });
  EXPECT_EQ(r.ExitCode, 0);
  for (const char* name : { "vtk-gpu", "vtk-fixed", "vtk-smart", "ct-angio", "mip" })
  {
    EXPECT_NE(r.Out.find(name), std::string::npos) << name;
  }
}

TEST(LumenRender, CommandLineErrors)
{
  ExpectOneLineError({}, "--out");
  ExpectOneLineError({ "--out", Out("x.png"), "--colour", "red" }, "--colour");
  ExpectOneLineError({ "--out", Out("x.png"), "--size", "12x" }, "--size");
  ExpectOneLineError({ "--out", Out("x.png"), "--sample-distance", "-0.5" }, "--sample-distance");
  ExpectOneLineError({ "--out", Out("x.png"), "--blend", "max" }, "max");
  ExpectOneLineError({ "--out", Out("x.png"), "--zoom", "0" }, "--zoom");
}

TEST(LumenRender, ErrorsAboutTheScene)
{
  ExpectOneLineError({ "--out", Out("x.png"), "--mapper", "vtk-fast" }, "vtk-fast");
  ExpectOneLineError({ "--out", Out("x.png"), "--preset", "ct-angoi" }, "ct-angoi");
  ExpectOneLineError(
    { "--out", Out("x.png"), "--input", "/nonexistent/ct.vti" }, "/nonexistent/ct.vti");
  ExpectOneLineError(
    { "--out", Out("x.png"), "--input", Out("volume.dat") }, "no such file or folder");
  {
    std::ofstream garbage(Out("corrupt.vti"));
    garbage << "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 9 0 9 0 9\">";
  }
  ExpectOneLineError({ "--out", Out("x.png"), "--input", Out("corrupt.vti") }, "corrupt.vti");
  {
    std::ofstream bad(Out("bad-preset.json"));
    bad << "{\"color\": [[0, 0, 0, 0]], \"opacity\": [[0, 0]], \"colour\": 1}";
  }
  ExpectOneLineError({ "--out", Out("x.png"), "--preset", Out("bad-preset.json") }, "colour");
}

TEST(LumenRender, UnsupportedFeaturesAreErrorsNotFallbacks)
{
  ExpectOneLineError(
    { "--out", Out("x.png"), "--mapper", "vtk-fixed", "--blend", "isosurface", "--iso", "200" },
    "does not support --blend isosurface");
  ExpectOneLineError(
    { "--out", Out("x.png"), "--mapper", "vtk-gpu", "--interpolation", "cubic" }, "cubic");
  ExpectOneLineError(
    { "--out", Out("x.png"), "--mapper", "vtk-gpu", "--classification", "pre" }, "pre");
  ExpectOneLineError(
    { "--out", Out("x.png"), "--mapper", "vtk-fixed", "--gradient", "forward" }, "forward");
  ExpectOneLineError(
    { "--out", Out("x.png"), "--mapper", "vtk-gpu", "--blend", "isosurface" }, "--iso");
}

TEST(LumenRender, WritesThePhantomAtTheRequestedSize)
{
  const std::string png = Out("lumen-render-phantom.png");
  std::remove(png.c_str());
  const auto r = lumen::test::RunProgram("lumen-render",
    { "--out", png, "--size", "97x64", "--mapper", "vtk-fixed", "--elevation", "-90" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(png.c_str());
  reader->Update();
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 97);
  EXPECT_EQ(dims[1], 64);
  // Something was drawn: the phantom's vessels are not background.
  double range[2];
  reader->GetOutput()->GetScalarRange(range);
  EXPECT_GT(range[1], 50);
}

TEST(LumenRender, FramesPrintTheMedianLast)
{
  const auto r = lumen::test::RunProgram(
    "lumen-render", { "--frames", "3", "--size", "64x64", "--mapper", "vtk-fixed" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  std::string last = r.Out.substr(0, r.Out.size() - 1);
  last = last.substr(last.rfind('\n') == std::string::npos ? 0 : last.rfind('\n') + 1);
  ASSERT_EQ(last.rfind("median_frame_ms=", 0), 0u) << r.Out;
  EXPECT_GT(std::stod(last.substr(16)), 0.0);
}

TEST(LumenRender, WithoutADisplayItStartsItsOwn)
{
  const std::string png = Out("lumen-render-no-display.png");
  const auto r = lumen::test::RunProgram(
    "lumen-render", { "--out", png, "--size", "32x32", "--mapper", "vtk-fixed" }, { "-DISPLAY" });
  EXPECT_EQ(r.ExitCode, 0) << r.Err;
}

TEST(LumenRender, ABadDisplayIsAnErrorNotAnAbort)
{
  ExpectOneLineError(
    { "--out", Out("x.png"), "--size", "32x32" }, "cannot open X display", { "DISPLAY=:4711" });
}

TEST(LumenRender, AnUnwritableOutputIsAnErrorNamingIt)
{
  ExpectOneLineError(
    { "--out", "/nonexistent-dir/x.png", "--size", "32x32", "--mapper", "vtk-fixed" },
    "/nonexistent-dir/x.png");
}

namespace
{
std::string Segments(const std::string& name)
{
  return std::string(LUMEN_SOURCE_DIR) + "/resources/segments/" + name + ".json";
}

std::string OwnFile(const std::string& name)
{
  const std::string dir = Out(lumen::test::CurrentTestName());
  vtksys::SystemTools::MakeDirectory(dir);
  return dir + "/" + name;
}
}

// The phantom with its ground-truth labels and a shipped segment table, for each mapper that
// renders labels: written, and different from the image without labels.
TEST(LumenRender, RendersThePhantomsSegments)
{
  for (const char* mapper : { "lumen-raycast", "lumen-slice3d", "lumen-slice2d", "vtk-gpu" })
  {
    const std::string with = OwnFile(std::string(mapper) + "-segments.png");
    const std::string without = OwnFile(std::string(mapper) + "-plain.png");
    const std::vector<std::string> common = { "--size", "96x96", "--mapper", mapper, "--elevation",
      "-90", "--zoom", "1.3" };
    std::vector<std::string> a = common, b = common;
    a.insert(a.end(), { "--out", with, "--segments", Segments("phantom-vessels") });
    b.insert(b.end(), { "--out", without });
    const auto r = lumen::test::RunProgram("lumen-render", a);
    ASSERT_EQ(r.ExitCode, 0) << mapper << ": " << r.Err;
    ASSERT_EQ(lumen::test::RunProgram("lumen-render", b).ExitCode, 0) << mapper;
    vtkNew<vtkPNGReader> ra, rb;
    ra->SetFileName(with.c_str());
    ra->Update();
    rb->SetFileName(without.c_str());
    rb->Update();
    EXPECT_GT(lumen::test::MeanAbsoluteDifference(ra->GetOutput(), rb->GetOutput()), 0.005)
      << mapper;
  }
}

TEST(LumenRender, LabelErrorsAreOneLine)
{
  ExpectOneLineError({ "--out", OwnFile("x.png"), "--mapper", "vtk-fixed", "--segments",
                       Segments("phantom-vessels") },
    "mapper vtk-fixed does not support label maps");
  ExpectOneLineError({ "--out", OwnFile("x.png"), "--mapper", "lumen-slice3d", "--preset",
                       "ct-bone", "--pre-integration", "--segments", Segments("phantom-vessels") },
    "label maps do not combine with --pre-integration");
  ExpectOneLineError({ "--out", OwnFile("x.png"), "--segments", OwnFile("missing.json") },
    "missing.json: cannot open");
  {
    std::ofstream bad(OwnFile("bad.json"));
    bad << R"({"segments": [{"id": 1, "opacity": 1}]})";
  }
  ExpectOneLineError(
    { "--out", OwnFile("x.png"), "--segments", OwnFile("bad.json") }, "'opacity': unknown key");
  ExpectOneLineError({ "--out", OwnFile("x.png"), "--labels", OwnFile("none.nrrd"), "--segments",
                       Segments("phantom-vessels") },
    "none.nrrd: no such file");
  // A label map on another grid: an error naming what differs, unless resampling is asked for.
  auto small = vtkSmartPointer<vtkImageData>::New();
  small->SetDimensions(16, 16, 10);
  small->SetSpacing(11.2, 11.2, 25.0);
  small->SetOrigin(-89.25, -110.65, 412.625);
  small->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* p = static_cast<unsigned char*>(small->GetScalarPointer());
  for (vtkIdType i = 0; i < small->GetNumberOfPoints(); ++i)
  {
    p[i] = static_cast<unsigned char>(i % 5);
  }
  const std::string coarse = OwnFile("coarse.mha");
  lumen::WriteLabelMap(small, coarse);
  ExpectOneLineError(
    { "--out", OwnFile("x.png"), "--labels", coarse, "--segments", Segments("phantom-vessels") },
    "dimensions 16x16x10 vs the image's 256x256x200");
  const auto r = lumen::test::RunProgram("lumen-render",
    { "--out", OwnFile("resampled.png"), "--size", "64x64", "--labels", coarse, "--segments",
      Segments("phantom-vessels"), "--resample-labels" });
  EXPECT_EQ(r.ExitCode, 0) << r.Err;
}
