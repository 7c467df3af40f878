// Equivalences and invariances of the ray caster: front to back against back to front, opacity
// correction against the sample distance, empty-space skipping against none, jittering. The
// tolerances are those measured with margin; docs/ray-caster-accuracy.md lists the measurements.
#include "lumenRayCastTestScene.h"

#include <gtest/gtest.h>

#include <vtkContourValues.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
using lumen::test::PhantomScene;
using lumen::test::RayCastScene;

struct Variant
{
  std::string Name;
  int Interpolation; // VTK_NEAREST_INTERPOLATION or VTK_LINEAR_INTERPOLATION
  bool Cubic;
  bool Pre;
  bool Double;
};

const Variant Variants[] = {
  { "linear", VTK_LINEAR_INTERPOLATION, false, false, false },
  { "nearest", VTK_NEAREST_INTERPOLATION, false, false, false },
  { "cubic", VTK_LINEAR_INTERPOLATION, true, false, false },
  { "pre-classified", VTK_LINEAR_INTERPOLATION, false, true, false },
  { "linear, double", VTK_LINEAR_INTERPOLATION, false, false, true },
};

void Apply(RayCastScene& scene, const Variant& v)
{
  scene.Property->SetInterpolationType(v.Interpolation);
  scene.Mapper->SetCubicInterpolation(v.Cubic);
  scene.Mapper->SetPreClassification(v.Pre);
  scene.Mapper->SetDoublePrecision(v.Double);
}
}

// Both orders evaluate the same sum; they differ by rounding only. ct-angio is shaded and has
// gradient opacity, so every part of the classification takes part. Measured max |diff|: 3.6e-7
// in single precision (tolerance 1e-5), 0 in double (tolerance 1e-12).
TEST(RayCastInvariance, FrontToBackEqualsBackToFront)
{
  PhantomScene scene("ct-angio");
  scene.Mapper->SetEarlyRayTerminationOpacity(1.0);
  for (const Variant& v : Variants)
  {
    Apply(scene, v);
    scene.Mapper->BackToFrontOff();
    const auto front = scene.Render(64, 64);
    scene.Mapper->BackToFrontOn();
    const auto back = scene.Render(64, 64);
    ASSERT_GT(lumen::test::CountCovered(front, 0.05f), 200) << "the phantom is in view";
    const auto d = lumen::test::Compare(front, back);
    lumen::test::ReportMeasured("front to back vs back to front, max |diff|, " + v.Name, d.Max);
    EXPECT_LT(d.Max, v.Double ? 1e-12 : 1e-5) << v.Name;
  }
}

namespace
{
// Two smooth Gaussian blobs in a 32³ volume of 1 mm voxels: no edges finer than the coarsest
// step, so what remains of the difference between sample distances is the quadrature error.
vtkSmartPointer<vtkImageData> SmoothBlobs()
{
  return lumen::scenes::MakeVolume({ { 32, 32, 32 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } }, VTK_FLOAT,
    [](int i, int j, int k)
    {
      const double a = (i - 13.0) * (i - 13.0) + (j - 15.0) * (j - 15.0) + (k - 16.0) * (k - 16.0);
      const double b = (i - 21.0) * (i - 21.0) + (j - 18.0) * (j - 18.0) + (k - 12.0) * (k - 12.0);
      return 1000.0 * std::exp(-a / 72.0) + 700.0 * std::exp(-b / 32.0);
    });
}

// Deviation of the images at 0.1 to 4 voxels from the image at 0.05 voxel, each checked against
// a tolerance given as a function of the step in voxels; returns the largest.
template <typename MaxTolerance, typename MeanTolerance>
lumen::test::ImageDifference SampleDistanceDeviation(RayCastScene& scene, double voxel, int size,
  const std::string& what, MaxTolerance maxTolerance, MeanTolerance meanTolerance)
{
  scene.Mapper->SetSampleDistance(0.05 * voxel);
  const auto reference = scene.Render(size, size);
  lumen::test::ImageDifference worst;
  for (double steps : { 0.1, 0.25, 0.5, 1.0, 2.0, 4.0 })
  {
    scene.Mapper->SetSampleDistance(steps * voxel);
    const auto d = lumen::test::Compare(reference, scene.Render(size, size));
    char label[64];
    std::snprintf(label, sizeof label, "%s at %g voxels", what.c_str(), steps);
    lumen::test::ReportMeasured(std::string(label) + ", max |diff|", d.Max);
    lumen::test::ReportMeasured(std::string(label) + ", mean |diff|", d.Mean);
    EXPECT_LE(d.Max, maxTolerance(steps)) << label;
    EXPECT_LE(d.Mean, meanTolerance(steps)) << label;
    worst.Max = std::max(worst.Max, d.Max);
    worst.Mean = std::max(worst.Mean, d.Mean);
  }
  return worst;
}
}

// With opacity correction, the composite image does not depend on the sample distance beyond
// the quadrature error, from 0.05 to 4 voxels. On smooth data that error is that of the midpoint
// rule, second order in the step. Measured (max |diff| over all channels against 0.05 voxel):
// 2.2e-5 at 0.1, 5.1e-4 at 0.5, 2.2e-3 at 1, 8.1e-3 at 2, 0.033 at 4 voxels; means 1/30 of these.
// The control at the end shows what the tolerance catches: without the correction (each sample
// keeping the opacity of one unit distance, emulated by a unit distance equal to the step) the
// 4-voxel image differs from the 0.05-voxel one by far more.
TEST(RayCastInvariance, SampleDistanceWithOpacityCorrectionSmoothVolume)
{
  auto volume = SmoothBlobs();
  RayCastScene scene(volume);
  scene.Opacity->AddPoint(0.0, 0.0);
  scene.Opacity->AddPoint(150.0, 0.0);
  scene.Opacity->AddPoint(1000.0, 0.25);
  scene.Color->AddRGBPoint(0.0, 0.2, 0.3, 1.0);
  scene.Color->AddRGBPoint(500.0, 1.0, 0.5, 0.2);
  scene.Color->AddRGBPoint(1000.0, 1.0, 1.0, 0.9);
  scene.Property->ShadeOn();
  scene.Mapper->SetEarlyRayTerminationOpacity(1.0);
  scene.LookParallel({ { 15.5, 15.5, 15.5 } }, { { 1.0, 0.6, -0.8 } }, { { 0, 0, 1 } }, 17.0);
  ASSERT_GT(lumen::test::CountCovered(scene.Render(32, 32), 0.1f), 100);
  // Tolerance 0.003·n² + 1e-4 on the max and 1e-4·n² + 1e-5 on the mean for n voxels: 0.048
  // and 0.0016 at 4 voxels.
  const auto worst = SampleDistanceDeviation(
    scene, 1.0, 32, "smooth blobs", [](double n) { return 0.003 * n * n + 1e-4; },
    [](double n) { return 1e-4 * n * n + 1e-5; });
  EXPECT_LT(worst.Max, 0.05);

  scene.Property->SetScalarOpacityUnitDistance(0.05);
  scene.Mapper->SetSampleDistance(0.05);
  const auto fine = scene.Render(32, 32);
  scene.Property->SetScalarOpacityUnitDistance(4.0);
  scene.Mapper->SetSampleDistance(4.0);
  const auto uncorrected = lumen::test::Compare(fine, scene.Render(32, 32));
  lumen::test::ReportMeasured(
    "smooth blobs, uncorrected 4 vs 0.05 voxels, max |diff|", uncorrected.Max);
  EXPECT_GT(uncorrected.Max, 0.2);
}

// The phantom has one-voxel partial-volume edges and noise, which steps of a voxel and more
// undersample: the mean deviation grows about linearly with the step, single pixels at thin
// vessels deviate by up to 0.9 at 4 voxels. Measured mean |diff|: 8.5e-5 at 0.1, 9.7e-4 at 0.5,
// 2.8e-3 at 1, 7.1e-3 at 2, 0.012 at 4 voxels; max 0.062 at 0.5 voxel, 0.18 at 1 voxel.
TEST(RayCastInvariance, SampleDistanceWithOpacityCorrectionPhantom)
{
  PhantomScene scene("ct-angio");
  scene.Mapper->SetEarlyRayTerminationOpacity(1.0);
  // Mean within 0.005·n + 0.001; max within 0.1 up to half a voxel, 0.3 at a voxel.
  SampleDistanceDeviation(
    scene, 2.8, 48, "phantom", [](double n) { return n <= 0.5 ? 0.1 : (n <= 1.0 ? 0.3 : 1.0); },
    [](double n) { return 0.005 * n + 0.001; });
}

// Skipped blocks are those the transfer function makes transparent for every value their
// samples can read, so skipping must not change a single pixel (measured: 0 in every case).
TEST(RayCastInvariance, EmptySpaceSkippingLeavesImageUnchanged)
{
  struct Case
  {
    std::string Name;
    int Blend;
    Variant V;
    bool Jitter;
  };
  const Case cases[] = {
    { "composite linear", vtkVolumeMapper::COMPOSITE_BLEND, Variants[0], false },
    { "composite nearest", vtkVolumeMapper::COMPOSITE_BLEND, Variants[1], false },
    { "composite cubic", vtkVolumeMapper::COMPOSITE_BLEND, Variants[2], false },
    { "composite pre-classified", vtkVolumeMapper::COMPOSITE_BLEND, Variants[3], false },
    { "composite linear jittered", vtkVolumeMapper::COMPOSITE_BLEND, Variants[0], true },
    { "composite cubic double jittered", vtkVolumeMapper::COMPOSITE_BLEND,
      { "", VTK_LINEAR_INTERPOLATION, true, false, true }, true },
    { "additive", vtkVolumeMapper::ADDITIVE_BLEND, Variants[0], false },
    { "isosurface linear", vtkVolumeMapper::ISOSURFACE_BLEND, Variants[0], false },
    { "isosurface cubic jittered", vtkVolumeMapper::ISOSURFACE_BLEND, Variants[2], true },
  };
  PhantomScene scene("ct-angio");
  scene.Property->GetIsoSurfaceValues()->SetValue(0, 250.0);
  for (const Case& c : cases)
  {
    Apply(scene, c.V);
    scene.Mapper->SetBlendMode(c.Blend);
    scene.Mapper->SetJittering(c.Jitter);
    scene.Mapper->EmptySpaceSkippingOn();
    const auto skipped = scene.Render(64, 64);
    scene.Mapper->EmptySpaceSkippingOff();
    const auto full = scene.Render(64, 64);
    ASSERT_GT(lumen::test::CountCovered(full, 0.01f), 200) << c.Name;
    const auto d = lumen::test::Compare(skipped, full);
    EXPECT_LE(d.Max, 1e-6) << c.Name;
    lumen::test::ReportMeasured("empty-space skipping on vs off, max |diff|, " + c.Name, d.Max);
  }
}

// At steps of a block (4 voxels) and longer no two samples of a ray share a block, and the walk
// tests every sample's block instead of computing where the ray leaves a visible one; at shorter
// steps it computes that exit. Both must leave the image as it is without skipping, shaded and
// jittered too (measured: 0 in every case). The rays run along y, with 2.8 mm voxels.
TEST(RayCastInvariance, EmptySpaceSkippingLeavesImageUnchangedAtLongSteps)
{
  PhantomScene scene("ct-angio");
  const double voxel = scene.Image->GetSpacing()[1];
  for (int voxels : { 2, 4, 6, 9 })
  {
    scene.Mapper->SetSampleDistance(voxels * voxel);
    for (bool jitter : { false, true })
    {
      scene.Mapper->SetJittering(jitter);
      scene.Mapper->EmptySpaceSkippingOn();
      const auto skipped = scene.Render(64, 64);
      scene.Mapper->EmptySpaceSkippingOff();
      const auto full = scene.Render(64, 64);
      const std::string name = std::to_string(voxels) + " voxels" + (jitter ? " jittered" : "");
      ASSERT_GT(lumen::test::CountCovered(full, 0.01f), 200) << name;
      const auto d = lumen::test::Compare(skipped, full);
      EXPECT_LE(d.Max, 1e-6) << name;
      lumen::test::ReportMeasured("empty-space skipping on vs off, max |diff|, " + name, d.Max);
    }
  }
}

// Catmull-Rom interpolation overshoots: next to a step from 500 to 1000 it undershoots to about
// 463 (a weight of −2/27 on the far voxel), below every voxel of its stencil but within the
// data's range (a slab of 0 elsewhere). A transfer function that shows only values in [300, 480]
// makes that undershoot the only visible thing near the step, and skipping must keep it.
TEST(RayCastInvariance, EmptySpaceSkippingKeepsCubicOvershoot)
{
  auto volume = lumen::scenes::MakeVolume({ { 32, 32, 32 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } },
    VTK_FLOAT, [](int i, int, int) { return i < 4 ? 0.0 : (i < 16 ? 500.0 : 1000.0); });
  RayCastScene scene(volume);
  scene.Opacity->AddPoint(290.0, 0.0);
  scene.Opacity->AddPoint(300.0, 0.6);
  scene.Opacity->AddPoint(480.0, 0.6);
  scene.Opacity->AddPoint(490.0, 0.0);
  scene.Color->AddRGBPoint(0.0, 1.0, 0.8, 0.2);
  scene.Color->AddRGBPoint(1100.0, 1.0, 0.8, 0.2);
  scene.Mapper->CubicInterpolationOn();
  scene.Mapper->SetSampleDistance(0.5);
  scene.LookParallel({ { 15.5, 15.5, 15.5 } }, { { 0.2, 0.1, -1.0 } }, { { 0, 1, 0 } }, 16.0);
  for (int blend : { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::ADDITIVE_BLEND })
  {
    scene.Mapper->SetBlendMode(blend);
    scene.Mapper->EmptySpaceSkippingOff();
    const auto full = scene.Render(64, 64);
    // The undershoot sheet at x ≈ 14.7 (and the ramp at x = 4): visible without skipping.
    ASSERT_GT(lumen::test::CountCovered(full, 0.01f), 20);
    scene.Mapper->EmptySpaceSkippingOn();
    const auto skipped = scene.Render(64, 64);
    const auto d = lumen::test::Compare(skipped, full);
    lumen::test::ReportMeasured("cubic overshoot, skipping on vs off, max |diff|", d.Max);
    EXPECT_LE(d.Max, 1e-6) << "blend " << blend;
  }
}

// The first-hit search skips blocks whose range excludes the iso-value; the crossing it finds
// next, and the bisection that refines it, must be those of the search without skipping, also
// for steps longer than a voxel, where the last sample before the crossing can lie in a skipped
// block. A sphere of radius 9.3 mm in a 48³ distance field of 1 mm voxels, shaded.
TEST(RayCastInvariance, EmptySpaceSkippingKeepsFirstHit)
{
  auto volume = lumen::scenes::MakeVolume({ { 48, 48, 48 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } },
    VTK_FLOAT,
    [](int i, int j, int k) {
      return std::sqrt((i - 23.2) * (i - 23.2) + (j - 24.6) * (j - 24.6) + (k - 22.9) * (k - 22.9));
    });
  RayCastScene scene(volume);
  scene.Opacity->AddPoint(0.0, 1.0);
  scene.Opacity->AddPoint(100.0, 1.0);
  scene.Color->AddRGBPoint(0.0, 1.0, 0.9, 0.8);
  scene.Color->AddRGBPoint(100.0, 1.0, 0.9, 0.8);
  scene.Property->ShadeOn();
  scene.Property->GetIsoSurfaceValues()->SetValue(0, 9.3);
  scene.Mapper->SetBlendMode(vtkVolumeMapper::ISOSURFACE_BLEND);
  scene.LookParallel({ { 23.5, 23.5, 23.5 } }, { { 0.7, -0.5, -0.9 } }, { { 0, 0, 1 } }, 12.0);
  for (double step : { 0.3, 1.1, 1.7, 2.9 })
  {
    scene.Mapper->SetSampleDistance(step);
    for (bool jitter : { false, true })
    {
      scene.Mapper->SetJittering(jitter);
      scene.Mapper->EmptySpaceSkippingOff();
      const auto full = scene.Render(48, 48);
      ASSERT_GT(lumen::test::CountCovered(full, 0.5f), 400);
      scene.Mapper->EmptySpaceSkippingOn();
      const auto d = lumen::test::Compare(scene.Render(48, 48), full);
      lumen::test::ReportMeasured("iso first hit, skipping on vs off, max |diff|, step " +
          std::to_string(step) + (jitter ? " jittered" : ""),
        d.Max);
      EXPECT_LE(d.Max, 1e-6) << "step " << step << " jitter " << jitter;
    }
  }
}

// Rays along +x with steps of 2.8 voxels sample x = 1.4, 4.2, 7.0, 9.8, ..., 21.0, 23.8, ... A
// step of the iso-value between two samples, one of which lies in a block that is skipped (its
// range with its apron excludes the iso-value), is a crossing without skipping, and must be one
// with skipping too:
// - 100 on voxels 0..9, 0 from voxel 10 (crossing at 9.5): 7.0 is in the skipped first block,
//   9.8 (value 20) past the crossing;
// - 0 on voxels 0..21, 100 from voxel 22 (crossing at 21.5): 21.0 is before the crossing, 23.8
//   (value 100) in the skipped last block.
TEST(RayCastInvariance, EmptySpaceSkippingKeepsFirstHitNextToSkippedBlocks)
{
  for (int step : { 9, 21 })
  {
    auto volume = lumen::scenes::MakeVolume({ { 32, 8, 8 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } },
      VTK_FLOAT, [step](int i, int, int) { return (i <= step) == (step == 9) ? 100.0 : 0.0; });
    RayCastScene scene(volume);
    scene.Opacity->AddPoint(0.0, 1.0);
    scene.Opacity->AddPoint(100.0, 1.0);
    scene.Color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
    scene.Color->AddRGBPoint(100.0, 1.0, 1.0, 1.0);
    scene.Property->GetIsoSurfaceValues()->SetValue(0, 50.0);
    scene.Mapper->SetBlendMode(vtkVolumeMapper::ISOSURFACE_BLEND);
    scene.Mapper->SetSampleDistance(2.8);
    scene.LookParallel({ { 15.5, 3.5, 3.5 } }, { { 1, 0, 0 } }, { { 0, 0, 1 } }, 2.0);
    scene.Mapper->EmptySpaceSkippingOff();
    const auto full = scene.Render(4, 4);
    EXPECT_EQ(lumen::test::CountCovered(full, 0.5f), 16) << "step at " << step;
    scene.Mapper->EmptySpaceSkippingOn();
    const auto skipped = scene.Render(4, 4);
    EXPECT_EQ(lumen::test::CountCovered(skipped, 0.5f), 16) << "step at " << step << ", skipping";
    EXPECT_LE(lumen::test::Compare(skipped, full).Max, 1e-6) << "step at " << step;
  }
}

// Jittering moves each ray's sample lattice by a fraction of a step: a different image, as
// close to the unjittered one as the sampling error. Measured: max |diff| 0.078 (single pixels at
// edges), mean 6.0e-4.
TEST(RayCastInvariance, JitteringChangesTheImageSlightly)
{
  PhantomScene scene("ct-angio");
  const auto plain = scene.Render(64, 64);
  scene.Mapper->JitteringOn();
  const auto jittered = scene.Render(64, 64);
  const auto again = scene.Render(64, 64);
  const auto d = lumen::test::Compare(plain, jittered);
  lumen::test::ReportMeasured("jittering on vs off, max |diff|", d.Max);
  lumen::test::ReportMeasured("jittering on vs off, mean |diff|", d.Mean);
  EXPECT_GT(d.Max, 1e-3) << "jittering changes the image";
  EXPECT_LT(d.Mean, 0.01) << "but not by more than sampling error";
  EXPECT_EQ(lumen::test::Compare(jittered, again).Max, 0.0) << "and it is deterministic";
}
