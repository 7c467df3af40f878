#include "lumenVolumeGrid.h"

#include <vtkSMPTools.h>

void lumen::ComputeLattice(const VolumeGrid& grid, bool central, std::vector<float>& out)
{
  out.resize(4 * static_cast<size_t>(grid.Dims[0]) * grid.Dims[1] * grid.Dims[2]);
  vtkSMPTools::For(0, grid.Dims[2],
    [&](vtkIdType k0, vtkIdType k1)
    {
      for (int k = static_cast<int>(k0); k < k1; ++k)
      {
        for (int j = 0; j < grid.Dims[1]; ++j)
        {
          for (int i = 0; i < grid.Dims[0]; ++i)
          {
            float* v = &out[4 * (i * grid.Stride[0] + j * grid.Stride[1] + k * grid.Stride[2])];
            const float here = grid.At(i, j, k);
            v[0] = here;
            float* g = v + 1;
            if (central)
            {
              g[0] = 0.5f * (grid.At(i + 1, j, k) - grid.At(i - 1, j, k));
              g[1] = 0.5f * (grid.At(i, j + 1, k) - grid.At(i, j - 1, k));
              g[2] = 0.5f * (grid.At(i, j, k + 1) - grid.At(i, j, k - 1));
            }
            else
            {
              g[0] = grid.At(i + 1, j, k) - here;
              g[1] = grid.At(i, j + 1, k) - here;
              g[2] = grid.At(i, j, k + 1) - here;
            }
          }
        }
      }
    });
}
