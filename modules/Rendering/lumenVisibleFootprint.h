#ifndef lumenVisibleFootprint_h
#define lumenVisibleFootprint_h

#include "lumenEmptySpaceMap.h"

#include <vector>

namespace lumen
{
/**
 * The pixels whose rays can meet an index-space box: the bounding rectangle of its projected
 * corners, one pixel wider on each side against rounding, as inclusive pixel ranges
 * [first[a], last[a]] (clamped to [−1, size]; first > last when it is off the image). Pixel i's
 * ray passes through NDC x = 2(i + ½)/width − 1. False when a corner lies at or behind the eye
 * plane, where the projection says nothing: then every pixel may be met.
 */
bool ProjectedPixels(const double indexToClip[16], const double box[3][2], int width, int height,
  int first[2], int last[2]);

/**
 * Where a ray caster's rays can meet visible blocks: cells of CellSize × CellSize image pixels,
 * each marked when the projected rectangle (ProjectedPixels) of one of the empty-space map's
 * visible boxes overlaps it. A ray of an unmarked cell's pixel meets no visible block, so every
 * one of its samples would be skipped and the ray, left transparent, need not be cast: the image
 * is the same. Built per frame from the map's boxes (at most EmptySpaceMap::MaximumBoxes, eight
 * corners each); when a box reaches behind the eye, every cell is marked.
 */
class VisibleFootprint
{
public:
  static constexpr int CellSize = 8;

  void Build(const EmptySpaceMap& map, const double indexToClip[16], int width, int height);
  /** Whether pixel (i, j)'s ray can meet a visible block. */
  bool Covers(int i, int j) const
  {
    return this->All ||
      this->Cells[static_cast<size_t>(j / CellSize) * this->CellsX + i / CellSize];
  }
  /** Whether any pixel of [i0, i1) × [j0, j1) is covered. */
  bool CoversAny(int i0, int i1, int j0, int j1) const;

private:
  bool All = true;
  int CellsX = 0;
  int CellsY = 0;
  std::vector<unsigned char> Cells;
};
}

#endif
