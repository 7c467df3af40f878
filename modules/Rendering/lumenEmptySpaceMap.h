#ifndef lumenEmptySpaceMap_h
#define lumenEmptySpaceMap_h

#include "lumenVolumeGrid.h"

#include <vector>

namespace lumen
{
class Classifier;

/**
 * Min-max blocks over the volume for empty-space skipping. Each block of BlockSize³ voxels keeps
 * the range of the voxels it and an apron of Apron voxels around it hold, which covers every
 * voxel that trilinear or Catmull-Rom interpolation and the gradient stencil read from inside the
 * block. Classify marks a block visible when the transfer function gives any of its values
 * non-zero opacity, so skipping a block leaves the image exactly as it is.
 * Ranges are rebuilt when the data change (Build), the flags when the transfer function does.
 */
class EmptySpaceMap
{
public:
  static constexpr int BlockSize = 8;
  static constexpr int Apron = 3;

  void Build(const VolumeGrid& grid);
  void Classify(const Classifier& classifier);
  /** Marks the blocks whose range holds `value` (isosurface search). */
  void ClassifyContaining(float value);
  /** Marks every block visible (no skipping). */
  void MarkAllVisible();

  /** The block holding index position p (clamped). */
  template<typename Real>
  inline int BlockOf(const Real p[3], int block[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      int b = static_cast<int>(std::floor(p[a] + Real(0.5))) / BlockSize;
      block[a] = b < 0 ? 0 : (b >= this->Blocks[a] ? this->Blocks[a] - 1 : b);
    }
    return (block[2] * this->Blocks[1] + block[1]) * this->Blocks[0] + block[0];
  }

  bool IsVisible(int index) const { return this->Visible[index] != 0; }
  int GetBlocks(int axis) const { return this->Blocks[axis]; }

private:
  int Blocks[3] = { 0, 0, 0 };
  std::vector<float> Min;
  std::vector<float> Max;
  std::vector<unsigned char> Visible;
};
}

#endif
