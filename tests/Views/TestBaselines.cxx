// Image regression tests, VTK style: each test renders a scene at a fixed odd size and camera,
// without multisampling, and compares it with Testing/Data/Baseline/<TestName>.png.
#include "lumenBatchRender.h"
#include "lumenBuiltinRenderingMethods.h"
#include "lumenPresetLibrary.h"
#include "lumenScenePhantoms.h"
#include "lumenSliceScene.h"
#include "lumenTestSupport.h"
#include "lumenVolumeFileReader.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>

namespace
{
lumen::RenderSettings Anterior(const std::string& mapper, const std::string& preset)
{
  lumen::RenderSettings s = lumen::test::BaselineSettings(mapper);
  s.PresetName = preset;
  return s;
}

vtkSmartPointer<vtkImageData> Render(vtkImageData* volume, const lumen::RenderSettings& s)
{
  lumen::test::EnsureDisplay();
  const auto preset = lumen::PresetLibrary().Load(s.PresetName);
  return lumen::RenderScene(volume, preset, s, lumen::BuiltinRenderingMethods()).Image;
}

// Fraction of pixels brighter than `threshold` in their red channel.
double Coverage(vtkImageData* image, int threshold)
{
  const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer());
  const vtkIdType n = image->GetNumberOfPoints();
  vtkIdType lit = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    lit += p[3 * i] > threshold;
  }
  return static_cast<double>(lit) / n;
}

vtkSmartPointer<vtkImageData> RenderSlice(lumen::SliceOrientation orientation)
{
  lumen::test::EnsureDisplay();
  lumen::SliceScene scene(orientation);
  scene.SetImage(lumen::scenes::SharedPhantom().Image);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(301, 300);
  window->AddRenderer(scene.GetRenderer());
  window->Render();
  return lumen::CaptureWindow(window);
}
}

TEST(Baseline, TestPhantomGPUComposite)
{
  EXPECT_EQ(lumen::test::CompareWithBaseline(
              Render(lumen::scenes::SharedPhantom().Image, Anterior("vtk-gpu", "ct-angio")),
              lumen::test::CurrentTestName()),
    "");
}

TEST(Baseline, TestPhantomGPUMIP)
{
  EXPECT_EQ(lumen::test::CompareWithBaseline(
              Render(lumen::scenes::SharedPhantom().Image, Anterior("vtk-gpu", "mip")),
              lumen::test::CurrentTestName()),
    "");
}

TEST(Baseline, TestPhantomFixedComposite)
{
  EXPECT_EQ(lumen::test::CompareWithBaseline(
              Render(lumen::scenes::SharedPhantom().Image, Anterior("vtk-fixed", "ct-angio")),
              lumen::test::CurrentTestName()),
    "");
}

TEST(Baseline, TestPhantomFixedMIP)
{
  EXPECT_EQ(lumen::test::CompareWithBaseline(
              Render(lumen::scenes::SharedPhantom().Image, Anterior("vtk-fixed", "mip")),
              lumen::test::CurrentTestName()),
    "");
}

TEST(Baseline, TestPhantomMPRAxial)
{
  EXPECT_EQ(lumen::test::CompareWithBaseline(
              RenderSlice(lumen::SliceOrientation::Axial), lumen::test::CurrentTestName()),
    "");
}

TEST(Baseline, TestPhantomMPRCoronal)
{
  EXPECT_EQ(lumen::test::CompareWithBaseline(
              RenderSlice(lumen::SliceOrientation::Coronal), lumen::test::CurrentTestName()),
    "");
}

TEST(Baseline, TestPhantomMPRSagittal)
{
  EXPECT_EQ(lumen::test::CompareWithBaseline(
              RenderSlice(lumen::SliceOrientation::Sagittal), lumen::test::CurrentTestName()),
    "");
}

// The aneurysm data may not be committed, nor anything derived from it (DEVELOPERS.md), so its
// check has no stored baseline: the two VTK mappers must agree with each other, and the vessel
// preset must show vessels without filling the frame.
TEST(Baseline, TestAneurismVesselPreset)
{
  const std::string file = lumen::test::DataFile("aneurism.vti");
  if (file.empty())
  {
    GTEST_SKIP() << "aneurism.vti not found in " << lumen::test::DataDirectory()
                 << " (set LUMEN_DATA_DIR)";
  }
  auto volume = lumen::ReadVolumeFile(file);
  auto settings = Anterior("vtk-gpu", "ra-vessels");
  settings.Camera.Elevation = 0;
  settings.Camera.Zoom = 1.6;
  const auto gpu = Render(volume, settings);
  settings.Mapper = "vtk-fixed";
  const auto fixed = Render(volume, settings);
  lumen::WritePNG(gpu, lumen::test::OutputDirectory() + "/TestAneurismVesselPreset-gpu.png");
  lumen::WritePNG(fixed, lumen::test::OutputDirectory() + "/TestAneurismVesselPreset-fixed.png");

  const double vessels = Coverage(gpu, 40);
  EXPECT_GT(vessels, 0.05) << "the vessel tree is visible";
  EXPECT_LT(vessels, 0.40) << "the background stays transparent";
  EXPECT_NEAR(Coverage(fixed, 40), vessels, 0.02);
  EXPECT_LT(lumen::test::MeanAbsoluteDifference(gpu, fixed), 0.02);
}
