// Levoy's iso-value contour opacity (the seed's formula) against its closed form on a ramp.
#include "lumenRayCastTestScene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
// A ramp f = 10·x (value per mm) along x over 0..40 mm, viewed along x with a parallel camera;
// Levoy's opacity with f_v = 200, α_v and r = 1.5 mm is a tent of half-width r around x = 20 mm.
float CentreAlpha(double alphaV, double radius, double step)
{
  auto ramp = lumen::scenes::MakeVolume({ { 41, 9, 9 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } },
    VTK_FLOAT, [](int i, int, int) { return 10.0 * i; });
  lumen::test::RayCastScene scene(ramp);
  scene.Color->AddRGBPoint(0, 1, 1, 1);
  scene.Color->AddRGBPoint(400, 1, 1, 1);
  scene.Opacity->AddPoint(0, 1); // replaced by Levoy's opacity: must not count
  scene.Opacity->AddPoint(400, 1);
  scene.Mapper->SetIsoContourOpacity(true, 200.0, alphaV, radius);
  scene.Mapper->SetSampleDistance(step);
  scene.Mapper->SetEarlyRayTerminationOpacity(1.0);
  scene.LookParallel({ { 20, 4, 4 } }, { { 1, 0, 0 } }, { { 0, 0, 1 } }, 4.0);
  const auto image = scene.Render(5, 5);
  return image.At(2, 2)[3];
}

// Closed form: T = exp(∫ ln(1 − α(x)) dx) with the tent α(x) = α_v (1 − |x − 20| / r).
double ExpectedAlpha(double alphaV, double radius)
{
  double integral = 0;
  const int n = 200000;
  const double h = 2 * radius / n;
  for (int i = 0; i < n; ++i)
  {
    const double x = -radius + (i + 0.5) * h;
    integral += std::log1p(-alphaV * (1 - std::abs(x) / radius)) * h;
  }
  return 1 - std::exp(integral);
}
}

TEST(IsoContourOpacity, MatchesTheSeedFormulaOnARamp)
{
  for (double alphaV : { 0.2, 0.6, 0.95 })
  {
    for (double step : { 0.05, 0.1 })
    {
      EXPECT_NEAR(CentreAlpha(alphaV, 1.5, step), ExpectedAlpha(alphaV, 1.5), 2e-3)
        << "alpha_v " << alphaV << " step " << step;
    }
  }
}

TEST(IsoContourOpacity, TheTransitionWidthFollowsTheRadius)
{
  // A wider tent absorbs more.
  EXPECT_GT(CentreAlpha(0.5, 3.0, 0.05), CentreAlpha(0.5, 1.0, 0.05) + 0.1);
  EXPECT_NEAR(CentreAlpha(0.5, 3.0, 0.05), ExpectedAlpha(0.5, 3.0), 2e-3);
}
