// lumenRayCastMapper with pre-integrated classification (lumen::PreIntegrationTable in the
// shared core): each segment classified by the slab table entry of the values at its two ends.
// Through RenderToImage (no display).
#include "lumenRayCastTestScene.h"

#include "lumenScenePresets.h"
#include "lumenVolumePropertyBuilder.h"

#include <gtest/gtest.h>

#include <vtkObject.h>

#include <cmath>

namespace
{
using lumen::scenes::MakeVolume;
using lumen::test::ReportMeasured;

struct ShellScene : lumen::test::RayCastScene
{
  explicit ShellScene(bool shade)
    : RayCastScene(lumen::scenes::SteepShellVolume())
  {
    lumen::ApplyPreset(lumen::scenes::SteepShellPreset(shade), this->Property);
    this->LookParallel({ { 15.75, 15.75, 15.75 } }, { { 0.2, -0.3, -1.0 } }, { { 0, 1, 0 } }, 13.0);
  }

  lumen::test::RGBAImage At(double step, bool preIntegration)
  {
    this->Mapper->SetSampleDistance(step);
    this->Mapper->SetPreIntegration(preIntegration);
    return this->Render(96, 96);
  }
};
}

// At a coarse step the shell falls between the samples (rings); pre-integration integrates the
// transfer function between them. Against the ray caster at 0.02 mm, its error is far smaller at
// every coarse step, shaded or not, and shrinks with the step.
TEST(RayCastPreIntegration, RemovesTheRingsOfASteepTransferFunction)
{
  for (const bool shade : { false, true })
  {
    ShellScene scene(shade);
    const auto reference = scene.At(0.02, false);
    ASSERT_GT(lumen::test::CountCovered(reference, 0.05f), 1000);
    double previous = 1.0;
    for (const double step : { 2.0, 1.0, 0.5 })
    {
      const double plain = lumen::test::Compare(scene.At(step, false), reference).Mean;
      const auto integratedImage = scene.At(step, true);
      EXPECT_EQ(lumen::test::CheckPremultiplied(integratedImage), "");
      const double integrated = lumen::test::Compare(integratedImage, reference).Mean;
      const std::string name = std::string(shade ? "shaded" : "unshaded") + " shell, step " +
        std::to_string(step).substr(0, 3) + " mm, mean |diff| to 0.02 mm, ";
      ReportMeasured(name + "post-classified", plain);
      ReportMeasured(name + "pre-integrated", integrated);
      EXPECT_LT(integrated, 0.5 * plain) << name;
      EXPECT_LT(integrated, previous) << name;
      previous = integrated;
    }
  }
}

// Where the value is constant along every ray the slab table's diagonal is exactly the opacity
// correction, so pre-integration gives the post-classified image (Beer–Lambert through the box).
TEST(RayCastPreIntegration, AConstantBoxIsThePostClassifiedBox)
{
  auto box = lumen::scenes::ConstantVolume(
    { { 20, 20, 20 } }, { { 1.0, 1.0, 1.0 } }, { { 0, 0, 0 } }, VTK_SHORT, 100.0);
  lumen::test::RayCastScene scene(box);
  scene.Color->AddRGBPoint(0, 0.9, 0.6, 0.3);
  scene.Color->AddRGBPoint(200, 0.9, 0.6, 0.3);
  scene.Opacity->AddPoint(0, 0.05);
  scene.Opacity->AddPoint(200, 0.05);
  scene.LookParallel({ { 9.5, 9.5, 9.5 } }, { { 0, 0, -1 } }, { { 0, 1, 0 } }, 8.0);
  scene.Mapper->SetSampleDistance(0.7);
  const auto post = scene.Render(32, 32);
  scene.Mapper->PreIntegrationOn();
  const auto integrated = scene.Render(32, 32);
  const auto d = lumen::test::Compare(post, integrated);
  ReportMeasured("constant box, pre-integrated against post-classified, max |diff|", d.Max);
  EXPECT_LT(d.Max, 2e-5);
  // And the box is there: 19 mm at 0.05 per mm.
  EXPECT_NEAR(integrated.At(16, 16)[3], 1.0 - std::pow(0.95, 19.0), 1e-4);
}

// Empty-space skipping leaves the pre-integrated image unchanged: a segment is skipped only when
// it lies wholly inside empty blocks, where every value between its ends is transparent.
TEST(RayCastPreIntegration, EmptySpaceSkippingLeavesTheImageUnchanged)
{
  for (const double step : { 0.3, 1.7, 4.0 })
  {
    ShellScene scene(true);
    scene.Mapper->SetSampleDistance(step);
    scene.Mapper->PreIntegrationOn();
    scene.Mapper->SetJittering(step > 1.0);
    const auto skipping = scene.Render(96, 96);
    scene.Mapper->EmptySpaceSkippingOff();
    const auto walking = scene.Render(96, 96);
    const auto d = lumen::test::Compare(skipping, walking);
    EXPECT_EQ(d.Max, 0.0) << "step " << step;
    EXPECT_GT(lumen::test::CountCovered(skipping, 0.05f), 500) << "step " << step;
  }
}

// What the slab table cannot do is an error naming it, not a silent fallback: nothing is drawn.
TEST(RayCastPreIntegration, UnsupportedCombinationsRenderNothing)
{
  ShellScene scene(false);
  scene.Mapper->SetSampleDistance(1.0);
  scene.Mapper->PreIntegrationOn();
  ASSERT_GT(lumen::test::CountCovered(scene.Render(48, 48)), 100);
  vtkObject::GlobalWarningDisplayOff();
  scene.Mapper->SetBlendModeToMaximumIntensity();
  EXPECT_EQ(lumen::test::CountCovered(scene.Render(48, 48)), 0);
  scene.Mapper->SetBlendModeToComposite();
  scene.Mapper->BackToFrontOn();
  EXPECT_EQ(lumen::test::CountCovered(scene.Render(48, 48)), 0);
  scene.Mapper->BackToFrontOff();
  scene.Mapper->PreClassificationOn();
  EXPECT_EQ(lumen::test::CountCovered(scene.Render(48, 48)), 0);
  scene.Mapper->PreClassificationOff();
  vtkNew<vtkPiecewiseFunction> gradientOpacity;
  gradientOpacity->AddPoint(0, 0.2);
  gradientOpacity->AddPoint(10, 1.0);
  scene.Property->SetGradientOpacity(gradientOpacity);
  scene.Property->DisableGradientOpacityOff();
  EXPECT_EQ(lumen::test::CountCovered(scene.Render(48, 48)), 0);
  vtkObject::GlobalWarningDisplayOn();
}
