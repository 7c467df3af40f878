// The preset format of ARCHITECTURE.md: good files, unknown keys, malformed JSON, bad values.
#include "lumenError.h"
#include "lumenPreset.h"
#include "lumenTestSupport.h"
#include "lumenTextFile.h"
#include "lumenVolumePropertyBuilder.h"

#include <gtest/gtest.h>

#include <vtkColorTransferFunction.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>
#include <vtksys/Directory.hxx>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace
{
const char* Minimal = R"({"color": [[0, 0, 0, 0], [100, 1, 1, 1]], "opacity": [[0, 0], [100, 1]]})";

std::string ErrorOf(const std::string& json)
{
  try
  {
    lumen::ParsePreset(json, "test.json");
  }
  catch (const lumen::Error& e)
  {
    return e.what();
  }
  return "";
}
}

TEST(Preset, ParsesTheArchitectureExample)
{
  const auto p = lumen::ParsePreset(R"({
    "name": "ct-angio",
    "description": "Contrast-filled vessels over soft tissue, bone dimmed",
    "color":   [[-1024, 0, 0, 0], [150, 0.7, 0.1, 0.1], [400, 1, 0.9, 0.8], [3071, 1, 1, 1]],
    "opacity": [[-1024, 0], [150, 0], [250, 0.4], [3071, 0.8]],
    "gradient_opacity": [[0, 0.2], [100, 1]],
    "scalar_opacity_unit_distance": 1.0,
    "shade": true, "ambient": 0.1, "diffuse": 0.5, "specular": 0.4, "specular_power": 20,
    "interpolation": "linear",
    "blend": "composite"
  })",
    "example");
  EXPECT_EQ(p.Name, "ct-angio");
  ASSERT_EQ(p.Color.size(), 4u);
  EXPECT_DOUBLE_EQ(p.Color[1].Value, 150);
  EXPECT_DOUBLE_EQ(p.Color[1].R, 0.7);
  EXPECT_DOUBLE_EQ(p.Color[1].G, 0.1);
  ASSERT_EQ(p.Opacity.size(), 4u);
  EXPECT_DOUBLE_EQ(p.Opacity[2].Alpha, 0.4);
  ASSERT_EQ(p.GradientOpacity.size(), 2u);
  EXPECT_DOUBLE_EQ(p.GradientOpacity[0].Alpha, 0.2);
  EXPECT_TRUE(p.Shade);
  EXPECT_DOUBLE_EQ(p.Diffuse, 0.5);
  EXPECT_DOUBLE_EQ(p.Specular, 0.4);
  EXPECT_DOUBLE_EQ(p.SpecularPower, 20);
  EXPECT_EQ(p.InterpolationMode, lumen::Interpolation::Linear);
  EXPECT_EQ(p.Blend, lumen::BlendMode::Composite);
}

TEST(Preset, OmittedKeysTakeVTKDefaults)
{
  const auto p = lumen::ParsePreset(Minimal, "minimal");
  vtkNew<vtkVolumeProperty> fresh;
  vtkNew<vtkVolumeProperty> applied;
  lumen::ApplyPreset(p, applied);
  EXPECT_DOUBLE_EQ(applied->GetAmbient(), fresh->GetAmbient());
  EXPECT_DOUBLE_EQ(applied->GetDiffuse(), fresh->GetDiffuse());
  EXPECT_DOUBLE_EQ(applied->GetSpecular(), fresh->GetSpecular());
  EXPECT_DOUBLE_EQ(applied->GetSpecularPower(), fresh->GetSpecularPower());
  EXPECT_EQ(applied->GetShade(), fresh->GetShade());
  EXPECT_EQ(applied->GetInterpolationType(), fresh->GetInterpolationType());
  EXPECT_DOUBLE_EQ(applied->GetScalarOpacityUnitDistance(), fresh->GetScalarOpacityUnitDistance());
  EXPECT_FALSE(p.Blend.has_value());
  EXPECT_TRUE(applied->GetDisableGradientOpacity());
}

TEST(Preset, AppliesControlPointsToTheProperty)
{
  const auto p = lumen::ParsePreset(Minimal, "minimal");
  vtkNew<vtkVolumeProperty> property;
  lumen::ApplyPreset(p, property);
  EXPECT_NEAR(property->GetScalarOpacity()->GetValue(50), 0.5, 1e-12);
  double rgb[3];
  property->GetRGBTransferFunction()->GetColor(25, rgb);
  EXPECT_NEAR(rgb[0], 0.25, 1e-6);
}

TEST(Preset, RoundTripsThroughJSON)
{
  auto p = lumen::ParsePreset(Minimal, "minimal");
  p.Name = "round-trip";
  p.GradientOpacity = { { 0, 0.1 }, { 80, 0.9 } };
  p.TransferFunction2D = { { 100, 300, 0, 50, 1, 0, 0, 0.5 } };
  p.Shade = true;
  p.SpecularPower = 42;
  p.Blend = lumen::BlendMode::MinimumIntensity;
  p.InterpolationMode = lumen::Interpolation::Cubic;
  const auto q = lumen::ParsePreset(lumen::WritePreset(p), "written");
  EXPECT_EQ(q.Name, p.Name);
  ASSERT_EQ(q.Color.size(), p.Color.size());
  EXPECT_DOUBLE_EQ(q.Color[1].Value, p.Color[1].Value);
  ASSERT_EQ(q.GradientOpacity.size(), 2u);
  EXPECT_DOUBLE_EQ(q.GradientOpacity[1].Alpha, 0.9);
  ASSERT_EQ(q.TransferFunction2D.size(), 1u);
  EXPECT_DOUBLE_EQ(q.TransferFunction2D[0].ValueMax, 300);
  EXPECT_DOUBLE_EQ(q.TransferFunction2D[0].Alpha, 0.5);
  EXPECT_TRUE(q.Shade);
  EXPECT_DOUBLE_EQ(q.SpecularPower, 42);
  EXPECT_EQ(q.Blend, lumen::BlendMode::MinimumIntensity);
  EXPECT_EQ(q.InterpolationMode, lumen::Interpolation::Cubic);
}

TEST(Preset, EveryShippedPresetParses)
{
  const std::string dir = std::string(LUMEN_SOURCE_DIR) + "/resources/presets";
  vtksys::Directory listing;
  ASSERT_TRUE(listing.Load(dir));
  int count = 0;
  for (unsigned long i = 0; i < listing.GetNumberOfFiles(); ++i)
  {
    const std::string file = listing.GetFile(i);
    if (file.size() > 5 && file.substr(file.size() - 5) == ".json")
    {
      EXPECT_NO_THROW(lumen::ReadPresetFile(dir + "/" + file)) << file;
      const auto p = lumen::ReadPresetFile(dir + "/" + file);
      EXPECT_EQ(p.Name + ".json", file) << "a preset's name is its file name";
      ++count;
    }
  }
  EXPECT_GE(count, 5);
}

TEST(Preset, UnknownKeyIsAnErrorNamingTheKey)
{
  const std::string e =
    ErrorOf(R"({"color": [[0, 0, 0, 0]], "opacity": [[0, 0]], "opactiy_unit": 2})");
  EXPECT_NE(e.find("opactiy_unit"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("test.json"), std::string::npos) << e;
}

TEST(Preset, MalformedJSONIsAnErrorWithItsPosition)
{
  const std::string e = ErrorOf("{\"color\": [[0, 0, 0, 0]]\n \"opacity\": [[0, 0]]}");
  EXPECT_NE(e.find("malformed JSON"), std::string::npos) << e;
  EXPECT_NE(e.find("Line 2"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one line";
  EXPECT_NE(ErrorOf("").find("malformed JSON"), std::string::npos);
  EXPECT_NE(ErrorOf(std::string(Minimal) + " trailing").find("malformed JSON"), std::string::npos);
}

TEST(Preset, DuplicateKeysAreRejected)
{
  EXPECT_NE(ErrorOf(R"({"color": [[0, 0, 0, 0]], "opacity": [[0, 0]], "opacity": [[0, 1]]})"), "");
}

TEST(Preset, BadValuesAreErrorsNamingTheKey)
{
  struct Case
  {
    const char* Json;
    const char* Mentions;
  };
  const Case cases[] = {
    { R"({"color": [[0, 0, 0, 0]], "opacity": [[0, 1.5]]})", "opacity[0]" },
    { R"({"color": [[0, 0, 0]], "opacity": [[0, 1]]})", "color[0]" },
    { R"({"color": [[0, 0, 0, 0], [0, 1, 1, 1]], "opacity": [[0, 1]]})", "increase" },
    { R"({"color": [[0, 0, 0, 0]], "opacity": "none"})", "opacity" },
    { R"({"color": [[0, 0, 0, 0]], "opacity": []})", "opacity" },
    { R"({"opacity": [[0, 1]]})", "color" },
    { R"({"color": [[0, 0, 0, 0]]})", "opacity" },
    { R"({"color": [[0, 0, 0, 0]], "opacity": [[0, 1]], "blend": "maximum"})", "blend" },
    { R"({"color": [[0, 0, 0, 0]], "opacity": [[0, 1]], "interpolation": 1})", "interpolation" },
    { R"({"color": [[0, 0, 0, 0]], "opacity": [[0, 1]], "shade": "yes"})", "shade" },
    { R"({"color": [[0, 0, 0, 0]], "opacity": [[0, 1]], "ambient": 2})", "ambient" },
    { R"({"color": [[0, 0, 0, 0]], "opacity": [[0, 1]], "scalar_opacity_unit_distance": 0})",
      "scalar_opacity_unit_distance" },
    { R"({"color": [[0, 0, 0, 0]], "opacity": [[0, 1]], "gradient_opacity": [[-1, 1]]})",
      "gradient_opacity" },
    { R"({"color": [[0, 0, 0, 0]], "opacity": [[0, 1]], "transfer_function_2d": [{"value": [1, 0],
      "gradient": [0, 1], "color": [1, 1, 1], "opacity": 1}]})",
      "transfer_function_2d[0]" },
    { R"({"color": [[0, 0, 0, 0]], "opacity": [[0, 1]], "transfer_function_2d": [{"value": [0, 1],
      "gradient": [0, 1], "color": [1, 1, 1]}]})",
      "opacity" },
    { R"([1, 2, 3])", "object" },
  };
  for (const auto& c : cases)
  {
    const std::string e = ErrorOf(c.Json);
    EXPECT_NE(e, "") << c.Json;
    EXPECT_NE(e.find(c.Mentions), std::string::npos) << c.Json << " -> " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(Preset, MissingFileIsAnErrorNamingIt)
{
  try
  {
    lumen::ReadPresetFile("/nonexistent/preset.json");
    FAIL() << "no error";
  }
  catch (const lumen::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/preset.json"), std::string::npos);
  }
}

TEST(Preset, FeaturesVTKPropertiesCannotHoldAreRefusedNotDropped)
{
  auto p = lumen::ParsePreset(Minimal, "minimal");
  vtkNew<vtkVolumeProperty> property;
  p.InterpolationMode = lumen::Interpolation::Cubic;
  EXPECT_THROW(lumen::ApplyPreset(p, property), lumen::Error);
}

TEST(Preset, A2DTransferFunctionBecomesTheProperty2DTable)
{
  auto p = lumen::ParsePreset(Minimal, "minimal");
  p.TransferFunction2D = { { 100, 300, 10, 50, 1, 0, 0, 0.5 }, { 200, 400, 0, 20, 0, 0, 1, 0.25 } };
  vtkNew<vtkVolumeProperty> property;
  lumen::ApplyPreset(p, property);
  EXPECT_EQ(property->GetTransferFunctionMode(), vtkVolumeProperty::TF_2D);
  vtkImageData* table = property->GetTransferFunction2D();
  ASSERT_NE(table, nullptr);
  EXPECT_DOUBLE_EQ(table->GetOrigin()[0], 100);
  // Texel at value 150, gradient 30: inside the first region only.
  const double* o = table->GetOrigin();
  const double* s = table->GetSpacing();
  const int i = static_cast<int>(std::lround((150 - o[0]) / s[0]));
  const int j = static_cast<int>(std::lround((30 - o[1]) / s[1]));
  EXPECT_FLOAT_EQ(table->GetScalarComponentAsFloat(i, j, 0, 0), 1.f);
  EXPECT_FLOAT_EQ(table->GetScalarComponentAsFloat(i, j, 0, 3), 0.5f);
  // Value 350, gradient 10: the second region only.
  const int i2 = static_cast<int>(std::lround((350 - o[0]) / s[0]));
  const int j2 = static_cast<int>(std::lround((10 - o[1]) / s[1]));
  EXPECT_FLOAT_EQ(table->GetScalarComponentAsFloat(i2, j2, 0, 2), 1.f);
  EXPECT_FLOAT_EQ(table->GetScalarComponentAsFloat(i2, j2, 0, 3), 0.25f);
  // Value 150, gradient 5: in neither region.
  const int j3 = static_cast<int>(std::lround((5 - o[1]) / s[1]));
  EXPECT_FLOAT_EQ(table->GetScalarComponentAsFloat(i, j3, 0, 3), 0.f);
}

TEST(Preset, IsoContourOpacity)
{
  const auto p = lumen::ParsePreset(R"({"color": [[0, 0, 0, 0], [100, 1, 1, 1]],
    "opacity": [[0, 0], [100, 1]], "iso_contour": {"value": 40, "opacity": 0.8, "radius": 2}})",
    "levoy");
  ASSERT_TRUE(p.IsoContour.has_value());
  EXPECT_DOUBLE_EQ(p.IsoContour->Value, 40);
  EXPECT_DOUBLE_EQ(p.IsoContour->Opacity, 0.8);
  EXPECT_DOUBLE_EQ(p.IsoContour->Radius, 2);
  const auto q = lumen::ParsePreset(lumen::WritePreset(p), "written");
  ASSERT_TRUE(q.IsoContour.has_value());
  EXPECT_DOUBLE_EQ(q.IsoContour->Radius, 2);
  EXPECT_NE(ErrorOf(R"({"color": [[0, 0, 0, 0]], "opacity": [[0, 0]],
    "iso_contour": {"value": 40, "opacity": 0.8}})")
              .find("radius"),
    std::string::npos);
  EXPECT_NE(ErrorOf(R"({"color": [[0, 0, 0, 0]], "opacity": [[0, 0]],
    "iso_contour": {"value": 40, "opacity": 2, "radius": 1}})")
              .find("opacity"),
    std::string::npos);
  EXPECT_NE(ErrorOf(R"({"color": [[0, 0, 0, 0]], "opacity": [[0, 0]],
    "iso_contour": {"value": 40, "opacity": 1, "radius": 1, "width": 3}})")
              .find("width"),
    std::string::npos);
}

// Bounded reads and parses (issue 16): what a preset file may be, how large, how many control
// points, how deep; every refusal one line naming the file.
namespace
{
// A path for this test's own files, in the build tree's temporary folder.
std::string TestPath(const std::string& suffix)
{
  return lumen::test::OutputDirectory() + "/" + lumen::test::CurrentTestName() + "-" +
    std::to_string(::getpid()) + suffix;
}

std::string ReadError(const std::string& path)
{
  try
  {
    lumen::ReadPresetFile(path);
  }
  catch (const lumen::Error& e)
  {
    return e.what();
  }
  return "";
}

// A preset of `n` opacity, `g` gradient-opacity and `c` colour points, values 0, 1, 2, ...
std::string PresetText(size_t c, size_t n, size_t g)
{
  std::string text = "{\"color\": [";
  for (size_t i = 0; i < c; ++i)
  {
    text += (i ? ",[" : "[") + std::to_string(i) + ",0.5,0.25,1]";
  }
  text += "], \"opacity\": [";
  for (size_t i = 0; i < n; ++i)
  {
    text += (i ? ",[" : "[") + std::to_string(i) + (i % 2 ? ",1]" : ",0.25]");
  }
  text += "]";
  if (g)
  {
    text += ", \"gradient_opacity\": [";
    for (size_t i = 0; i < g; ++i)
    {
      text += (i ? ",[" : "[") + std::to_string(i) + (i % 3 ? ",0.5]" : ",0]");
    }
    text += "]";
  }
  return text + "}";
}

void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
}
}

TEST(PresetLimits, OnlyRegularFilesAreRead)
{
  const std::string fifo = TestPath(".fifo");
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // No writer: reading would block forever; the refusal comes at once.
  const std::string e = ReadError(fifo);
  EXPECT_NE(e.find("preset " + fifo + ": not a regular file (a FIFO)"), std::string::npos) << e;
  ::unlink(fifo.c_str());

  const std::string zero = ReadError("/dev/zero");
  EXPECT_NE(zero.find("/dev/zero: not a regular file (a character device)"), std::string::npos)
    << zero;
  const std::string dir = ReadError(lumen::test::OutputDirectory());
  EXPECT_NE(dir.find(": not a regular file (a directory)"), std::string::npos) << dir;
  for (const std::string& m : { e, zero, dir })
  {
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(PresetLimits, FilesOverTheSizeLimitAreRefused)
{
  // Sparse: its size says 17 MiB, nothing is written or read.
  const std::string big = TestPath(".json");
  WriteText(big, "");
  ASSERT_EQ(::truncate(big.c_str(), 17 << 20), 0);
  const std::string e = ReadError(big);
  EXPECT_NE(e.find("preset " + big + ": larger than the 16 MiB limit"), std::string::npos) << e;
  ::unlink(big.c_str());

  // The text itself, as ParsePreset (the fuzzers' entry point) gets it.
  const std::string text = std::string(lumen::MaximumPresetBytes + 1, ' ');
  EXPECT_NE(ErrorOf(text).find("test.json: text:"), std::string::npos) << ErrorOf(text);
}

// Files that report size 0 (/proc) are bounded while they are read, not only by their size.
TEST(PresetLimits, TheLimitHoldsWhileReading)
{
  struct stat info;
  ASSERT_EQ(::stat("/proc/self/status", &info), 0);
  ASSERT_EQ(info.st_size, 0) << "a file whose size says nothing of its content";
  try
  {
    lumen::ReadTextFile("/proc/self/status", "preset", 64);
    FAIL() << "no error";
  }
  catch (const lumen::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("/proc/self/status: larger than the 64 bytes limit"),
      std::string::npos)
      << e.what();
  }
  EXPECT_GT(lumen::ReadTextFile("/proc/self/status", "preset").size(), 64u);
}

TEST(PresetLimits, ControlPointsBeyondTheLimitAreRefused)
{
  const std::string opacity = ErrorOf(PresetText(2, lumen::MaximumOpacityPoints + 1, 0));
  EXPECT_NE(opacity.find("test.json: opacity: 65537 control points; a transfer function takes "
                         "at most 65536"),
    std::string::npos)
    << opacity;
  const std::string gradient = ErrorOf(PresetText(2, 2, lumen::MaximumOpacityPoints + 1));
  EXPECT_NE(gradient.find("gradient_opacity: 65537 control points"), std::string::npos) << gradient;
  const std::string color = ErrorOf(PresetText(lumen::MaximumColorPoints + 1, 2, 0));
  EXPECT_NE(color.find("color: 4097 control points; a transfer function takes at most 4096"),
    std::string::npos)
    << color;
  std::string regions =
    R"({"color": [[0, 0, 0, 0]], "opacity": [[0, 1]], "transfer_function_2d": [)";
  for (size_t i = 0; i <= lumen::MaximumTransferFunction2DRegions; ++i)
  {
    regions += std::string(i ? "," : "") +
      R"({"value": [0, 1], "gradient": [0, 1], "color": [1, 1, 1], "opacity": 1})";
  }
  const std::string tf2d = ErrorOf(regions + "]}");
  EXPECT_NE(tf2d.find("transfer_function_2d: 1025 regions"), std::string::npos) << tf2d;
}

// At the limits a preset builds its functions in one sort each (VTK's AddPoint sorts every node
// per point: minutes here): the nodes are the points, and the function interpolates them.
TEST(PresetLimits, APresetAtTheLimitsBuildsItsFunctions)
{
  const auto p = lumen::ParsePreset(
    PresetText(lumen::MaximumColorPoints, lumen::MaximumOpacityPoints, lumen::MaximumOpacityPoints),
    "big.json");
  vtkNew<vtkVolumeProperty> property;
  lumen::ApplyPreset(p, property);
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
  vtkPiecewiseFunction* gradient = property->GetGradientOpacity();
  ASSERT_EQ(opacity->GetSize(), static_cast<int>(lumen::MaximumOpacityPoints));
  ASSERT_EQ(gradient->GetSize(), static_cast<int>(lumen::MaximumOpacityPoints));
  ASSERT_EQ(
    property->GetRGBTransferFunction()->GetSize(), static_cast<int>(lumen::MaximumColorPoints));
  for (int i = 0; i < opacity->GetSize(); i += 997)
  {
    double node[4];
    opacity->GetNodeValue(i, node);
    EXPECT_EQ(node[0], p.Opacity[i].Value);
    EXPECT_EQ(node[1], p.Opacity[i].Alpha);
    EXPECT_EQ(node[2], 0.5);
    EXPECT_EQ(node[3], 0.0);
    gradient->GetNodeValue(i, node);
    EXPECT_EQ(node[1], p.GradientOpacity[i].Alpha);
    if (i + 1 < opacity->GetSize())
    {
      EXPECT_DOUBLE_EQ(
        opacity->GetValue(i + 0.5), 0.5 * (p.Opacity[i].Alpha + p.Opacity[i + 1].Alpha));
    }
  }
}

// The functions ApplyPreset builds are those of VTK's AddPoint one point at a time, value for
// value, on random presets: unsorted and with repeated values (which a parsed preset never has,
// but a preset made in code may), where AddPoint keeps the last point of a value.
TEST(PresetLimits, FunctionsEqualPointByPointInsertion)
{
  std::mt19937 random(16);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 4; ++trial)
  {
    lumen::Preset p = lumen::ParsePreset(Minimal, "minimal");
    p.Opacity.clear();
    for (int i = 0; i < 1500; ++i)
    {
      const double value =
        trial % 2 ? std::floor(400 * unit(random)) - 100 : 1000 * unit(random) - 200;
      p.Opacity.push_back({ value, unit(random) });
    }
    if (trial >= 2)
    {
      std::sort(p.Opacity.begin(), p.Opacity.end(),
        [](const lumen::OpacityPoint& a, const lumen::OpacityPoint& b)
        { return a.Value < b.Value; });
    }
    p.GradientOpacity = p.Opacity;
    for (auto& g : p.GradientOpacity)
    {
      g.Value = std::abs(g.Value);
    }
    vtkNew<vtkVolumeProperty> property;
    lumen::ApplyPreset(p, property);
    for (const bool isGradient : { false, true })
    {
      const auto& points = isGradient ? p.GradientOpacity : p.Opacity;
      vtkNew<vtkPiecewiseFunction> reference;
      for (const auto& o : points)
      {
        reference->AddPoint(o.Value, o.Alpha);
      }
      vtkPiecewiseFunction* built =
        isGradient ? property->GetGradientOpacity() : property->GetScalarOpacity();
      ASSERT_EQ(built->GetSize(), reference->GetSize()) << trial;
      for (int i = 0; i < reference->GetSize(); ++i)
      {
        double a[4], b[4];
        built->GetNodeValue(i, a);
        reference->GetNodeValue(i, b);
        for (int c = 0; c < 4; ++c)
        {
          ASSERT_EQ(a[c], b[c]) << "trial " << trial << " node " << i;
        }
      }
      EXPECT_EQ(built->GetRange()[0], reference->GetRange()[0]);
      EXPECT_EQ(built->GetRange()[1], reference->GetRange()[1]);
      double x[2];
      reference->GetRange(x);
      std::vector<double> ta(4099), tb(4099);
      built->GetTable(x[0] - 10, x[1] + 10, 4099, ta.data());
      reference->GetTable(x[0] - 10, x[1] + 10, 4099, tb.data());
      EXPECT_EQ(ta, tb) << trial;
    }
  }
}

// jsoncpp throws past 1000 levels of nesting; the error names the preset, in one line.
TEST(PresetLimits, DeepNestingIsAnErrorNamingThePreset)
{
  const std::string deep = std::string(5000, '[') + std::string(5000, ']');
  const std::string e = ErrorOf(deep);
  EXPECT_NE(e.find("preset test.json: malformed JSON:"), std::string::npos) << e;
  EXPECT_NE(e.find("nested deeper than 1000 levels"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  const std::string inKey = ErrorOf(R"({"color": [[0, 0, 0, 0]], "opacity": )" +
    std::string(2000, '[') + std::string(2000, ']') + "}");
  EXPECT_NE(inKey.find("preset test.json: malformed JSON:"), std::string::npos) << inKey;

  const std::string path = TestPath(".json");
  WriteText(path, deep);
  EXPECT_NE(ReadError(path).find("preset " + path + ": malformed JSON"), std::string::npos)
    << ReadError(path);
  ::unlink(path.c_str());
}
