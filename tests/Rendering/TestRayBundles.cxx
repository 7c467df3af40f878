// lumen::IntegrateRays walks a bundle of rays together: interleaved, or eight at a time in SIMD
// lanes where the build has AVX2 and the setup allows (lumenRayIntegrator.cxx, LaneWalk). Either
// way each ray's result must be that of lumen::IntegrateRay for the ray alone. Checked on random
// rays through a volume of blobs and thin tubes (empty space between them), with and without
// empty-space skipping, 16-bit voxels, gradients, shading, gradient opacity, jitter and early
// termination, at steps from a third of a voxel to six voxels.
#include "lumenClassifier.h"
#include "lumenEmptySpaceMap.h"
#include "lumenRayCastTestScene.h"
#include "lumenRayIntegrator.h"
#include "lumenVolumeGrid.h"

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace
{
constexpr int Dims[3] = { 41, 37, 33 };

// Whole numbers in [0, 2000]: three Gaussian blobs and a tube along each axis, on a faint
// background that stays transparent.
std::vector<float> BlobVoxels()
{
  std::vector<float> v(static_cast<size_t>(Dims[0]) * Dims[1] * Dims[2]);
  const double blobs[3][4] = { { 12, 10, 9, 4 }, { 28, 25, 20, 6 }, { 30, 9, 25, 3 } };
  for (int k = 0; k < Dims[2]; ++k)
  {
    for (int j = 0; j < Dims[1]; ++j)
    {
      for (int i = 0; i < Dims[0]; ++i)
      {
        double value = 100.0;
        for (const auto& b : blobs)
        {
          const double r2 =
            (i - b[0]) * (i - b[0]) + (j - b[1]) * (j - b[1]) + (k - b[2]) * (k - b[2]);
          value += 1900.0 * std::exp(-r2 / (b[3] * b[3]));
        }
        const double tubes = std::min({ std::hypot(j - 30.0, k - 6.0),
          std::hypot(i - 6.0, k - 28.0), std::hypot(i - 35.0, j - 4.0) });
        value += 1500.0 * std::exp(-tubes * tubes / 1.5);
        v[(static_cast<size_t>(k) * Dims[1] + j) * Dims[0] + i] =
          static_cast<float>(std::round(std::min(value, 2000.0)));
      }
    }
  }
  return v;
}

struct Config
{
  double Step = 1.0;
  bool EmptySpace = true;
  bool Compact = true;
  bool Lattice = false;
  bool Shade = false;
  bool GradientOpacity = false;
  bool Jitter = false;
  double Termination = 1.0;

  std::string Describe() const
  {
    std::ostringstream s;
    s << "step " << this->Step << (this->EmptySpace ? ", skipping" : "")
      << (this->Compact ? ", 16-bit" : ", float") << (this->Lattice ? ", lattice" : "")
      << (this->Shade ? ", shaded" : "") << (this->GradientOpacity ? ", gradient opacity" : "")
      << (this->Jitter ? ", jitter" : "") << ", termination " << this->Termination;
    return s.str();
  }
};

std::uint32_t Next(std::uint32_t& state)
{
  state = state * 1664525u + 1013904223u;
  return state >> 8;
}

double Uniform(std::uint32_t& state)
{
  return static_cast<double>(Next(state)) / 16777216.0;
}

// Random rays through the box [−½, Dims − ½]: from outside, or (one in eight) from inside it.
std::vector<lumen::IndexRay<float>> RandomRays(int count, bool jitter, std::uint32_t seed)
{
  std::vector<lumen::IndexRay<float>> rays;
  std::uint32_t state = seed;
  while (static_cast<int>(rays.size()) < count)
  {
    double target[3], d[3], norm = 0;
    for (int a = 0; a < 3; ++a)
    {
      target[a] = -0.5 + Uniform(state) * Dims[a];
      d[a] = Uniform(state) * 2.0 - 1.0;
      norm += d[a] * d[a];
    }
    norm = std::sqrt(norm);
    if (norm < 0.1)
    {
      continue;
    }
    const bool inside = Next(state) % 8 == 0;
    lumen::IndexRay<float> ray;
    double enter = 0, exit = 1e30;
    for (int a = 0; a < 3; ++a)
    {
      d[a] /= norm;
      const double o = target[a] - (inside ? 0.0 : 80.0) * d[a];
      ray.Origin[a] = static_cast<float>(o);
      ray.Direction[a] = static_cast<float>(d[a]);
      ray.ViewDir[a] = static_cast<float>(d[a]);
      if (d[a] != 0.0)
      {
        const double t0 = (-0.5 - o) / d[a], t1 = (Dims[a] - 0.5 - o) / d[a];
        enter = std::max(enter, std::min(t0, t1));
        exit = std::min(exit, std::max(t0, t1));
      }
    }
    if (!(exit > enter))
    {
      continue;
    }
    ray.Enter = ray.VisibleEnter = static_cast<float>(enter);
    ray.Exit = ray.VisibleExit = static_cast<float>(exit);
    ray.Jitter = jitter ? static_cast<float>(Uniform(state)) : 0.f;
    rays.push_back(ray);
  }
  return rays;
}

// The largest difference, over the rays and channels, between IntegrateRays over bundles of
// MaximumBundle and IntegrateRay ray by ray; `covered` counts rays of opacity above 0.05.
double LargestDifference(const Config& config, int& covered)
{
  const std::vector<float> voxels = BlobVoxels();
  lumen::VolumeGrid grid;
  grid.Data = voxels.data();
  for (int a = 0; a < 3; ++a)
  {
    grid.Dims[a] = Dims[a];
  }
  grid.Stride[0] = 1;
  grid.Stride[1] = Dims[0];
  grid.Stride[2] = static_cast<vtkIdType>(Dims[0]) * Dims[1];
  const double range[2] = { 0.0, 2000.0 };
  std::vector<std::uint16_t> compact;
  if (config.Compact &&
    lumen::MakeCompact(voxels.data(), voxels.size(), range, compact, grid.CompactOffset))
  {
    grid.Compact = compact.data();
  }
  std::vector<std::int16_t> compactLattice;
  std::vector<float> floatLattice;
  if (config.Lattice && grid.Compact &&
    lumen::ComputeCompactLattice(grid, true, compactLattice, grid.CompactLatticeScale))
  {
    grid.CompactLattice = compactLattice.data();
  }
  else if (config.Lattice)
  {
    lumen::ComputeLattice(grid, false, floatLattice);
    grid.Lattice = floatLattice.data();
  }

  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0);
  opacity->AddPoint(500, 0);
  opacity->AddPoint(1200, 0.35);
  opacity->AddPoint(2000, 0.9);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(0, 0, 0, 0);
  colour->AddRGBPoint(900, 0.8, 0.2, 0.1);
  colour->AddRGBPoint(2000, 1, 1, 0.9);
  vtkNew<vtkPiecewiseFunction> gradientOpacity;
  gradientOpacity->AddPoint(0, 0.2);
  gradientOpacity->AddPoint(300, 1);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(colour);
  property->SetScalarOpacityUnitDistance(1.5);
  property->SetGradientOpacity(gradientOpacity);
  property->SetDisableGradientOpacity(!config.GradientOpacity);
  lumen::Classifier tables;
  tables.Build(property, range, true);
  tables.CorrectFor(config.Step / 1.5);

  lumen::EmptySpaceMap map;
  map.Build(grid, 1);
  map.Classify(tables);

  lumen::IntegrationSetup setup;
  setup.Grid = &grid;
  setup.Tables = &tables;
  setup.EmptySpace = config.EmptySpace ? &map : nullptr;
  setup.SampleDistance = config.Step;
  setup.TerminationOpacity = config.Termination;
  setup.Shade = config.Shade;
  setup.Ambient = 0.15;
  setup.Diffuse = 0.6;
  setup.Specular = 0.35;
  setup.SpecularPower = 25;
  lumen::ShadingLight light = { { 0.48, 0.6, 0.64 }, { 1, 1, 1 }, { 1, 1, 1 } };
  setup.Lights.push_back(light);

  const auto rays = RandomRays(4 * lumen::MaximumBundle + 7, config.Jitter, 12345u);
  std::vector<float> bundled(4 * rays.size()), alone(4 * rays.size());
  for (size_t first = 0; first < rays.size(); first += lumen::MaximumBundle)
  {
    const int n = static_cast<int>(std::min<size_t>(lumen::MaximumBundle, rays.size() - first));
    lumen::IntegrateRays(
      setup, rays.data() + first, n, reinterpret_cast<float(*)[4]>(bundled.data() + 4 * first));
  }
  double largest = 0;
  covered = 0;
  for (size_t r = 0; r < rays.size(); ++r)
  {
    lumen::IntegrateRay(setup, rays[r], alone.data() + 4 * r);
    for (int c = 0; c < 4; ++c)
    {
      largest = std::max(largest, std::abs(double(bundled[4 * r + c]) - alone[4 * r + c]));
    }
    covered += alone[4 * r + 3] > 0.05f ? 1 : 0;
  }
  return largest;
}
}

TEST(RayBundles, EachRayAsIntegratedAlone)
{
  std::vector<Config> configs;
  for (const double step : { 0.37, 1.0, 2.5, 6.0 })
  {
    Config c;
    c.Step = step;
    configs.push_back(c); // unshaded, 16-bit, skipping
    c.EmptySpace = false;
    c.Compact = false;
    configs.push_back(c); // float voxels, every sample
    c = Config();
    c.Step = step;
    c.Shade = true;
    c.Lattice = true;
    configs.push_back(c); // shaded, 16-bit lattice
    c.GradientOpacity = true;
    c.Jitter = true;
    configs.push_back(c);
    c.Compact = false;
    c.Termination = 0.95;
    configs.push_back(c); // float voxels and lattice (forward differences)
    c.Lattice = false;
    configs.push_back(c); // gradients on the fly
    c = Config();
    c.Step = step;
    c.Jitter = true;
    c.Termination = 0.9;
    configs.push_back(c);
  }
  double worst = 0;
  for (const Config& config : configs)
  {
    int covered = 0;
    const double difference = LargestDifference(config, covered);
    worst = std::max(worst, difference);
    // Equal up to the rounding of fused multiply-adds where the lanes fuse an expression the
    // scalar walk's compiler did not (measured: 2.7e-7 in the Release build, 3.8e-6 in the
    // unoptimized sanitizer build, which fuses nothing; an opacity off by 1e-4 relative in the
    // lanes shows as 1e-4).
    EXPECT_LE(difference, 1e-5) << config.Describe();
    // The rays meet the blobs: the comparison is not one of empty images.
    EXPECT_GE(covered, lumen::MaximumBundle) << config.Describe();
  }
  lumen::test::ReportMeasured("largest bundle-vs-alone difference", worst);
}
