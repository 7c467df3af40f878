// Numerical extremes: every image must be free of NaN and Inf, within [0, 1] in every channel,
// premultiplied (no colour channel above alpha), and rendered without a crash or a hang. Where a
// closed form exists (homogeneous volumes) the value is checked as well.
#include "lumenRayCastTestScene.h"
#include "lumenVTKMessageCapture.h"

#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkContourValues.h>

#include <cmath>
#include <limits>
#include <string>

namespace
{
using lumen::test::CheckPremultiplied;
using lumen::test::RayCastScene;
using lumen::test::Vec3;

const int Blends[] = { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND,
  vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, vtkVolumeMapper::AVERAGE_INTENSITY_BLEND,
  vtkVolumeMapper::ADDITIVE_BLEND, vtkVolumeMapper::ISOSURFACE_BLEND };

// A smooth, non-constant field in [−1, 1].
double Wave(int i, int j, int k)
{
  return std::sin(0.7 * i + 0.3) * std::cos(0.45 * j - 0.2) + 0.3 * std::sin(0.9 * k);
}

vtkSmartPointer<vtkImageData> WaveVolume(
  const std::array<int, 3>& dims, const Vec3& spacing, const Vec3& origin = { { 0, 0, 0 } })
{
  return lumen::scenes::MakeVolume(
    dims, spacing, origin, VTK_FLOAT, [](int i, int j, int k) { return 1000.0 * Wave(i, j, k); });
}

vtkSmartPointer<vtkImageData> ConstantVolume(const std::array<int, 3>& dims, const Vec3& spacing)
{
  return lumen::scenes::ConstantVolume(dims, spacing, { { 0, 0, 0 } }, VTK_FLOAT, 7.0);
}

void RampTransferFunction(RayCastScene& scene, double lo, double hi, double maxOpacity)
{
  scene.Opacity->RemoveAllPoints();
  scene.Opacity->AddPoint(lo, 0.0);
  scene.Opacity->AddPoint(hi, maxOpacity);
  scene.Color->RemoveAllPoints();
  scene.Color->AddRGBPoint(lo, 0.1, 0.2, 1.0);
  scene.Color->AddRGBPoint(0.5 * (lo + hi), 1.0, 0.3, 0.1);
  scene.Color->AddRGBPoint(hi, 1.0, 1.0, 0.9);
  scene.Property->GetIsoSurfaceValues()->SetValue(0, 0.5 * (lo + hi));
}

void ConstantTransferFunction(RayCastScene& scene, double alpha, const double color[3])
{
  scene.Opacity->RemoveAllPoints();
  scene.Opacity->AddPoint(-1e6, alpha);
  scene.Opacity->AddPoint(1e6, alpha);
  scene.Color->RemoveAllPoints();
  scene.Color->AddRGBPoint(-1e6, color[0], color[1], color[2]);
  scene.Color->AddRGBPoint(1e6, color[0], color[1], color[2]);
}

Vec3 Centre(vtkImageData* image)
{
  double b[6];
  image->GetBounds(b);
  return { { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) } };
}

// An oblique parallel view of the whole volume.
void LookOblique(RayCastScene& scene)
{
  double b[6];
  scene.Image->GetBounds(b);
  const double size = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-300 });
  scene.LookParallel(Centre(scene.Image), { { 0.6, -0.9, -0.5 } }, { { 0, 0, 1 } }, 0.7 * size);
}

// Renders every blend mode, shaded and not, and checks each image.
void ExpectSaneForEveryBlend(RayCastScene& scene, int width, int height, const std::string& what)
{
  for (int blend : Blends)
  {
    scene.Mapper->SetBlendMode(blend);
    for (int shade : { 0, 1 })
    {
      scene.Property->SetShade(shade);
      EXPECT_EQ(CheckPremultiplied(scene.Render(width, height)), "")
        << what << ", blend " << blend << ", shade " << shade;
    }
  }
  scene.Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
  scene.Property->ShadeOff();
}

// The alpha of pixel (i, j) against the homogeneous closed form for a ray crossing `length`.
void ExpectClosedForm(const lumen::test::RGBAImage& image, int i, int j, double alpha,
  double length, double unit, double tolerance, const std::string& what)
{
  const double expected = 1.0 - std::pow(1.0 - alpha, length / unit);
  EXPECT_NEAR(image.At(i, j)[3], expected, tolerance) << what << " (L " << length << ")";
  lumen::test::ReportMeasured(
    what + ", |alpha - closed form|", std::abs(image.At(i, j)[3] - expected));
}
}

TEST(RayCastExtremes, OpacityZeroAndOneEverywhere)
{
  auto volume = WaveVolume({ { 24, 24, 24 } }, { { 1, 1, 1 } });
  RayCastScene scene(volume);
  const double white[3] = { 1, 1, 1 };
  scene.Property->GetIsoSurfaceValues()->SetValue(0, 100.0);
  for (double alpha : { 0.0, 1.0 })
  {
    ConstantTransferFunction(scene, alpha, white);
    LookOblique(scene);
    ExpectSaneForEveryBlend(scene, 24, 24, "opacity " + std::to_string(alpha));
    for (int shade : { 0, 1 })
    {
      scene.Property->SetShade(shade);
      // Framing the interior along z: every ray crosses the volume.
      scene.LookParallel(Centre(volume), { { 0, 0, -1 } }, { { 0, 1, 0 } }, 8.0);
      const auto image = scene.Render(8, 8);
      for (int n = 0; n < 64; ++n)
      {
        for (int c = 0; c < 3; ++c)
        {
          EXPECT_LE(image.Pixels[4 * n + c], image.Pixels[4 * n + 3]);
        }
        EXPECT_EQ(image.Pixels[4 * n + 3], static_cast<float>(alpha)) << "shade " << shade;
      }
    }
    scene.Property->ShadeOff();
  }
}

TEST(RayCastExtremes, SampleDistancesTinyAndHuge)
{
  // 1e-3 voxel: 1.5·10⁴ samples on a ray across 15 voxels; 100 voxels: one segment for the ray.
  auto wave = WaveVolume({ { 16, 16, 16 } }, { { 1, 1, 1 } });
  RayCastScene waves(wave);
  RampTransferFunction(waves, -1000.0, 1000.0, 0.3);
  LookOblique(waves);
  for (double step : { 1e-3, 100.0 })
  {
    waves.Mapper->SetSampleDistance(step);
    ExpectSaneForEveryBlend(waves, 8, 8, "step " + std::to_string(step));
  }

  auto constant = ConstantVolume({ { 16, 16, 16 } }, { { 1, 1, 1 } });
  RayCastScene box(constant);
  box.Mapper->SetEarlyRayTerminationOpacity(1.0);
  const double color[3] = { 0.5, 0.5, 0.5 };
  ConstantTransferFunction(box, 0.05, color);
  box.LookParallel(Centre(constant), { { 0, 0, -1 } }, { { 0, 1, 0 } }, 4.0);
  for (double step : { 1e-3, 100.0 })
  {
    box.Mapper->SetSampleDistance(step);
    const auto image = box.Render(4, 4);
    ExpectClosedForm(image, 1, 2, 0.05, 15.0, 1.0, 1e-3, "step " + std::to_string(step));
  }
}

TEST(RayCastExtremes, SamplesPerRayAreCapped)
{
  // 1e-6 mm across a 16³ volume would be 2.6·10⁷ samples per ray: the mapper coarsens the step to
  // 10⁶ samples across the diagonal, warns, and still renders.
  auto volume = WaveVolume({ { 16, 16, 16 } }, { { 1, 1, 1 } });
  RayCastScene scene(volume);
  RampTransferFunction(scene, -1000.0, 1000.0, 0.3);
  scene.Mapper->SetSampleDistance(1e-6);
  scene.LookParallel(Centre(volume), { { 0, 0, -1 } }, { { 0, 1, 0 } }, 6.0);
  lumen::VTKMessageCapture capture;
  const auto image = scene.Render(4, 4);
  EXPECT_EQ(CheckPremultiplied(image), "");
  EXPECT_GT(lumen::test::CountCovered(image), 0);
  EXPECT_NE(capture.Warnings().find("samples per ray"), std::string::npos) << capture.Warnings();
  EXPECT_FALSE(capture.HasError()) << capture.FirstError();
}

TEST(RayCastExtremes, SingleVoxelVolume)
{
  // A single voxel is a box one voxel thick on every axis.
  const Vec3 spacing = { { 0.3, 0.4, 0.5 } };
  auto volume = ConstantVolume({ { 1, 1, 1 } }, spacing);
  RayCastScene scene(volume);
  scene.Mapper->SetEarlyRayTerminationOpacity(1.0);
  scene.Mapper->SetSampleDistance(0.07);
  const double color[3] = { 1.0, 0.5, 0.25 };
  ConstantTransferFunction(scene, 0.5, color);
  scene.LookParallel(Centre(volume), { { 0, 0, -1 } }, { { 0, 1, 0 } }, 0.1);
  ExpectClosedForm(scene.Render(4, 4), 1, 1, 0.5, spacing[2], 1.0, 1e-4, "1×1×1 along z");
  scene.LookParallel(Centre(volume), { { 1, 0, 0 } }, { { 0, 0, 1 } }, 0.1);
  ExpectClosedForm(scene.Render(4, 4), 2, 1, 0.5, spacing[0], 1.0, 1e-4, "1×1×1 along x");
  LookOblique(scene);
  ExpectSaneForEveryBlend(scene, 9, 9, "1×1×1 oblique");
  // VTK's own camera reset on a volume with empty bounds.
  scene.Renderer->GetActiveCamera()->ParallelProjectionOff();
  scene.Renderer->ResetCamera();
  ExpectSaneForEveryBlend(scene, 9, 9, "1×1×1 after ResetCamera");
}

TEST(RayCastExtremes, SingleSliceVolume)
{
  // 1 × 16 × 16: one voxel thick along x.
  const Vec3 spacing = { { 2.0, 0.5, 0.5 } };
  auto volume = ConstantVolume({ { 1, 16, 16 } }, spacing);
  RayCastScene scene(volume);
  scene.Mapper->SetEarlyRayTerminationOpacity(1.0);
  scene.Mapper->SetSampleDistance(0.3);
  const double color[3] = { 0.2, 0.8, 0.6 };
  ConstantTransferFunction(scene, 0.3, color);
  scene.LookParallel(Centre(volume), { { -1, 0, 0 } }, { { 0, 0, 1 } }, 2.0);
  const auto face = scene.Render(6, 6);
  EXPECT_EQ(CheckPremultiplied(face), "");
  ExpectClosedForm(face, 3, 3, 0.3, spacing[0], 1.0, 1e-4, "1×16×16 face on");
  // Edge on, along z: rays inside the slab's one-voxel thickness cross its 7.5 mm height.
  scene.LookParallel(Centre(volume), { { 0, 0, -1 } }, { { 0, 1, 0 } }, 0.5);
  const auto edge = scene.Render(4, 4);
  EXPECT_EQ(CheckPremultiplied(edge), "");
  ExpectClosedForm(edge, 2, 2, 0.3, 15 * spacing[2], 1.0, 1e-3, "1×16×16 edge on");
  auto wave = WaveVolume({ { 1, 16, 16 } }, spacing);
  RayCastScene waves(wave);
  RampTransferFunction(waves, -1000.0, 1000.0, 0.5);
  LookOblique(waves);
  ExpectSaneForEveryBlend(waves, 16, 16, "1×16×16 oblique");
}

TEST(RayCastExtremes, LongThinVolume)
{
  // 2048 × 2 × 2: a ray along x crosses 2047 voxels; α = 10⁻³ per voxel leaves it unsaturated.
  auto volume = ConstantVolume({ { 2048, 2, 2 } }, { { 1, 1, 1 } });
  RayCastScene scene(volume);
  scene.Mapper->SetEarlyRayTerminationOpacity(1.0);
  const double color[3] = { 1.0, 1.0, 1.0 };
  ConstantTransferFunction(scene, 1e-3, color);
  scene.LookParallel(Centre(volume), { { -1, 0, 0 } }, { { 0, 0, 1 } }, 0.3);
  for (double step : { 0.7, 1.0 })
  {
    scene.Mapper->SetSampleDistance(step);
    ExpectClosedForm(scene.Render(4, 4), 1, 2, 1e-3, 2047.0, 1.0, 1e-3, "2048×2×2 along x");
  }
  auto wave = WaveVolume({ { 2048, 2, 2 } }, { { 1, 1, 1 } });
  RayCastScene waves(wave);
  RampTransferFunction(waves, -1000.0, 1000.0, 0.2);
  LookOblique(waves);
  ExpectSaneForEveryBlend(waves, 16, 8, "2048×2×2 oblique");
  waves.Renderer->GetActiveCamera()->ParallelProjectionOff();
  waves.Renderer->ResetCamera();
  ExpectSaneForEveryBlend(waves, 16, 8, "2048×2×2 perspective");
}

TEST(RayCastExtremes, SpacingScaleInvariance)
{
  // Scaling spacing, sample distance, unit distance and camera together leaves the image as it
  // is: at 1e-4 mm and 1e4 mm as at 1 mm. Shaded, so the gradients' scaling takes part.
  auto render = [](double s)
  {
    auto volume = WaveVolume({ { 16, 16, 16 } }, { { s, s, s } });
    RayCastScene scene(volume);
    RampTransferFunction(scene, -1000.0, 1000.0, 0.4);
    scene.Property->ShadeOn();
    scene.Property->SetScalarOpacityUnitDistance(s);
    scene.Mapper->SetSampleDistance(0.5 * s);
    scene.LookParallel(Centre(volume), { { 0.6, -0.9, -0.5 } }, { { 0, 0, 1 } }, 11.0 * s);
    return scene.Render(16, 16);
  };
  const auto unit = render(1.0);
  ASSERT_GT(lumen::test::CountCovered(unit, 0.05f), 50);
  for (double s : { 1e-4, 1e4 })
  {
    const auto scaled = render(s);
    EXPECT_EQ(CheckPremultiplied(scaled), "");
    const auto d = lumen::test::Compare(unit, scaled);
    lumen::test::ReportMeasured("spacing " + std::to_string(s) + " vs 1, max |diff|", d.Max);
    EXPECT_LT(d.Max, 1e-4) << "spacing " << s;
  }
  // The default sample distance (1 mm) on the 1e-4 mm volume: one sample per ray.
  auto tiny = WaveVolume({ { 16, 16, 16 } }, { { 1e-4, 1e-4, 1e-4 } });
  RayCastScene scene(tiny);
  RampTransferFunction(scene, -1000.0, 1000.0, 0.4);
  LookOblique(scene);
  ExpectSaneForEveryBlend(scene, 8, 8, "spacing 1e-4, default sample distance");
  auto huge = WaveVolume({ { 16, 16, 16 } }, { { 1e4, 1e4, 1e4 } });
  RayCastScene hugeScene(huge);
  RampTransferFunction(hugeScene, -1000.0, 1000.0, 0.4);
  hugeScene.Mapper->SetSampleDistance(5e3);
  LookOblique(hugeScene);
  ExpectSaneForEveryBlend(hugeScene, 8, 8, "spacing 1e4");
}

TEST(RayCastExtremes, FarOrigin)
{
  // An origin at 1e7 mm with the camera following it gives the image at the origin.
  auto render = [](double origin)
  {
    auto volume =
      WaveVolume({ { 16, 16, 16 } }, { { 0.8, 0.8, 0.8 } }, { { origin, -origin, origin } });
    RayCastScene scene(volume);
    RampTransferFunction(scene, -1000.0, 1000.0, 0.4);
    scene.Property->ShadeOn();
    LookOblique(scene);
    auto image = scene.Render(16, 16);
    scene.Renderer->GetActiveCamera()->ParallelProjectionOff();
    scene.Renderer->ResetCamera();
    EXPECT_EQ(CheckPremultiplied(scene.Render(16, 16)), "") << "perspective, origin " << origin;
    return image;
  };
  const auto near = render(0.0);
  const auto far = render(1e7);
  EXPECT_EQ(CheckPremultiplied(far), "");
  ASSERT_GT(lumen::test::CountCovered(near, 0.05f), 50);
  const auto d = lumen::test::Compare(near, far);
  lumen::test::ReportMeasured("origin 1e7 vs 0, max |diff|", d.Max);
  EXPECT_LT(d.Max, 1e-3);
}

TEST(RayCastExtremes, FullRangeInt16)
{
  // Values from −32768 to 32767 (65536 table entries); the MIP of a column is its largest voxel.
  auto volume =
    lumen::scenes::MakeVolume({ { 8, 8, 8 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } }, VTK_SHORT,
      [](int i, int j, int k)
      { return std::round(-32768.0 + (i + 8 * j + 64 * k) * (65535.0 / 511.0)); });
  double range[2];
  volume->GetScalarRange(range);
  ASSERT_EQ(range[0], -32768.0);
  ASSERT_EQ(range[1], 32767.0);
  RayCastScene scene(volume);
  scene.Opacity->AddPoint(-32768.0, 0.0);
  scene.Opacity->AddPoint(32767.0, 1.0);
  scene.Color->AddRGBPoint(-32768.0, 1.0, 1.0, 1.0);
  scene.Color->AddRGBPoint(32767.0, 1.0, 1.0, 1.0);
  scene.Property->GetIsoSurfaceValues()->SetValue(0, 0.0);
  LookOblique(scene);
  ExpectSaneForEveryBlend(scene, 16, 16, "int16 full range");
  scene.Mapper->CubicInterpolationOn();
  ExpectSaneForEveryBlend(scene, 16, 16, "int16 full range, cubic");
  scene.Mapper->CubicInterpolationOff();

  scene.Property->SetInterpolationTypeToNearest();
  scene.Mapper->SetSampleDistance(0.5);
  scene.Mapper->SetBlendMode(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
  scene.LookParallel({ { 3.5, 3.5, 3.5 } }, { { 0, 0, -1 } }, { { 0, 1, 0 } }, 4.0);
  const auto image = scene.Render(8, 8);
  for (int j = 0; j < 8; ++j)
  {
    for (int i = 0; i < 8; ++i)
    {
      const double max = volume->GetScalarComponentAsDouble(i, j, 7, 0);
      EXPECT_NEAR(image.At(i, j)[3], (max + 32768.0) / 65535.0, 1e-5) << i << ", " << j;
    }
  }
}

TEST(RayCastExtremes, NonFiniteFloatVoxels)
{
  // NaN reads as the lowest finite value, ±Inf as the extreme finite values.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto volume = lumen::scenes::MakeVolume({ { 12, 12, 12 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } },
    VTK_FLOAT,
    [=](int i, int j, int k)
    {
      const int n = i + 12 * j + 144 * k;
      if (i == 5 && j == 6)
      {
        return k == 4 ? inf : 0.0; // a column whose maximum is +Inf
      }
      if (i == 7 && j == 2)
      {
        return k == 9 ? -inf : 0.0; // a column whose minimum is −Inf
      }
      if (i == 3 && j == 3)
      {
        return k == 6 ? nan : 0.0; // a column whose minimum is NaN
      }
      return n % 7 == 0 ? nan : (n % 11 == 0 ? inf : (n % 13 == 0 ? -inf : 500.0 * Wave(i, j, k)));
    });
  RayCastScene scene(volume);
  const double lo = -650.0, hi = 650.0; // the finite values lie within 500·[−1.3, 1.3]
  RampTransferFunction(scene, lo, hi, 0.6);
  scene.Property->GetIsoSurfaceValues()->SetValue(0, 100.0);
  LookOblique(scene);
  ExpectSaneForEveryBlend(scene, 16, 16, "NaN and Inf voxels");
  scene.Mapper->CubicInterpolationOn();
  ExpectSaneForEveryBlend(scene, 16, 16, "NaN and Inf voxels, cubic");
  scene.Mapper->CubicInterpolationOff();
  scene.Mapper->SetGradientMode(lumen::GradientMode::Forward);
  scene.Mapper->PreClassificationOn();
  ExpectSaneForEveryBlend(scene, 16, 16, "NaN and Inf voxels, forward, pre-classified");
  scene.Mapper->PreClassificationOff();

  // The columns with non-finite values project to the extreme finite values.
  double finite[2] = { 1e300, -1e300 };
  for (int k = 0; k < 12; ++k)
  {
    for (int j = 0; j < 12; ++j)
    {
      for (int i = 0; i < 12; ++i)
      {
        const double v = volume->GetScalarComponentAsDouble(i, j, k, 0);
        if (std::isfinite(v))
        {
          finite[0] = std::min(finite[0], v);
          finite[1] = std::max(finite[1], v);
        }
      }
    }
  }
  scene.Property->SetInterpolationTypeToNearest();
  scene.Mapper->SetSampleDistance(0.5);
  scene.Opacity->RemoveAllPoints();
  scene.Opacity->AddPoint(lo, 0.0);
  scene.Opacity->AddPoint(hi, 1.0);
  scene.LookParallel({ { 5.5, 5.5, 5.5 } }, { { 0, 0, -1 } }, { { 0, 1, 0 } }, 6.0);
  auto alphaOf = [&](double v) { return (v - lo) / (hi - lo); };
  scene.Mapper->SetBlendMode(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
  const auto mip = scene.Render(12, 12);
  EXPECT_NEAR(mip.At(5, 6)[3], alphaOf(finite[1]), 1e-4)
    << "+Inf reads as the largest finite value";
  scene.Mapper->SetBlendMode(vtkVolumeMapper::MINIMUM_INTENSITY_BLEND);
  const auto minip = scene.Render(12, 12);
  EXPECT_NEAR(minip.At(7, 2)[3], alphaOf(finite[0]), 1e-4)
    << "−Inf reads as the smallest finite value";
  EXPECT_NEAR(minip.At(3, 3)[3], alphaOf(finite[0]), 1e-4)
    << "NaN reads as the smallest finite value";
}

TEST(RayCastExtremes, ConstantVolumeShadedIsAmbientOnly)
{
  // No gradient, no normal: only the ambient term, ka·C, remains; the opacity is the closed form.
  auto volume = ConstantVolume({ { 9, 9, 17 } }, { { 1, 1, 0.6 } });
  RayCastScene scene(volume);
  scene.Mapper->SetEarlyRayTerminationOpacity(1.0);
  scene.Mapper->SetSampleDistance(0.45);
  const double color[3] = { 0.9, 0.5, 0.2 };
  ConstantTransferFunction(scene, 0.15, color);
  scene.Property->ShadeOn();
  scene.Property->SetAmbient(0.3);
  scene.Property->SetDiffuse(0.7);
  scene.Property->SetSpecular(0.5);
  scene.LookParallel(Centre(volume), { { 0, 0, -1 } }, { { 0, 1, 0 } }, 2.0);
  const double alpha = 1.0 - std::pow(0.85, 16 * 0.6);
  for (lumen::GradientMode mode : { lumen::GradientMode::Central, lumen::GradientMode::Forward })
  {
    for (int interpolation : { 0, 1, 2 })
    {
      scene.Mapper->SetGradientMode(mode);
      scene.Property->SetInterpolationType(
        interpolation == 0 ? VTK_NEAREST_INTERPOLATION : VTK_LINEAR_INTERPOLATION);
      scene.Mapper->SetCubicInterpolation(interpolation == 2);
      const auto image = scene.Render(5, 5);
      EXPECT_EQ(CheckPremultiplied(image), "");
      for (int n = 0; n < 25; ++n)
      {
        for (int c = 0; c < 3; ++c)
        {
          EXPECT_NEAR(image.Pixels[4 * n + c], 0.3 * color[c] * alpha, 1e-4)
            << "gradient mode " << lumen::ToString(mode) << " interpolation " << interpolation;
        }
        EXPECT_NEAR(image.Pixels[4 * n + 3], alpha, 1e-4);
      }
    }
  }
}

TEST(RayCastExtremes, CameraInsideVolume)
{
  // A perspective camera at the centre of a homogeneous 21³ volume of 1 mm voxels: the centre ray
  // runs from the near plane to the wall, 10 mm − near away.
  auto volume = ConstantVolume({ { 21, 21, 21 } }, { { 1, 1, 1 } });
  RayCastScene scene(volume);
  scene.Mapper->SetEarlyRayTerminationOpacity(1.0);
  scene.Mapper->SetSampleDistance(0.3);
  const double color[3] = { 1.0, 0.7, 0.4 };
  ConstantTransferFunction(scene, 0.08, color);
  scene.Property->ShadeOn();
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  const double near = 0.05;
  const Vec3 directions[] = { { { 0, 0, 1 } }, { { 0, 0, -1 } }, { { 1, 0, 0 } },
    { { 0, -1, 0 } } };
  for (const Vec3& d : directions)
  {
    camera->ParallelProjectionOff();
    camera->SetPosition(10, 10, 10);
    camera->SetFocalPoint(10 + d[0], 10 + d[1], 10 + d[2]);
    camera->SetViewUp(d[2] == 0 ? 0 : 1, 0, d[2] == 0 ? 1 : 0);
    camera->SetViewAngle(60);
    camera->SetClippingRange(near, 100);
    const auto image = scene.Render(9, 9);
    EXPECT_EQ(CheckPremultiplied(image), "");
    EXPECT_EQ(lumen::test::CountCovered(image), 81) << "every ray starts inside";
    ExpectClosedForm(image, 4, 4, 0.08, 10.0 - near, 1.0, 1e-3, "camera inside");
  }
  // Inside a non-constant volume, oblique, every blend mode.
  auto wave = WaveVolume({ { 21, 21, 21 } }, { { 1, 1, 1 } });
  RayCastScene waves(wave);
  RampTransferFunction(waves, -1000.0, 1000.0, 0.3);
  vtkCamera* inside = waves.Renderer->GetActiveCamera();
  inside->SetPosition(8, 11, 9);
  inside->SetFocalPoint(9, 12.3, 8.1);
  inside->SetViewUp(0, 0, 1);
  inside->SetViewAngle(90);
  inside->SetClippingRange(1e-3, 100);
  ExpectSaneForEveryBlend(waves, 16, 16, "camera inside, oblique");
}

TEST(RayCastExtremes, ExtremeZoom)
{
  auto volume = WaveVolume({ { 16, 16, 16 } }, { { 1, 1, 1 } });
  RayCastScene scene(volume);
  RampTransferFunction(scene, -1000.0, 1000.0, 0.6);
  for (bool parallel : { true, false })
  {
    for (double zoom : { 1e-3, 1e3 })
    {
      vtkCamera* camera = scene.Renderer->GetActiveCamera();
      camera->SetParallelProjection(parallel);
      camera->SetPosition(7.5, 7.5, 60);
      camera->SetFocalPoint(7.5, 7.5, 7.5);
      camera->SetViewUp(0, 1, 0);
      camera->SetViewAngle(30);
      camera->SetParallelScale(10);
      scene.Renderer->ResetCamera();
      camera->Zoom(zoom);
      scene.Renderer->ResetCameraClippingRange();
      const std::string what =
        std::string(parallel ? "parallel" : "perspective") + " zoom " + std::to_string(zoom);
      ExpectSaneForEveryBlend(scene, 16, 16, what);
      scene.Mapper->SetBlendMode(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
      const int covered = lumen::test::CountCovered(scene.Render(16, 16));
      scene.Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
      if (zoom > 1)
      {
        EXPECT_EQ(covered, 256) << what << ": the volume fills the view";
      }
      else
      {
        EXPECT_LE(covered, 4) << what << ": the volume is below a pixel";
      }
    }
  }
}
