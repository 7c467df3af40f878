#include "lumenSegmentBenchCases.h"

#include "lumenConnectedComponents.h"
#include "lumenError.h"
#include "lumenMorphology.h"
#include "lumenPhantom.h"
#include "lumenRegionGrowing.h"
#include "lumenSegmentationMetrics.h"
#include "lumenThreshold.h"
#include "lumenVesselness.h"
#include "lumenVolumeFileReader.h"
#include "lumenVolumeLoader.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Extracts an archive of the data folder into work/<archive>/ once; returns that folder.
std::string Extract(
  const std::string& dataDirectory, const std::string& archive, const std::string& work)
{
  const std::string source = dataDirectory + "/" + archive;
  if (!fs::exists(source))
    throw lumen::Error(source + ": no such file (see --data-dir)");
  const std::string dir = work + "/" + archive + ".d";
  if (!fs::exists(dir + "/.extracted"))
  {
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string command =
      "cd '" + dir + "' && '" LUMEN_CMAKE_COMMAND "' -E tar xf '" + source + "'";
    if (std::system(command.c_str()) != 0)
      throw lumen::Error(source + ": extraction into " + dir + " failed");
    std::ofstream(dir + "/.extracted") << "ok\n";
  }
  return dir;
}

std::vector<std::uint8_t> Mask(vtkImageData* labels)
{
  const std::size_t n = static_cast<std::size_t>(labels->GetNumberOfPoints());
  std::vector<std::uint8_t> m(n);
  vtkDataArray* s = labels->GetPointData()->GetScalars();
  for (std::size_t i = 0; i < n; ++i)
    m[i] = s->GetTuple1(static_cast<vtkIdType>(i)) != 0.0;
  return m;
}

std::string Vector(const double* v, int n)
{
  std::ostringstream s;
  s.precision(6);
  for (int i = 0; i < n; ++i)
    s << (i ? "," : "") << v[i];
  return s.str();
}

// Fill holes and keep the largest component, then close by a ball of `closeRadius` mm (0: no
// closing) and fill again: the clean-up shared by the cases.
std::vector<std::uint8_t> CleanUp(vtkImageData* grown, double closeRadius)
{
  vtkSmartPointer<vtkImageData> m = lumen::FillHoles(grown);
  m = lumen::KeepLargestComponents(m, lumen::Connectivity::Faces6);
  if (closeRadius > 0.0)
  {
    m = lumen::Morphology(
      m, lumen::MorphologyOperation::Close, lumen::StructuringElement::Ball, closeRadius);
    m = lumen::FillHoles(m);
  }
  return Mask(m);
}
// A phantom case: its grid and the reference, the ground-truth vessel and aneurysm labels.
lumen::SegmentBenchCase PhantomCase(const std::string& name, const lumen::Phantom& phantom)
{
  lumen::SegmentBenchCase c;
  c.Name = name;
  c.Reference = "lumen::MakePhantom() ground-truth labels 3 (vessel) and 4 (aneurysm)";
  c.Grid = lumen::GridOf(phantom.Image, "phantom");
  c.ReferenceMask.resize(c.Grid.Count());
  const auto* labels = static_cast<const unsigned char*>(phantom.Labels->GetScalarPointer());
  for (std::size_t i = 0; i < c.ReferenceMask.size(); ++i)
    c.ReferenceMask[i] = labels[i] == lumen::LabelVessel || labels[i] == lumen::LabelAneurysm;
  return c;
}
}

lumen::SegmentBenchCase lumen::PhantomVesselsCase()
{
  const Phantom phantom = MakePhantom();
  SegmentBenchCase c = PhantomCase("phantom vessels", phantom);
  // The seed: the middle of the aorta's axis (its first segment), as a user would click it.
  const auto& aorta = phantom.Geometry.Vessels.front();
  PhantomParameters defaults;
  SeedPoint seed;
  for (int a = 0; a < 3; ++a)
  {
    const double x = 0.5 * (aorta.Start[a] + aorta.End[a]);
    seed.Position[a] = std::round((x + 0.5 * defaults.Extent[a]) / c.Grid.Spacing[a] - 0.5);
  }
  c.Notes.push_back("seed: voxel " + Vector(seed.Position.data(), 3) + " (the aorta's axis)");
  const auto start = Clock::now();
  RegionGrowingParameters grow;
  grow.Seeds = { seed };
  grow.Lower = 250;
  grow.Upper = 600;
  const auto grown = GrowRegion(phantom.Image, grow);
  c.Segmentation = CleanUp(grown.Labels, 0.0);
  c.Seconds = Since(start);
  c.Pipeline = "grow from the seed over [250, 600] HU, 6-connected; fill holes; keep the largest "
               "component";
  return c;
}

lumen::SegmentBenchCase lumen::PhantomVesselnessCase()
{
  const Phantom phantom = MakePhantom();
  SegmentBenchCase c = PhantomCase("phantom vessels, vesselness", phantom);
  const auto start = Clock::now();
  VesselnessParameters p;
  p.Scales = { 1.5, 2.5, 4.0, 6.0, 8.0 };
  // c in HU: a fixed value well below the vessels' structureness (about half their contrast
  // of 320 HU); the automatic c (half the largest, set by the cortical bone at 1100 HU) damps
  // the vessels (docs/segmentation.md).
  p.C = 60.0;
  const auto v = Vesselness(phantom.Image, p);
  auto inRange = Threshold(phantom.Image, 250, 600);
  auto tubular = Threshold(v.Response, 0.05, 1.0);
  auto* a = static_cast<unsigned char*>(inRange->GetScalarPointer());
  const auto* b = static_cast<const unsigned char*>(tubular->GetScalarPointer());
  for (std::size_t i = 0; i < c.Grid.Count(); ++i)
    a[i] = a[i] && b[i];
  c.Segmentation = CleanUp(inRange, 0.0);
  c.Seconds = Since(start);
  c.Pipeline = "vesselness (σ = 1.5, 2.5, 4, 6, 8 mm; α = β = 0.5; c = 60 HU) above 0.05 and "
               "[250, 600] HU; fill holes; keep the largest component";
  return c;
}

lumen::SegmentBenchCase lumen::VmtkAortaCase(
  const std::string& dataDirectory, const std::string& work)
{
  SegmentBenchCase c;
  c.Name = "vmtk aorta";
  c.Reference = "aorta-final-levelset.mha < 0 (vmtk-test-data)";
  const std::string dir = Extract(dataDirectory, "vessel-aorta-vmtk.tar.xz", work);
  auto image = ReadVolumeFile(dir + "/vessel-aorta-vmtk/aorta.mha");
  auto levelSet = ReadVolumeFile(dir + "/vessel-aorta-vmtk/aorta-final-levelset.mha");
  RequireSameGrid(image, levelSet, "vmtk aorta: the level set");
  c.Grid = GridOf(image, "vmtk aorta");
  std::vector<std::uint8_t> reference(c.Grid.Count());
  vtkDataArray* ls = levelSet->GetPointData()->GetScalars();
  std::size_t deepest = 0;
  for (std::size_t i = 0; i < reference.size(); ++i)
  {
    const double v = ls->GetTuple1(static_cast<vtkIdType>(i));
    reference[i] = v < 0.0;
    if (v < ls->GetTuple1(static_cast<vtkIdType>(deepest)))
      deepest = i;
  }
  c.ReferenceMask = reference;
  // The seed: the level set's deepest voxel, standing in for a click inside the aorta.
  const std::size_t nx = c.Grid.Dimensions[0], ny = c.Grid.Dimensions[1];
  SeedPoint seed;
  seed.Position = { { double(deepest % nx), double((deepest / nx) % ny),
    double(deepest / (nx * ny)) } };
  c.Notes.push_back("seed: voxel " + Vector(seed.Position.data(), 3) +
    " (the reference's deepest point, standing in for a click)");
  const auto start = Clock::now();
  RegionGrowingParameters grow;
  grow.Seeds = { seed };
  grow.Lower = 1200;
  grow.Upper = 2600;
  const auto grown = GrowRegion(image, grow);
  c.Segmentation = CleanUp(grown.Labels, 0.0);
  c.Seconds = Since(start);
  c.Pipeline = "grow from the seed over [1200, 2600], 6-connected; fill holes; keep the largest "
               "component; scored within the reference's extent along j (the vessel's axis)";
  // The level set covers the aorta over j in [84, 178] only, while the same vessel goes on
  // beyond: the comparison is made within the reference's extent along j, and the whole-volume
  // numbers are noted too.
  const auto whole = CompareSegmentations(c.Segmentation, c.ReferenceMask, c.Grid);
  int first = c.Grid.Dimensions[1], last = -1;
  for (std::size_t i = 0; i < reference.size(); ++i)
    if (reference[i])
    {
      const int j = static_cast<int>((i / nx) % ny);
      first = std::min(first, j);
      last = std::max(last, j);
    }
  for (std::size_t i = 0; i < reference.size(); ++i)
  {
    const int j = static_cast<int>((i / nx) % ny);
    if (j < first || j > last)
      c.Segmentation[i] = 0;
  }
  std::ostringstream note;
  note.precision(3);
  note << "the reference spans j = " << first << " .. " << last << " of " << ny
       << "; over the whole volume (the vessel beyond it counted as wrong): Dice " << whole.Dice
       << ", mean surface distance " << whole.MeanSurfaceDistance << " mm";
  c.Notes.push_back(note.str());
  return c;
}

lumen::SegmentBenchCase lumen::TotalSegAortaCase(
  const std::string& dataDirectory, const std::string& work)
{
  SegmentBenchCase c;
  c.Name = "TotalSegmentator aorta";
  c.Reference = "segmentation.nii.gz label 52 (TotalSegmentator), resampled by world position";
  const std::string dir = Extract(dataDirectory, "ct-abdomen-totalseg.tar.xz", work);
  const LoadedVolume volume = LoadVolume(dir + "/ct-abdomen-totalseg/dicom");
  auto image = volume.Image;
  auto labels = ReadVolumeFile(dir + "/ct-abdomen-totalseg/segmentation.nii.gz");
  c.Grid = GridOf(image, "TotalSegmentator CT");
  const VoxelGrid labelGrid = GridOf(labels, "TotalSegmentator labels");
  c.Notes.push_back("CT (DICOM): dims " + std::to_string(c.Grid.Dimensions[0]) + "x" +
    std::to_string(c.Grid.Dimensions[1]) + "x" + std::to_string(c.Grid.Dimensions[2]) +
    ", spacing " + Vector(image->GetSpacing(), 3) + ", origin " + Vector(image->GetOrigin(), 3) +
    ", direction " + Vector(image->GetDirectionMatrix()->GetData(), 9));
  c.Notes.push_back("labels (NIfTI): dims " + std::to_string(labelGrid.Dimensions[0]) + "x" +
    std::to_string(labelGrid.Dimensions[1]) + "x" + std::to_string(labelGrid.Dimensions[2]) +
    ", spacing " + Vector(labels->GetSpacing(), 3) + ", origin " + Vector(labels->GetOrigin(), 3) +
    ", direction " + Vector(labels->GetDirectionMatrix()->GetData(), 9));
  // Each CT voxel centre, through both images' geometry (LPS), to the label map's voxel.
  std::vector<std::uint8_t> reference(c.Grid.Count(), 0);
  double worst = 0.0;
  std::size_t outside = 0;
  vtkDataArray* ls = labels->GetPointData()->GetScalars();
  for (int k = 0; k < c.Grid.Dimensions[2]; ++k)
    for (int j = 0; j < c.Grid.Dimensions[1]; ++j)
      for (int i = 0; i < c.Grid.Dimensions[0]; ++i)
      {
        double p[3], q[3];
        image->TransformIndexToPhysicalPoint(i, j, k, p);
        labels->TransformPhysicalPointToContinuousIndex(p, q);
        int r[3];
        for (int a = 0; a < 3; ++a)
        {
          r[a] = static_cast<int>(std::lround(q[a]));
          worst = std::max(worst, std::abs(q[a] - r[a]));
        }
        if (!labelGrid.Contains(r[0], r[1], r[2]))
        {
          ++outside;
          continue;
        }
        reference[c.Grid.Index(i, j, k)] =
          ls->GetTuple1(static_cast<vtkIdType>(labelGrid.Index(r[0], r[1], r[2]))) == 52.0;
      }
  std::ostringstream check;
  check << "grid match: every CT voxel centre lies within " << worst
        << " voxels of a label voxel centre; " << outside << " outside the label map";
  c.Notes.push_back(check.str());
  if (worst > 0.01 || outside > 0)
    throw Error("TotalSegmentator: the label map is not on the CT's grid (" + check.str() + ")");
  c.ReferenceMask = reference;
  // The seed: the reference aorta's voxel nearest its centroid in the middle slice, standing
  // in for a click.
  const int mid = c.Grid.Dimensions[2] / 2;
  double si = 0, sj = 0;
  std::size_t n = 0;
  for (int j = 0; j < c.Grid.Dimensions[1]; ++j)
    for (int i = 0; i < c.Grid.Dimensions[0]; ++i)
      if (reference[c.Grid.Index(i, j, mid)])
      {
        si += i;
        sj += j;
        ++n;
      }
  if (n == 0)
    throw Error("TotalSegmentator: no aorta (label 52) in the middle slice");
  SeedPoint seed;
  seed.Position = { { std::round(si / n), std::round(sj / n), double(mid) } };
  c.Notes.push_back("seed: voxel " + Vector(seed.Position.data(), 3) +
    " (the reference's centroid in the middle slice, standing in for a click)");
  const auto start = Clock::now();
  RegionGrowingParameters grow;
  grow.Seeds = { seed };
  grow.Criterion = GrowingCriterion::Confidence;
  grow.Multiplier = 2.5;
  grow.Iterations = 4;
  grow.InitialRadius = 2;
  const auto grown = GrowRegion(image, grow);
  c.Notes.push_back("confidence interval after 4 rounds: [" + std::to_string(grown.Lower) + ", " +
    std::to_string(grown.Upper) + "] HU");
  c.Segmentation = CleanUp(grown.Labels, 4.0);
  c.Seconds = Since(start);
  c.Pipeline = "confidence-connected growth from the seed (mean ± 2.5 σ, 4 rounds, 5³ first "
               "estimate), 6-connected; fill holes; keep the largest component; close with a 4 mm "
               "ball (the wall and its calcifications, which the reference includes); fill holes";
  return c;
}
