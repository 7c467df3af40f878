#include "lumenRegionGrowing.h"

#include "lumenError.h"
#include "lumenFloodFill.h"

#include <vtkImageData.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>

namespace
{
// Floods from the seeds over voxels in [lower, upper]; returns the number of voxels reached.
std::size_t Flood(const std::vector<float>& values, const lumen::VoxelGrid& grid,
  const std::vector<std::size_t>& seeds, const std::vector<std::array<int, 3>>& offsets,
  double lower, double upper, std::vector<std::uint8_t>& region, const lumen::ProgressStage& stage)
{
  std::fill(region.begin(), region.end(), 0);
  std::deque<std::size_t> queue;
  auto inside = [&](std::size_t i) { return values[i] >= lower && values[i] <= upper; };
  for (std::size_t s : seeds)
  {
    if (!region[s] && inside(s))
    {
      region[s] = 1;
      queue.push_back(s);
    }
  }
  std::size_t popped = 0;
  const std::size_t reached = queue.size() +
    lumen::FloodFill(
      grid, offsets, queue,
      [&](std::size_t n)
      {
        if (region[n] || !inside(n))
          return false;
        region[n] = 1;
        return true;
      },
      stage, popped, static_cast<double>(grid.Count()));
  stage.Report(1.0);
  return reached;
}

// Mean and standard deviation (population) of the values where `where` is set.
void Statistics(const std::vector<float>& values, const std::vector<std::uint8_t>& where,
  double& mean, double& sigma)
{
  double sum = 0.0, squares = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    if (where[i])
    {
      sum += values[i];
      squares += static_cast<double>(values[i]) * values[i];
      ++n;
    }
  }
  mean = n ? sum / n : 0.0;
  sigma = n ? std::sqrt(std::max(0.0, squares / n - mean * mean)) : 0.0;
}
}

lumen::RegionGrowingResult lumen::GrowRegion(
  vtkImageData* image, const RegionGrowingParameters& p, const ImagingProgress& progress)
{
  const ProgressStage stage(progress, "region growing");
  stage.Report(0.0);
  if (p.Seeds.empty())
  {
    throw Error("region growing: no seed point");
  }
  RequireLabel(p.Label, 255, "region growing: label");
  const VoxelGrid grid = GridOf(image, "region growing");
  const std::vector<float> values = ScalarsAsFloat(image, "region growing");
  std::vector<std::size_t> seeds;
  for (const auto& s : p.Seeds)
  {
    const auto ijk = SeedIndex(image, s);
    seeds.push_back(grid.Index(ijk[0], ijk[1], ijk[2]));
  }
  const auto offsets = NeighbourOffsets(p.Neighbours);
  std::vector<std::uint8_t> region(grid.Count(), 0);
  RegionGrowingResult result;

  if (p.Criterion == GrowingCriterion::Range)
  {
    if (!(p.Lower <= p.Upper))
    {
      std::ostringstream s;
      s << "region growing: the range [" << p.Lower << ", " << p.Upper << "] is empty";
      throw Error(s.str());
    }
    for (std::size_t s : seeds)
    {
      if (!(values[s] >= p.Lower && values[s] <= p.Upper))
      {
        const auto v = VoxelOf(grid, s);
        std::ostringstream m;
        m << "region growing: the seed at voxel " << v[0] << ", " << v[1] << ", " << v[2]
          << " has the value " << values[s] << ", outside [" << p.Lower << ", " << p.Upper << "]";
        throw Error(m.str());
      }
    }
    result.Voxels = Flood(values, grid, seeds, offsets, p.Lower, p.Upper, region, stage);
    result.Lower = p.Lower;
    result.Upper = p.Upper;
  }
  else
  {
    if (!(p.Multiplier > 0.0) || !std::isfinite(p.Multiplier))
    {
      throw Error("region growing: the confidence multiplier must be a positive number");
    }
    if (p.Iterations < 0 || p.Iterations > 100)
    {
      throw Error("region growing: iterations must be in [0, 100]");
    }
    if (p.InitialRadius < 0 || p.InitialRadius > 10)
    {
      throw Error("region growing: the initial radius must be in [0, 10] voxels");
    }
    // The first estimate: the cubes around the seeds.
    std::vector<std::uint8_t> around(grid.Count(), 0);
    for (std::size_t s : seeds)
    {
      const auto v = VoxelOf(grid, s);
      const int r = p.InitialRadius;
      for (int dk = -r; dk <= r; ++dk)
        for (int dj = -r; dj <= r; ++dj)
          for (int di = -r; di <= r; ++di)
            if (grid.Contains(v[0] + di, v[1] + dj, v[2] + dk))
              around[grid.Index(v[0] + di, v[1] + dj, v[2] + dk)] = 1;
    }
    double seedLow = values[seeds[0]], seedHigh = values[seeds[0]];
    for (std::size_t s : seeds)
    {
      seedLow = std::min<double>(seedLow, values[s]);
      seedHigh = std::max<double>(seedHigh, values[s]);
    }
    double mean = 0.0, sigma = 0.0;
    Statistics(values, around, mean, sigma);
    const int rounds = p.Iterations + 1;
    for (int round = 0; round < rounds; ++round)
    {
      const double lower = std::min(mean - p.Multiplier * sigma, seedLow);
      const double upper = std::max(mean + p.Multiplier * sigma, seedHigh);
      result.Voxels = Flood(values, grid, seeds, offsets, lower, upper, region,
        stage.Sub(static_cast<double>(round) / rounds, 1.0 / rounds));
      result.Lower = lower;
      result.Upper = upper;
      if (round + 1 < rounds)
      {
        Statistics(values, region, mean, sigma);
      }
    }
  }
  for (auto& r : region)
  {
    r = r ? static_cast<std::uint8_t>(p.Label) : 0;
  }
  result.Labels = MaskImage(image, region);
  return result;
}
