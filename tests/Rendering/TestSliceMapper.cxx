// lumenSliceMapper's physics and limits on synthetic volumes, through OpenGL (Mesa llvmpipe under
// Xvfb here): Beer-Lambert through a homogeneous box in both modes, opacity correction on and
// off, the projections' known extremes, opaque geometry, bricking, 16-bit data and the errors.
#include "lumenError.h"
#include "lumenRayCastTestScene.h"
#include "lumenScenePresets.h"
#include "lumenSliceTestSupport.h"

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

#include <cmath>
#include <functional>
#include <string>

namespace
{
using lumen::scenes::ConstantPreset;
using lumen::scenes::MakeVolume;
using lumen::test::RenderVolume;
using lumen::test::SmallParallel;

// 8-bit read-back: half a step of rounding plus a step of rasterisation slack.
constexpr double Tolerance = 1.5 / 255.0;

// The mean red channel over the central 8 x 8 pixels.
double CentreRed(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  double sum = 0;
  for (int j = dims[1] / 2 - 4; j < dims[1] / 2 + 4; ++j)
  {
    for (int i = dims[0] / 2 - 4; i < dims[0] / 2 + 4; ++i)
    {
      double rgb[3];
      lumen::test::Pixel(image, i, j, rgb);
      sum += rgb[0];
    }
  }
  return sum / 64.0;
}

// A box of values near 100, 1 mm voxels.
vtkSmartPointer<vtkImageData> Box(int nx, int ny, int nz, int type = VTK_SHORT)
{
  return MakeVolume({ nx, ny, nz }, { 1, 1, 1 }, { -3, 5, 2 }, type,
    [](int i, int, int) { return 100.0 + (i % 2); });
}
}

// The box of voxel centres is 19 mm deep; with α₀ = 0.05 per mm its opacity is 1 − 0.95¹⁹,
// whatever the slice count, when the opacity is corrected for the slab.
TEST(SliceMapperPhysics, BeerLambertThroughABoxAtAnySliceCount)
{
  auto box = Box(20, 20, 20);
  const double expected = 1.0 - std::pow(0.95, 19.0);
  for (int slices : { 4, 19, 76 })
  {
    auto s = SmallParallel("lumen-slice3d");
    s.Slices = slices;
    EXPECT_NEAR(CentreRed(RenderVolume(box, ConstantPreset(50, 150, 0.05), s)), expected, Tolerance)
      << slices << " slices";
  }
  auto s = SmallParallel("lumen-slice3d");
  s.SampleDistance = 0.25;
  EXPECT_NEAR(CentreRed(RenderVolume(box, ConstantPreset(50, 150, 0.05), s)), expected, Tolerance);
}

// Without correction each slice keeps the opacity per unit distance: N slices give 1 − 0.95ᴺ,
// the brightness follows the slice count instead of the depth.
TEST(SliceMapperPhysics, WithoutCorrectionTheOpacityFollowsTheSliceCount)
{
  auto box = Box(20, 20, 20);
  for (int slices : { 4, 19, 76 })
  {
    auto s = SmallParallel("lumen-slice3d");
    s.Slices = slices;
    s.OpacityCorrection = false;
    EXPECT_NEAR(CentreRed(RenderVolume(box, ConstantPreset(50, 150, 0.05), s)),
      1.0 - std::pow(0.95, slices), Tolerance)
      << slices << " slices";
  }
}

// 2D mode: a slab of 6 voxel planes (1 mm apart) seen at θ from its normal. A ray crosses each
// plane's slab over 1/cos θ mm: corrected, the opacity is 1 − 0.95^(6/cos θ) and grows with θ;
// uncorrected it stays 1 − 0.95⁶ (the textbook's apparent brightness change as the view turns).
TEST(SliceMapperPhysics, TwoDimensionalStacksCorrectForTheObliquePath)
{
  auto slab = Box(40, 40, 6);
  const double uncorrected = 1.0 - std::pow(0.95, 6.0);
  for (double degrees : { 0.0, 25.0, 40.0 })
  {
    auto s = SmallParallel("lumen-slice2d");
    s.Camera.Azimuth = degrees;
    const double corrected = 1.0 - std::pow(0.95, 6.0 / std::cos(degrees * M_PI / 180.0));
    EXPECT_NEAR(
      CentreRed(RenderVolume(slab, ConstantPreset(50, 150, 0.05), s)), corrected, Tolerance)
      << degrees << " degrees, corrected";
    s.OpacityCorrection = false;
    const double shown = CentreRed(RenderVolume(slab, ConstantPreset(50, 150, 0.05), s));
    EXPECT_NEAR(shown, uncorrected, Tolerance) << degrees << " degrees, uncorrected";
    if (degrees == 40.0)
    {
      EXPECT_GT(corrected - shown, 0.05) << "the uncorrected stack is visibly too faint";
    }
  }
}

// The projections return the known extreme of the values along the ray, classified after: a
// block of 600 in zeros (maximum), of 400 in 1000 (minimum); a homogeneous 500 (average).
TEST(SliceMapperPhysics, ProjectionsReturnTheKnownValue)
{
  lumen::Preset ramp;
  ramp.Name = "ramp";
  ramp.Color = { { 0, 0, 0, 0 }, { 1000, 1, 1, 1 } };
  ramp.Opacity = { { 0, 0 }, { 1000, 1 } };
  ramp.InterpolationMode = lumen::Interpolation::Linear;
  auto inBlock = [](int i, int j, int k)
  { return i >= 8 && i < 16 && j >= 8 && j < 16 && k >= 8 && k < 16; };
  auto maximum = MakeVolume({ 24, 24, 24 }, { 1, 1, 1 }, { 0, 0, 0 }, VTK_SHORT,
    [&](int i, int j, int k) { return inBlock(i, j, k) ? 600.0 : 0.0; });
  auto minimum = MakeVolume({ 24, 24, 24 }, { 1, 1, 1 }, { 0, 0, 0 }, VTK_SHORT,
    [&](int i, int j, int k) { return inBlock(i, j, k) ? 400.0 : 1000.0; });
  auto average = MakeVolume({ 24, 24, 24 }, { 1, 1, 1 }, { 0, 0, 0 }, VTK_SHORT,
    [](int i, int, int) { return i % 2 ? 499.0 : 501.0; });
  for (const char* mapper : { "lumen-slice2d", "lumen-slice3d" })
  {
    auto s = SmallParallel(mapper);
    s.Blend = lumen::BlendMode::MaximumIntensity;
    EXPECT_NEAR(CentreRed(RenderVolume(maximum, ramp, s)), 0.6 * 0.6, Tolerance) << mapper;
    s.Blend = lumen::BlendMode::MinimumIntensity;
    EXPECT_NEAR(CentreRed(RenderVolume(minimum, ramp, s)), 0.4 * 0.4, Tolerance) << mapper;
    s.Blend = lumen::BlendMode::AverageIntensity;
    EXPECT_NEAR(CentreRed(RenderVolume(average, ramp, s)), 0.5 * 0.5, Tolerance) << mapper;
  }
}

// Opaque geometry in front hides the volume; behind it, the volume is composited over it.
TEST(SliceMapperScene, OpaqueGeometryBoundsTheSlices)
{
  auto box = Box(20, 20, 20);
  for (const bool front : { true, false })
  {
    lumen::test::SliceScene scene(box);
    scene.Color->AddRGBPoint(0, 1, 1, 1);
    scene.Opacity->AddPoint(50, 0.05);
    scene.Opacity->AddPoint(150, 0.05);
    scene.Mapper->SetNumberOfSlices(19); // 1 mm slabs through the 19 mm box
    vtkNew<vtkPlaneSource> plane;        // the left half of the view, in front of or behind the box
    const double z = front ? 40.0 : -30.0;
    plane->SetOrigin(-20, -10, z);
    plane->SetPoint1(6.5, -10, z);
    plane->SetPoint2(-20, 40, z);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(1, 0, 0);
    actor->GetProperty()->SetAmbient(1);
    actor->GetProperty()->SetDiffuse(0);
    actor->GetProperty()->LightingOff();
    const double alpha = 1.0 - std::pow(0.95, 19.0);
    double left[3], right[3];
    // First without the plane: the mapper keeps a cleared depth texture and reads no z-buffer;
    // the plane added afterwards must still bound the slices, and hidden again must not.
    lumen::test::Pixel(scene.Render(), 20, 32, left);
    EXPECT_NEAR(left[1], alpha, Tolerance) << "no geometry yet";
    scene.Renderer->AddActor(actor); // the camera stays reset to the box alone
    auto image = scene.Render();
    ASSERT_TRUE(scene.Errors.empty()) << scene.Errors.front();
    lumen::test::Pixel(image, 20, 32, left);
    lumen::test::Pixel(image, 44, 32, right);
    EXPECT_NEAR(right[1], alpha, Tolerance) << "the volume alone";
    EXPECT_NEAR(left[0], 1.0, Tolerance);
    EXPECT_NEAR(left[1], front ? 0.0 : alpha, Tolerance)
      << (front ? "the plane hides the volume" : "the volume over the plane");
    actor->VisibilityOff();
    lumen::test::Pixel(scene.Render(), 20, 32, left);
    EXPECT_NEAR(left[0], alpha, Tolerance) << "the plane hidden";
    EXPECT_NEAR(left[1], alpha, Tolerance) << "the plane hidden";
  }
}

// Bricks (3D) share a voxel plane and tiles (2D) a row of voxels, so the bricked image equals
// the single-texture image.
TEST(SliceMapperScene, BrickingLeavesTheImageUnchanged)
{
  auto volume = MakeVolume({ 48, 40, 36 }, { 0.8, 0.9, 1.1 }, { 0, 0, 0 }, VTK_SHORT,
    [](int i, int j, int k)
    {
      const double x = i - 24.0, y = j - 20.0, z = k - 18.0;
      return 1000.0 * std::exp(-(x * x + y * y + z * z) / 200.0) + 10.0 * i;
    });
  auto render = [&](int mode, double megabytes, int& bricks)
  {
    lumen::test::SliceScene scene(volume, 96);
    scene.Mapper->SetSliceMode(mode);
    scene.Color->AddRGBPoint(0, 0.2, 0.4, 1);
    scene.Color->AddRGBPoint(1200, 1, 0.8, 0.3);
    scene.Opacity->AddPoint(300, 0);
    scene.Opacity->AddPoint(900, 0.3);
    scene.Mapper->SetSampleDistance(0.5);
    scene.Mapper->SetMaximumTextureMemory(megabytes);
    scene.Renderer->GetActiveCamera()->Azimuth(30);
    scene.Renderer->GetActiveCamera()->Elevation(20);
    auto image = scene.Render();
    EXPECT_TRUE(scene.Errors.empty()) << scene.Errors.front();
    bricks = scene.Mapper->GetLastBrickCount();
    return image;
  };
  for (const int mode : { lumenSliceMapper::SLICES_3D, lumenSliceMapper::SLICES_2D })
  {
    const std::string name = mode == lumenSliceMapper::SLICES_3D ? "3D" : "2D";
    int one = 0, many = 0;
    auto whole = render(mode, 1024, one);
    // 3D: 13107 voxels a brick; 2D: 512 voxels a tile of a slice.
    auto bricked = render(mode, mode == lumenSliceMapper::SLICES_3D ? 0.05 : 0.002, many);
    EXPECT_EQ(one, 1) << name;
    EXPECT_GE(many, 4) << name;
    // The same texels are read; what remains is the filter's fixed-point weights near the
    // shared planes and rows (measured on llvmpipe: 3D at most 2/255; 2D one seam pixel 7/255).
    const auto d = lumen::test::Difference(whole, bricked);
    const int off = lumen::test::ChannelsOffBy(whole, bricked, 2);
    lumen::test::ReportMeasured(name + " bricked vs whole max |diff|", d.Max);
    lumen::test::ReportMeasured(name + " bricked vs whole mean |diff|", d.Mean);
    lumen::test::ReportMeasured(name + " bricked vs whole channels off by > 2/255", off);
    EXPECT_LE(off, 6) << name;
    EXPECT_LE(d.Max, 8.0 / 255.0 + 1e-9) << name;
    EXPECT_LT(d.Mean, 1e-4) << name;
  }
}

// Values one apart at 40000 stay apart: the texture holds them as float, not as 8 bits.
TEST(SliceMapperScene, SixteenBitValuesKeepTheirPrecision)
{
  auto volume = MakeVolume({ 32, 32, 8 }, { 1, 1, 1 }, { 0, 0, 0 }, VTK_UNSIGNED_SHORT,
    [](int i, int, int) { return i < 16 ? 40000.0 : 40001.0; });
  for (const char* mapper : { "lumen-slice2d", "lumen-slice3d" })
  {
    lumen::Preset step;
    step.Name = "step";
    step.Color = { { 40000, 1, 1, 1 }, { 40001, 1, 1, 1 } };
    step.Opacity = { { 40000, 0 }, { 40001, 0.1 } };
    step.InterpolationMode = lumen::Interpolation::Nearest;
    auto image = RenderVolume(volume, step, SmallParallel(mapper));
    double left[3], right[3];
    lumen::test::Pixel(image, 16, 32, left);
    lumen::test::Pixel(image, 48, 32, right);
    EXPECT_NEAR(left[0], 0.0, Tolerance) << mapper;
    // 2D: the 8 voxel planes, 1 mm each; 3D: the 7 mm between the first and last voxel centres.
    const double depth = std::string(mapper) == "lumen-slice2d" ? 8.0 : 7.0;
    EXPECT_NEAR(right[0], 1.0 - std::pow(0.9, depth), Tolerance) << mapper;
  }
}

// What the mapper cannot do is an error naming it, and the render goes on without a crash.
TEST(SliceMapperScene, UnsupportedRequestsAreErrors)
{
  auto box = Box(16, 16, 16);
  auto expectError =
    [&](const std::function<void(lumen::test::SliceScene&)>& setUp, const std::string& words)
  {
    lumen::test::SliceScene scene(box);
    scene.Color->AddRGBPoint(0, 1, 1, 1);
    scene.Opacity->AddPoint(0, 0.1);
    setUp(scene);
    scene.Render();
    ASSERT_FALSE(scene.Errors.empty()) << words;
    EXPECT_NE(scene.Errors.front().find(words), std::string::npos)
      << words << ": " << scene.Errors.front();
  };
  expectError(
    [](lumen::test::SliceScene& s) { s.Mapper->SetBlendModeToIsoSurface(); }, "no blend mode");
  expectError(
    [](lumen::test::SliceScene& s)
    {
      s.Mapper->SetBlendModeToMaximumIntensity();
      s.Mapper->PreClassificationOn();
    },
    "composite and additive");
  expectError(
    [](lumen::test::SliceScene& s)
    {
      s.Mapper->PreIntegrationOn();
      s.Mapper->PreClassificationOn();
    },
    "exclude each other");
  expectError(
    [](lumen::test::SliceScene& s)
    {
      s.Mapper->PreIntegrationOn();
      s.Mapper->OpacityCorrectionOff();
    },
    "opacity correction");
  expectError(
    [](lumen::test::SliceScene& s)
    {
      s.Mapper->PreIntegrationOn();
      vtkNew<vtkPiecewiseFunction> g;
      g->AddPoint(0, 0);
      g->AddPoint(10, 1);
      s.Property->SetGradientOpacity(g);
    },
    "gradient opacity");
  expectError([](lumen::test::SliceScene& s) { s.Mapper->SetMaximumTextureMemory(1e-6); },
    "cannot be bricked");
}
