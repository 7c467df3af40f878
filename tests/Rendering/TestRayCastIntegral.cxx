// The volume rendering integral against closed forms. Parallel rays along a lattice axis; the
// mapper's domain is point-centred (voxel centres from index 0 to dims − 1), so a ray along axis
// a crosses L = (dims[a] − 1)·spacing[a] of volume. Opacities are given per unit distance d₀
// (the property's ScalarOpacityUnitDistance). Early termination is off (1.0) where the closed form
// is compared, since stopping at 1 − 1/512 is an approximation by design (tested separately).
#include "lumenRayCastTestScene.h"

#include <gtest/gtest.h>

#include <vtkCamera.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
using lumen::test::Vec3;

struct AxisView
{
  int Axis;
  Vec3 Direction;
  Vec3 Up;
};

// Views along each axis, from the + side and (for z) from the − side.
const AxisView Views[] = {
  { 2, { { 0, 0, -1 } }, { { 0, 1, 0 } } },
  { 2, { { 0, 0, 1 } }, { { 0, 1, 0 } } },
  { 0, { { -1, 0, 0 } }, { { 0, 0, 1 } } },
  { 1, { { 0, -1, 0 } }, { { 0, 0, 1 } } },
};

// Looks along the view's axis at the middle of the box, framing only the inner 60 % of its
// cross-section, so that every pixel's ray crosses the full length L.
void FrameInterior(lumen::test::RayCastScene& scene, const AxisView& view)
{
  double b[6];
  scene.Image->GetBounds(b);
  const Vec3 centre = { { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) } };
  double smallest = 1e300;
  for (int a = 0; a < 3; ++a)
  {
    if (a != view.Axis)
    {
      smallest = std::min(smallest, b[2 * a + 1] - b[2 * a]);
    }
  }
  scene.LookParallel(centre, view.Direction, view.Up, 0.3 * smallest);
}

double BoxLength(vtkImageData* image, int axis)
{
  return (image->GetDimensions()[axis] - 1) * image->GetSpacing()[axis];
}

// Largest error of any channel of any pixel against the premultiplied (C·A, A).
double WorstError(const lumen::test::RGBAImage& image, const double color[3], double alpha)
{
  double worst = 0.0;
  for (int j = 0; j < image.Height; ++j)
  {
    for (int i = 0; i < image.Width; ++i)
    {
      const float* p = image.At(i, j);
      for (int c = 0; c < 3; ++c)
      {
        worst = std::max(worst, std::abs(p[c] - color[c] * alpha));
      }
      worst = std::max(worst, std::abs(p[3] - alpha));
    }
  }
  return worst;
}

vtkSmartPointer<vtkImageData> HomogeneousBox()
{
  return lumen::scenes::ConstantVolume(
    { { 7, 9, 23 } }, { { 0.8, 1.1, 0.45 } }, { { -3.1, 2.7, 10.0 } }, VTK_FLOAT, 100.0);
}

void SetConstantTransferFunction(
  lumen::test::RayCastScene& scene, double alpha, const double color[3])
{
  scene.Opacity->RemoveAllPoints();
  scene.Opacity->AddPoint(-1000.0, alpha);
  scene.Opacity->AddPoint(1000.0, alpha);
  scene.Color->RemoveAllPoints();
  scene.Color->AddRGBPoint(-1000.0, color[0], color[1], color[2]);
  scene.Color->AddRGBPoint(1000.0, color[0], color[1], color[2]);
}
}

// pixel = C·(1 − (1 − α)^(L/d₀)) for every α, d₀ and Δs, whether or not Δs divides L, with the
// sample lattice shifted by jitter or not: the last (shorter) segment and a jittered first one are
// opacity-corrected for their own length. Box lengths 9.9, 4.8 and 8.8 mm; none of the sample
// distances divides them.
TEST(RayCastIntegral, HomogeneousBoxMatchesClosedForm)
{
  auto volume = HomogeneousBox();
  lumen::test::RayCastScene scene(volume);
  scene.Mapper->SetEarlyRayTerminationOpacity(1.0);
  const double color[3] = { 0.9, 0.6, 0.3 };
  double worst = 0.0;
  for (const AxisView& view : Views)
  {
    FrameInterior(scene, view);
    const double length = BoxLength(volume, view.Axis);
    for (double alpha : { 0.01, 0.2, 0.5, 0.99 })
    {
      SetConstantTransferFunction(scene, alpha, color);
      for (double unit : { 0.37, 1.0, 2.9 })
      {
        scene.Property->SetScalarOpacityUnitDistance(unit);
        for (double step : { 0.23, 0.7, 1.9 })
        {
          ASSERT_GT(std::abs(length / step - std::round(length / step)), 0.02);
          scene.Mapper->SetSampleDistance(step);
          for (bool jitter : { false, true })
          {
            scene.Mapper->SetJittering(jitter);
            const double expected = 1.0 - std::pow(1.0 - alpha, length / unit);
            const double error = WorstError(scene.Render(12, 12), color, expected);
            worst = std::max(worst, error);
            EXPECT_LT(error, 1e-3) << "axis " << view.Axis << " alpha " << alpha << " d0 " << unit
                                   << " step " << step << " jitter " << jitter << " L " << length;
          }
        }
      }
    }
  }
  lumen::test::ReportMeasured("homogeneous box, single precision, worst |error|", worst);
}

// The same in double precision: only the float tables (colour and opacity stored as float) remain.
TEST(RayCastIntegral, HomogeneousBoxDoublePrecision)
{
  auto volume = HomogeneousBox();
  lumen::test::RayCastScene scene(volume);
  scene.Mapper->SetEarlyRayTerminationOpacity(1.0);
  scene.Mapper->DoublePrecisionOn();
  const double color[3] = { 0.25, 1.0, 0.5 };
  double worst = 0.0;
  for (const AxisView& view : Views)
  {
    FrameInterior(scene, view);
    const double length = BoxLength(volume, view.Axis);
    for (double alpha : { 0.01, 0.5, 0.99 })
    {
      SetConstantTransferFunction(scene, alpha, color);
      for (double unit : { 0.5, 3.1 })
      {
        scene.Property->SetScalarOpacityUnitDistance(unit);
        for (double step : { 0.07, 1.3 })
        {
          scene.Mapper->SetSampleDistance(step);
          // α is stored as float: the closed form of that α, to isolate the integration.
          const double a = static_cast<float>(alpha);
          const double expected = 1.0 - std::pow(1.0 - a, length / unit);
          const double error = WorstError(scene.Render(8, 8), color, expected);
          worst = std::max(worst, error);
          EXPECT_LT(error, 1e-5) << "axis " << view.Axis << " alpha " << alpha << " d0 " << unit
                                 << " step " << step;
        }
      }
    }
  }
  lumen::test::ReportMeasured("homogeneous box, double precision, worst |error|", worst);
}

// Early termination at 1 − 1/512 (the default) stops a ray once it is that opaque, so it loses at
// most 1/512 of the closed form, and never adds to it.
TEST(RayCastIntegral, EarlyTerminationErrorIsBounded)
{
  auto volume = HomogeneousBox();
  lumen::test::RayCastScene scene(volume);
  ASSERT_DOUBLE_EQ(scene.Mapper->GetEarlyRayTerminationOpacity(), 1.0 - 1.0 / 512.0);
  const double color[3] = { 1.0, 1.0, 1.0 };
  FrameInterior(scene, Views[0]);
  const double length = BoxLength(volume, 2);
  for (double alpha : { 0.3, 0.9, 0.99 })
  {
    SetConstantTransferFunction(scene, alpha, color);
    for (double step : { 0.11, 0.9 })
    {
      scene.Mapper->SetSampleDistance(step);
      const double expected = 1.0 - std::pow(1.0 - alpha, length / 1.0);
      const auto image = scene.Render(6, 6);
      for (int n = 0; n < 36; ++n)
      {
        const float a = image.Pixels[4 * n + 3];
        EXPECT_LE(a, expected + 1e-5);
        EXPECT_GE(a, expected - 1.0 / 512.0 - 1e-5);
        EXPECT_GE(a, std::min(expected, 1.0 - 1.0 / 512.0) - 1e-5);
      }
    }
  }
}

namespace
{
// Closed form for a value ramp along the ray, v(s) = v₀ + g·s, with an opacity transfer function
// linear in v, α(v) = αmax·v / 400, and a colour linear in v: α(s) = p + q·s, extinction
// σ(s) = −ln(1 − α(s)) / d₀, optical depth τ(s) = ∫₀ˢ σ = (G(u(s)) − G(u(0))) / (q·d₀) with
// u = 1 − α and G(u) = u·ln u − u, and the emission-absorption integral of the premultiplied
// colour I = ∫₀ᴸ C(s)·σ(s)·e^(−τ(s)) ds (composite Simpson, 2·10⁵ intervals, in double).
struct Ramp
{
  double V0, G, AlphaMax, Unit, Length;
  double C0[3], C1[3]; // colour at v = 0 and v = 400

  double Value(double s) const { return this->V0 + this->G * s; }
  double Alpha(double s) const { return this->AlphaMax * this->Value(s) / 400.0; }
  double Sigma(double s) const { return -std::log1p(-this->Alpha(s)) / this->Unit; }
  double Tau(double s) const
  {
    const double p = this->Alpha(0.0), q = this->AlphaMax * this->G / 400.0;
    auto g = [](double u) { return u * std::log(u) - u; };
    return (g(1.0 - p - q * s) - g(1.0 - p)) / (q * this->Unit);
  }
  void Expected(double rgba[4]) const
  {
    const int n = 200000;
    const double h = this->Length / n;
    double sum[3] = { 0, 0, 0 };
    for (int i = 0; i <= n; ++i)
    {
      const double s = i * h;
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      const double f = this->Sigma(s) * std::exp(-this->Tau(s));
      const double t = this->Value(s) / 400.0;
      for (int c = 0; c < 3; ++c)
      {
        sum[c] += w * f * (this->C0[c] + t * (this->C1[c] - this->C0[c]));
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      rgba[c] = sum[c] * h / 3.0;
    }
    rgba[3] = -std::expm1(-this->Tau(this->Length));
  }
};
}

// A linear ramp of values along the ray through a linear opacity and colour transfer function,
// against the closed form above, for rays running up and down the ramp.
TEST(RayCastIntegral, LinearRampMatchesClosedForm)
{
  // v = 10·k on 41 slices 0.5 mm apart: v runs 0..400 over L = 20 mm, linear under trilinear
  // interpolation, and the transfer function tables (16384 entries for float data) are exact
  // for linear functions.
  auto volume = lumen::scenes::MakeVolume({ { 5, 5, 41 } }, { { 1.0, 1.0, 0.5 } }, { { 0, 0, 0 } },
    VTK_FLOAT, [](int, int, int k) { return 10.0 * k; });
  lumen::test::RayCastScene scene(volume);
  scene.Mapper->SetEarlyRayTerminationOpacity(1.0);
  const double alphaMax = 0.2;
  Ramp ramp{ 0, 0, alphaMax, 1, 20.0, { 0.1, 0.9, 0.2 }, { 1.0, 0.2, 0.5 } };
  scene.Opacity->AddPoint(0.0, 0.0);
  scene.Opacity->AddPoint(400.0, alphaMax);
  scene.Color->AddRGBPoint(0.0, ramp.C0[0], ramp.C0[1], ramp.C0[2]);
  scene.Color->AddRGBPoint(400.0, ramp.C1[0], ramp.C1[1], ramp.C1[2]);

  double worst = 0.0;
  for (int down = 0; down < 2; ++down)
  {
    // From +z the ray meets v = 400 first and descends; from −z it ascends from v = 0.
    ramp.V0 = down ? 400.0 : 0.0;
    ramp.G = down ? -20.0 : 20.0;
    FrameInterior(scene, down ? Views[0] : Views[1]);
    for (double unit : { 0.5, 2.0 })
    {
      ramp.Unit = unit;
      scene.Property->SetScalarOpacityUnitDistance(unit);
      double expected[4];
      ramp.Expected(expected);
      for (double step : { 0.05, 0.13, 0.31 })
      {
        scene.Mapper->SetSampleDistance(step);
        for (bool jitter : { false, true })
        {
          scene.Mapper->SetJittering(jitter);
          const auto image = scene.Render(6, 6);
          double error = 0.0;
          for (int n = 0; n < 36; ++n)
          {
            for (int c = 0; c < 4; ++c)
            {
              error = std::max(error, std::abs(image.Pixels[4 * n + c] - expected[c]));
            }
          }
          worst = std::max(worst, error);
          EXPECT_LT(error, 1e-3) << (down ? "descending" : "ascending") << " d0 " << unit
                                 << " step " << step << " jitter " << jitter << " expected alpha "
                                 << expected[3];
        }
      }
    }
  }
  lumen::test::ReportMeasured("linear ramp, worst |error|", worst);
}
