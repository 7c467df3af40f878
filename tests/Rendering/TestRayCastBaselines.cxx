// lumen-raycast through the whole pipeline (lumen::RenderScene, as lumen-render renders): its
// agreement with VTK's GPU ray caster, and image regression baselines of the default phantom at
// 301 × 300 with the anterior camera (Elevation −90, Zoom 1.3), each test named after its
// baseline in Testing/Data/Baseline.
#include "lumenBatchRender.h"
#include "lumenBuiltinRenderingMethods.h"
#include "lumenPresetLibrary.h"
#include "lumenRayCastTestScene.h"
#include "lumenScenePhantoms.h"
#include "lumenScenePresets.h"
#include "lumenTestSupport.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace
{
vtkSmartPointer<vtkImageData> Render(const lumen::Preset& preset, const lumen::RenderSettings& s)
{
  lumen::test::EnsureDisplay();
  return lumen::RenderScene(
    lumen::scenes::SharedPhantom().Image, preset, s, lumen::BuiltinRenderingMethods())
    .Image;
}

vtkSmartPointer<vtkImageData> Render(const std::string& preset, const lumen::RenderSettings& s)
{
  return Render(lumen::PresetLibrary().Load(preset), s);
}

std::string CompareWithBaseline(vtkImageData* image)
{
  return lumen::test::CompareWithBaseline(image, lumen::test::CurrentTestName());
}

// Mean and maximum absolute difference per RGB channel, in [0, 1].
struct ChannelDifference
{
  std::array<double, 3> Mean{ { 0, 0, 0 } };
  std::array<double, 3> Max{ { 0, 0, 0 } };
  double FractionAbove = 0.0; // pixels with any channel differing by more than 0.1
};

ChannelDifference Difference(vtkImageData* a, vtkImageData* b)
{
  ChannelDifference d;
  const auto* pa = static_cast<const unsigned char*>(a->GetScalarPointer());
  const auto* pb = static_cast<const unsigned char*>(b->GetScalarPointer());
  const vtkIdType n = a->GetNumberOfPoints();
  vtkIdType above = 0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    bool far = false;
    for (int c = 0; c < 3; ++c)
    {
      const double e = std::abs(pa[3 * p + c] - pb[3 * p + c]) / 255.0;
      d.Mean[c] += e;
      d.Max[c] = std::max(d.Max[c], e);
      far = far || e > 0.1;
    }
    above += far;
  }
  for (double& m : d.Mean)
  {
    m /= static_cast<double>(n);
  }
  d.FractionAbove = static_cast<double>(above) / static_cast<double>(n);
  return d;
}

// lumen-raycast against vtk-gpu at the same sample distance (half the smallest spacing).
void ExpectAgreesWithGPU(const std::string& preset, lumen::RenderSettings settings,
  double meanTolerance, double maxTolerance, double fractionTolerance)
{
  settings.Mapper = "lumen-raycast";
  const auto lumenImage = Render(preset, settings);
  settings.Mapper = "vtk-gpu";
  const auto gpuImage = Render(preset, settings);
  const std::string stem = lumen::test::OutputDirectory() + "/" + lumen::test::CurrentTestName();
  lumen::WritePNG(lumenImage, stem + "-lumen-raycast.png");
  lumen::WritePNG(gpuImage, stem + "-vtk-gpu.png");
  const auto d = Difference(lumenImage, gpuImage);
  const char* channel[3] = { "R", "G", "B" };
  for (int c = 0; c < 3; ++c)
  {
    lumen::test::ReportMeasured(
      lumen::test::CurrentTestName() + " mean |diff| " + channel[c], d.Mean[c]);
    lumen::test::ReportMeasured(
      lumen::test::CurrentTestName() + " max |diff| " + channel[c], d.Max[c]);
    EXPECT_LT(d.Mean[c], meanTolerance) << channel[c];
    EXPECT_LE(d.Max[c], maxTolerance) << channel[c];
  }
  lumen::test::ReportMeasured(
    lumen::test::CurrentTestName() + " fraction of pixels > 0.1", d.FractionAbove);
  EXPECT_LT(d.FractionAbove, fractionTolerance);
}
}

// Tolerances per channel, in [0, 1], on llvmpipe, from the measurements
// (docs/ray-caster-accuracy.md) with margin: mean |diff| < 0.003 (measured 0.00023 to 0.0014),
// max |diff| ≤ 0.2 (measured 0.008 to 0.11) and fewer than 0.2 % of the pixels off by more than
// 0.1 in any channel (measured 0 to 0.009 %). The differences sit on silhouettes and in the noise
// texture, where the GPU's 8-bit transfer-function textures and its own sampling of the ray differ
// most.
TEST(RayCastAgreement, PhantomCompositeAnteriorMatchesGPU)
{
  ExpectAgreesWithGPU("ct-angio", lumen::test::BaselineSettings(""), 0.003, 0.2, 0.002);
}

TEST(RayCastAgreement, PhantomBoneLateralMatchesGPU)
{
  auto settings = lumen::test::BaselineSettings("");
  settings.Camera.Azimuth = 90;
  ExpectAgreesWithGPU("ct-bone", settings, 0.003, 0.2, 0.002);
}

TEST(RayCastAgreement, PhantomSoftTissueMatchesGPU)
{
  ExpectAgreesWithGPU("ct-soft-tissue", lumen::test::BaselineSettings(""), 0.003, 0.2, 0.002);
}

namespace
{
// The intensity-weighted centre, in pixels, of the image's red channel over columns [x0, x1).
std::array<double, 2> Centroid(vtkImageData* image, int x0, int x1)
{
  int dims[3];
  image->GetDimensions(dims);
  double sx = 0, sy = 0, sum = 0;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      const double v = *static_cast<const unsigned char*>(image->GetScalarPointer(x, y, 0));
      sx += v * x;
      sy += v * y;
      sum += v;
    }
  }
  return { { sum > 0 ? sx / sum : -1.0, sum > 0 ? sy / sum : -1.0 } };
}
}

// Each image pixel shows the ray cast through its centre: two one-voxel lines seen end-on land
// where vtk-gpu draws them, within 0.05 pixel (measured: 0.017 at most). (VTK's
// vtkRayCastImageDisplayHelper maps the first and last texel centres onto the viewport's edges,
// which stretched the image by W/(W − 1) and moved these spots by 0.11 and 0.19 pixel.)
TEST(RayCastAgreement, ImagePixelsLandWhereTheirRaysWereCast)
{
  auto volume =
    lumen::scenes::MakeVolume({ 32, 32, 32 }, { 1, 1, 1 }, { 0, 0, 0 }, VTK_UNSIGNED_CHAR,
      [](int i, int j, int)
      { return (i == 10 && j == 20) ? 255.0 : (i == 25 && j == 5 ? 200.0 : 0.0); });
  auto preset = lumen::PresetLibrary().Load("mip");
  preset.InterpolationMode = lumen::Interpolation::Nearest;
  lumen::RenderSettings settings;
  settings.Size = { { 64, 64 } };
  settings.Camera.Parallel = true;
  settings.SampleDistance = 0.25;
  std::array<std::array<double, 2>, 2> spots[2];
  int m = 0;
  for (const char* mapper : { "lumen-raycast", "vtk-gpu" })
  {
    settings.Mapper = mapper;
    lumen::test::EnsureDisplay();
    auto image =
      lumen::RenderScene(volume, preset, settings, lumen::BuiltinRenderingMethods()).Image;
    spots[m][0] = Centroid(image, 0, 32);
    spots[m][1] = Centroid(image, 32, 64);
    ++m;
  }
  for (int s = 0; s < 2; ++s)
  {
    ASSERT_GE(spots[1][s][0], 0.0) << "vtk-gpu shows spot " << s;
    for (int a = 0; a < 2; ++a)
    {
      EXPECT_NEAR(spots[0][s][a], spots[1][s][a], 0.05) << "spot " << s << " axis " << a;
    }
  }
}

TEST(RayCastBaseline, TestRayCastPhantomComposite)
{
  EXPECT_EQ(
    CompareWithBaseline(Render("ct-angio", lumen::test::BaselineSettings("lumen-raycast"))), "");
}

TEST(RayCastBaseline, TestRayCastPhantomMIP)
{
  EXPECT_EQ(CompareWithBaseline(Render("mip", lumen::test::BaselineSettings("lumen-raycast"))), "");
}

// Every anterior ray leaves the body through air, so the minimum is viewed axially (Elevation 0),
// where the rays inside the body stay in it.
TEST(RayCastBaseline, TestRayCastPhantomMinIP)
{
  auto settings = lumen::test::BaselineSettings("lumen-raycast");
  settings.Camera.Elevation = 0;
  EXPECT_EQ(CompareWithBaseline(Render(lumen::scenes::PhantomMinIPPreset(), settings)), "");
}

TEST(RayCastBaseline, TestRayCastPhantomAverage)
{
  EXPECT_EQ(CompareWithBaseline(Render(lumen::scenes::PhantomAveragePreset(),
              lumen::test::BaselineSettings("lumen-raycast"))),
    "");
}

TEST(RayCastBaseline, TestRayCastPhantomAdditive)
{
  EXPECT_EQ(CompareWithBaseline(Render(lumen::scenes::PhantomAdditivePreset(),
              lumen::test::BaselineSettings("lumen-raycast"))),
    "");
}

TEST(RayCastBaseline, TestRayCastPhantomIsoSurface)
{
  auto settings = lumen::test::BaselineSettings("lumen-raycast");
  settings.Blend = lumen::BlendMode::IsoSurface;
  settings.IsoValue = 250.0;
  EXPECT_EQ(CompareWithBaseline(Render("ct-angio", settings)), "");
}

TEST(RayCastBaseline, TestRayCastPhantomNearest)
{
  auto settings = lumen::test::BaselineSettings("lumen-raycast");
  settings.InterpolationMode = lumen::Interpolation::Nearest;
  EXPECT_EQ(CompareWithBaseline(Render("ct-angio", settings)), "");
}

TEST(RayCastBaseline, TestRayCastPhantomCubic)
{
  auto settings = lumen::test::BaselineSettings("lumen-raycast");
  settings.InterpolationMode = lumen::Interpolation::Cubic;
  EXPECT_EQ(CompareWithBaseline(Render("ct-angio", settings)), "");
}

TEST(RayCastBaseline, TestRayCastPhantomPreClassification)
{
  auto settings = lumen::test::BaselineSettings("lumen-raycast");
  settings.ClassificationMode = lumen::Classification::Pre;
  EXPECT_EQ(CompareWithBaseline(Render("ct-angio", settings)), "");
}

TEST(RayCastBaseline, TestRayCastPhantomForwardGradient)
{
  auto settings = lumen::test::BaselineSettings("lumen-raycast");
  settings.Gradient = lumen::GradientMode::Forward;
  EXPECT_EQ(CompareWithBaseline(Render("ct-angio", settings)), "");
}
