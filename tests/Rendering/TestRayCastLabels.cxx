// Rendering with segments: each sample classified by the transfer functions of the labels around
// it (lumenLabelField.h), through lumenRayCastMapper::RenderToImage (no display).
#include "lumenBallError.h"
#include "lumenLabelScenes.h"
#include "lumenRayCastTestScene.h"
#include "lumenTestSupport.h"

#include "lumenClassifier.h"
#include "lumenEmptySpaceMap.h"
#include "lumenLabelField.h"
#include "lumenSegmentTable.h"
#include "lumenVTKMessageCapture.h"
#include "lumenVolumePropertyBuilder.h"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <sys/resource.h>

namespace
{
using lumen::test::Vec3;

// The label scenes and their transfer functions (lumenLabelScenes.h).
using namespace lumen::scenes;

constexpr int N = LabelSceneSize;

struct LabelScene : lumen::test::RayCastScene
{
  explicit LabelScene(vtkImageData* volume, const lumen::Preset& own)
    : RayCastScene(volume)
  {
    lumen::ApplyPreset(own, this->Property);
    this->Mapper->SetSampleDistance(0.5);
    this->LookParallel({ { 15.5, 15.5, 15.5 } }, { { 0.3, -0.4, -1.0 } }, { { 0, 1, 0 } }, 17.0);
  }

  lumen::test::RGBAImage With(vtkImageData* labels, const lumen::SegmentTable& table)
  {
    this->Mapper->SetLabelMap(labels);
    this->Mapper->SetSegments(table);
    return this->Render(96, 96);
  }
};

double MaxDifference(const lumen::test::RGBAImage& a, const lumen::test::RGBAImage& b)
{
  return lumen::test::Compare(a, b).Max;
}
}

// "Without that segment's voxels": the segment's voxels neither emit nor absorb; they are what
// unlabelled voxels are in a volume whose own transfer function is transparent (air). So a scene
// with segment 2 at zero opacity must equal, bit for bit, the scene whose label map has segment
// 2's voxels set to 0, the volume's own function being transparent: the boundary of segment 1
// fades against them exactly as it fades against air.
TEST(RayCastLabels, ZeroOpacitySegmentEqualsItsVoxelsRemoved)
{
  auto volume = LabelRampVolume();
  LabelScene scene(volume, TransparentPreset());
  lumen::SegmentTable table;
  table.Segments = { MakeSegment(1, LabelRampPreset(0.6, true)),
    MakeSegment(2, TransparentPreset()) };
  const auto withZero = scene.With(TwoBalls(1, 2), table);
  const auto removed = scene.With(TwoBalls(1, 0), table);
  ASSERT_GT(lumen::test::CountCovered(removed, 0.05f), 200); // segment 1 is there
  EXPECT_EQ(MaxDifference(withZero, removed), 0.0);
  EXPECT_EQ(lumen::test::CheckPremultiplied(withZero), "");

  // And segment 2 at non-zero opacity does show: the test above can fail.
  table.Segments[1] = MakeSegment(2, LabelRampPreset(0.6, false));
  EXPECT_GT(MaxDifference(scene.With(TwoBalls(1, 2), table), removed), 0.1);
}

// A hidden segment is a segment of zero opacity: the same image, bit for bit.
TEST(RayCastLabels, HiddenSegmentEqualsZeroOpacity)
{
  auto volume = LabelRampVolume();
  LabelScene scene(volume, LabelRampPreset(0.05, false));
  lumen::SegmentTable zero, hidden;
  zero.Segments = { MakeSegment(1, LabelRampPreset(0.6, true)),
    MakeSegment(2, TransparentPreset()) };
  hidden.Segments = { MakeSegment(1, LabelRampPreset(0.6, true)),
    MakeSegment(2, LabelRampPreset(0.9, true), false) };
  auto labels = TwoBalls(1, 2);
  const auto a = scene.With(labels, zero);
  const auto b = scene.With(labels, hidden);
  EXPECT_EQ(MaxDifference(a, b), 0.0);
  for (bool nearest : { true })
  {
    scene.Mapper->SetNearestLabels(nearest);
    EXPECT_EQ(MaxDifference(scene.With(labels, zero), scene.With(labels, hidden)), 0.0);
  }
}

// One segment whose transfer function (and shading) equals the volume's: the image without
// labels, within 1e-4 (the weights of the one-hot interpolation sum to 1 up to rounding).
TEST(RayCastLabels, SegmentWithTheVolumesFunctionEqualsNoLabels)
{
  auto volume = LabelRampVolume();
  for (bool shade : { false, true })
  {
    const lumen::Preset own = LabelRampPreset(0.4, shade);
    LabelScene scene(volume, own);
    const auto plain = scene.Render(96, 96);
    lumen::SegmentTable table;
    table.Segments = { MakeSegment(1, own) };
    const auto labelled = scene.With(TwoBalls(1, 0), table);
    ASSERT_GT(lumen::test::CountCovered(plain, 0.05f), 1000);
    const double d = MaxDifference(plain, labelled);
    lumen::test::ReportMeasured(std::string("one segment with the volume's function, shade ") +
        (shade ? "on" : "off") + ", max |diff|",
      d);
    EXPECT_LT(d, 1e-4) << "shade " << shade;

    // Removing the labels again gives the path without labels, bit for bit.
    scene.Mapper->SetLabelMap(nullptr);
    EXPECT_EQ(MaxDifference(plain, scene.Render(96, 96)), 0.0);
  }
}

// uint16 label maps and ids up to 65535: the same image as the uint8 map with ids 1 and 2, when
// the segments carry the same functions.
TEST(RayCastLabels, WideIdsRenderAsNarrowOnes)
{
  auto volume = LabelRampVolume();
  LabelScene scene(volume, LabelRampPreset(0.05, false));
  lumen::SegmentTable narrow, wide;
  narrow.Segments = { MakeSegment(1, LabelRampPreset(0.6, true)),
    MakeSegment(2, LabelRampPreset(0.3, false)) };
  wide.Segments = { MakeSegment(65535, LabelRampPreset(0.6, true)),
    MakeSegment(300, LabelRampPreset(0.3, false)) };
  auto small = TwoBalls(1, 2);
  auto large = lumen::scenes::MakeVolume({ { N, N, N } }, { { 1.0, 1.0, 1.0 } },
    { { 0.0, 0.0, 0.0 } }, VTK_UNSIGNED_SHORT,
    [&](int i, int j, int k)
    {
      const double v = small->GetScalarComponentAsDouble(i, j, k, 0);
      return v == 1.0 ? 65535.0 : (v == 2.0 ? 300.0 : 0.0);
    });
  const auto a = scene.With(small, narrow);
  ASSERT_GT(lumen::test::CountCovered(a, 0.05f), 200);
  EXPECT_EQ(MaxDifference(a, scene.With(large, wide)), 0.0);
}

// Blocks whose labels are all hidden (or transparent) segments are empty space: a hidden
// segment's voxels cause no per-sample work there.
TEST(RayCastLabels, HiddenSegmentBlocksAreEmptySpace)
{
  auto volume = LabelRampVolume();
  std::vector<float> voxels(static_cast<size_t>(N) * N * N);
  std::vector<std::uint16_t> labels(voxels.size(), 0);
  for (size_t i = 0; i < voxels.size(); ++i)
  {
    voxels[i] = static_cast<float>(volume->GetPointData()->GetScalars()->GetComponent(i, 0));
  }
  // Label 5 fills the first 16 slices, label 0 the others.
  for (size_t i = 0; i < labels.size() / 2; ++i)
  {
    labels[i] = 5;
  }
  const lumen::VolumeGrid grid = lumen::test::CubeGrid(voxels, N);
  vtkNew<vtkVolumeProperty> transparent, opaque;
  lumen::ApplyPreset(TransparentPreset(), transparent);
  lumen::ApplyPreset(LabelRampPreset(0.8, false), opaque);
  const double range[2] = { 0.0, 400.0 };
  lumen::Classifier own, segment;
  own.Build(transparent, range, true);
  segment.Build(opaque, range, true);
  const lumen::LabelClass classes[2] = { { &own, false, false }, { &segment, false, false } };
  std::vector<std::uint32_t> classOf(6, 0);
  lumen::LabelField field;
  field.Labels = labels.data();
  field.ClassOf = classOf.data();
  field.ClassOfSize = classOf.size();
  field.Classes = classes;
  field.ClassCount = 2;
  lumen::EmptySpaceMap map;
  map.Build(grid, 1);
  map.BuildLabels(grid, labels.data());
  auto visibleBlocks = [&]
  {
    int count = 0;
    const int* b = map.GetBlocks();
    for (int k = 0; k < b[2]; ++k)
      for (int j = 0; j < b[1]; ++j)
        for (int i = 0; i < b[0]; ++i)
          count += map.BlockDistance(i, j, k) == 0;
    return count;
  };
  classOf[5] = 1; // visible segment 5: the blocks holding it are visible
  map.ClassifyLabelled(field);
  const int* b = map.GetBlocks();
  const int blocksWithFive = b[0] * b[1] *
    ((N / 2 + 1 + lumen::EmptySpaceMap::BlockSize - 1) / lumen::EmptySpaceMap::BlockSize);
  EXPECT_EQ(visibleBlocks(), blocksWithFive);
  classOf[5] = lumen::LabelField::Hidden; // hidden: nothing left to see
  map.ClassifyLabelled(field);
  EXPECT_EQ(visibleBlocks(), 0);
  double lo[3], hi[3];
  EXPECT_FALSE(map.VisibleBounds(lo, hi));
}

// Smooth boundaries: a ball label (the voxels whose centres lie within the analytic radius) over
// a constant volume, its segment of constant opacity α per mm, the volume's own function
// transparent, viewed along z with 8 pixels per voxel. Each pixel's opacity is compared with the
// analytic ball's, 1 − (1 − α)^chord. Both lookups share the error of the voxelisation itself
// (a voxel is in or out by its centre); on top of it the nearest lookup adds the staircase. The
// smooth lookup's error near the silhouette (within 1.5 voxels of it) must be below 3/4 of the
// nearest one's (measured: 0.034 against 0.062, a ratio of 0.56; docs/label-maps.md), and
// smaller over the whole disk too.
TEST(RayCastLabels, SmoothBoundariesBeatNearestLabelsOnASphere)
{
  const lumen::scenes::BallLabelScene ballScene = lumen::scenes::MakeBallLabelScene();
  const Vec3 centre = ballScene.Centre;
  const double radius = ballScene.Radius, alpha = ballScene.Alpha;
  const auto& ball = ballScene.Labels;
  LabelScene scene(ballScene.Volume, TransparentPreset());
  const int size = 256;
  const double halfHeight = 16.0; // voxels: 8 pixels per voxel
  scene.LookParallel(centre, { { 0, 0, -1 } }, { { 0, 1, 0 } }, halfHeight);
  scene.Mapper->SetSampleDistance(0.1);
  scene.Mapper->SetEarlyRayTerminationOpacity(1.0);
  lumen::Preset constant = LabelRampPreset(alpha, false);
  constant.Opacity = { { 0, alpha }, { 1000, alpha } };
  lumen::SegmentTable table;
  table.Segments = { MakeSegment(1, constant) };
  lumen::test::BallError e[2];
  for (int nearest = 0; nearest < 2; ++nearest)
  {
    scene.Mapper->SetNearestLabels(nearest == 1);
    scene.Mapper->SetLabelMap(ball);
    scene.Mapper->SetSegments(table);
    const auto image = scene.Render(size, size);
    e[nearest] = lumen::test::MeasureBall(
      size, size, [&](int i, int j) { return double(image.At(i, j)[3]); },
      size / (2.0 * halfHeight), radius, alpha, 1.5);
  }
  lumen::test::ReportMeasured(
    "ball, smooth labels, RMS opacity error at the silhouette", e[0].Edge);
  lumen::test::ReportMeasured(
    "ball, nearest labels, RMS opacity error at the silhouette", e[1].Edge);
  lumen::test::ReportMeasured("ball, smooth labels, RMS opacity error over the disk", e[0].Disk);
  lumen::test::ReportMeasured("ball, nearest labels, RMS opacity error over the disk", e[1].Disk);
  EXPECT_LT(e[0].Edge, 0.75 * e[1].Edge);
  EXPECT_LT(e[0].Disk, e[1].Disk);
}

// Labels the ray caster cannot render are errors, not fallbacks: the image stays empty.
TEST(RayCastLabels, UnsupportedCombinationsRenderNothing)
{
  auto volume = LabelRampVolume();
  LabelScene scene(volume, LabelRampPreset(0.4, false));
  lumen::SegmentTable table;
  table.Segments = { MakeSegment(1, LabelRampPreset(0.6, false)) };
  scene.Mapper->SetLabelMap(TwoBalls(1, 2));
  scene.Mapper->SetSegments(table);
  ASSERT_GT(lumen::test::CountCovered(scene.Render(48, 48)), 100);
  scene.Mapper->SetBlendModeToMaximumIntensity();
  vtkObject::GlobalWarningDisplayOff();
  EXPECT_EQ(lumen::test::CountCovered(scene.Render(48, 48)), 0);
  scene.Mapper->SetBlendModeToComposite();
  scene.Mapper->SetCubicInterpolation(true);
  EXPECT_EQ(lumen::test::CountCovered(scene.Render(48, 48)), 0);
  scene.Mapper->SetCubicInterpolation(false);
  auto small = lumen::scenes::ConstantVolume(
    { { 8, 8, 8 } }, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } }, VTK_UNSIGNED_CHAR, 1.0);
  scene.Mapper->SetLabelMap(small);
  EXPECT_EQ(lumen::test::CountCovered(scene.Render(48, 48)), 0);
  vtkObject::GlobalWarningDisplayOn();
}

// Segment tables of every id (issue 16): only the segments some voxel holds get tables, so a
// table of 65535 segments over a map of two labels costs what the two do and renders the same;
// and when the segments in use would need more than the tables' budget, the frame is refused
// before any is built, with the count and the memory in the message.
namespace
{
long PeakResidentKiB()
{
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}
}

TEST(RayCastLabels, SegmentsNoVoxelHoldsCostNothing)
{
  auto volume = LabelRampVolume();
  LabelScene scene(volume, LabelRampPreset(0.05, false));
  const std::vector<lumen::Segment> two = { MakeSegment(1, LabelRampPreset(0.6, true)),
    MakeSegment(2, LabelRampPreset(0.3, false)) };
  lumen::SegmentTable small;
  small.Segments = two;
  auto labels = TwoBalls(1, 2);
  const auto a = scene.With(labels, small);
  ASSERT_GT(lumen::test::CountCovered(a, 0.05f), 200);
  EXPECT_EQ(MaxDifference(a, scene.With(labels, lumen::scenes::EveryIdTable(two))), 0.0);
}

TEST(RayCastLabels, TooManySegmentsInUseAreRefusedBeforeTheirTables)
{
  // 41 × 40 × 40 voxels hold every id once over a float volume (16384 table entries): 384 KiB of
  // tables per segment, 24 GiB for all of them.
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
  LabelScene scene(volume, LabelRampPreset(0.05, false));
  const lumen::SegmentTable table = lumen::scenes::EveryIdTable({});
  const long before = PeakResidentKiB();
  lumen::VTKMessageCapture capture;
  EXPECT_EQ(lumen::test::CountCovered(scene.With(labels, table)), 0);
  const std::string error = capture.FirstError();
  EXPECT_NE(error.find("65535 visible segments occur in the label map; their classification "
                       "tables would take 24575 MiB (393216 bytes each for 16384 table entries"),
    std::string::npos)
    << error;
  EXPECT_NE(error.find("over the limit of 1024 MiB"), std::string::npos) << error;
  // Refused before the tables: far less than the budget was allocated.
  EXPECT_LT(PeakResidentKiB() - before, 256 * 1024);

  // Hiding most of them brings the rest within the budget: the same map renders.
  lumen::SegmentTable fewer = table;
  for (auto& s : fewer.Segments)
  {
    s.Visible = s.Id <= 100;
  }
  capture.Clear();
  scene.With(labels, fewer);
  EXPECT_FALSE(capture.HasError()) << capture.FirstError();
}

// Each segment's (and the volume's) tables sample its functions in one pass over the nodes
// (lumenClassifier.cxx), not one scan of every node per entry: value for value what GetValue
// gives, for curved segments (midpoint, sharpness), with and without clamping, over a range wider
// than the nodes.
TEST(SegmentTablesBuild, TablesEqualPointwiseSampling)
{
  std::mt19937 random(16);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const bool clamping : { true, false })
  {
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->SetClamping(clamping);
    double x = 1000.0;
    for (int i = 0; i < 3000; ++i)
    {
      x += 0.5 + 20.0 * unit(random);
      opacity->AddPoint(x, unit(random), unit(random), i % 3 ? 0.0 : unit(random));
    }
    vtkNew<vtkVolumeProperty> property;
    lumen::ApplyPreset(LabelRampPreset(0.5, false), property);
    property->SetScalarOpacity(opacity);
    property->SetGradientOpacity(opacity);
    property->DisableGradientOpacityOff();
    for (const bool integer : { true, false })
    {
      const double range[2] = { 0.0, integer ? 65535.0 : 70000.0 };
      lumen::Classifier tables;
      tables.Build(property, range, integer);
      const int size = tables.GetTableSize();
      ASSERT_EQ(size, integer ? 65536 : 16384);
      const double span = range[1] - range[0];
      for (int i = 0; i < size; ++i)
      {
        const double value = range[0] + span * i / (size - 1);
        ASSERT_EQ(tables.OpacityEntry(i),
          static_cast<float>(std::clamp(opacity->GetValue(value), 0.0, 1.0)))
          << "entry " << i << " clamping " << clamping;
      }
    }
  }
}
