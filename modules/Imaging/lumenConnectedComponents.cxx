#include "lumenConnectedComponents.h"

#include "lumenError.h"
#include "lumenFloodFill.h"

#include <vtkImageData.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>

lumen::Components lumen::LabelComponents(const std::vector<std::uint8_t>& mask,
  const VoxelGrid& grid, Connectivity connectivity, const ProgressStage& stage)
{
  if (mask.size() != grid.Count())
  {
    throw Error(stage.What() + ": the mask does not fit the grid");
  }
  stage.Report(0.0);
  const auto offsets = NeighbourOffsets(connectivity);
  std::vector<std::uint32_t> raw(mask.size(), 0);
  std::vector<std::size_t> sizes;
  std::deque<std::size_t> queue;
  std::size_t visited = 0;
  for (std::size_t start = 0; start < mask.size(); ++start)
  {
    if (!mask[start] || raw[start])
      continue;
    const auto id = static_cast<std::uint32_t>(sizes.size() + 1);
    raw[start] = id;
    queue.push_back(start);
    const std::size_t size = 1 +
      FloodFill(
        grid, offsets, queue,
        [&](std::size_t n)
        {
          if (!mask[n] || raw[n])
            return false;
          raw[n] = id;
          return true;
        },
        stage, visited, static_cast<double>(mask.size()));
    sizes.push_back(size);
  }
  // Rank by size, ties by discovery order (= first voxel in point order).
  std::vector<std::uint32_t> order(sizes.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
    [&](std::uint32_t a, std::uint32_t b) { return sizes[a] > sizes[b]; });
  std::vector<std::uint32_t> rank(sizes.size() + 1, 0);
  Components c;
  c.Sizes.resize(sizes.size());
  for (std::size_t r = 0; r < order.size(); ++r)
  {
    rank[order[r] + 1] = static_cast<std::uint32_t>(r + 1);
    c.Sizes[r] = sizes[order[r]];
  }
  c.Labels.resize(mask.size());
  for (std::size_t i = 0; i < raw.size(); ++i)
    c.Labels[i] = rank[raw[i]];
  stage.Report(1.0);
  return c;
}

namespace
{
lumen::Components ComponentsOf(vtkImageData* labels, lumen::Connectivity connectivity, int label,
  const lumen::ImagingProgress& progress, const std::string& what)
{
  const lumen::VoxelGrid grid = lumen::GridOf(labels, what);
  return lumen::LabelComponents(
    lumen::MaskOf(labels, label, what), grid, connectivity, lumen::ProgressStage(progress, what));
}

vtkSmartPointer<vtkImageData> KeepRanks(vtkImageData* labels, const lumen::Components& c,
  std::size_t ranks, int outputLabel, const std::string& what)
{
  lumen::RequireLabel(outputLabel, 255, what + ": output label");
  std::vector<std::uint8_t> mask(c.Labels.size());
  for (std::size_t i = 0; i < mask.size(); ++i)
    mask[i] =
      (c.Labels[i] != 0 && c.Labels[i] <= ranks) ? static_cast<std::uint8_t>(outputLabel) : 0;
  return lumen::MaskImage(labels, mask);
}
}

vtkSmartPointer<vtkImageData> lumen::ConnectedComponents(
  vtkImageData* labels, Connectivity connectivity, int label, const ImagingProgress& progress)
{
  const Components c = ComponentsOf(labels, connectivity, label, progress, "components");
  if (c.Sizes.size() > 65535)
  {
    throw Error("components: " + std::to_string(c.Sizes.size()) +
      " components, more than a uint16 label map holds (remove small islands first)");
  }
  auto out = MakeImageLike(labels, VTK_UNSIGNED_SHORT);
  auto* o = static_cast<unsigned short*>(out->GetScalarPointer());
  for (std::size_t i = 0; i < c.Labels.size(); ++i)
    o[i] = static_cast<unsigned short>(c.Labels[i]);
  return out;
}

vtkSmartPointer<vtkImageData> lumen::KeepLargestComponents(vtkImageData* labels,
  Connectivity connectivity, int count, int label, int outputLabel, const ImagingProgress& progress)
{
  if (count < 1)
  {
    throw Error("keep largest: the count must be at least 1");
  }
  const Components c = ComponentsOf(labels, connectivity, label, progress, "keep largest");
  return KeepRanks(labels, c, static_cast<std::size_t>(count), outputLabel, "keep largest");
}

vtkSmartPointer<vtkImageData> lumen::RemoveIslands(vtkImageData* labels, Connectivity connectivity,
  std::size_t minimumVoxels, int label, int outputLabel, const ImagingProgress& progress)
{
  const Components c = ComponentsOf(labels, connectivity, label, progress, "remove islands");
  // Sizes are sorted, so the kept components are the first ranks.
  std::size_t keep = 0;
  while (keep < c.Sizes.size() && c.Sizes[keep] >= minimumVoxels)
    ++keep;
  return KeepRanks(labels, c, keep, outputLabel, "remove islands");
}

std::size_t lumen::MinimumVoxelsForVolume(vtkImageData* image, double cubicMillimetres)
{
  if (!(cubicMillimetres >= 0.0) || !std::isfinite(cubicMillimetres))
  {
    throw Error("remove islands: the volume must be a finite number of mm³, not negative");
  }
  const VoxelGrid grid = GridOf(image, "remove islands");
  // In doubles, clamped to one more than the grid's voxels (no component reaches that) before the
  // conversion: a count beyond size_t (1e300 mm³) would be undefined.
  const double voxels = std::ceil(cubicMillimetres / grid.VoxelVolume() - 1e-9);
  const double beyond = static_cast<double>(grid.Count()) + 1.0;
  if (!(voxels > 0.0))
  {
    return 0; // 0 mm³ (or 0 / 0 on voxels too small for a double)
  }
  return voxels >= beyond ? grid.Count() + 1 : static_cast<std::size_t>(voxels);
}
