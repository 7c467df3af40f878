// The main window's segmentation tools, headless: a tool's input from the model, the run through
// modules/Imaging, and the result applied into a segment.
#include "lumenError.h"
#include "lumenLabelEditModel.h"
#include "lumenSceneVolumes.h"
#include "lumenSegmentationTool.h"
#include "lumenSplit.h"
#include "lumenVoxelValues.h"

#include <vtkImageData.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using lumen::scenes::Hash01;
using lumen::scenes::MakeVolume;
using lumen::test::Values;

const std::array<int, 3> Dims{ { 24, 20, 16 } };
const std::array<double, 3> Spacing{ { 0.8, 0.9, 1.6 } };
const std::array<double, 3> Origin{ { -12, 40, 7 } };

bool InA(int i, int j, int k)
{
  return i >= 3 && i < 10 && j >= 4 && j < 14 && k >= 3 && k < 12;
}
bool InB(int i, int j, int k)
{
  return i >= 10 && i < 17 && j >= 4 && j < 14 && k >= 3 && k < 12;
}
bool InC(int i, int j, int k)
{
  return i >= 19 && i < 22 && j >= 4 && j < 8 && k >= 3 && k < 6;
}

// Box A at 300, box B touching it at 900, box C apart at 300; the rest near 0 with noise.
vtkSmartPointer<vtkImageData> Image()
{
  return MakeVolume(Dims, Spacing, Origin, VTK_SHORT,
    [](int i, int j, int k)
    {
      const double noise = std::floor(20 * Hash01(i, j, k, 5));
      return (InA(i, j, k) || InC(i, j, k) ? 300 : InB(i, j, k) ? 900 : 0) + noise;
    });
}

lumen::SegmentTable Table()
{
  lumen::SegmentTable table;
  for (std::uint16_t id = 1; id <= 3; ++id)
  {
    lumen::Segment s;
    s.Id = id;
    s.Name = "s" + std::to_string(id);
    s.TransferFunction.Color = { { 0, 1, 1, 1 } };
    s.TransferFunction.Opacity = { { 0, 0 }, { 1000, 1 } };
    table.Segments.push_back(s);
  }
  return table;
}

// The world point of a voxel centre (identity direction).
std::array<double, 3> World(int i, int j, int k)
{
  return { { Origin[0] + Spacing[0] * i, Origin[1] + Spacing[1] * j, Origin[2] + Spacing[2] * k } };
}

template <typename F>
void ForEachVoxel(F&& f)
{
  std::size_t n = 0;
  for (int k = 0; k < Dims[2]; ++k)
    for (int j = 0; j < Dims[1]; ++j)
      for (int i = 0; i < Dims[0]; ++i)
        f(i, j, k, n++);
}
}

TEST(SegmentationTool, ThresholdIntoSegment2ChangesOnlyThoseVoxels)
{
  auto image = Image();
  // Segment 1 on the lower half in k, segment 3 on one column; the rest unlabelled.
  auto labels = MakeVolume(Dims, Spacing, Origin, VTK_UNSIGNED_CHAR,
    [](int i, int, int k) { return i == 2 ? 3.0 : (k < 8 ? 1.0 : 0.0); });
  const std::vector<double> before = Values(labels);
  const std::vector<double> values = Values(image);
  lumen::LabelEditModel model;
  model.Reset(image, labels, Table());
  lumen::SegmentationToolParameters p;
  p.Operation = lumen::SegmentationOperation::Threshold;
  p.Lower = 250;
  p.Upper = 400;
  const auto result = lumen::RunSegmentationTool(p, lumen::MakeToolInput(model, p.Operation, 0));
  const std::size_t changed = lumen::ApplyToolResult(model, p, result, 2, 0, lumen::ApplyMode::Add);
  const std::vector<double> after = Values(model.GetLabels());
  std::size_t expectedChanges = 0;
  for (std::size_t n = 0; n < after.size(); ++n)
  {
    const bool in = values[n] >= 250 && values[n] <= 400;
    ASSERT_EQ(after[n], in ? 2.0 : before[n]) << n;
    expectedChanges += in && before[n] != 2.0;
  }
  EXPECT_EQ(changed, expectedChanges);
  EXPECT_GT(changed, 0u);
  EXPECT_EQ(model.UndoText(), "threshold (add)");
}

TEST(SegmentationTool, GrowFromAWorldSeedFillsItsBoxOnly)
{
  auto image = Image();
  lumen::LabelEditModel model;
  model.Reset(image, nullptr, Table());
  const auto seed = World(5, 8, 6);
  model.AddSeed({ { seed[0] + 0.3, seed[1] - 0.4, seed[2] + 0.7 } }, 1);
  lumen::SegmentationToolParameters p;
  p.Operation = lumen::SegmentationOperation::Grow;
  p.Lower = 250;
  p.Upper = 400;
  const auto result = lumen::RunSegmentationTool(p, lumen::MakeToolInput(model, p.Operation, 0));
  lumen::ApplyToolResult(model, p, result, 1, 0, lumen::ApplyMode::Replace);
  ForEachVoxel([&](int i, int j, int k, std::size_t)
    { ASSERT_EQ(model.LabelAt(i, j, k), InA(i, j, k) ? 1 : 0) << i << " " << j << " " << k; });
}

TEST(SegmentationTool, MorphologyAndFillHolesWorkOnTheSourceSegment)
{
  auto image = Image();
  // Segment 1: box A with a hole at its centre; segment 2: box C.
  auto labels = MakeVolume(Dims, Spacing, Origin, VTK_UNSIGNED_CHAR,
    [](int i, int j, int k) {
      return InA(i, j, k) && !(i == 6 && j == 9 && k == 7) ? 1.0 : InC(i, j, k) ? 2.0 : 0.0;
    });
  lumen::LabelEditModel model;
  model.Reset(image, labels, Table());
  lumen::SegmentationToolParameters p;
  p.Operation = lumen::SegmentationOperation::FillHoles;
  auto result = lumen::RunSegmentationTool(p, lumen::MakeToolInput(model, p.Operation, 1));
  lumen::ApplyToolResult(model, p, result, 1, 1, lumen::ApplyMode::Replace);
  EXPECT_EQ(model.LabelAt(6, 9, 7), 1);
  EXPECT_EQ(model.CountVoxels(1), 7u * 10 * 9);
  EXPECT_EQ(model.CountVoxels(2), 3u * 4 * 3);
  // Erode segment 1 with a box of 1.6 mm: floor(1.6 / spacing) voxels either side, 2 in i
  // (0.8 mm), 1 in j (0.9 mm) and 1 in k (1.6 mm); the 7 x 10 x 9 box becomes 3 x 8 x 7.
  p.Operation = lumen::SegmentationOperation::Erode;
  p.Box = true;
  p.Radius = 1.6;
  result = lumen::RunSegmentationTool(p, lumen::MakeToolInput(model, p.Operation, 1));
  lumen::ApplyToolResult(model, p, result, 1, 1, lumen::ApplyMode::Replace);
  EXPECT_EQ(model.CountVoxels(1), 3u * 8 * 7);
  EXPECT_EQ(model.CountVoxels(2), 3u * 4 * 3);
}

TEST(SegmentationTool, SplitBySeedsOfTwoSegments)
{
  auto image = Image();
  // Segment 1 holds both touching boxes; seeds of 1 in A and of 2 in B split them on the edge.
  auto labels = MakeVolume(Dims, Spacing, Origin, VTK_UNSIGNED_CHAR,
    [](int i, int j, int k) { return InA(i, j, k) || InB(i, j, k) ? 1.0 : 0.0; });
  lumen::LabelEditModel model;
  model.Reset(image, labels, Table());
  lumen::SegmentationToolParameters p;
  p.Operation = lumen::SegmentationOperation::Split;
  EXPECT_THROW(lumen::MakeToolInput(model, p.Operation, 1), lumen::Error); // no seeds
  model.AddSeed(World(4, 5, 4), 1);
  EXPECT_THROW(lumen::MakeToolInput(model, p.Operation, 1), lumen::Error); // one segment
  model.AddSeed(World(15, 12, 10), 2);
  p.GradientScale = 0.8;
  const auto input = lumen::MakeToolInput(model, p.Operation, 1);
  ASSERT_EQ(input.Seeds.size(), 2u);
  EXPECT_EQ(input.Seeds[1].Label, 2);
  const auto result = lumen::RunSegmentationTool(p, input);
  lumen::ApplyToolResult(model, p, result, 1, 1, lumen::ApplyMode::Replace);
  // The same as Imaging's own call with index seeds.
  lumen::SplitParameters direct;
  direct.GradientScale = 0.8;
  direct.Seeds = { lumen::SeedPoint{ { { 4, 5, 4 } }, false, 1 },
    lumen::SeedPoint{ { { 15, 12, 10 } }, false, 2 } };
  EXPECT_EQ(Values(lumen::SplitBySeeds(image, labels, direct)), Values(model.GetLabels()));
  // Exact away from the boxes' outer rim, where the contact meets the outside (the watershed's
  // ties there go either way; docs/segmentation.md).
  std::size_t rim = 0;
  ForEachVoxel(
    [&](int i, int j, int k, std::size_t)
    {
      const int label = model.LabelAt(i, j, k);
      const bool inner = j > 4 && j < 13 && k > 3 && k < 11;
      if (!InA(i, j, k) && !InB(i, j, k))
      {
        ASSERT_EQ(label, 0);
      }
      else if (inner)
      {
        ASSERT_EQ(label, InA(i, j, k) ? 1 : 2) << i << " " << j << " " << k;
      }
      else
      {
        ASSERT_TRUE(label == 1 || label == 2);
        rim += label != (InA(i, j, k) ? 1 : 2);
      }
    });
  EXPECT_LE(rim, 4u);
}

TEST(SegmentationTool, ComponentsAndKeepLargest)
{
  auto image = Image();
  auto labels = MakeVolume(Dims, Spacing, Origin, VTK_UNSIGNED_CHAR,
    [](int i, int j, int k) { return InA(i, j, k) || InC(i, j, k) ? 3.0 : 0.0; });
  lumen::LabelEditModel model;
  model.Reset(image, labels, Table());
  lumen::SegmentationToolParameters p;
  p.Operation = lumen::SegmentationOperation::KeepLargest;
  auto result = lumen::RunSegmentationTool(p, lumen::MakeToolInput(model, p.Operation, 3));
  lumen::ApplyToolResult(model, p, result, 3, 3, lumen::ApplyMode::Replace);
  EXPECT_EQ(model.CountVoxels(3), 7u * 10 * 9);
  model.Undo();
  p.Operation = lumen::SegmentationOperation::Components;
  p.Count = 2;
  result = lumen::RunSegmentationTool(p, lumen::MakeToolInput(model, p.Operation, 3));
  EXPECT_EQ(result.Summary, "components: 2 components");
  lumen::ApplyToolResult(model, p, result, 3, 3, lumen::ApplyMode::Replace);
  EXPECT_EQ(model.CountVoxels(3), 0u);
  EXPECT_EQ(model.CountVoxels(4), 7u * 10 * 9);
  EXPECT_EQ(model.CountVoxels(5), 3u * 4 * 3);
  // Remove islands below 42 mm³: 37 voxels of 1.152 mm³; box C has 36 (41.5 mm³), A 630.
  model.Undo();
  p.Operation = lumen::SegmentationOperation::RemoveIslands;
  p.MinimumVolume = 42;
  result = lumen::RunSegmentationTool(p, lumen::MakeToolInput(model, p.Operation, 3));
  lumen::ApplyToolResult(model, p, result, 3, 3, lumen::ApplyMode::Replace);
  EXPECT_EQ(model.CountVoxels(3), 7u * 10 * 9);
}

TEST(SegmentationTool, CancelStopsTheRunAndChangesNothing)
{
  auto image = Image();
  lumen::LabelEditModel model;
  model.Reset(image, nullptr, Table());
  lumen::SegmentationToolParameters p;
  p.Operation = lumen::SegmentationOperation::Vesselness;
  p.Scales = { 1.0 };
  p.Lower = 0;
  p.Upper = 1000;
  const auto input = lumen::MakeToolInput(model, p.Operation, 0);
  EXPECT_THROW(
    lumen::RunSegmentationTool(p, input, [](double) { return false; }), lumen::Cancelled);
  EXPECT_FALSE(model.CanUndo());
  p.Upper = -1;
  EXPECT_THROW(lumen::RunSegmentationTool(p, input), lumen::Error);
}

TEST(SegmentationTool, WindowAndVesselnessMasks)
{
  // A bright tube of radius 1.5 mm along k at 0.5 mm spacing over 0.
  const auto inTube = [](int i, int j)
  { return std::hypot(0.5 * (i - 15.5), 0.5 * (j - 15.5)) <= 1.5; };
  auto image = MakeVolume({ { 32, 32, 16 } }, { { 0.5, 0.5, 0.5 } }, VTK_SHORT,
    [&inTube](int i, int j, int) { return inTube(i, j) ? 300.0 : 0.0; });
  lumen::LabelEditModel model;
  model.Reset(image, nullptr, Table());
  // Window 300 +- 50: the tube exactly.
  lumen::SegmentationToolParameters p;
  p.Operation = lumen::SegmentationOperation::Window;
  p.Center = 300;
  p.Width = 100;
  auto result = lumen::RunSegmentationTool(p, lumen::MakeToolInput(model, p.Operation, 0));
  lumen::ApplyToolResult(model, p, result, 1, 0, lumen::ApplyMode::Replace);
  std::size_t tube = 0;
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i)
      {
        ASSERT_EQ(model.LabelAt(i, j, k), inTube(i, j) ? 1 : 0);
        tube += inTube(i, j);
      }
  // Vesselness at the tube's scale (sigma = r / sqrt 2), in the tube's range: the axis in, the
  // background out, nothing outside the tube.
  p.Operation = lumen::SegmentationOperation::Vesselness;
  p.Scales = { 1.06 };
  p.C = 50;
  p.ResponseThreshold = 0.05;
  p.Lower = 100;
  p.Upper = 1000;
  result = lumen::RunSegmentationTool(p, lumen::MakeToolInput(model, p.Operation, 0));
  lumen::ApplyToolResult(model, p, result, 2, 0, lumen::ApplyMode::Replace);
  EXPECT_EQ(model.LabelAt(15, 15, 8), 2);
  EXPECT_EQ(model.LabelAt(16, 16, 8), 2);
  EXPECT_EQ(model.LabelAt(2, 2, 8), 0);
  EXPECT_GT(model.CountVoxels(2), tube / 2);
  EXPECT_EQ(model.CountVoxels(1) + model.CountVoxels(2), tube);
}
