#include "lumenEmptySpaceMap.h"

#include "lumenClassifier.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <limits>

void lumen::EmptySpaceMap::Build(const VolumeGrid& grid)
{
  for (int a = 0; a < 3; ++a)
  {
    this->Blocks[a] = (grid.Dims[a] + BlockSize - 1) / BlockSize;
  }
  const size_t count = static_cast<size_t>(this->Blocks[0]) * this->Blocks[1] * this->Blocks[2];
  this->Min.assign(count, std::numeric_limits<float>::max());
  this->Max.assign(count, std::numeric_limits<float>::lowest());
  this->Visible.assign(count, 1);
  vtkSMPTools::For(0,
    this->Blocks[2],
    [&](vtkIdType kb0, vtkIdType kb1)
    {
      for (vtkIdType kb = kb0; kb < kb1; ++kb)
      {
        for (int jb = 0; jb < this->Blocks[1]; ++jb)
        {
          for (int ib = 0; ib < this->Blocks[0]; ++ib)
          {
            const int lo[3] = { ib * BlockSize - Apron,
              jb * BlockSize - Apron,
              static_cast<int>(kb) * BlockSize - Apron };
            float mn = std::numeric_limits<float>::max();
            float mx = std::numeric_limits<float>::lowest();
            for (int k = std::max(lo[2], 0);
                 k <= std::min(lo[2] + BlockSize + 2 * Apron, grid.Dims[2] - 1);
                 ++k)
            {
              for (int j = std::max(lo[1], 0);
                   j <= std::min(lo[1] + BlockSize + 2 * Apron, grid.Dims[1] - 1);
                   ++j)
              {
                const float* row = grid.Data + j * grid.Stride[1] + k * grid.Stride[2];
                for (int i = std::max(lo[0], 0);
                     i <= std::min(lo[0] + BlockSize + 2 * Apron, grid.Dims[0] - 1);
                     ++i)
                {
                  mn = std::min(mn, row[i]);
                  mx = std::max(mx, row[i]);
                }
              }
            }
            const size_t index = (kb * this->Blocks[1] + jb) * this->Blocks[0] + ib;
            this->Min[index] = mn;
            this->Max[index] = mx;
          }
        }
      }
    });
}

void lumen::EmptySpaceMap::Classify(const Classifier& classifier)
{
  for (size_t i = 0; i < this->Visible.size(); ++i)
  {
    this->Visible[i] = classifier.AnyVisible(this->Min[i], this->Max[i]) ? 1 : 0;
  }
}

void lumen::EmptySpaceMap::ClassifyContaining(float value)
{
  for (size_t i = 0; i < this->Visible.size(); ++i)
  {
    this->Visible[i] = (this->Min[i] <= value && value <= this->Max[i]) ? 1 : 0;
  }
}

void lumen::EmptySpaceMap::MarkAllVisible()
{
  std::fill(this->Visible.begin(), this->Visible.end(), 1);
}
