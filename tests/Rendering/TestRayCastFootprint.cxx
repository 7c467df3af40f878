// Rays whose pixels no visible block projects onto are not cast (lumen::VisibleFootprint): the
// footprint covers every visible block, leaves empty parts of the image out, and the image is
// that of casting every ray.
#include "lumenClassifier.h"
#include "lumenEmptySpaceMap.h"
#include "lumenRayCastTestScene.h"
#include "lumenTestSupport.h"
#include "lumenVisibleFootprint.h"

#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

#include <cmath>
#include <string>
#include <vector>

namespace
{
using lumen::test::RayCastScene;

constexpr int N = 64;

// Two balls of radius 3 voxels, at (12, 14, 20) and (50, 44, 40), value 100 inside, 0 outside.
double TwoBalls(int i, int j, int k)
{
  const auto inside = [&](double x, double y, double z)
  { return (i - x) * (i - x) + (j - y) * (j - y) + (k - z) * (k - z) <= 9.0; };
  return inside(12, 14, 20) || inside(50, 44, 40) ? 100.0 : 0.0;
}

// Index (x, y) to NDC by an orthographic view down −z of the N³ grid, z kept in front of the eye.
void OrthographicIndexToClip(double m[16])
{
  const double s = 2.0 / N;
  const double values[16] = { s, 0, 0, -1 + 0.5 * s, 0, s, 0, -1 + 0.5 * s, 0, 0, 0.01, 0, 0, 0, 0,
    1 };
  std::copy(values, values + 16, m);
}
}

TEST(RayCastFootprint, CoversTheVisibleBlocksAndNotTheEmptyImage)
{
  std::vector<float> voxels(static_cast<size_t>(N) * N * N);
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i)
        voxels[(static_cast<size_t>(k) * N + j) * N + i] = static_cast<float>(TwoBalls(i, j, k));
  const lumen::VolumeGrid grid = lumen::test::CubeGrid(voxels, N);
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0);
  opacity->AddPoint(50, 0);
  opacity->AddPoint(100, 0.5);
  property->SetScalarOpacity(opacity);
  const double range[2] = { 0, 100 };
  lumen::Classifier tables;
  tables.Build(property, range, true);
  lumen::EmptySpaceMap map;
  map.Build(grid, 1);
  map.Classify(tables);
  ASSERT_FALSE(map.GetVisibleBoxes().empty());

  double indexToClip[16];
  OrthographicIndexToClip(indexToClip);
  lumen::VisibleFootprint footprint;
  footprint.Build(map, indexToClip, N, N);
  // Pixel (i, j) looks down the grid's column (i, j): every column through a ball is covered.
  int covered = 0;
  for (int j = 0; j < N; ++j)
  {
    for (int i = 0; i < N; ++i)
    {
      bool meets = false;
      for (int k = 0; k < N; ++k)
      {
        meets = meets || TwoBalls(i, j, k) > 0;
      }
      if (meets)
      {
        EXPECT_TRUE(footprint.Covers(i, j)) << "pixel " << i << ", " << j;
      }
      covered += footprint.Covers(i, j);
    }
  }
  // Each ball (with the blocks' one-voxel apron) makes two blocks of 8 voxels per axis visible:
  // 16 x 16 pixels, widened by a pixel each way and rounded out to cells of 8 pixels, at most
  // 5 x 5 cells per ball. The rest of the image is left out.
  lumen::test::ReportMeasured("footprint of two balls, covered pixels of 64 x 64", covered);
  EXPECT_LE(covered, 2 * 5 * 5 * 64);
  EXPECT_FALSE(footprint.Covers(32, 0));
  EXPECT_FALSE(footprint.CoversAny(24, 40, 56, 64));
  EXPECT_TRUE(footprint.CoversAny(0, 16, 0, 16));

  // A box reaching behind the eye: every pixel counts as covered.
  double behind[16];
  std::copy(indexToClip, indexToClip + 16, behind);
  behind[12] = 0;
  behind[14] = 1; // w = z − 30: the first ball lies at w < 0
  behind[15] = -30;
  footprint.Build(map, behind, N, N);
  EXPECT_TRUE(footprint.Covers(32, 0));
}

// The image with the footprint (skipping on) equals casting every ray (skipping off), for a
// sparse volume seen in perspective from outside and inside, shaded, and in parallel.
TEST(RayCastFootprint, RaysLeftUncastChangeNothing)
{
  auto volume = lumen::scenes::MakeVolume(
    { { N, N, N } }, { { 0.9, 1.1, 1.3 } }, { { -20, 5, 100 } }, VTK_SHORT, TwoBalls);
  RayCastScene scene(volume);
  scene.Opacity->AddPoint(0, 0);
  scene.Opacity->AddPoint(50, 0);
  scene.Opacity->AddPoint(100, 0.5);
  scene.Color->AddRGBPoint(0, 1.0, 0.5, 0.2);
  scene.Color->AddRGBPoint(100, 0.3, 0.8, 1.0);
  scene.Property->ShadeOn();
  scene.Mapper->SetSampleDistance(0.7);
  struct View
  {
    std::string Name;
    double Azimuth, Elevation, Zoom;
    bool Parallel;
  };
  const View views[] = { { "perspective", 30, 20, 1.0, false },
    { "perspective, zoomed in", -50, 70, 3.0, false }, { "parallel", 10, -35, 1.5, true } };
  for (const View& v : views)
  {
    scene.Renderer->ResetCamera();
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetParallelProjection(v.Parallel);
    camera->Azimuth(v.Azimuth);
    camera->Elevation(v.Elevation);
    camera->OrthogonalizeViewUp();
    camera->Zoom(v.Zoom);
    scene.Renderer->ResetCameraClippingRange();
    scene.Mapper->EmptySpaceSkippingOff();
    const auto full = scene.Render(96, 80);
    ASSERT_GT(lumen::test::CountCovered(full, 0.01f), 20) << v.Name;
    scene.Mapper->EmptySpaceSkippingOn();
    const auto skipped = scene.Render(96, 80);
    const auto d = lumen::test::Compare(skipped, full);
    lumen::test::ReportMeasured("footprint on vs every ray cast, max |diff|, " + v.Name, d.Max);
    EXPECT_LE(d.Max, 1e-6) << v.Name;
    // Restore the camera for the next view.
    camera->SetParallelProjection(false);
    camera->SetPosition(0, 0, 1);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
  }
}
