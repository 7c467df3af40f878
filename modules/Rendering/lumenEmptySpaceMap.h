#ifndef lumenEmptySpaceMap_h
#define lumenEmptySpaceMap_h

#include "lumenVolumeGrid.h"

#include <vector>

namespace lumen
{
class Classifier;

/**
 * Min-max blocks over the volume for empty-space skipping. A block holds the samples whose
 * nearest voxel lies in its BlockSize³ voxels, and keeps the range of those voxels and of an
 * apron around them wide enough for every voxel the interpolation stencil reads (1 for nearest
 * and trilinear, 3 for Catmull-Rom with on-the-fly gradients; with 3 the range is widened by
 * Catmull-Rom's overshoot, which can leave the stencil's range). Classify marks a block visible
 * when the transfer function gives any value in its range non-zero opacity, so skipping a block
 * leaves the image exactly as it is. Ranges are rebuilt when the data or the apron change
 * (Build), the flags when the transfer function does.
 */
class EmptySpaceMap
{
public:
  static constexpr int BlockSize = 8;

  void Build(const VolumeGrid& grid, int apron);
  int GetApron() const { return this->Apron; }
  void Classify(const Classifier& classifier);
  /** Marks the blocks whose range holds `value` (isosurface search). */
  void ClassifyContaining(float value);
  /** Marks every block visible (no skipping). */
  void MarkAllVisible();

  /** Blocks of CoarseFactor³ fine blocks: one test skips a whole empty region. */
  static constexpr int CoarseFactor = 4;

  /**
   * For a sample at index position p: 0 when its block is visible, with the fine block's
   * coordinates in `block`; else the edge length in voxels of the largest empty block holding it
   * (coarse first, then fine), with that block's coordinates in units of its edge length.
   */
  template <typename Real>
  inline int EmptyBlock(const Real p[3], int block[3]) const
  {
    int n[3];
    for (int a = 0; a < 3; ++a)
    {
      const int v = static_cast<int>(std::floor(p[a] + Real(0.5)));
      n[a] = v < 0 ? 0 : (v >= this->Dims[a] ? this->Dims[a] - 1 : v);
    }
    constexpr int coarse = BlockSize * CoarseFactor;
    const int c[3] = { n[0] / coarse, n[1] / coarse, n[2] / coarse };
    if (!this->CoarseVisible[(c[2] * this->Coarse[1] + c[1]) * this->Coarse[0] + c[0]])
    {
      block[0] = c[0];
      block[1] = c[1];
      block[2] = c[2];
      return coarse;
    }
    block[0] = n[0] / BlockSize;
    block[1] = n[1] / BlockSize;
    block[2] = n[2] / BlockSize;
    return this->Visible[(block[2] * this->Blocks[1] + block[1]) * this->Blocks[0] + block[0]]
      ? 0
      : BlockSize;
  }

  /**
   * The box, in index positions, outside which every sample lies in an empty block; false when
   * no block is visible.
   */
  bool VisibleBounds(double lo[3], double hi[3]) const;

private:
  void UpdateSummaries();

  int Apron = -1;
  int Dims[3] = { 0, 0, 0 };
  int Blocks[3] = { 0, 0, 0 };
  int Coarse[3] = { 0, 0, 0 };
  std::vector<unsigned char> CoarseVisible;
  int FirstVisible[3] = { 0, 0, 0 }; // the range of visible fine blocks; Last < 0: none
  int LastVisible[3] = { -1, -1, -1 };
  std::vector<float> Min;
  std::vector<float> Max;
  std::vector<unsigned char> Visible;
};
}

#endif
