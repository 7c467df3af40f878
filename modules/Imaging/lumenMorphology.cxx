#include "lumenMorphology.h"

#include "lumenDistanceTransform.h"
#include "lumenError.h"
#include "lumenFloodFill.h"

#include <vtkImageData.h>

#include <algorithm>
#include <cmath>
#include <deque>

namespace
{
// Dilates `mask` by a box of half-widths w along each axis: running counts over each line.
void BoxDilate(std::vector<std::uint8_t>& mask, const lumen::VoxelGrid& grid,
  const std::array<int, 3>& w, const lumen::ProgressStage& stage)
{
  const int n[3] = { grid.Dimensions[0], grid.Dimensions[1], grid.Dimensions[2] };
  const std::size_t stride[3] = { 1, static_cast<std::size_t>(n[0]),
    static_cast<std::size_t>(n[0]) * n[1] };
  for (int axis = 0; axis < 3; ++axis)
  {
    if (w[axis] == 0)
      continue;
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    std::vector<int> prefix(n[axis] + 1);
    for (int ib = 0; ib < n[b]; ++ib)
    {
      for (int ia = 0; ia < n[a]; ++ia)
      {
        const std::size_t base = ia * stride[a] + ib * stride[b];
        prefix[0] = 0;
        for (int t = 0; t < n[axis]; ++t)
          prefix[t + 1] = prefix[t] + (mask[base + t * stride[axis]] != 0);
        for (int t = 0; t < n[axis]; ++t)
        {
          const int lo = std::max(0, t - w[axis]);
          const int hi = std::min(n[axis], t + w[axis] + 1);
          mask[base + t * stride[axis]] = prefix[hi] - prefix[lo] > 0;
        }
      }
      stage.Report((axis + static_cast<double>(ib + 1) / n[b]) / 3.0);
    }
  }
}

void Dilate(std::vector<std::uint8_t>& mask, const lumen::VoxelGrid& grid,
  lumen::StructuringElement element, double radius, const lumen::ProgressStage& stage)
{
  if (element == lumen::StructuringElement::Box)
  {
    std::array<int, 3> w;
    for (int a = 0; a < 3; ++a)
      // Wider than the image changes nothing: clamped, so that a huge radius cannot overflow.
      w[a] = static_cast<int>(
        std::min<double>(grid.Dimensions[a], std::floor(radius / grid.Spacing[a] + 1e-9)));
    BoxDilate(mask, grid, w, stage);
    return;
  }
  const std::vector<float> d = lumen::SquaredDistanceTransform(mask, grid, stage);
  // The distances are floats: a relative tolerance above their rounding, so that a radius of
  // exactly k spacings includes the voxel k away.
  const double r2 = radius * radius * (1.0 + 1e-6) + 1e-12;
  for (std::size_t i = 0; i < mask.size(); ++i)
    mask[i] = d[i] <= r2;
}

void Invert(std::vector<std::uint8_t>& mask)
{
  for (auto& m : mask)
    m = !m;
}

void Erode(std::vector<std::uint8_t>& mask, const lumen::VoxelGrid& grid,
  lumen::StructuringElement element, double radius, const lumen::ProgressStage& stage)
{
  Invert(mask);
  Dilate(mask, grid, element, radius, stage);
  Invert(mask);
}
}

void lumen::Morphology(std::vector<std::uint8_t>& mask, const VoxelGrid& grid,
  MorphologyOperation operation, StructuringElement element, double radius,
  const ProgressStage& stage)
{
  if (!(radius >= 0.0) || !std::isfinite(radius))
  {
    throw Error(stage.What() + ": the radius must be a finite number of mm, not negative");
  }
  if (mask.size() != grid.Count())
  {
    throw Error(stage.What() + ": the mask does not fit the grid");
  }
  stage.Report(0.0);
  for (auto& m : mask)
    m = m != 0;
  switch (operation)
  {
    case MorphologyOperation::Dilate:
      Dilate(mask, grid, element, radius, stage);
      break;
    case MorphologyOperation::Erode:
      Erode(mask, grid, element, radius, stage);
      break;
    case MorphologyOperation::Open:
      Erode(mask, grid, element, radius, stage.Sub(0.0, 0.5));
      Dilate(mask, grid, element, radius, stage.Sub(0.5, 0.5));
      break;
    case MorphologyOperation::Close:
      Dilate(mask, grid, element, radius, stage.Sub(0.0, 0.5));
      Erode(mask, grid, element, radius, stage.Sub(0.5, 0.5));
      break;
  }
  stage.Report(1.0);
}

namespace
{
vtkSmartPointer<vtkImageData> Labelled(
  vtkImageData* reference, std::vector<std::uint8_t>& mask, int outputLabel)
{
  for (auto& m : mask)
    m = m ? static_cast<std::uint8_t>(outputLabel) : 0;
  return lumen::MaskImage(reference, mask);
}

const char* Name(lumen::MorphologyOperation operation)
{
  switch (operation)
  {
    case lumen::MorphologyOperation::Dilate:
      return "dilate";
    case lumen::MorphologyOperation::Erode:
      return "erode";
    case lumen::MorphologyOperation::Open:
      return "open";
    case lumen::MorphologyOperation::Close:
      return "close";
  }
  return "morphology";
}
}

vtkSmartPointer<vtkImageData> lumen::Morphology(vtkImageData* labels, MorphologyOperation operation,
  StructuringElement element, double radius, int label, int outputLabel,
  const ImagingProgress& progress)
{
  const std::string what = Name(operation);
  RequireLabel(outputLabel, 255, what + ": output label");
  const VoxelGrid grid = GridOf(labels, what);
  std::vector<std::uint8_t> mask = MaskOf(labels, label, what);
  Morphology(mask, grid, operation, element, radius, ProgressStage(progress, what));
  return Labelled(labels, mask, outputLabel);
}

void lumen::FillHoles(
  std::vector<std::uint8_t>& mask, const VoxelGrid& grid, const ProgressStage& stage)
{
  if (mask.size() != grid.Count())
  {
    throw Error(stage.What() + ": the mask does not fit the grid");
  }
  stage.Report(0.0);
  for (auto& m : mask)
    m = m != 0;
  // 2: background reached from the border.
  std::deque<std::size_t> queue;
  const int nx = grid.Dimensions[0], ny = grid.Dimensions[1], nz = grid.Dimensions[2];
  auto start = [&](int i, int j, int k)
  {
    const std::size_t at = grid.Index(i, j, k);
    if (!mask[at])
    {
      mask[at] = 2;
      queue.push_back(at);
    }
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1)
          start(i, j, k);
  std::size_t popped = 0;
  FloodFill(
    grid, NeighbourOffsets(Connectivity::Faces6), queue,
    [&](std::size_t n)
    {
      if (mask[n])
        return false;
      mask[n] = 2;
      return true;
    },
    stage, popped, static_cast<double>(mask.size()));
  for (auto& m : mask)
    m = m != 2;
  stage.Report(1.0);
}

vtkSmartPointer<vtkImageData> lumen::FillHoles(
  vtkImageData* labels, int label, int outputLabel, const ImagingProgress& progress)
{
  RequireLabel(outputLabel, 255, "fill holes: output label");
  const VoxelGrid grid = GridOf(labels, "fill holes");
  std::vector<std::uint8_t> mask = MaskOf(labels, label, "fill holes");
  FillHoles(mask, grid, ProgressStage(progress, "fill holes"));
  return Labelled(labels, mask, outputLabel);
}
