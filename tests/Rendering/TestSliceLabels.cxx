// lumenSliceMapper with segments: each fragment classified by the transfer functions of the labels
// around it (lumenLabelField.h, shaders/lumenSliceLabelClassify.glsl), in both modes, through
// OpenGL (Mesa llvmpipe under Xvfb here). The same physics the ray caster's label tests check
// (TestRayCastLabels.cxx), and agreement with the ray caster's label rendering on the phantom.
#include "lumenBallError.h"
#include "lumenBatchRender.h"
#include "lumenBuiltinRenderingMethods.h"
#include "lumenLabelScenes.h"
#include "lumenPresetLibrary.h"
#include "lumenRayCastTestScene.h"
#include "lumenSegmentTable.h"
#include "lumenSliceTestSupport.h"
#include "lumenTestSupport.h"
#include "lumenVolumePropertyBuilder.h"

#include "lumenScenePhantoms.h"

#include <gtest/gtest.h>

#include <vtkCamera.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace
{
using lumen::test::ReportMeasured;
using lumen::test::Vec3;

// The label scenes and their transfer functions (lumenLabelScenes.h).
using namespace lumen::scenes;

constexpr int N = LabelSceneSize;

lumen::SegmentTable Table(std::initializer_list<lumen::Segment> segments)
{
  lumen::SegmentTable t;
  t.Segments = segments;
  return t;
}

// The ramp volume seen obliquely with a parallel camera, the volume's own function `own`.
struct LabelScene : lumen::test::SliceScene
{
  LabelScene(vtkImageData* volume, const lumen::Preset& own, int mode)
    : SliceScene(volume, 96)
  {
    lumen::ApplyPreset(own, this->Property);
    this->Mapper->SetSliceMode(mode);
    this->Mapper->SetSampleDistance(0.5);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetFocalPoint(15.5, 15.5, 15.5);
    camera->SetPosition(15.5 - 0.3 * 100, 15.5 + 0.4 * 100, 15.5 + 1.0 * 100);
    camera->SetViewUp(0, 1, 0);
    camera->SetParallelScale(17.0);
  }

  vtkSmartPointer<vtkImageData> With(vtkImageData* labels, const lumen::SegmentTable& table)
  {
    this->Mapper->SetLabelMap(labels);
    this->Mapper->SetSegments(table);
    return this->Render();
  }
};

double MaxDifference(vtkImageData* a, vtkImageData* b)
{
  return lumen::test::Difference(a, b).Max;
}

// Pixels with some channel above `level`.
int Covered(vtkImageData* image, double level = 0.05)
{
  int dims[3];
  image->GetDimensions(dims);
  int count = 0;
  for (int j = 0; j < dims[1]; ++j)
  {
    for (int i = 0; i < dims[0]; ++i)
    {
      double rgb[3];
      lumen::test::Pixel(image, i, j, rgb);
      count += std::max({ rgb[0], rgb[1], rgb[2] }) > level ? 1 : 0;
    }
  }
  return count;
}

class SliceLabels : public ::testing::TestWithParam<int>
{
};

std::string ModeName(const ::testing::TestParamInfo<int>& info)
{
  return info.param == lumenSliceMapper::SLICES_2D ? "TwoD" : "ThreeD";
}
}

// "Without that segment's voxels": a segment of zero opacity must give, pixel for pixel, the
// image whose label map has that segment's voxels set to 0, the volume's own function being
// transparent (TestRayCastLabels.cxx explains why that is the image without them).
TEST_P(SliceLabels, ZeroOpacitySegmentEqualsItsVoxelsRemoved)
{
  auto volume = LabelRampVolume();
  LabelScene scene(volume, TransparentPreset(), GetParam());
  auto table =
    Table({ MakeSegment(1, LabelRampPreset(0.6, true)), MakeSegment(2, TransparentPreset()) });
  const auto withZero = scene.With(TwoBalls(1, 2), table);
  const auto removed = scene.With(TwoBalls(1, 0), table);
  ASSERT_TRUE(scene.Errors.empty()) << scene.Errors.front();
  ASSERT_GT(Covered(removed), 200); // segment 1 is there
  EXPECT_EQ(MaxDifference(withZero, removed), 0.0);

  // And segment 2 at non-zero opacity does show: the test above can fail.
  table.Segments[1] = MakeSegment(2, LabelRampPreset(0.6, false));
  EXPECT_GT(MaxDifference(scene.With(TwoBalls(1, 2), table), removed), 0.1);
}

// A hidden segment is a segment of zero opacity: the same image, pixel for pixel.
TEST_P(SliceLabels, HiddenSegmentEqualsZeroOpacity)
{
  auto volume = LabelRampVolume();
  LabelScene scene(volume, LabelRampPreset(0.3, false), GetParam());
  const auto hidden = scene.With(TwoBalls(1, 2),
    Table({ MakeSegment(1, LabelRampPreset(0.6, true)),
      MakeSegment(2, LabelRampPreset(0.9, true), false) }));
  const auto zero = scene.With(TwoBalls(1, 2),
    Table({ MakeSegment(1, LabelRampPreset(0.6, true)), MakeSegment(2, TransparentPreset()) }));
  ASSERT_TRUE(scene.Errors.empty()) << scene.Errors.front();
  ASSERT_GT(Covered(hidden), 200);
  EXPECT_EQ(MaxDifference(hidden, zero), 0.0);
}

// One segment whose transfer function is the volume's: the image without labels. Where a
// fragment's cell holds one class its weight is exactly 1 and its table the volume's, entry for
// entry; across the boundary with label 0 the weights of the two classes sum to 1 within float
// rounding (1e-7), which the 8-bit image could show as a step of 1/255 at most. Measured: none.
// Shaded, with gradient opacity, so that every part of the class's classification is compared.
TEST_P(SliceLabels, SegmentWithTheVolumesFunctionEqualsNoLabels)
{
  auto volume = LabelRampVolume();
  lumen::Preset own = LabelRampPreset(0.5, true);
  own.GradientOpacity = { { 0.0, 0.2 }, { 6.0, 1.0 } };
  LabelScene scene(volume, own, GetParam());
  const auto without = scene.Render();
  const auto with = scene.With(TwoBalls(1, 2), Table({ MakeSegment(1, own), MakeSegment(2, own) }));
  ASSERT_TRUE(scene.Errors.empty()) << scene.Errors.front();
  ASSERT_GT(Covered(without), 1000);
  const auto d = lumen::test::Difference(with, without);
  ReportMeasured(lumen::test::CurrentTestName() + " max |diff|", d.Max);
  EXPECT_LT(d.Mean, 1e-4);
  EXPECT_LE(d.Max, 1.0 / 255.0 + 1e-9);
}

// Label ids above 255 (a uint16 map) classify as their segments do: the same image as the
// uint8 map with ids 1 and 2. 65535, the largest id, is also the cell texture's "mixed" mark: its
// cells take the general path, which must give the same image.
TEST_P(SliceLabels, WideIdsRenderAsNarrowOnes)
{
  auto volume = LabelRampVolume();
  LabelScene scene(volume, LabelRampPreset(0.2, false), GetParam());
  const auto narrow = scene.With(TwoBalls(1, 2),
    Table(
      { MakeSegment(1, LabelRampPreset(0.6, true)), MakeSegment(2, LabelRampPreset(0.9, false)) }));
  const auto wide = scene.With(TwoBalls(300, 65535, VTK_UNSIGNED_SHORT),
    Table({ MakeSegment(300, LabelRampPreset(0.6, true)),
      MakeSegment(65535, LabelRampPreset(0.9, false)) }));
  ASSERT_TRUE(scene.Errors.empty()) << scene.Errors.front();
  ASSERT_GT(Covered(narrow), 200);
  EXPECT_EQ(MaxDifference(narrow, wide), 0.0);
}

// Bricks (3D) and plane tiles (2D) carry their labels: a budget that splits the textures gives
// the image of the single texture, within what TestSliceMapper's BrickingLeavesTheImageUnchanged
// allows for the filter's fixed-point weights near the shared planes (the label weights are
// computed from the same texture coordinates, in each brick's own texels).
TEST_P(SliceLabels, BrickedLabelsEqualOneTexture)
{
  auto volume = LabelRampVolume();
  LabelScene scene(volume, LabelRampPreset(0.2, false), GetParam());
  const auto table = Table(
    { MakeSegment(1, LabelRampPreset(0.6, true)), MakeSegment(2, LabelRampPreset(0.9, false)) });
  const auto whole = scene.With(TwoBalls(1, 2), table);
  ASSERT_EQ(scene.Mapper->GetLastBrickCount(), 1);
  scene.Mapper->SetMaximumTextureMemory(GetParam() == lumenSliceMapper::SLICES_2D ? 0.0008 : 0.03);
  const auto split = scene.With(TwoBalls(1, 2), table);
  ASSERT_TRUE(scene.Errors.empty()) << scene.Errors.front();
  EXPECT_GT(scene.Mapper->GetLastBrickCount(), 1);
  const auto d = lumen::test::Difference(whole, split);
  const int off = lumen::test::ChannelsOffBy(whole, split, 2);
  ReportMeasured(lumen::test::CurrentTestName() + " max |diff|", d.Max);
  ReportMeasured(lumen::test::CurrentTestName() + " mean |diff|", d.Mean);
  ReportMeasured(lumen::test::CurrentTestName() + " channels off by > 2/255", off);
  EXPECT_LE(off, 10); // measured on llvmpipe: 5 (2D), 2 (3D); max 4/255 in both
  EXPECT_LE(d.Max, 8.0 / 255.0 + 1e-9);
  EXPECT_LT(d.Mean, 1e-4);
}

// Labels the slicer cannot render are errors naming the problem, not fallbacks: nothing is drawn.
TEST_P(SliceLabels, UnsupportedCombinationsAreErrors)
{
  auto volume = LabelRampVolume();
  LabelScene scene(volume, LabelRampPreset(0.4, false), GetParam());
  const auto table = Table({ MakeSegment(1, LabelRampPreset(0.6, false)) });
  ASSERT_GT(Covered(scene.With(TwoBalls(1, 2), table)), 100);
  ASSERT_TRUE(scene.Errors.empty());
  auto expectError = [&](const std::string& what)
  {
    scene.Errors.clear();
    EXPECT_EQ(Covered(scene.Render(), 0.0), 0) << what;
    ASSERT_FALSE(scene.Errors.empty()) << what;
    for (const std::string& error : scene.Errors)
    {
      EXPECT_NE(error.find(what), std::string::npos) << error;
    }
  };
  scene.Mapper->SetBlendModeToMaximumIntensity();
  expectError("composite or additive");
  scene.Mapper->SetBlendModeToComposite();
  scene.Mapper->PreClassificationOn();
  expectError("post-classification");
  scene.Mapper->PreClassificationOff();
  scene.Mapper->PreIntegrationOn();
  expectError("pre-integration");
  scene.Mapper->PreIntegrationOff();
  auto small = lumen::scenes::ConstantVolume(
    { { 8, 8, 8 } }, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } }, VTK_UNSIGNED_CHAR, 1.0);
  scene.Mapper->SetLabelMap(small);
  expectError("8x8x8 voxels");
  auto floats = lumen::scenes::ConstantVolume(
    { { N, N, N } }, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } }, VTK_FLOAT, 1.0);
  scene.Mapper->SetLabelMap(floats);
  expectError("uint8 or uint16");
  // What was set before stays usable: the same labels render again.
  scene.Errors.clear();
  EXPECT_GT(Covered(scene.With(TwoBalls(1, 2), table)), 100);
  EXPECT_TRUE(scene.Errors.empty());
}

// Segment tables of every id (issue 16, TestRayCastLabels.cxx): the table texture has rows for
// the segments some voxel holds only, so 65535 segments over two labels render as the two do;
// too many in use are refused before their tables are built.

TEST_P(SliceLabels, SegmentsNoVoxelHoldsCostNothing)
{
  auto volume = LabelRampVolume();
  LabelScene scene(volume, LabelRampPreset(0.05, false), GetParam());
  const std::vector<lumen::Segment> two = { MakeSegment(1, LabelRampPreset(0.6, true)),
    MakeSegment(2, LabelRampPreset(0.3, false)) };
  auto labels = TwoBalls(1, 2);
  const auto a = scene.With(labels, Table({ two[0], two[1] }));
  ASSERT_GT(Covered(a), 100);
  const auto b = scene.With(labels, lumen::scenes::EveryIdTable(two));
  EXPECT_TRUE(scene.Errors.empty()) << scene.Errors.front();
  EXPECT_EQ(MaxDifference(a, b), 0.0);
}

TEST_P(SliceLabels, TooManySegmentsInUseAreRefusedBeforeTheirTables)
{
  const std::array<int, 3> dims{ { 41, 40, 40 } };
  auto volume = lumen::scenes::MakeVolume(dims, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } },
    VTK_FLOAT, [](int i, int j, int k) { return 100.0 + i + j + k; });
  auto labels = lumen::scenes::MakeVolume(dims, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } },
    VTK_UNSIGNED_SHORT,
    [&](int i, int j, int k)
    {
      const int id = i + dims[0] * (j + dims[1] * k);
      return id <= 65535 ? static_cast<double>(id) : 0.0;
    });
  LabelScene scene(volume, LabelRampPreset(0.05, false), GetParam());
  EXPECT_EQ(Covered(scene.With(labels, lumen::scenes::EveryIdTable({})), 0.0), 0);
  ASSERT_FALSE(scene.Errors.empty());
  EXPECT_NE(
    scene.Errors.front().find("65535 visible segments occur in the label map"), std::string::npos)
    << scene.Errors.front();
  EXPECT_NE(scene.Errors.front().find("over the limit of 1024 MiB"), std::string::npos)
    << scene.Errors.front();
}

INSTANTIATE_TEST_SUITE_P(Modes, SliceLabels,
  ::testing::Values(lumenSliceMapper::SLICES_2D, lumenSliceMapper::SLICES_3D), ModeName);

// Smooth boundaries, as TestRayCastLabels' ball: a ball label over a constant volume, its segment
// of constant opacity α per mm (white), the volume's own function transparent, viewed along z at
// 8 pixels per voxel with slices 0.1 mm apart. The smooth lookup's error near the silhouette must
// be below 3/4 of the nearest lookup's, and smaller over the whole disk too.
TEST(SliceLabelsBoundary, SmoothBoundariesBeatNearestLabelsOnASphere)
{
  const lumen::scenes::BallLabelScene ballScene = lumen::scenes::MakeBallLabelScene();
  const Vec3 centre = ballScene.Centre;
  const double radius = ballScene.Radius, alpha = ballScene.Alpha;
  const auto& volume = ballScene.Volume;
  const auto& ball = ballScene.Labels;
  const int size = 256;
  const double halfHeight = 16.0; // voxels: 8 pixels per voxel
  lumen::Preset white = LabelRampPreset(alpha, false);
  white.Color = { { 0, 1, 1, 1 }, { 1000, 1, 1, 1 } };
  white.Opacity = { { 0, alpha }, { 1000, alpha } };
  lumen::test::SliceScene scene(volume, size);
  lumen::ApplyPreset(TransparentPreset(), scene.Property);
  scene.Mapper->SetSampleDistance(0.1);
  scene.Mapper->SetLabelMap(ball);
  scene.Mapper->SetSegments(Table({ MakeSegment(1, white) }));
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetFocalPoint(centre[0], centre[1], centre[2]);
  camera->SetPosition(centre[0], centre[1], centre[2] + 100.0);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(halfHeight);
  lumen::test::BallError e[2];
  for (int nearest = 0; nearest < 2; ++nearest)
  {
    scene.Mapper->SetNearestLabels(nearest == 1);
    const auto image = scene.Render();
    e[nearest] = lumen::test::MeasureBall(
      size, size,
      [&](int i, int j)
      {
        double rgb[3];
        lumen::test::Pixel(image, i, j, rgb);
        return rgb[1]; // white on black: each channel is the opacity
      },
      size / (2.0 * halfHeight), radius, alpha, 1.5);
  }
  ASSERT_TRUE(scene.Errors.empty()) << scene.Errors.front();
  ReportMeasured("slicer ball, smooth labels, RMS opacity error at the silhouette", e[0].Edge);
  ReportMeasured("slicer ball, nearest labels, RMS opacity error at the silhouette", e[1].Edge);
  ReportMeasured("slicer ball, smooth labels, RMS opacity error over the disk", e[0].Disk);
  ReportMeasured("slicer ball, nearest labels, RMS opacity error over the disk", e[1].Disk);
  EXPECT_LT(e[0].Edge, 0.75 * e[1].Edge);
  EXPECT_LT(e[0].Disk, e[1].Disk);
}

namespace
{
const lumen::Phantom& PhantomWithLabels()
{
  return lumen::scenes::SharedPhantom(lumen::scenes::HalfPhantomSize);
}

vtkSmartPointer<vtkImageData> RenderPhantom(const std::string& mapper, const std::string& segments,
  double sampleDistance, const lumen::SceneLabels* labels)
{
  lumen::test::EnsureDisplay();
  lumen::RenderSettings settings = lumen::test::BaselineSettings(mapper);
  if (sampleDistance > 0.0)
  {
    settings.SampleDistance = sampleDistance;
  }
  lumen::SceneLabels scene;
  if (!segments.empty())
  {
    scene.Labels = PhantomWithLabels().Labels;
    scene.Segments = lumen::ReadSegmentTableFile(
      std::string(LUMEN_SOURCE_DIR) + "/resources/segments/" + segments + ".json");
    labels = &scene;
  }
  return lumen::RenderScene(PhantomWithLabels().Image, lumen::PresetLibrary().Load("ct-angio"),
    settings, lumen::BuiltinRenderingMethods(), labels)
    .Image;
}

// Renders the phantom with the shipped segment table through `mapper` and through lumen-raycast
// (as lumen-render does), writes both, and checks their agreement against the stated tolerance,
// and that the labels changed the image by far more than the two mappers differ.
void ExpectLabelsAgreeWithRayCast(const std::string& mapper, double sampleDistance,
  double rayDistance, double meanTolerance, double maxTolerance)
{
  const auto slices = RenderPhantom(mapper, "phantom-vessels", sampleDistance, nullptr);
  const auto rays = RenderPhantom("lumen-raycast", "phantom-vessels", rayDistance, nullptr);
  const auto unlabelled = RenderPhantom(mapper, "", sampleDistance, nullptr);
  const std::string stem = lumen::test::OutputDirectory() + "/" + lumen::test::CurrentTestName();
  lumen::WritePNG(slices, stem + "-" + mapper + ".png");
  lumen::WritePNG(rays, stem + "-lumen-raycast.png");
  const auto between = lumen::test::Difference(slices, rays);
  const auto effect = lumen::test::Difference(slices, unlabelled);
  ReportMeasured(lumen::test::CurrentTestName() + " mean |diff|", between.Mean);
  ReportMeasured(lumen::test::CurrentTestName() + " max |diff|", between.Max);
  ReportMeasured(lumen::test::CurrentTestName() + " labels' effect, mean", effect.Mean);
  EXPECT_LT(between.Mean, meanTolerance);
  EXPECT_LE(between.Max, maxTolerance);
  EXPECT_GT(effect.Mean, 10 * between.Mean);
}
}

// The phantom with phantom-vessels.json (soft tissue hidden; bone, vessels and aneurysm shaded,
// each with its own function) and ct-angio for the unlabelled voxels, the baselines' anterior view.
// 3D mode at 0.35 mm against the ray caster at 0.35 mm. Tolerances from the measurements with
// margin (measured on llvmpipe: mean 0.00013, max 0.039; docs/label-maps.md).
TEST(SliceLabelsAgreement, ThreeDimensionalMatchesTheRayCaster)
{
  ExpectLabelsAgreeWithRayCast("lumen-slice3d", 0.35, 0.35, 0.001, 0.1);
}

// 2D mode: the planes of the stack facing the anterior view (y, 1.4 mm apart at this size),
// against the ray caster at the same 1.4 mm. The two sample the integral at different depths, so
// the tolerance is wider (measured: mean 0.0011, max 0.22).
TEST(SliceLabelsAgreement, TwoDimensionalMatchesTheRayCaster)
{
  ExpectLabelsAgreeWithRayCast("lumen-slice2d", 0.0, 1.4, 0.004, 0.4);
}
