// lumenSliceMapper against its reference, lumen-raycast, and against itself: agreement on the
// default phantom at a fine slice distance, the 2D mode's image jump when the stack switches near
// 45 degrees, pre-integration against slab artifacts, and image regression baselines of each
// mode and blend (301 x 300, the anterior camera), each test named after its baseline.
#include "lumenPresetLibrary.h"
#include "lumenRayCastTestScene.h"
#include "lumenSliceTestSupport.h"
#include "lumenTestSupport.h"

#include "lumenBatchRender.h"
#include "lumenScenePhantoms.h"
#include "lumenScenePresets.h"

#include <gtest/gtest.h>

#include <vtkCamera.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
using lumen::test::ReportMeasured;

vtkSmartPointer<vtkImageData> RenderPhantom(
  const lumen::Preset& preset, const lumen::RenderSettings& settings)
{
  return lumen::test::RenderVolume(lumen::scenes::SharedPhantom().Image, preset, settings);
}

lumen::Preset Shipped(const std::string& name)
{
  return lumen::PresetLibrary().Load(name);
}

// Renders with `mapper` and with lumen-raycast at the same sample distance, writes both, and
// checks the mean and largest RGB difference.
void ExpectAgreesWithRayCast(const std::string& mapper, const lumen::Preset& preset,
  lumen::RenderSettings settings, double meanTolerance, double maxTolerance)
{
  settings.Mapper = mapper;
  const auto slices = RenderPhantom(preset, settings);
  settings.Mapper = "lumen-raycast";
  settings.Slices.reset();
  settings.PreIntegration = false;
  const auto rays = RenderPhantom(preset, settings);
  const std::string stem = lumen::test::OutputDirectory() + "/" + lumen::test::CurrentTestName();
  lumen::WritePNG(slices, stem + "-" + mapper + ".png");
  lumen::WritePNG(rays, stem + "-lumen-raycast.png");
  const auto d = lumen::test::Difference(slices, rays);
  ReportMeasured(lumen::test::CurrentTestName() + " mean |diff|", d.Mean);
  ReportMeasured(lumen::test::CurrentTestName() + " max |diff|", d.Max);
  EXPECT_LT(d.Mean, meanTolerance);
  EXPECT_LE(d.Max, maxTolerance);
}
}

// 3D mode at 0.35 mm (half the smallest spacing) against the ray caster at 0.35 mm: the same
// integral sampled on planes instead of along rays. Tolerances from the measurements with margin
// (docs/slice-mapper.md: mean 0.00006 to 0.00056, max 0.004 to 0.10).
TEST(SliceAgreement, ThreeDimensionalCompositeMatchesTheRayCaster)
{
  auto settings = lumen::test::BaselineSettings("");
  settings.SampleDistance = 0.35;
  ExpectAgreesWithRayCast("lumen-slice3d", Shipped("ct-angio"), settings, 0.0015, 0.15);
}

TEST(SliceAgreement, ThreeDimensionalProjectionsMatchTheRayCaster)
{
  auto settings = lumen::test::BaselineSettings("");
  settings.SampleDistance = 0.35;
  ExpectAgreesWithRayCast("lumen-slice3d", Shipped("mip"), settings, 0.0015, 0.15);
  ExpectAgreesWithRayCast(
    "lumen-slice3d", lumen::scenes::PhantomAveragePreset(), settings, 0.0015, 0.15);
  ExpectAgreesWithRayCast(
    "lumen-slice3d", lumen::scenes::PhantomAdditivePreset(), settings, 0.0015, 0.15);
  settings.Camera.Elevation = 0;
  ExpectAgreesWithRayCast(
    "lumen-slice3d", lumen::scenes::PhantomMinIPPreset(), settings, 0.0015, 0.15);
}

TEST(SliceAgreement, ThreeDimensionalPreClassificationMatchesTheRayCaster)
{
  auto settings = lumen::test::BaselineSettings("");
  settings.SampleDistance = 0.35;
  settings.ClassificationMode = lumen::Classification::Pre;
  ExpectAgreesWithRayCast("lumen-slice3d", Shipped("ct-angio"), settings, 0.0015, 0.15);
}

namespace
{
// An asymmetric scene of sharp-edged balls and a tilted rod, 64 voxels a side, with one voxel
// of partial volume at their surfaces: the fine detail a stack of slices samples differently
// from each side.
vtkSmartPointer<vtkImageData> Blobs()
{
  return lumen::scenes::MakeVolume({ 64, 64, 64 }, { 1, 1, 1 }, { 0, 0, 0 }, VTK_SHORT,
    [](int i, int j, int k)
    {
      auto ball = [&](double x, double y, double z, double r)
      {
        const double d = std::sqrt((i - x) * (i - x) + (j - y) * (j - y) + (k - z) * (k - z));
        return std::clamp(r - d + 0.5, 0.0, 1.0);
      };
      // A rod along (1, 1, 1) through (32, 32, 32), radius 3.
      const double t = ((i - 32.0) + (j - 32.0) + (k - 32.0)) / 3.0;
      const double dx = i - 32.0 - t, dy = j - 32.0 - t, dz = k - 32.0 - t;
      const double rod = std::clamp(3.5 - std::sqrt(dx * dx + dy * dy + dz * dz), 0.0, 1.0);
      return 1000.0 *
        std::max(
          { ball(20, 30, 25, 9), 0.8 * ball(44, 36, 40, 7), 0.6 * ball(32, 16, 48, 5), 0.9 * rod });
    });
}

struct TurntableFrame
{
  vtkSmartPointer<vtkImageData> Image;
  int Axis = -1;
};

TurntableFrame RenderTurned(vtkImageData* volume, int mode, double azimuth)
{
  lumen::test::SliceScene scene(volume, 128);
  scene.Color->AddRGBPoint(0, 0.3, 0.5, 1.0);
  scene.Color->AddRGBPoint(1000, 1.0, 0.9, 0.6);
  scene.Opacity->AddPoint(400, 0.0);
  scene.Opacity->AddPoint(600, 0.6);
  scene.Mapper->SetSliceMode(mode);
  scene.Mapper->SetSampleDistance(0.25);
  scene.Renderer->GetActiveCamera()->Azimuth(azimuth);
  scene.Renderer->GetActiveCamera()->Elevation(10);
  TurntableFrame frame;
  frame.Image = scene.Render();
  EXPECT_TRUE(scene.Errors.empty()) << scene.Errors.front();
  frame.Axis = scene.Mapper->GetLastStackAxis();
  return frame;
}
}

// The textbook's 45-degree artifact, measured. The 2D mode's error against the 3D mode at a fine
// spacing (the same view) changes little when the view turns by 0.4 degrees within one stack
// (44.0 -> 44.4 degrees), and much more when the stack switches (44.8 -> 45.2 degrees): every
// sampling point jumps to the other stack's planes.
TEST(SliceTurntable, TwoDimensionalStacksJumpWhereTheStackSwitches)
{
  auto volume = Blobs();
  // The signed error of the 2D mode's red channel per pixel at `degrees`, and its stack.
  auto error = [&](double degrees, int& axis)
  {
    const auto flat = RenderTurned(volume, lumenSliceMapper::SLICES_2D, degrees);
    const auto fine = RenderTurned(volume, lumenSliceMapper::SLICES_3D, degrees);
    axis = flat.Axis;
    const auto* a = static_cast<const unsigned char*>(flat.Image->GetScalarPointer());
    const auto* b = static_cast<const unsigned char*>(fine.Image->GetScalarPointer());
    std::vector<double> e(3 * static_cast<size_t>(flat.Image->GetNumberOfPoints()));
    for (size_t i = 0; i < e.size(); ++i)
    {
      e[i] = (a[i] - b[i]) / 255.0;
    }
    return e;
  };
  auto change = [](const std::vector<double>& a, const std::vector<double>& b)
  {
    double sum = 0;
    for (size_t i = 0; i < a.size(); ++i)
    {
      sum += std::abs(a[i] - b[i]);
    }
    return sum / static_cast<double>(a.size());
  };
  int axis[4];
  const auto e0 = error(44.0, axis[0]);
  const auto e1 = error(44.4, axis[1]);
  const auto e2 = error(44.8, axis[2]);
  const auto e3 = error(45.2, axis[3]);
  EXPECT_EQ(axis[0], axis[2]);
  EXPECT_NE(axis[2], axis[3]) << "the stack switches at 45 degrees";
  const double within = change(e0, e1);
  const double across = change(e2, e3);
  ReportMeasured("2D error change 44.0->44.4 (one stack)", within);
  ReportMeasured("2D error change 44.8->45.2 (stack switch)", across);
  EXPECT_GT(across, 2.0 * within); // measured on llvmpipe: 2.9 times
}

// At few slices a steep transfer function falls between the slices (slab rings); pre-integration
// integrates it between them. Its error against the ray caster at 0.02 mm is smaller at every
// slice count and shrinks as slices are added.
TEST(SlicePreIntegration, RemovesSlabArtifactsOfASteepTransferFunction)
{
  auto volume = lumen::scenes::SteepShellVolume();
  auto settings = lumen::test::SmallParallel("lumen-raycast", 128);
  settings.Camera.Azimuth = 20;
  settings.Camera.Elevation = 30;
  settings.SampleDistance = 0.02;
  const auto reference =
    lumen::test::RenderVolume(volume, lumen::scenes::SteepShellPreset(), settings);
  lumen::WritePNG(reference,
    lumen::test::OutputDirectory() + "/" + lumen::test::CurrentTestName() + "-reference.png");
  settings.SampleDistance.reset();
  settings.Mapper = "lumen-slice3d";
  double previous = 1.0;
  for (int slices : { 12, 24, 48 })
  {
    settings.Slices = slices;
    const std::string stem = lumen::test::OutputDirectory() + "/" + lumen::test::CurrentTestName() +
      "-" + std::to_string(slices);
    settings.PreIntegration = false;
    const auto plainImage =
      lumen::test::RenderVolume(volume, lumen::scenes::SteepShellPreset(), settings);
    settings.PreIntegration = true;
    const auto integratedImage =
      lumen::test::RenderVolume(volume, lumen::scenes::SteepShellPreset(), settings);
    lumen::WritePNG(plainImage, stem + "-post.png");
    lumen::WritePNG(integratedImage, stem + "-preintegrated.png");
    const double plain = lumen::test::Difference(plainImage, reference).Mean;
    const double integrated = lumen::test::Difference(integratedImage, reference).Mean;
    ReportMeasured(std::to_string(slices) + " slices mean |diff|, post-classified", plain);
    ReportMeasured(std::to_string(slices) + " slices mean |diff|, pre-integrated", integrated);
    EXPECT_LT(integrated, 0.5 * plain) << slices << " slices";
    EXPECT_LT(integrated, previous) << slices << " slices";
    previous = integrated;
  }
  // 2D mode: its slabs are the voxel planes (0.5 mm apart), still far coarser than the shell.
  settings.Mapper = "lumen-slice2d";
  settings.Slices.reset();
  settings.PreIntegration = false;
  const double plain = lumen::test::Difference(
    lumen::test::RenderVolume(volume, lumen::scenes::SteepShellPreset(), settings), reference)
                         .Mean;
  settings.PreIntegration = true;
  const double integrated = lumen::test::Difference(
    lumen::test::RenderVolume(volume, lumen::scenes::SteepShellPreset(), settings), reference)
                              .Mean;
  ReportMeasured("2D mean |diff|, post-classified", plain);
  ReportMeasured("2D mean |diff|, pre-integrated", integrated);
  EXPECT_LT(integrated, 0.5 * plain);
}

// Shaded, a pre-integrated slab takes the mean of its front and back gradients: at a ball's
// surface the slabs begin in the constant background (zero gradient) and would otherwise be lit
// by the ambient term alone, darker than the reference (found by lumen-bench on the aneurysm).
TEST(SlicePreIntegration, ShadedSlabsAreLitLikeTheReference)
{
  auto volume = lumen::scenes::MakeVolume({ 64, 64, 64 }, { 0.5, 0.5, 0.5 }, { 0, 0, 0 }, VTK_FLOAT,
    [](int i, int j, int k)
    {
      const double x = 0.5 * (i - 31.5), y = 0.5 * (j - 31.5), z = 0.5 * (k - 31.5);
      // 1000 inside r = 10 mm, 0 outside, over a 1 mm edge.
      return 1000.0 * std::clamp(10.5 - std::sqrt(x * x + y * y + z * z), 0.0, 1.0);
    });
  lumen::Preset preset;
  preset.Name = "ball-surface";
  preset.Color = { { 0, 1, 0.8, 0.5 }, { 1000, 0.5, 0.8, 1 } };
  preset.Opacity = { { 300, 0 }, { 500, 0.9 }, { 700, 0 } };
  preset.InterpolationMode = lumen::Interpolation::Linear;
  preset.Shade = true;
  preset.Ambient = 0.2;
  preset.Diffuse = 0.7;
  preset.Specular = 0.3;
  auto settings = lumen::test::SmallParallel("lumen-raycast", 128);
  settings.Camera.Azimuth = 20;
  settings.Camera.Elevation = 30;
  settings.SampleDistance = 0.02;
  const auto reference = lumen::test::RenderVolume(volume, preset, settings);
  settings.SampleDistance.reset();
  for (const char* mapper : { "lumen-slice3d", "lumen-slice2d" })
  {
    settings.Mapper = mapper;
    settings.Slices.reset();
    if (settings.Mapper == "lumen-slice3d")
    {
      settings.Slices = 24;
    }
    settings.PreIntegration = false;
    const double plain =
      lumen::test::Difference(lumen::test::RenderVolume(volume, preset, settings), reference).Mean;
    settings.PreIntegration = true;
    const double integrated =
      lumen::test::Difference(lumen::test::RenderVolume(volume, preset, settings), reference).Mean;
    ReportMeasured(std::string(mapper) + " shaded mean |diff|, post-classified", plain);
    ReportMeasured(std::string(mapper) + " shaded mean |diff|, pre-integrated", integrated);
    EXPECT_LT(integrated, 0.5 * plain) << mapper;
  }
}

// A volume whose direction matrix turns and mirrors it renders, in both modes, where the ray
// caster (which honours the matrix) renders it.
TEST(SliceAgreement, TheDirectionMatrixIsHonoured)
{
  auto volume = Blobs();
  const double c = std::cos(0.5), s = std::sin(0.5);
  // A rotation by 0.5 rad about z, then a mirror of y: determinant −1.
  const double direction[9] = { c, -s, 0, -s, -c, 0, 0, 0, 1 };
  volume->SetDirectionMatrix(direction);
  volume->SetOrigin(10, -20, 5);
  lumen::Preset preset;
  preset.Name = "blobs";
  preset.Color = { { 0, 0.3, 0.5, 1.0 }, { 1000, 1.0, 0.9, 0.6 } };
  preset.Opacity = { { 400, 0 }, { 600, 0.3 } };
  preset.InterpolationMode = lumen::Interpolation::Linear;
  auto settings = lumen::test::SmallParallel("lumen-raycast", 128);
  settings.Camera.Azimuth = 30;
  settings.Camera.Elevation = 20;
  settings.SampleDistance = 0.25;
  const auto rays = lumen::test::RenderVolume(volume, preset, settings);
  for (const char* mapper : { "lumen-slice3d", "lumen-slice2d" })
  {
    settings.Mapper = mapper;
    if (settings.Mapper == "lumen-slice2d")
    {
      settings.SampleDistance.reset(); // its slices are the voxel planes
    }
    const auto d =
      lumen::test::Difference(lumen::test::RenderVolume(volume, preset, settings), rays);
    ReportMeasured(
      std::string(mapper) + " vs lumen-raycast, turned and mirrored, mean |diff|", d.Mean);
    ReportMeasured(
      std::string(mapper) + " vs lumen-raycast, turned and mirrored, max |diff|", d.Max);
    EXPECT_LT(d.Mean, 0.01) << mapper;
  }
  // The same with the identity direction differs: the matrix matters in this view.
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  volume->SetDirectionMatrix(identity);
  settings.Mapper = "lumen-slice3d";
  EXPECT_GT(
    lumen::test::Difference(lumen::test::RenderVolume(volume, preset, settings), rays).Mean, 0.03);
}

namespace
{
std::string CompareWithBaseline(vtkImageData* image)
{
  return lumen::test::CompareWithBaseline(image, lumen::test::CurrentTestName());
}

lumen::RenderSettings Baseline(const char* mapper, lumen::BlendMode blend)
{
  auto settings = lumen::test::BaselineSettings(mapper);
  settings.Blend = blend;
  if (blend == lumen::BlendMode::MinimumIntensity)
  {
    settings.Camera.Elevation = 0; // see TestRayCastBaselines: anterior rays all reach air
  }
  return settings;
}

lumen::Preset BlendPreset(lumen::BlendMode blend)
{
  switch (blend)
  {
    case lumen::BlendMode::MaximumIntensity:
      return Shipped("mip");
    case lumen::BlendMode::MinimumIntensity:
      return lumen::scenes::PhantomMinIPPreset();
    case lumen::BlendMode::AverageIntensity:
      return lumen::scenes::PhantomAveragePreset();
    case lumen::BlendMode::Additive:
      return lumen::scenes::PhantomAdditivePreset();
    default:
      return Shipped("ct-angio");
  }
}

void ExpectBaseline(const char* mapper, lumen::BlendMode blend)
{
  EXPECT_EQ(CompareWithBaseline(RenderPhantom(BlendPreset(blend), Baseline(mapper, blend))), "");
}
}

// One baseline per mode and blend, named TestSlice<mode>Phantom<blend>.
#define LUMEN_SLICE_BASELINE(mode, mapper, blendName, blend)                                       \
  TEST(SliceBaseline, TestSlice##mode##Phantom##blendName)                                         \
  {                                                                                                \
    ExpectBaseline(mapper, lumen::BlendMode::blend);                                               \
  }

LUMEN_SLICE_BASELINE(2D, "lumen-slice2d", Composite, Composite)
LUMEN_SLICE_BASELINE(2D, "lumen-slice2d", MIP, MaximumIntensity)
LUMEN_SLICE_BASELINE(2D, "lumen-slice2d", MinIP, MinimumIntensity)
LUMEN_SLICE_BASELINE(2D, "lumen-slice2d", Average, AverageIntensity)
LUMEN_SLICE_BASELINE(2D, "lumen-slice2d", Additive, Additive)
LUMEN_SLICE_BASELINE(3D, "lumen-slice3d", Composite, Composite)
LUMEN_SLICE_BASELINE(3D, "lumen-slice3d", MIP, MaximumIntensity)
LUMEN_SLICE_BASELINE(3D, "lumen-slice3d", MinIP, MinimumIntensity)
LUMEN_SLICE_BASELINE(3D, "lumen-slice3d", Average, AverageIntensity)
LUMEN_SLICE_BASELINE(3D, "lumen-slice3d", Additive, Additive)
