#include "lumenSegmentationMetrics.h"

#include "lumenDistanceTransform.h"
#include "lumenError.h"
#include "lumenNeighbourhood.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
std::vector<std::uint8_t> Surface(const std::vector<std::uint8_t>& mask, const lumen::VoxelGrid& g)
{
  const auto offsets = lumen::NeighbourOffsets(lumen::Connectivity::Faces6);
  std::vector<std::uint8_t> surface(mask.size(), 0);
  for (std::size_t i = 0; i < mask.size(); ++i)
  {
    if (!mask[i])
      continue;
    const auto v = lumen::VoxelOf(g, i);
    for (const auto& o : offsets)
    {
      const int a = v[0] + o[0], b = v[1] + o[1], c = v[2] + o[2];
      if (!g.Contains(a, b, c) || !mask[g.Index(a, b, c)])
      {
        surface[i] = 1;
        break;
      }
    }
  }
  return surface;
}
}

lumen::SegmentationAgreement lumen::CompareSegmentations(
  const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, const VoxelGrid& grid)
{
  if (a.size() != grid.Count() || b.size() != grid.Count())
  {
    throw Error("segmentation comparison: the masks do not fit the grid");
  }
  SegmentationAgreement r;
  std::size_t both = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    r.Voxels += a[i] != 0;
    r.ReferenceVoxels += b[i] != 0;
    both += (a[i] != 0 && b[i] != 0);
  }
  if (r.Voxels + r.ReferenceVoxels == 0)
  {
    r.Dice = 1.0;
    return r;
  }
  r.Dice = 2.0 * static_cast<double>(both) / static_cast<double>(r.Voxels + r.ReferenceVoxels);
  if (r.Voxels == 0 || r.ReferenceVoxels == 0)
  {
    r.MeanSurfaceDistance = r.HausdorffDistance = std::numeric_limits<double>::infinity();
    return r;
  }
  const auto sa = Surface(a, grid);
  const auto sb = Surface(b, grid);
  const ProgressStage none({}, "segmentation comparison");
  const auto da = SquaredDistanceTransform(sa, grid, none);
  const auto db = SquaredDistanceTransform(sb, grid, none);
  double sum = 0.0, largest = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    if (sa[i])
    {
      const double d = std::sqrt(static_cast<double>(db[i]));
      sum += d;
      largest = std::max(largest, d);
      ++n;
    }
    if (sb[i])
    {
      const double d = std::sqrt(static_cast<double>(da[i]));
      sum += d;
      largest = std::max(largest, d);
      ++n;
    }
  }
  r.MeanSurfaceDistance = sum / static_cast<double>(n);
  r.HausdorffDistance = largest;
  return r;
}
