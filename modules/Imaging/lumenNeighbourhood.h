#ifndef lumenNeighbourhood_h
#define lumenNeighbourhood_h

#include "lumenVoxelGrid.h"

#include <array>
#include <vector>

namespace lumen
{
/** Voxel connectivity: 6 (faces) or 26 (faces, edges and corners). */
enum class Connectivity
{
  Faces6 = 6,
  Full26 = 26
};

/** The neighbour offsets of a connectivity, as (di, dj, dk). */
inline std::vector<std::array<int, 3>> NeighbourOffsets(Connectivity connectivity)
{
  std::vector<std::array<int, 3>> offsets;
  for (int dk = -1; dk <= 1; ++dk)
  {
    for (int dj = -1; dj <= 1; ++dj)
    {
      for (int di = -1; di <= 1; ++di)
      {
        const int taxicab = (di != 0) + (dj != 0) + (dk != 0);
        if (taxicab == 0 || (connectivity == Connectivity::Faces6 && taxicab > 1))
        {
          continue;
        }
        offsets.push_back({ { di, dj, dk } });
      }
    }
  }
  return offsets;
}

/**
 * Calls visit(neighbourIndex) for each neighbour of voxel `at` (i, j, k) inside the grid. One
 * place for the bounds logic of every flood fill in this module.
 */
template <typename Visit>
void ForEachNeighbour(const VoxelGrid& grid, const std::vector<std::array<int, 3>>& offsets, int i,
  int j, int k, Visit&& visit)
{
  for (const auto& o : offsets)
  {
    const int a = i + o[0], b = j + o[1], c = k + o[2];
    if (grid.Contains(a, b, c))
    {
      visit(grid.Index(a, b, c));
    }
  }
}

/** The (i, j, k) of a point index of the grid. */
inline std::array<int, 3> VoxelOf(const VoxelGrid& grid, std::size_t index)
{
  const std::size_t nx = static_cast<std::size_t>(grid.Dimensions[0]);
  const std::size_t ny = static_cast<std::size_t>(grid.Dimensions[1]);
  return { { static_cast<int>(index % nx), static_cast<int>((index / nx) % ny),
    static_cast<int>(index / (nx * ny)) } };
}
}

#endif
