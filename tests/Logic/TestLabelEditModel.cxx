// The headless edit model behind the main window's segment panel and tools: applying results
// into segments, undo/redo with bounded memory, seeds from world points.
#include "lumenError.h"
#include "lumenLabelEditModel.h"
#include "lumenSceneVolumes.h"
#include "lumenSegmentTransferFunction.h"
#include "lumenVoxelValues.h"

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace
{
using lumen::scenes::Hash01;
using lumen::scenes::MakeVolume;
using lumen::test::Values;

lumen::Segment MakeSegment(std::uint16_t id, const std::string& name)
{
  lumen::Segment s;
  s.Id = id;
  s.Name = name;
  s.TransferFunction.Color = { { 0, 1, 0, 0 }, { 100, 1, 1, 1 } };
  s.TransferFunction.Opacity = { { 0, 0 }, { 100, 1 } };
  return s;
}

lumen::SegmentTable ThreeSegments()
{
  lumen::SegmentTable table;
  table.Name = "three";
  for (std::uint16_t id = 1; id <= 3; ++id)
  {
    table.Segments.push_back(MakeSegment(id, "s" + std::to_string(id)));
  }
  return table;
}

const std::array<int, 3> Dims{ { 20, 17, 11 } };

// Labels 0..3 scattered by a hash, as uint8.
vtkSmartPointer<vtkImageData> RandomLabels(vtkImageData* image)
{
  auto labels = MakeVolume(Dims, { { 1, 1, 1 } }, VTK_UNSIGNED_CHAR,
    [](int i, int j, int k) { return std::floor(4 * Hash01(i, j, k, 7)); });
  labels->SetSpacing(image->GetSpacing());
  labels->SetOrigin(image->GetOrigin());
  return labels;
}

vtkSmartPointer<vtkImageData> Image()
{
  return MakeVolume(Dims, { { 0.7, 0.8, 1.5 } }, { { -10, 5, 30 } }, VTK_SHORT,
    [](int i, int j, int k) { return std::floor(1000 * Hash01(i, j, k, 3)); });
}

// A mask: voxels where the hash of salt 11 is below a half.
vtkSmartPointer<vtkImageData> HalfMask()
{
  return MakeVolume(Dims, { { 1, 1, 1 } }, VTK_UNSIGNED_CHAR,
    [](int i, int j, int k) { return Hash01(i, j, k, 11) < 0.5 ? 1.0 : 0.0; });
}

std::vector<double> Labels(const lumen::LabelEditModel& model)
{
  return Values(model.GetLabels());
}
}

TEST(LabelEditModel, ApplyModesChangeOnlyTheirVoxels)
{
  auto image = Image();
  auto labels = RandomLabels(image);
  const std::vector<double> before = Values(labels);
  const std::vector<double> mask = Values(HalfMask());
  for (lumen::ApplyMode mode :
    { lumen::ApplyMode::Replace, lumen::ApplyMode::Add, lumen::ApplyMode::Remove })
  {
    lumen::LabelEditModel model;
    model.Reset(image, labels, ThreeSegments());
    model.ApplyMask(HalfMask(), 2, mode, "test");
    const std::vector<double> after = Labels(model);
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t i = 0; i < after.size(); ++i)
    {
      const bool in = mask[i] != 0;
      double expected = before[i];
      if (mode == lumen::ApplyMode::Replace)
      {
        expected = in ? 2 : (before[i] == 2 ? 0 : before[i]);
      }
      else if (mode == lumen::ApplyMode::Add)
      {
        expected = in ? 2 : before[i];
      }
      else
      {
        expected = (in && before[i] == 2) ? 0 : before[i];
      }
      ASSERT_EQ(after[i], expected) << lumen::ToString(mode) << " voxel " << i;
    }
  }
}

TEST(LabelEditModel, UndoRestoresTheExactLabelMapAndRedoReplays)
{
  auto image = Image();
  lumen::LabelEditModel model;
  model.Reset(image, RandomLabels(image), ThreeSegments());
  const std::vector<double> original = Labels(model);
  const vtkSmartPointer<vtkImageData> originalImage = model.GetLabels();
  model.ApplyMask(HalfMask(), 3, lumen::ApplyMode::Replace, "first");
  const std::vector<double> first = Labels(model);
  EXPECT_NE(first, original);
  // The previous label image is left as it was for whoever holds it.
  EXPECT_EQ(Values(originalImage), original);
  model.RemoveSegment(1);
  const std::vector<double> second = Labels(model);
  EXPECT_EQ(model.CountVoxels(1), 0u);
  EXPECT_EQ(model.GetTable().Find(1), nullptr);
  ASSERT_EQ(model.UndoCount(), 2u);
  EXPECT_EQ(model.UndoText(), "remove segment s1");

  model.Undo();
  EXPECT_EQ(Labels(model), first);
  ASSERT_NE(model.GetTable().Find(1), nullptr);
  model.Undo();
  EXPECT_EQ(Labels(model), original);
  EXPECT_FALSE(model.CanUndo());
  EXPECT_EQ(model.RedoText(), "first");
  model.Redo();
  EXPECT_EQ(Labels(model), first);
  model.Redo();
  EXPECT_EQ(Labels(model), second);
  EXPECT_FALSE(model.CanRedo());

  // A new edit after an undo drops the redo steps.
  model.Undo();
  model.ApplyMask(HalfMask(), 1, lumen::ApplyMode::Remove, "third");
  EXPECT_FALSE(model.CanRedo());
}

TEST(LabelEditModel, TableEditsAreUndoable)
{
  auto image = Image();
  lumen::LabelEditModel model;
  model.Reset(image, nullptr, ThreeSegments());
  EXPECT_EQ(model.GetLabels()->GetScalarType(), VTK_UNSIGNED_CHAR);
  EXPECT_EQ(model.CountVoxels(0), static_cast<std::size_t>(image->GetNumberOfPoints()));
  lumen::SegmentTable table = model.GetTable();
  table.Segments[1].Visible = false;
  table.Segments[1].TransferFunction.Shade = true;
  model.SetTable(table, "hide s2");
  EXPECT_FALSE(model.GetTable().Find(2)->Visible);
  model.Undo();
  EXPECT_TRUE(model.GetTable().Find(2)->Visible);
  EXPECT_FALSE(model.GetTable().Find(2)->TransferFunction.Shade);
  table.Segments[2].Id = 1;
  EXPECT_THROW(model.SetTable(table, "duplicate"), lumen::Error);
}

TEST(LabelEditModel, HighIdsWidenTheMapAndUndoNarrowsIt)
{
  auto image = Image();
  lumen::LabelEditModel model;
  lumen::SegmentTable table = ThreeSegments();
  table.Segments.push_back(MakeSegment(300, "wide"));
  model.Reset(image, RandomLabels(image), table);
  EXPECT_EQ(model.GetLabels()->GetScalarType(), VTK_UNSIGNED_CHAR);
  model.ApplyMask(HalfMask(), 300, lumen::ApplyMode::Add, "wide");
  EXPECT_EQ(model.GetLabels()->GetScalarType(), VTK_UNSIGNED_SHORT);
  EXPECT_GT(model.CountVoxels(300), 0u);
  model.Undo();
  EXPECT_EQ(model.GetLabels()->GetScalarType(), VTK_UNSIGNED_CHAR);
  EXPECT_EQ(model.AddSegment("next", { { 1, 0, 0 } }, {}), 301);
  EXPECT_THROW(model.ApplyMask(HalfMask(), 42, lumen::ApplyMode::Add, "x"), lumen::Error);
}

TEST(LabelEditModel, HistoryMemoryIsBounded)
{
  auto image = Image();
  lumen::LabelEditModel model;
  model.Reset(image, nullptr, ThreeSegments());
  const std::size_t voxels = static_cast<std::size_t>(image->GetNumberOfPoints());
  // Each step flips every voxel between 0 and segment 1: 8 bytes a voxel.
  auto all =
    lumen::scenes::ConstantVolume(Dims, { { 1, 1, 1 } }, { { 0, 0, 0 } }, VTK_UNSIGNED_CHAR, 1);
  model.ApplyMask(all, 1, lumen::ApplyMode::Add, "step 0");
  const std::size_t oneStep = model.HistoryBytes();
  EXPECT_GE(oneStep, 8 * voxels);
  model.SetHistoryBudget(3 * oneStep + oneStep / 2);
  for (int n = 1; n < 10; ++n)
  {
    model.ApplyMask(all, 1, n % 2 ? lumen::ApplyMode::Remove : lumen::ApplyMode::Add,
      "step " + std::to_string(n));
    EXPECT_LE(model.HistoryBytes(), model.GetHistoryBudget());
  }
  EXPECT_EQ(model.UndoCount(), 3u);
  // The newest steps are kept: undoing all three ends after step 6 (segment 1 everywhere).
  model.Undo();
  model.Undo();
  model.Undo();
  EXPECT_FALSE(model.CanUndo());
  EXPECT_EQ(model.CountVoxels(1), voxels);
  // A budget smaller than one step keeps the newest step alone.
  model.Redo();
  model.SetHistoryBudget(1);
  EXPECT_EQ(model.UndoCount(), 1u);
}

TEST(LabelEditModel, SeedsMapToTheNearestVoxelOnAnObliqueGrid)
{
  // Rotated by 30 degrees about z, then 20 about x; anisotropic spacing; off-centre origin.
  auto image = Image();
  const double a = 30.0 * M_PI / 180.0, b = 20.0 * M_PI / 180.0;
  const double rz[3][3] = { { std::cos(a), -std::sin(a), 0 }, { std::sin(a), std::cos(a), 0 },
    { 0, 0, 1 } };
  const double rx[3][3] = { { 1, 0, 0 }, { 0, std::cos(b), -std::sin(b) },
    { 0, std::sin(b), std::cos(b) } };
  double d[3][3] = {};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int m = 0; m < 3; ++m)
        d[r][c] += rx[r][m] * rz[m][c];
  vtkNew<vtkMatrix3x3> direction;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      direction->SetElement(r, c, d[r][c]);
  image->SetDirectionMatrix(direction);
  lumen::LabelEditModel model;
  model.Reset(image, nullptr, ThreeSegments());
  const double* s = image->GetSpacing();
  const double* o = image->GetOrigin();
  const std::array<std::array<int, 3>, 4> voxels{ { { { 0, 0, 0 } }, { { 19, 16, 10 } },
    { { 7, 3, 9 } }, { { 12, 15, 1 } } } };
  for (const auto& v : voxels)
  {
    // The centre, moved by 0.4 of a voxel along each of the grid's axes.
    const double index[3] = { v[0] + 0.4, v[1] - 0.4, v[2] + 0.4 };
    std::array<double, 3> world{};
    for (int r = 0; r < 3; ++r)
    {
      world[r] = o[r];
      for (int c = 0; c < 3; ++c)
      {
        world[r] += d[r][c] * s[c] * index[c];
      }
    }
    EXPECT_EQ(model.WorldToVoxel(world), v);
    model.AddSeed(world, 2);
    EXPECT_EQ(model.GetSeeds().back().Voxel, v);
    EXPECT_EQ(model.GetSeeds().back().Segment, 2);
  }
  // Outside: one voxel beyond the last along i.
  std::array<double, 3> outside{};
  for (int r = 0; r < 3; ++r)
  {
    outside[r] = o[r] + d[r][0] * s[0] * 20.6;
  }
  EXPECT_THROW(model.WorldToVoxel(outside), lumen::Error);
  unsigned seen = 0;
  const int handle = model.AddObserver([&seen](unsigned changes) { seen |= changes; });
  model.ClearSeeds();
  EXPECT_TRUE(model.GetSeeds().empty());
  EXPECT_EQ(seen, unsigned(lumen::LabelEditModel::SeedsChanged));
  model.RemoveObserver(handle);
}

TEST(LabelEditModel, ComponentsBecomeSegments)
{
  auto image = Image();
  // Segment 1: a 3x3x3 cube and a 2x2x2 cube apart; ranks as ConnectedComponents gives them.
  auto labels = MakeVolume(Dims, { { 1, 1, 1 } }, VTK_UNSIGNED_CHAR,
    [](int i, int j, int k)
    {
      const bool big = i >= 1 && i <= 3 && j >= 1 && j <= 3 && k >= 1 && k <= 3;
      const bool small = i >= 10 && i <= 11 && j >= 10 && j <= 11 && k >= 5 && k <= 6;
      return big || small ? 1.0 : (i == 15 ? 2.0 : 0.0);
    });
  labels->SetSpacing(image->GetSpacing());
  labels->SetOrigin(image->GetOrigin());
  auto ranks = MakeVolume(Dims, { { 1, 1, 1 } }, VTK_UNSIGNED_SHORT,
    [](int i, int j, int k)
    {
      const bool big = i >= 1 && i <= 3 && j >= 1 && j <= 3 && k >= 1 && k <= 3;
      const bool small = i >= 10 && i <= 11 && j >= 10 && j <= 11 && k >= 5 && k <= 6;
      return big ? 1.0 : small ? 2.0 : 0.0;
    });
  lumen::LabelEditModel model;
  model.Reset(image, labels, ThreeSegments());
  const std::vector<std::uint16_t> ids = model.SplitComponents(ranks, 1, 1);
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(ids[0], 4);
  EXPECT_EQ(model.CountVoxels(4), 27u);
  EXPECT_EQ(model.CountVoxels(1), 8u);
  EXPECT_EQ(model.GetTable().Find(4)->Name, "s1 1");
  EXPECT_EQ(model.CountVoxels(2), static_cast<std::size_t>(Dims[1] * Dims[2]));
  model.Undo();
  EXPECT_EQ(model.CountVoxels(1), 35u);
  EXPECT_EQ(model.GetTable().Find(4), nullptr);
}

TEST(LabelEditModel, MismatchedLabelsAreRefused)
{
  auto image = Image();
  auto labels = lumen::scenes::ConstantVolume(
    { { 5, 5, 5 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } }, VTK_UNSIGNED_CHAR, 0);
  lumen::LabelEditModel model;
  EXPECT_THROW(model.Reset(image, labels, ThreeSegments(), "small.mha"), lumen::Error);
  EXPECT_EQ(model.GetLabels(), nullptr);
  EXPECT_THROW(model.ApplyMask(HalfMask(), 1, lumen::ApplyMode::Add, "x"), lumen::Error);
}

// The colour cell recolours a uniform function and leaves edited colour points alone.
TEST(SegmentTransferFunction, SegmentColorKeepsEditedColourPoints)
{
  lumen::Segment s;
  s.TransferFunction = lumen::DefaultSegmentFunction(0, 1000, { { 1, 0, 0 } });
  EXPECT_TRUE(lumen::HasUniformColor(s.TransferFunction));
  lumen::SetSegmentColor(s, { { 0, 1, 0 } });
  EXPECT_EQ(s.Color[1], 1);
  ASSERT_FALSE(s.TransferFunction.Color.empty());
  for (const auto& p : s.TransferFunction.Color)
  {
    EXPECT_EQ(p.R, 0);
    EXPECT_EQ(p.G, 1);
  }
  s.TransferFunction.Color = { { 0, 1, 0, 0 }, { 400, 1, 1, 0 }, { 1000, 0, 0, 1 } };
  EXPECT_FALSE(lumen::HasUniformColor(s.TransferFunction));
  const auto edited = s.TransferFunction.Color;
  lumen::SetSegmentColor(s, { { 0, 0, 1 } });
  EXPECT_EQ(s.Color[2], 1);
  ASSERT_EQ(s.TransferFunction.Color.size(), edited.size());
  for (size_t i = 0; i < edited.size(); ++i)
  {
    EXPECT_EQ(s.TransferFunction.Color[i].Value, edited[i].Value);
    EXPECT_EQ(s.TransferFunction.Color[i].R, edited[i].R);
    EXPECT_EQ(s.TransferFunction.Color[i].B, edited[i].B);
  }
}

TEST(SegmentTransferFunction, RampRoundTripsAndPeakScales)
{
  lumen::Preset preset;
  // phantom-vessels' vessel opacity.
  preset.Opacity = { { -1024, 0 }, { 120, 0 }, { 250, 0.5 }, { 3071, 0.9 } };
  lumen::OpacityRamp ramp = lumen::OpacityRampOf(preset);
  EXPECT_EQ(ramp.Lower, 120);
  EXPECT_EQ(ramp.Upper, 3071);
  EXPECT_DOUBLE_EQ(ramp.Peak, 0.9);
  lumen::SetPeakOpacity(preset, 0.45);
  EXPECT_DOUBLE_EQ(preset.Opacity[2].Alpha, 0.25);
  EXPECT_DOUBLE_EQ(preset.Opacity[3].Alpha, 0.45);
  lumen::SetOpacityRamp(preset, { 200, 500, 0.7 });
  ASSERT_EQ(preset.Opacity.size(), 2u);
  ramp = lumen::OpacityRampOf(preset);
  EXPECT_EQ(ramp.Lower, 200);
  EXPECT_EQ(ramp.Upper, 500);
  EXPECT_DOUBLE_EQ(ramp.Peak, 0.7);
  lumen::SetPeakOpacity(preset, 0.0);
  lumen::SetPeakOpacity(preset, 0.3); // all zero: every point becomes the peak
  EXPECT_DOUBLE_EQ(preset.Opacity[0].Alpha, 0.3);
  preset.Color = { { -1024, 1, 0, 0 }, { 0, 0, 1, 0 }, { 3071, 0, 0, 1 } };
  lumen::SetUniformColor(preset, { { 0.2, 0.4, 0.6 } });
  ASSERT_EQ(preset.Color.size(), 2u);
  EXPECT_EQ(preset.Color[1].Value, 3071);
  EXPECT_EQ(preset.Color[0].G, 0.4);
}
