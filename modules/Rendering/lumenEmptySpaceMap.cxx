#include "lumenEmptySpaceMap.h"

#include "lumenClassifier.h"
#include "lumenLabelField.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <limits>

template <typename Visit>
void lumen::EmptySpaceMap::ForEachBlock(const VolumeGrid& grid, Visit&& visit) const
{
  const int apron = this->Apron;
  vtkSMPTools::For(0, this->Blocks[2],
    [&](vtkIdType kb0, vtkIdType kb1)
    {
      for (vtkIdType kb = kb0; kb < kb1; ++kb)
      {
        for (int jb = 0; jb < this->Blocks[1]; ++jb)
        {
          for (int ib = 0; ib < this->Blocks[0]; ++ib)
          {
            const int b[3] = { ib, jb, static_cast<int>(kb) };
            int lo[3], hi[3];
            for (int a = 0; a < 3; ++a)
            {
              lo[a] = std::max(b[a] * BlockSize - apron, 0);
              hi[a] = std::min(b[a] * BlockSize - apron + BlockSize + 2 * apron, grid.Dims[a] - 1);
            }
            visit((kb * this->Blocks[1] + jb) * this->Blocks[0] + ib, lo, hi);
          }
        }
      }
    });
}

void lumen::EmptySpaceMap::Build(const VolumeGrid& grid, int apron)
{
  this->Apron = apron;
  for (int a = 0; a < 3; ++a)
  {
    this->Dims[a] = grid.Dims[a];
    this->Blocks[a] = (grid.Dims[a] + BlockSize - 1) / BlockSize;
  }
  const size_t count = static_cast<size_t>(this->Blocks[0]) * this->Blocks[1] * this->Blocks[2];
  this->Min.assign(count, std::numeric_limits<float>::max());
  this->Max.assign(count, std::numeric_limits<float>::lowest());
  this->Visible.assign(count, 1);
  this->ForEachBlock(grid,
    [&](size_t index, const int lo[3], const int hi[3])
    {
      float mn = std::numeric_limits<float>::max();
      float mx = std::numeric_limits<float>::lowest();
      for (int k = lo[2]; k <= hi[2]; ++k)
      {
        for (int j = lo[1]; j <= hi[1]; ++j)
        {
          const float* row = grid.Data + j * grid.Stride[1] + k * grid.Stride[2];
          for (int i = lo[0]; i <= hi[0]; ++i)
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
      this->Min[index] = mn;
      this->Max[index] = mx;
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

void lumen::EmptySpaceMap::BuildLabels(const VolumeGrid& grid, const std::uint16_t* labels)
{
  const size_t count = this->Visible.size();
  std::vector<std::vector<std::uint16_t>> perBlock(count);
  this->ForEachBlock(grid,
    [&](size_t index, const int lo[3], const int hi[3])
    {
      std::vector<std::uint16_t>& found = perBlock[index];
      int last = -1;
      for (int k = lo[2]; k <= hi[2]; ++k)
      {
        for (int j = lo[1]; j <= hi[1]; ++j)
        {
          const std::uint16_t* row = labels + j * grid.Stride[1] + k * grid.Stride[2];
          for (int i = lo[0]; i <= hi[0]; ++i)
          {
            if (row[i] != last)
            {
              last = row[i];
              if (std::find(found.begin(), found.end(), row[i]) == found.end())
              {
                found.push_back(row[i]);
              }
            }
          }
        }
      }
    });
  this->LabelStart.assign(count + 1, 0);
  this->BlockLabels.clear();
  for (size_t b = 0; b < count; ++b)
  {
    this->BlockLabels.insert(this->BlockLabels.end(), perBlock[b].begin(), perBlock[b].end());
    this->LabelStart[b + 1] = static_cast<std::uint32_t>(this->BlockLabels.size());
  }
}

void lumen::EmptySpaceMap::ClassifyLabelled(const LabelField& field)
{
  for (size_t b = 0; b < this->Visible.size(); ++b)
  {
    bool visible = false;
    for (std::uint32_t i = this->LabelStart[b]; i < this->LabelStart[b + 1] && !visible; ++i)
    {
      const std::uint16_t label = this->BlockLabels[i];
      const std::uint32_t c = label < field.ClassOfSize ? field.ClassOf[label] : 0;
      visible =
        c != LabelField::Hidden && field.Classes[c].Tables->AnyVisible(this->Min[b], this->Max[b]);
    }
    this->Visible[b] = visible ? 1 : 0;
  }
  this->UpdateSummaries();
}

namespace
{
// One pass of the separable Chebyshev distance transform along the lines through `count`
// blocks `stride` apart, from `first`: d'(x) = min over x' of max(|x − x'|, d(x')), searched
// outwards from x and stopped once the offset alone is no better than the best found.
void ChebyshevPass(unsigned char* first, vtkIdType stride, int count, std::vector<int>& line)
{
  line.resize(static_cast<size_t>(count));
  for (int x = 0; x < count; ++x)
  {
    line[x] = first[x * stride];
  }
  for (int x = 0; x < count; ++x)
  {
    int best = line[x];
    for (int r = 1; r < best; ++r)
    {
      if (x - r >= 0)
      {
        best = std::min(best, std::max(r, line[x - r]));
      }
      if (x + r < count)
      {
        best = std::min(best, std::max(r, line[x + r]));
      }
    }
    first[x * stride] = static_cast<unsigned char>(best);
  }
}
}

// The distances and the box of the visible blocks, from the flags: once per classification, not
// per frame.
void lumen::EmptySpaceMap::UpdateSummaries()
{
  constexpr int far = 255;
  // Three bytes of padding after the distances (GetDistances).
  this->Distance.assign(this->Visible.size() + 3, 0);
  for (size_t i = 0; i < this->Visible.size(); ++i)
  {
    this->Distance[i] = this->Visible[i] ? 0 : far;
  }
  const vtkIdType stride[3] = { 1, this->Blocks[0],
    static_cast<vtkIdType>(this->Blocks[0]) * this->Blocks[1] };
  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    vtkSMPTools::For(0, this->Blocks[v],
      [&](vtkIdType v0, vtkIdType v1)
      {
        std::vector<int> line;
        for (vtkIdType iv = v0; iv < v1; ++iv)
        {
          for (int iu = 0; iu < this->Blocks[u]; ++iu)
          {
            ChebyshevPass(this->Distance.data() + iu * stride[u] + iv * stride[v], stride[axis],
              this->Blocks[axis], line);
          }
        }
      });
  }
  // The visible blocks' bounding box, and that of each group of groupSize³ blocks.
  int groupSize = 1;
  int groups[3];
  for (;;)
  {
    for (int a = 0; a < 3; ++a)
    {
      groups[a] = (this->Blocks[a] + groupSize - 1) / groupSize;
    }
    if (static_cast<long long>(groups[0]) * groups[1] * groups[2] <= MaximumBoxes)
    {
      break;
    }
    groupSize *= 2;
  }
  std::vector<BlockBox> perGroup(static_cast<size_t>(groups[0]) * groups[1] * groups[2]);
  for (BlockBox& box : perGroup)
  {
    for (int a = 0; a < 3; ++a)
    {
      box.Lo[a] = std::numeric_limits<int>::max();
      box.Hi[a] = std::numeric_limits<int>::lowest();
    }
  }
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
          const int b[3] = { i, j, k };
          BlockBox& box =
            perGroup[(static_cast<size_t>(k / groupSize) * groups[1] + j / groupSize) * groups[0] +
              i / groupSize];
          for (int a = 0; a < 3; ++a)
          {
            this->FirstVisible[a] = std::min(this->FirstVisible[a], b[a]);
            this->LastVisible[a] = std::max(this->LastVisible[a], b[a]);
            box.Lo[a] = std::min(box.Lo[a], b[a]);
            box.Hi[a] = std::max(box.Hi[a], b[a] + 1);
          }
        }
      }
    }
  }
  this->VisibleBoxes.clear();
  for (const BlockBox& box : perGroup)
  {
    if (box.Hi[0] > box.Lo[0])
    {
      this->VisibleBoxes.push_back(box);
    }
  }
}

void lumen::EmptySpaceMap::SampleBounds(const BlockBox& box, double bounds[3][2])
{
  for (int a = 0; a < 3; ++a)
  {
    // Blocks hold the samples whose nearest voxel they contain: [b·size − ½, (b + 1)·size − ½).
    bounds[a][0] = box.Lo[a] * BlockSize - 0.5;
    bounds[a][1] = box.Hi[a] * BlockSize - 0.5;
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
