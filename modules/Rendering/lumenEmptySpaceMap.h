#ifndef lumenEmptySpaceMap_h
#define lumenEmptySpaceMap_h

#include "lumenVolumeGrid.h"

#include <cstdint>
#include <vector>

namespace lumen
{
class Classifier;
struct LabelField;

/**
 * Min-max blocks over the volume for empty-space skipping. A block holds the samples whose
 * nearest voxel lies in its BlockSize³ voxels, and keeps the range of those voxels and of an
 * apron around them wide enough for every voxel the interpolation stencil reads (1 for nearest
 * and trilinear, 3 for Catmull-Rom with on-the-fly gradients; with 3 the range is widened by
 * Catmull-Rom's overshoot, which can leave the stencil's range). Classify marks a block visible
 * when the transfer function gives any value in its range non-zero opacity, so skipping a block
 * leaves the image exactly as it is. Ranges are rebuilt when the data or the apron change
 * (Build), the flags when the transfer function does.
 *
 * With the flags, every block gets its Chebyshev (L∞) distance, in blocks, to the nearest
 * visible one (0 for a visible block, capped at 255): the cube of blocks within distance − 1 of
 * an empty block is empty, so a ray leaps out of that whole cube in one step, however far it is
 * from visible blocks, and takes single-block steps only next to them. The distances come from
 * three separable passes over the block grid, once per classification.
 *
 * With a label field, BuildLabels keeps each block's distinct labels (over the same voxels and
 * apron), and ClassifyLabelled marks a block visible only when one of the classes of those
 * labels that is not hidden (the volume's own function for label 0 and ids without a segment)
 * gives a value of the block's range non-zero opacity: a block of hidden or transparent
 * segments is skipped like empty space.
 */
class EmptySpaceMap
{
public:
  static constexpr int BlockSize = 4;

  void Build(const VolumeGrid& grid, int apron);
  int GetApron() const { return this->Apron; }
  void Classify(const Classifier& classifier);
  /** The distinct labels of every block (call after Build, with the same grid). */
  void BuildLabels(const VolumeGrid& grid, const std::uint16_t* labels);
  /** Classify by the classes of each block's labels (after BuildLabels). */
  void ClassifyLabelled(const LabelField& field);
  /** Marks the blocks whose range holds `value` (isosurface search). */
  void ClassifyContaining(float value);

  /**
   * For a sample at index position p: whether its block is empty. The blocks [lo, hi) (block
   * coordinates, per axis) are the largest cube around it known to be empty, or the visible block
   * itself when it is not. Their samples' index positions are [lo·BlockSize − ½,
   * hi·BlockSize − ½).
   */
  template <typename Real>
  inline bool EmptyRegion(const Real p[3], int lo[3], int hi[3]) const
  {
    int b[3];
    const int d = this->BlockAt(p, b);
    Region(b, d, lo, hi);
    return d > 0;
  }

  /**
   * The block of the sample at index position p (its coordinates to `b`) and that block's
   * distance to the nearest visible block: 0 when it is visible.
   */
  template <typename Real>
  LUMEN_ALWAYS_INLINE int BlockAt(const Real p[3], int b[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      // The nearest voxel; truncation is the floor wherever it matters (below −½ the voxel is
      // clamped to 0 anyway), and cheaper.
      const int v = static_cast<int>(p[a] + Real(0.5));
      b[a] = static_cast<int>(
        static_cast<unsigned>(v < 0 ? 0 : (v >= this->Dims[a] ? this->Dims[a] - 1 : v)) /
        static_cast<unsigned>(BlockSize));
    }
    return this
      ->Distance[(static_cast<size_t>(b[2]) * this->Blocks[1] + b[1]) * this->Blocks[0] + b[0]];
  }

  /**
   * The blocks [lo, hi) known from block b's distance d: the cube within d − 1 of it, all empty,
   * when d > 0, else b alone.
   */
  static LUMEN_ALWAYS_INLINE void Region(const int b[3], int d, int lo[3], int hi[3])
  {
    const int reach = d > 0 ? d - 1 : 0;
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = b[a] - reach;
      hi[a] = b[a] + reach + 1;
    }
  }

  /** The Chebyshev distance of block (i, j, k) to the nearest visible block (0: visible). */
  int BlockDistance(int i, int j, int k) const
  {
    return this->Distance[(static_cast<size_t>(k) * this->Blocks[1] + j) * this->Blocks[0] + i];
  }
  const int* GetBlocks() const { return this->Blocks; }
  /** The voxel dimensions of the grid the map was built for. */
  const int* GetDimensions() const { return this->Dims; }
  /**
   * Every block's distance (BlockDistance), x fastest, followed by three bytes of padding so that
   * a 32-bit gather at the last block stays inside the allocation.
   */
  const unsigned char* GetDistances() const { return this->Distance.data(); }

  /**
   * The box, in index positions, outside which every sample lies in an empty block; false when
   * no block is visible.
   */
  bool VisibleBounds(double lo[3], double hi[3]) const;

  /** Blocks [Lo, Hi) per axis, in block coordinates. */
  struct BlockBox
  {
    int Lo[3];
    int Hi[3];
  };
  /**
   * Boxes that hold every visible block: the grid is cut into at most MaximumBoxes groups of
   * cubes of blocks (a power of two blocks across), and each group with a visible block gives
   * the bounding box of its visible blocks. Made once per classification.
   */
  const std::vector<BlockBox>& GetVisibleBoxes() const { return this->VisibleBoxes; }
  static constexpr int MaximumBoxes = 4096;
  /** The index-position box of the samples of blocks [box.Lo, box.Hi). */
  static void SampleBounds(const BlockBox& box, double bounds[3][2]);

private:
  void UpdateSummaries();
  /**
   * Calls visit(block index, lo, hi) for every block, in parallel over z, with the inclusive
   * voxel ranges of the block and its apron clamped to the grid.
   */
  template <typename Visit>
  void ForEachBlock(const VolumeGrid& grid, Visit&& visit) const;

  int Apron = -1;
  int Dims[3] = { 0, 0, 0 };
  int Blocks[3] = { 0, 0, 0 };
  int FirstVisible[3] = { 0, 0, 0 }; // the range of visible blocks; Last < 0: none
  int LastVisible[3] = { -1, -1, -1 };
  std::vector<float> Min;
  std::vector<float> Max;
  std::vector<unsigned char> Visible;
  std::vector<std::uint32_t> LabelStart; // block b's labels: BlockLabels[LabelStart[b], [b + 1])
  std::vector<std::uint16_t> BlockLabels;
  std::vector<unsigned char> Distance;
  std::vector<BlockBox> VisibleBoxes;
};
}

#endif
