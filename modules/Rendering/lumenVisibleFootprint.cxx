#include "lumenVisibleFootprint.h"

#include <algorithm>
#include <cmath>
#include <limits>

bool lumen::ProjectedPixels(const double indexToClip[16], const double box[3][2], int width,
  int height, int first[2], int last[2])
{
  double lo[2] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
  double hi[2] = { std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest() };
  for (int corner = 0; corner < 8; ++corner)
  {
    const double p[3] = { box[0][corner & 1], box[1][(corner >> 1) & 1],
      box[2][(corner >> 2) & 1] };
    double clip[4];
    for (int r = 0; r < 4; ++r)
    {
      const double* m = indexToClip + 4 * r;
      clip[r] = m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3];
    }
    if (!(clip[3] > 1e-9 * (std::abs(clip[0]) + std::abs(clip[1]) + std::abs(clip[2]))) ||
      !std::isfinite(clip[3]))
    {
      return false;
    }
    for (int a = 0; a < 2; ++a)
    {
      lo[a] = std::min(lo[a], clip[a] / clip[3]);
      hi[a] = std::max(hi[a], clip[a] / clip[3]);
    }
  }
  const int size[2] = { width, height };
  for (int a = 0; a < 2; ++a)
  {
    const double l = std::floor((lo[a] + 1.0) * 0.5 * size[a] - 0.5) - 1.0;
    const double h = std::ceil((hi[a] + 1.0) * 0.5 * size[a] - 0.5) + 1.0;
    first[a] = static_cast<int>(std::clamp(l, -1.0, static_cast<double>(size[a])));
    last[a] = static_cast<int>(std::clamp(h, -1.0, static_cast<double>(size[a])));
  }
  return true;
}

void lumen::VisibleFootprint::Build(
  const EmptySpaceMap& map, const double indexToClip[16], int width, int height)
{
  this->CellsX = (width + CellSize - 1) / CellSize;
  this->CellsY = (height + CellSize - 1) / CellSize;
  this->Cells.assign(static_cast<size_t>(this->CellsX) * this->CellsY, 0);
  this->All = false;
  for (const EmptySpaceMap::BlockBox& box : map.GetVisibleBoxes())
  {
    double bounds[3][2];
    EmptySpaceMap::SampleBounds(box, bounds);
    int first[2], last[2];
    if (!ProjectedPixels(indexToClip, bounds, width, height, first, last))
    {
      this->All = true;
      return;
    }
    const int x0 = std::max(first[0], 0), x1 = std::min(last[0], width - 1);
    const int y0 = std::max(first[1], 0), y1 = std::min(last[1], height - 1);
    if (x0 > x1 || y0 > y1)
    {
      continue; // off the image
    }
    for (int r = y0 / CellSize; r <= y1 / CellSize; ++r)
    {
      unsigned char* row = this->Cells.data() + static_cast<size_t>(r) * this->CellsX;
      std::fill(row + x0 / CellSize, row + x1 / CellSize + 1, 1);
    }
  }
}

bool lumen::VisibleFootprint::CoversAny(int i0, int i1, int j0, int j1) const
{
  if (this->All)
  {
    return true;
  }
  for (int r = j0 / CellSize; r <= (j1 - 1) / CellSize; ++r)
  {
    const unsigned char* row = this->Cells.data() + static_cast<size_t>(r) * this->CellsX;
    for (int c = i0 / CellSize; c <= (i1 - 1) / CellSize; ++c)
    {
      if (row[c])
      {
        return true;
      }
    }
  }
  return false;
}
