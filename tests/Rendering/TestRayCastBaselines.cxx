// lumen-raycast through the whole pipeline (lumen::RenderScene, as lumen-render renders): its
// agreement with VTK's GPU ray caster, and image regression baselines of the default phantom at
// 301 × 300 with the anterior camera (Elevation −90, Zoom 1.3), each test named after its
// baseline in Testing/Data/Baseline.
#include "lumenBatchRender.h"
#include "lumenBuiltinRenderingMethods.h"
#include "lumenPresetLibrary.h"
#include "lumenRayCastTestScene.h"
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
    lumen::test::DefaultPhantomVolume(), preset, s, lumen::BuiltinRenderingMethods())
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
// (docs/ray-caster-accuracy.md) with margin: mean |diff| < 0.005 (measured 0.0017 to 0.0031), max
// |diff| ≤ 0.35 (measured 0.055 to 0.24) and fewer than 1 % of the pixels off by more than 0.1 in
// any channel (measured 0.10 % to 0.59 %). The differences sit on silhouettes and in the noise
// texture, where the GPU's 8-bit transfer-function textures and its own sampling of the ray differ
// most.
TEST(RayCastAgreement, PhantomCompositeAnteriorMatchesGPU)
{
  ExpectAgreesWithGPU("ct-angio", lumen::test::BaselineSettings(""), 0.005, 0.35, 0.01);
}

TEST(RayCastAgreement, PhantomBoneLateralMatchesGPU)
{
  auto settings = lumen::test::BaselineSettings("");
  settings.Camera.Azimuth = 90;
  ExpectAgreesWithGPU("ct-bone", settings, 0.005, 0.35, 0.01);
}

TEST(RayCastAgreement, PhantomSoftTissueMatchesGPU)
{
  ExpectAgreesWithGPU("ct-soft-tissue", lumen::test::BaselineSettings(""), 0.005, 0.35, 0.01);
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
  EXPECT_EQ(CompareWithBaseline(Render(lumen::test::MinIPTestPreset(), settings)), "");
}

TEST(RayCastBaseline, TestRayCastPhantomAverage)
{
  EXPECT_EQ(CompareWithBaseline(Render(
              lumen::test::AverageTestPreset(), lumen::test::BaselineSettings("lumen-raycast"))),
    "");
}

TEST(RayCastBaseline, TestRayCastPhantomAdditive)
{
  EXPECT_EQ(CompareWithBaseline(Render(
              lumen::test::AdditiveTestPreset(), lumen::test::BaselineSettings("lumen-raycast"))),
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
