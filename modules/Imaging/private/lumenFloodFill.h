#ifndef lumenFloodFill_h
#define lumenFloodFill_h

#include "lumenImagingProgress.h"
#include "lumenNeighbourhood.h"

#include <cstddef>
#include <deque>

namespace lumen
{
/**
 * Breadth-first flood fill, the one loop of region growing, fill holes and connected
 * components: takes voxels from the front of `queue`; for each neighbour inside the grid,
 * claim(neighbour) marks it and returns true when it joins, and a joined voxel is queued. Every
 * 65536 voxels taken it reports popped / total to `stage` (which throws lumen::Cancelled when
 * asked to stop); `popped` counts across calls, so that several floods over one volume report
 * one rising fraction. Returns the number of voxels claimed.
 */
template <typename Claim>
std::size_t FloodFill(const VoxelGrid& grid, const std::vector<std::array<int, 3>>& offsets,
  std::deque<std::size_t>& queue, Claim&& claim, const ProgressStage& stage, std::size_t& popped,
  double total)
{
  std::size_t claimed = 0;
  while (!queue.empty())
  {
    const std::size_t at = queue.front();
    queue.pop_front();
    if ((++popped & 0xFFFF) == 0)
    {
      stage.Report(static_cast<double>(popped) / total);
    }
    const auto v = VoxelOf(grid, at);
    ForEachNeighbour(grid, offsets, v[0], v[1], v[2],
      [&](std::size_t n)
      {
        if (claim(n))
        {
          queue.push_back(n);
          ++claimed;
        }
      });
  }
  return claimed;
}
}

#endif
