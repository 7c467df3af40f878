// lumen-render as users drive it: exit status, the one-line error, and the image it writes.
#include "lumenTestSupport.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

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
