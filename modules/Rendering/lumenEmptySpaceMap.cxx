#include "lumenEmptySpaceMap.h"

#include "lumenClassifier.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <limits>

void lumen::EmptySpaceMap::Build(const VolumeGrid& grid, int apron)
{
  this->Apron = apron;
  for (int a = 0; a < 3; ++a)
  {
    this->Dims[a] = grid.Dims[a];
    this->Coarse[a] = (grid.Dims[a] + BlockSize * CoarseFactor - 1) / (BlockSize * CoarseFactor);
  }
  for (int a = 0; a < 3; ++a)
  {
    this->Blocks[a] = (grid.Dims[a] + BlockSize - 1) / BlockSize;
  }
  const size_t count = static_cast<size_t>(this->Blocks[0]) * this->Blocks[1] * this->Blocks[2];
  this->Min.assign(count, std::numeric_limits<float>::max());
  this->Max.assign(count, std::numeric_limits<float>::lowest());
  this->Visible.assign(count, 1);
  this->CoarseVisible.assign(
    static_cast<size_t>(this->Coarse[0]) * this->Coarse[1] * this->Coarse[2], 1);
  vtkSMPTools::For(0, this->Blocks[2],
    [&](vtkIdType kb0, vtkIdType kb1)
    {
      for (vtkIdType kb = kb0; kb < kb1; ++kb)
      {
        for (int jb = 0; jb < this->Blocks[1]; ++jb)
        {
          for (int ib = 0; ib < this->Blocks[0]; ++ib)
          {
            const int lo[3] = { ib * BlockSize - apron, jb * BlockSize - apron,
              static_cast<int>(kb) * BlockSize - apron };
            float mn = std::numeric_limits<float>::max();
            float mx = std::numeric_limits<float>::lowest();
            for (int k = std::max(lo[2], 0);
                 k <= std::min(lo[2] + BlockSize + 2 * apron, grid.Dims[2] - 1); ++k)
            {
              for (int j = std::max(lo[1], 0);
                   j <= std::min(lo[1] + BlockSize + 2 * apron, grid.Dims[1] - 1); ++j)
              {
                const float* row = grid.Data + j * grid.Stride[1] + k * grid.Stride[2];
                for (int i = std::max(lo[0], 0);
                     i <= std::min(lo[0] + BlockSize + 2 * apron, grid.Dims[0] - 1); ++i)
                {
                  mn = std::min(mn, row[i]);
                  mx = std::max(mx, row[i]);
                }
              }
            }
            if (apron >= 3)
            {
              // Catmull-Rom leaves its stencil's range by up to the weight of its negative
              // lobes, (1.25³ − 1)/2 of the range in 3D.
              const float overshoot = 0.4765625f * (mx - mn);
              mn -= overshoot;
              mx += overshoot;
            }
            const size_t index = (kb * this->Blocks[1] + jb) * this->Blocks[0] + ib;
            this->Min[index] = mn;
            this->Max[index] = mx;
          }
        }
      }
    });
  this->UpdateSummaries();
}

void lumen::EmptySpaceMap::Classify(const Classifier& classifier)
{
  for (size_t i = 0; i < this->Visible.size(); ++i)
  {
    this->Visible[i] = classifier.AnyVisible(this->Min[i], this->Max[i]) ? 1 : 0;
  }
  this->UpdateSummaries();
}

// The coarse flags and the box of the visible blocks, from the fine flags: once per
// classification, not per frame.
void lumen::EmptySpaceMap::UpdateSummaries()
{
  std::fill(this->CoarseVisible.begin(), this->CoarseVisible.end(), 0);
  for (int a = 0; a < 3; ++a)
  {
    this->FirstVisible[a] = this->Blocks[a];
    this->LastVisible[a] = -1;
  }
  for (int k = 0; k < this->Blocks[2]; ++k)
  {
    for (int j = 0; j < this->Blocks[1]; ++j)
    {
      for (int i = 0; i < this->Blocks[0]; ++i)
      {
        if (this->Visible[(static_cast<size_t>(k) * this->Blocks[1] + j) * this->Blocks[0] + i])
        {
          this->CoarseVisible[(static_cast<size_t>(k / CoarseFactor) * this->Coarse[1] +
                                j / CoarseFactor) *
              this->Coarse[0] +
            i / CoarseFactor] = 1;
          const int b[3] = { i, j, k };
          for (int a = 0; a < 3; ++a)
          {
            this->FirstVisible[a] = std::min(this->FirstVisible[a], b[a]);
            this->LastVisible[a] = std::max(this->LastVisible[a], b[a]);
          }
        }
      }
    }
  }
}

void lumen::EmptySpaceMap::ClassifyContaining(float value)
{
  for (size_t i = 0; i < this->Visible.size(); ++i)
  {
    this->Visible[i] = (this->Min[i] <= value && value <= this->Max[i]) ? 1 : 0;
  }
  this->UpdateSummaries();
}

void lumen::EmptySpaceMap::MarkAllVisible()
{
  std::fill(this->Visible.begin(), this->Visible.end(), 1);
  this->UpdateSummaries();
}

bool lumen::EmptySpaceMap::VisibleBounds(double lo[3], double hi[3]) const
{
  if (this->LastVisible[0] < 0)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    // Blocks hold the samples whose nearest voxel they contain: [b·size − ½, (b + 1)·size − ½).
    lo[a] = this->FirstVisible[a] * BlockSize - 0.5;
    hi[a] = (this->LastVisible[a] + 1) * BlockSize - 0.5;
  }
  return true;
}
