// The samples guard of lumen::VolumeScene: a bounded number of samples per ray and per frame
// (rays x samples per ray), a sample distance that must be a positive length, and one short
// message naming the options involved and where the distance came from.
#include "lumenBuiltinRenderingMethods.h"
#include "lumenError.h"
#include "lumenPresetLibrary.h"
#include "lumenSceneVolumes.h"
#include "lumenVolumeScene.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>

#include <limits>

namespace
{
vtkSmartPointer<vtkImageData> Cube(const lumen::scenes::Vec3& spacing)
{
  return lumen::scenes::ConstantVolume({ { 8, 8, 8 } }, spacing, { { 0, 0, 0 } }, VTK_SHORT, 1);
}

std::string GuardOf(vtkImageData* image, const lumen::RenderSettings& settings)
{
  try
  {
    const double distance = settings.SampleDistance
      ? *settings.SampleDistance
      : lumen::VolumeScene::DefaultSampleDistance(image);
    lumen::VolumeScene::CheckSampling(image, settings, distance);
  }
  catch (const lumen::Error& e)
  {
    return e.what();
  }
  return "";
}
}

TEST(SamplingGuard, TheDefaultDistanceIsNamedWithItsSpacing)
{
  // 8 voxels of 1e-5 mm along x: the default step is 5e-06 mm, 3e6 samples across 14 mm.
  auto image = Cube({ { 1e-5, 2.0, 1.0 } });
  const std::string e = GuardOf(image, {});
  EXPECT_EQ(e.rfind("the default sample distance, half the smallest voxel spacing (5e-06 mm), "
                    "gives ",
              0),
    0u)
    << e;
  EXPECT_NE(e.find("the limit is 100000"), std::string::npos) << e;
  EXPECT_EQ(e.find("-9223372036854775808"), std::string::npos) << e;
  EXPECT_LT(e.size(), 200u) << e;
}

TEST(SamplingGuard, NegativeZeroOrNonFiniteDistancesNeverPass)
{
  // In memory, past the loader's geometry policy: a negative spacing gives a negative default.
  auto image = Cube({ { 1.0, -0.5, 1.0 } });
  EXPECT_EQ(GuardOf(image, {}),
    "the default sample distance, half the smallest voxel spacing (-0.25 mm), is not a positive "
    "length");
  for (double d : { 0.0, -1.0, std::numeric_limits<double>::quiet_NaN() })
  {
    lumen::RenderSettings settings;
    settings.SampleDistance = d;
    const std::string e = GuardOf(Cube({ { 1, 1, 1 } }), settings);
    EXPECT_EQ(e.rfind("--sample-distance ", 0), 0u) << e;
    EXPECT_NE(e.find("is not a positive length"), std::string::npos) << e;
  }
  // Apply refuses it too, before any mapper sees it.
  lumen::VolumeScene scene(lumen::BuiltinRenderingMethods());
  scene.SetImage(image);
  EXPECT_THROW(
    scene.Apply(lumen::PresetLibrary().Load("ct-angio"), lumen::RenderSettings{}), lumen::Error);
}

TEST(SamplingGuard, TheWorkPerFrameIsBounded)
{
  // 8 mm cube: diagonal 12.1 mm; a step of 2e-4 mm gives 6.1e4 samples per ray (under 1e5).
  auto image = Cube({ { 1, 1, 1 } });
  lumen::RenderSettings settings;
  settings.SampleDistance = 2e-4;
  settings.Size = { { 2048, 2048 } }; // 4.2e6 rays: 2.5e11 samples, under 2.7e11
  EXPECT_EQ(GuardOf(image, settings), "");
  settings.Size = { { 4096, 4096 } }; // 1.7e7 rays: 1e12 samples
  const std::string e = GuardOf(image, settings);
  EXPECT_EQ(e.rfind("--size 4096x4096 with --sample-distance 0.0002 mm gives 1.01", 0), 0u) << e;
  EXPECT_NE(e.find("the limit is 2.74878e+11"), std::string::npos) << e;
  EXPECT_LT(e.size(), 200u) << e;
  // One ray per 2 x 2 pixels is a quarter of the work.
  settings.ImageSampleDistance = 2;
  EXPECT_EQ(GuardOf(image, settings), "");
  // Texture slicing: the slices are the samples per ray; 4096 of them at the largest size pass.
  lumen::RenderSettings slices;
  slices.Size = { { 8192, 8192 } };
  slices.Slices = 4096;
  EXPECT_EQ(GuardOf(image, slices), "");
  slices.Slices = 16384;
  const std::string s = GuardOf(image, slices);
  EXPECT_EQ(s.rfind("--size 8192x8192 with --slices 16384 gives 1.09951e+12", 0), 0u) << s;
}
