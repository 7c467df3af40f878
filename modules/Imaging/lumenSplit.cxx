#include "lumenSplit.h"

#include "lumenError.h"
#include "lumenGaussianDerivatives.h"
#include "lumenParallelFor.h"

#include <vtkImageData.h>

#include <cmath>
#include <queue>
#include <set>
#include <sstream>
#include <tuple>

namespace
{
std::vector<float> GradientMagnitude(const std::vector<float>& values, const lumen::VoxelGrid& grid,
  double sigma, const lumen::ProgressStage& stage)
{
  const lumen::GaussianDerivativeFilter filter(values, grid, sigma, 1, stage.Sub(0.0, 0.5));
  const std::size_t plane = static_cast<std::size_t>(grid.Dimensions[0]) * grid.Dimensions[1];
  std::vector<float> magnitude(values.size());
  lumen::ParallelFor(
    static_cast<std::size_t>(grid.Dimensions[2]), 0,
    [&](std::size_t k)
    {
      std::vector<float> dx(plane), dy(plane), dz(plane);
      filter.Slice(static_cast<int>(k), 1, 0, 0, dx.data());
      filter.Slice(static_cast<int>(k), 0, 1, 0, dy.data());
      filter.Slice(static_cast<int>(k), 0, 0, 1, dz.data());
      for (std::size_t p = 0; p < plane; ++p)
        magnitude[k * plane + p] = std::sqrt(dx[p] * dx[p] + dy[p] * dy[p] + dz[p] * dz[p]);
    },
    stage.Sub(0.5, 0.5).Callback(), stage.What());
  return magnitude;
}
}

vtkSmartPointer<vtkImageData> lumen::SplitBySeeds(vtkImageData* image, vtkImageData* maskImage,
  const SplitParameters& p, int maskLabel, const ImagingProgress& progress)
{
  const ProgressStage stage(progress, "split");
  stage.Report(0.0);
  const VoxelGrid grid = GridOf(image, "split");
  RequireSameGrid(image, maskImage, "split: the mask");
  if (!(p.GradientScale > 0.0) || !std::isfinite(p.GradientScale))
  {
    throw Error("split: the gradient scale must be a positive number of mm");
  }
  const std::vector<std::uint8_t> mask = MaskOf(maskImage, maskLabel, "split: the mask");
  std::set<int> labels;
  std::vector<std::pair<std::size_t, int>> seeds;
  for (const auto& s : p.Seeds)
  {
    RequireLabel(s.Label, 65535, "split: seed label");
    const auto ijk = SeedIndex(image, s);
    const std::size_t at = grid.Index(ijk[0], ijk[1], ijk[2]);
    if (!mask[at])
    {
      std::ostringstream m;
      m << "split: the seed at voxel " << ijk[0] << ", " << ijk[1] << ", " << ijk[2]
        << " lies outside the mask";
      throw Error(m.str());
    }
    labels.insert(s.Label);
    seeds.emplace_back(at, s.Label);
  }
  if (labels.size() < 2)
  {
    throw Error("split: give seeds with at least two different labels");
  }
  const std::vector<float> gradient =
    GradientMagnitude(ScalarsAsFloat(image, "split"), grid, p.GradientScale, stage.Sub(0, 0.5));

  std::vector<std::uint16_t> out(grid.Count(), 0);
  // (gradient, arrival, voxel): the smallest gradient first, ties first come first served.
  using Entry = std::tuple<float, std::size_t, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::size_t arrival = 0;
  for (const auto& s : seeds)
  {
    if (!out[s.first])
    {
      out[s.first] = static_cast<std::uint16_t>(s.second);
      queue.emplace(gradient[s.first], arrival++, s.first);
    }
  }
  const auto offsets = NeighbourOffsets(p.Neighbours);
  const ProgressStage flood = stage.Sub(0.5, 0.5);
  std::size_t popped = 0;
  while (!queue.empty())
  {
    const std::size_t at = std::get<2>(queue.top());
    queue.pop();
    if ((++popped & 0xFFFF) == 0)
      flood.Report(static_cast<double>(popped) / static_cast<double>(grid.Count()));
    const auto v = VoxelOf(grid, at);
    ForEachNeighbour(grid, offsets, v[0], v[1], v[2],
      [&](std::size_t n)
      {
        if (mask[n] && !out[n])
        {
          out[n] = out[at];
          queue.emplace(gradient[n], arrival++, n);
        }
      });
  }
  flood.Report(1.0);
  const bool small = *labels.rbegin() < 256;
  auto result = MakeImageLike(image, small ? VTK_UNSIGNED_CHAR : VTK_UNSIGNED_SHORT);
  if (small)
  {
    auto* o = static_cast<unsigned char*>(result->GetScalarPointer());
    for (std::size_t i = 0; i < out.size(); ++i)
      o[i] = static_cast<unsigned char>(out[i]);
  }
  else
  {
    auto* o = static_cast<unsigned short*>(result->GetScalarPointer());
    std::copy(out.begin(), out.end(), o);
  }
  return result;
}
