// lumen-render's command line, parsed in process.
#include "lumenError.h"
#include "lumenRenderArguments.h"

#include <gtest/gtest.h>

namespace
{
std::string ErrorOf(const std::vector<std::string>& args)
{
  try
  {
    lumen::ParseRenderArguments(args);
  }
  catch (const lumen::Error& e)
  {
    return e.what();
  }
  return "";
}
}

TEST(RenderArguments, EveryOptionOfTheContract)
{
  const auto parsed = lumen::ParseRenderArguments({ "--input", "a.vti", "--out", "x.png", "--size",
    "301x300", "--mapper", "vtk-fixed", "--preset", "mip", "--blend", "isosurface", "--iso",
    "-12.5", "--sample-distance", "0.25", "--interpolation", "nearest", "--classification", "post",
    "--no-shade", "--gradient", "central", "--azimuth", "30", "--elevation", "-90", "--zoom", "1.5",
    "--parallel", "--background", "0.1,0.2,1", "--frames", "12" });
  const auto& s = parsed.Settings;
  EXPECT_EQ(s.Input, "a.vti");
  EXPECT_EQ(s.Output, "x.png");
  EXPECT_EQ(s.Size[0], 301);
  EXPECT_EQ(s.Size[1], 300);
  EXPECT_EQ(s.Mapper, "vtk-fixed");
  EXPECT_EQ(s.PresetName, "mip");
  EXPECT_EQ(s.Blend, lumen::BlendMode::IsoSurface);
  EXPECT_DOUBLE_EQ(*s.IsoValue, -12.5);
  EXPECT_DOUBLE_EQ(*s.SampleDistance, 0.25);
  EXPECT_EQ(s.InterpolationMode, lumen::Interpolation::Nearest);
  EXPECT_EQ(s.ClassificationMode, lumen::Classification::Post);
  EXPECT_EQ(s.Shade, false);
  EXPECT_EQ(s.Gradient, lumen::GradientMode::Central);
  EXPECT_DOUBLE_EQ(s.Camera.Azimuth, 30);
  EXPECT_DOUBLE_EQ(s.Camera.Elevation, -90);
  EXPECT_DOUBLE_EQ(s.Camera.Zoom, 1.5);
  EXPECT_TRUE(s.Camera.Parallel);
  EXPECT_DOUBLE_EQ(s.Background[1], 0.2);
  EXPECT_EQ(s.Frames, 12);
}

TEST(RenderArguments, DefaultsWithOnlyAnOutput)
{
  const auto s = lumen::ParseRenderArguments({ "--out", "x.png" }).Settings;
  EXPECT_TRUE(s.Input.empty()) << "the phantom";
  EXPECT_EQ(s.Size[0], 512);
  EXPECT_EQ(s.Size[1], 512);
  EXPECT_FALSE(s.Blend.has_value());
  EXPECT_FALSE(s.SampleDistance.has_value());
  EXPECT_FALSE(s.Shade.has_value());
  EXPECT_EQ(s.Frames, 0);
}

TEST(RenderArguments, HelpAndListsNeedNoOutput)
{
  EXPECT_TRUE(lumen::ParseRenderArguments({ "--help" }).Help);
  EXPECT_TRUE(lumen::ParseRenderArguments({ "--list-mappers" }).ListMappers);
  EXPECT_TRUE(lumen::ParseRenderArguments({ "--list-presets" }).ListPresets);
  EXPECT_NO_THROW(lumen::ParseRenderArguments({ "--frames", "4" }));
  EXPECT_NE(lumen::RenderUsage().find("--sample-distance"), std::string::npos);
}

TEST(RenderArguments, BadInputIsAnErrorNamingTheOptionAndValue)
{
  struct Case
  {
    std::vector<std::string> Args;
    const char* Mentions;
  };
  const Case cases[] = {
    { {}, "--out" },
    { { "--out", "x.png", "--bogus" }, "--bogus" },
    { { "--out" }, "--out: missing value" },
    { { "--out", "x.jpg" }, "x.jpg" },
    { { "--out", "x.png", "--size", "512" }, "512" },
    { { "--out", "x.png", "--size", "0x10" }, "--size" },
    { { "--out", "x.png", "--size", "100000x10" }, "--size" },
    { { "--out", "x.png", "--size", "axb" }, "axb" },
    { { "--out", "x.png", "--blend", "maximum" }, "maximum" },
    { { "--out", "x.png", "--interpolation", "bicubic" }, "bicubic" },
    { { "--out", "x.png", "--classification", "during" }, "during" },
    { { "--out", "x.png", "--gradient", "sobel" }, "sobel" },
    { { "--out", "x.png", "--sample-distance", "0" }, "--sample-distance" },
    { { "--out", "x.png", "--sample-distance", "-1" }, "--sample-distance" },
    { { "--out", "x.png", "--sample-distance", "nan" }, "nan" },
    { { "--out", "x.png", "--sample-distance", "1e999" }, "1e999" },
    { { "--out", "x.png", "--zoom", "0" }, "--zoom" },
    { { "--out", "x.png", "--zoom", "fast" }, "fast" },
    { { "--out", "x.png", "--azimuth", "inf" }, "--azimuth" },
    { { "--out", "x.png", "--iso", "12abc" }, "12abc" },
    { { "--out", "x.png", "--background", "1,1" }, "--background" },
    { { "--out", "x.png", "--background", "1,1,2" }, "--background" },
    { { "--out", "x.png", "--frames", "0" }, "--frames" },
    { { "--out", "x.png", "--frames", "2.5" }, "2.5" },
    { { "--out", "x.png", "--phantom", "--input", "a.vti" }, "--phantom" },
    { { "--out", "x.png", "--input", "--size" }, "--input: missing value" },
  };
  for (const auto& c : cases)
  {
    const std::string e = ErrorOf(c.Args);
    std::string joined;
    for (const auto& a : c.Args)
    {
      joined += a + " ";
    }
    EXPECT_NE(e, "") << joined;
    EXPECT_NE(e.find(c.Mentions), std::string::npos) << joined << "-> " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(RenderArguments, LumenExtensions)
{
  const auto s =
    lumen::ParseRenderArguments({ "--out", "x.png", "--image-sample-distance", "2", "--jitter",
                                  "--early-termination", "0.9", "--back-to-front" })
      .Settings;
  EXPECT_EQ(s.ImageSampleDistance, 2);
  EXPECT_TRUE(s.Jitter);
  EXPECT_DOUBLE_EQ(*s.EarlyTermination, 0.9);
  EXPECT_TRUE(s.BackToFront);
  EXPECT_NE(ErrorOf({ "--out", "x.png", "--image-sample-distance", "0" }), "");
  EXPECT_NE(ErrorOf({ "--out", "x.png", "--image-sample-distance", "17" }), "");
  EXPECT_NE(ErrorOf({ "--out", "x.png", "--early-termination", "0.3" }), "");
}

TEST(RenderArguments, TextureSlicingOptions)
{
  const auto s = lumen::ParseRenderArguments(
    { "--out", "x.png", "--mapper", "lumen-slice3d", "--slices", "300", "--pre-integration" })
                   .Settings;
  ASSERT_TRUE(s.Slices.has_value());
  EXPECT_EQ(*s.Slices, 300);
  EXPECT_TRUE(s.PreIntegration);
  EXPECT_TRUE(s.OpacityCorrection);
  const auto off =
    lumen::ParseRenderArguments({ "--out", "x.png", "--no-opacity-correction" }).Settings;
  EXPECT_FALSE(off.OpacityCorrection);
  EXPECT_FALSE(off.Slices.has_value());
  EXPECT_FALSE(off.PreIntegration);
  EXPECT_NE(ErrorOf({ "--out", "x.png", "--slices", "0" }).find("--slices"), std::string::npos);
  EXPECT_NE(ErrorOf({ "--out", "x.png", "--slices", "16385" }), "");
  EXPECT_NE(ErrorOf({ "--out", "x.png", "--slices", "many" }), "");
}

TEST(RenderArguments, LabelsAndSegments)
{
  const auto a = lumen::ParseRenderArguments({ "--out", "x.png", "--input", "ct.nrrd", "--labels",
    "labels.nrrd", "--segments", "segments.json", "--resample-labels" });
  EXPECT_EQ(a.Settings.Labels, "labels.nrrd");
  EXPECT_EQ(a.Settings.Segments, "segments.json");
  EXPECT_TRUE(a.Settings.ResampleLabels);
  // The phantom brings its own labels.
  const auto p = lumen::ParseRenderArguments({ "--out", "x.png", "--segments", "s.json" });
  EXPECT_EQ(p.Settings.Segments, "s.json");
  EXPECT_TRUE(p.Settings.Labels.empty());
  EXPECT_FALSE(p.Settings.ResampleLabels);
  auto error = [](const std::vector<std::string>& args)
  {
    try
    {
      lumen::ParseRenderArguments(args);
    }
    catch (const lumen::Error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error({ "--out", "x.png", "--labels", "l.nrrd" }).find("--labels: needs --segments"),
    std::string::npos);
  EXPECT_NE(error({ "--out", "x.png", "--input", "ct.nrrd", "--segments", "s.json" })
              .find("--segments: needs --labels"),
    std::string::npos);
  EXPECT_NE(
    error({ "--out", "x.png", "--resample-labels" }).find("--resample-labels"), std::string::npos);
  EXPECT_NE(
    error({ "--out", "x.png", "--labels" }).find("--labels: missing value"), std::string::npos);
}
