// Image sample distance and the coarser pass while the camera moves, through Render().
#include "lumenBatchRender.h"
#include "lumenRayCastTestScene.h"
#include "lumenTestSupport.h"

#include <gtest/gtest.h>

#include <vtkRenderWindow.h>

#include <cmath>

namespace
{
struct Window
{
  explicit Window(lumen::test::PhantomScene& scene)
  {
    lumen::test::EnsureDisplay();
    this->RenderWindow->SetOffScreenRendering(1);
    this->RenderWindow->SetMultiSamples(0);
    this->RenderWindow->SetSize(96, 80);
    this->RenderWindow->AddRenderer(scene.Renderer);
  }

  vtkSmartPointer<vtkImageData> Render(double desiredUpdateRate)
  {
    this->RenderWindow->SetDesiredUpdateRate(desiredUpdateRate);
    this->RenderWindow->Render();
    return lumen::CaptureWindow(this->RenderWindow);
  }

  vtkNew<vtkRenderWindow> RenderWindow;
};
}

TEST(RayCastInteraction, AnImageSampleDistanceOfTwoIsCloseToTheFullImage)
{
  lumen::test::PhantomScene scene("ct-angio");
  scene.Mapper->SetAutoAdjustSampleDistances(false);
  Window window(scene);
  const auto full = window.Render(0.0001);
  scene.Mapper->SetImageSampleDistance(2);
  const auto coarse = window.Render(0.0001);
  double maximum = 0;
  const double mean = lumen::test::MeanAbsoluteDifference(full, coarse, &maximum);
  lumen::test::ReportMeasured("image sample distance 2 vs 1, mean abs difference", mean);
  EXPECT_GT(mean, 0.0) << "a coarser image was drawn";
  EXPECT_LT(mean, 0.02) << "and upsampled over the whole viewport";
}

TEST(RayCastInteraction, AMovingCameraRendersTheCoarserPass)
{
  lumen::test::PhantomScene scene("ct-angio");
  const double step = scene.Mapper->GetSampleDistance();
  Window window(scene);
  // An interactor sets a high desired update rate while the camera moves.
  const auto moving = window.Render(15.0);
  // The coarser pass is exactly a still render at image sample distance 2 and twice the step.
  scene.Mapper->SetAutoAdjustSampleDistances(false);
  scene.Mapper->SetImageSampleDistance(2);
  scene.Mapper->SetSampleDistance(2 * step);
  const auto coarse = window.Render(0.0001);
  EXPECT_EQ(lumen::test::MeanAbsoluteDifference(moving, coarse), 0.0);
  // The still render afterwards is the full one.
  scene.Mapper->SetAutoAdjustSampleDistances(true);
  scene.Mapper->SetImageSampleDistance(1);
  scene.Mapper->SetSampleDistance(step);
  const auto still = window.Render(0.0001);
  scene.Mapper->SetAutoAdjustSampleDistances(false);
  const auto reference = window.Render(15.0);
  EXPECT_EQ(lumen::test::MeanAbsoluteDifference(still, reference), 0.0)
    << "without auto-adjust, no coarser pass";
  EXPECT_GT(lumen::test::MeanAbsoluteDifference(still, moving), 0.0);
}
