// Rays stop at opaque geometry already in the z-buffer, in an ordinary render window.
#include "lumenBatchRender.h"
#include "lumenRayCastTestScene.h"
#include "lumenTestSupport.h"

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>

namespace
{
// The centre pixel (RGB in [0, 1]) of a 64 x 64 render of a homogeneous red box, 31 mm deep,
// with an opaque green plane across it at height `planeZ` (none when NaN).
std::array<double, 3> CentrePixel(double planeZ)
{
  lumen::test::EnsureDisplay();
  auto box = lumen::scenes::ConstantVolume(
    { { 32, 32, 32 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } }, VTK_FLOAT, 1.0);
  lumen::test::RayCastScene scene(box);
  scene.Color->AddRGBPoint(0, 1, 0, 0);
  scene.Color->AddRGBPoint(2, 1, 0, 0);
  scene.Opacity->AddPoint(0, 0.2);
  scene.Opacity->AddPoint(2, 0.2);
  scene.Mapper->SetSampleDistance(0.25);
  scene.Mapper->SetEarlyRayTerminationOpacity(1.0);
  scene.Mapper->SetAutoAdjustSampleDistances(false);

  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-20, -20, planeZ);
  plane->SetPoint1(50, -20, planeZ);
  plane->SetPoint2(-20, 50, planeZ);
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(planeMapper);
  actor->GetProperty()->SetColor(0, 1, 0);
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  actor->GetProperty()->SetSpecular(0.0);
  if (!std::isnan(planeZ))
  {
    scene.Renderer->AddActor(actor);
  }
  // Looking down −z at the box's centre, parallel.
  scene.LookParallel({ { 15.5, 15.5, 15.5 } }, { { 0, 0, -1 } }, { { 0, 1, 0 } }, 20.0);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(64, 64);
  window->AddRenderer(scene.Renderer);
  window->Render();
  const auto grab = lumen::CaptureWindow(window);
  const auto* rgb = static_cast<const unsigned char*>(grab->GetScalarPointer(32, 32, 0));
  return { { rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0 } };
}
}

TEST(RayCastDepth, WithoutGeometryTheWholeBoxCounts)
{
  const auto p = CentrePixel(std::nan(""));
  EXPECT_NEAR(p[0], 1 - std::pow(0.8, 31.0), 2.0 / 255);
  EXPECT_NEAR(p[1], 0.0, 1.0 / 255);
}

TEST(RayCastDepth, AnOpaquePlaneInsideTheBoxStopsTheRays)
{
  // The plane at z = 15.5 leaves 15.5 mm of the box in front of it.
  const auto p = CentrePixel(15.5);
  const double front = 1 - std::pow(0.8, 15.5);
  EXPECT_NEAR(p[0], front, 2.0 / 255);
  EXPECT_NEAR(p[1], 1 - front, 2.0 / 255);
}

TEST(RayCastDepth, APlaneInFrontOfTheBoxHidesIt)
{
  const auto p = CentrePixel(40.0);
  EXPECT_NEAR(p[0], 0.0, 1.0 / 255);
  EXPECT_NEAR(p[1], 1.0, 1.0 / 255);
}
