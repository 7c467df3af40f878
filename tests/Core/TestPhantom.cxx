// The embedded CT-angiography phantom: geometry, labels, HU per label, and determinism.
#include "lumenError.h"
#include "lumenPhantom.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;

const lumen::Phantom& DefaultPhantom()
{
  static const lumen::Phantom phantom = lumen::MakePhantom();
  return phantom;
}

const short* HU(const lumen::Phantom& p)
{
  return static_cast<const short*>(p.Image->GetScalarPointer());
}

const unsigned char* Labels(const lumen::Phantom& p)
{
  return static_cast<const unsigned char*>(p.Labels->GetScalarPointer());
}

std::map<int, std::vector<short>> ValuesByLabel(const lumen::Phantom& p)
{
  std::map<int, std::vector<short>> values;
  const vtkIdType n = p.Image->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    values[Labels(p)[i]].push_back(HU(p)[i]);
  }
  for (auto& entry : values)
  {
    std::sort(entry.second.begin(), entry.second.end());
  }
  return values;
}

double Percentile(const std::vector<short>& sorted, double q)
{
  return sorted[static_cast<size_t>(q * (sorted.size() - 1))];
}

double VoxelVolume(const lumen::Phantom& p)
{
  const double* s = p.Image->GetSpacing();
  return s[0] * s[1] * s[2];
}

// World position of a point given relative to the volume centre (the geometry's frame, in which
// voxel centres sit at (i + 0.5) * spacing - extent / 2).
std::array<double, 3> ToWorld(const lumen::Phantom& p, const std::array<double, 3>& local)
{
  double bounds[6];
  p.Image->GetBounds(bounds);
  return { { 0.5 * (bounds[0] + bounds[1]) + local[0], 0.5 * (bounds[2] + bounds[3]) + local[1],
    0.5 * (bounds[4] + bounds[5]) + local[2] } };
}

// Voxels of `label` within `radius` mm of a point relative to the volume centre.
int CountNear(const lumen::Phantom& p, const std::array<double, 3>& local, double radius, int label)
{
  const auto c = ToWorld(p, local);
  int dims[3];
  p.Image->GetDimensions(dims);
  int count = 0;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        double x[3];
        const vtkIdType id = (static_cast<vtkIdType>(k) * dims[1] + j) * dims[0] + i;
        p.Image->GetPoint(id, x);
        const double d2 = (x[0] - c[0]) * (x[0] - c[0]) + (x[1] - c[1]) * (x[1] - c[1]) +
          (x[2] - c[2]) * (x[2] - c[2]);
        if (d2 <= radius * radius && Labels(p)[id] == label)
        {
          ++count;
        }
      }
  return count;
}
}

TEST(Phantom, DefaultGridIsAnisotropicInt16WithOffsetOrigin)
{
  const auto& p = DefaultPhantom();
  int dims[3];
  p.Image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 256);
  EXPECT_EQ(dims[1], 256);
  EXPECT_EQ(dims[2], 200);
  const double* s = p.Image->GetSpacing();
  EXPECT_NEAR(s[0], 0.7, 1e-12);
  EXPECT_NEAR(s[1], 0.7, 1e-12);
  EXPECT_NEAR(s[2], 1.25, 1e-12);
  const double* o = p.Image->GetOrigin();
  EXPECT_GT(std::abs(o[0]) + std::abs(o[1]) + std::abs(o[2]), 1.0);
  EXPECT_EQ(p.Image->GetScalarType(), VTK_SHORT);
  EXPECT_EQ(p.Image->GetNumberOfScalarComponents(), 1);

  EXPECT_EQ(p.Labels->GetScalarType(), VTK_UNSIGNED_CHAR);
  int labelDims[3];
  p.Labels->GetDimensions(labelDims);
  EXPECT_TRUE(std::equal(dims, dims + 3, labelDims));
  EXPECT_TRUE(std::equal(s, s + 3, p.Labels->GetSpacing()));
  EXPECT_TRUE(std::equal(o, o + 3, p.Labels->GetOrigin()));
}

TEST(Phantom, EveryLabelIsPresent)
{
  const auto values = ValuesByLabel(DefaultPhantom());
  for (int label : { lumen::LabelAir, lumen::LabelSoftTissue, lumen::LabelBone, lumen::LabelVessel,
         lumen::LabelAneurysm })
  {
    ASSERT_TRUE(values.count(label)) << "label " << label;
    EXPECT_GT(values.at(label).size(), 1000u) << "label " << label;
  }
  EXPECT_EQ(values.size(), 5u);
}

TEST(Phantom, BoneVolumeMatchesTheVertebralCylinders)
{
  const auto& p = DefaultPhantom();
  const auto& g = p.Geometry;
  const double expected =
    g.VertebraCentresZ.size() * Pi * g.VertebraRadius * g.VertebraRadius * g.VertebraHeight;
  const auto values = ValuesByLabel(p);
  const double measured = values.at(lumen::LabelBone).size() * VoxelVolume(p);
  EXPECT_NEAR(measured / expected, 1.0, 0.03);
}

TEST(Phantom, AneurysmIsASphereBesideTheAorta)
{
  const auto& p = DefaultPhantom();
  const auto& g = p.Geometry;
  const double sphere = 4.0 / 3.0 * Pi * std::pow(g.AneurysmRadius, 3);
  const double measured = ValuesByLabel(p).at(lumen::LabelAneurysm).size() * VoxelVolume(p);
  // Part of the sphere lies inside the aorta, which keeps the vessel label.
  EXPECT_LT(measured, sphere);
  EXPECT_GT(measured, 0.6 * sphere);
}

TEST(Phantom, StenosisNarrowsTheLeftRenalArtery)
{
  const auto& p = DefaultPhantom();
  const auto& renal = p.Geometry.Vessels[3];
  ASSERT_GT(renal.StenosisDepth, 0.0);
  auto along = [&](double t)
  {
    return std::array<double, 3>{ { renal.Start[0] + t * (renal.End[0] - renal.Start[0]),
      renal.Start[1] + t * (renal.End[1] - renal.Start[1]),
      renal.Start[2] + t * (renal.End[2] - renal.Start[2]) } };
  };
  const int narrow = CountNear(p, along(renal.StenosisPosition), 4.0, lumen::LabelVessel);
  const int healthy = CountNear(p, along(0.8), 4.0, lumen::LabelVessel);
  ASSERT_GT(healthy, 0);
  // A 60 % narrower radius leaves about 16 % of the lumen area.
  EXPECT_LT(narrow, 0.4 * healthy);
}

TEST(Phantom, HounsfieldUnitsPerLabel)
{
  const auto values = ValuesByLabel(DefaultPhantom());
  const lumen::PhantomMaterials m;
  EXPECT_NEAR(Percentile(values.at(lumen::LabelAir), 0.5), m.Air, 15);
  EXPECT_NEAR(Percentile(values.at(lumen::LabelSoftTissue), 0.5), m.SoftTissue, 20);
  EXPECT_NEAR(Percentile(values.at(lumen::LabelVessel), 0.5), m.Contrast, 20);
  EXPECT_NEAR(Percentile(values.at(lumen::LabelAneurysm), 0.5), m.Contrast, 20);
  // Bone holds a cortical shell and cancellous interior.
  EXPECT_GT(Percentile(values.at(lumen::LabelBone), 0.95), 900);
  EXPECT_LT(Percentile(values.at(lumen::LabelBone), 0.25), 450);
}

TEST(Phantom, VesselsAndBoneShareAnHURange)
{
  const auto values = ValuesByLabel(DefaultPhantom());
  const auto& vessel = values.at(lumen::LabelVessel);
  const auto& bone = values.at(lumen::LabelBone);
  const double lo = Percentile(vessel, 0.05), hi = Percentile(vessel, 0.95);
  const auto inside =
    std::count_if(bone.begin(), bone.end(), [&](short v) { return v >= lo && v <= hi; });
  // A third of the bone lies in the vessels' central 90 % range: no 1D transfer function
  // shows the vessels without that bone.
  EXPECT_GT(static_cast<double>(inside) / bone.size(), 0.3);
}

TEST(Phantom, NoiseHasTheRequestedSigma)
{
  lumen::PhantomParameters noiseless;
  noiseless.Dimensions = { { 64, 64, 50 } };
  noiseless.NoiseSigma = 0.0;
  lumen::PhantomParameters noisy = noiseless;
  noisy.NoiseSigma = 12.0;
  const auto a = lumen::MakePhantom(noiseless);
  const auto b = lumen::MakePhantom(noisy);
  const vtkIdType n = a.Image->GetNumberOfPoints();
  double sum = 0, sum2 = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double d = HU(b)[i] - HU(a)[i];
    sum += d;
    sum2 += d * d;
  }
  const double mean = sum / n;
  const double sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.2);
  EXPECT_NEAR(sigma, 12.0, 0.3); // rounding to integers adds 1/12 HU^2 of variance
}

TEST(Phantom, PartialVolumeEdgesAreIntermediate)
{
  lumen::PhantomParameters params;
  params.Dimensions = { { 64, 64, 50 } };
  params.NoiseSigma = 0.0;
  const auto p = lumen::MakePhantom(params);
  const lumen::PhantomMaterials m;
  const vtkIdType n = p.Image->GetNumberOfPoints();
  int between = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const short v = HU(p)[i];
    if (v > m.Air + 50 && v < m.SoftTissue - 50)
    {
      ++between;
    }
  }
  // The body outline is blurred over about one voxel, not a step from air to tissue.
  EXPECT_GT(between, 500);
}

TEST(Phantom, SameSeedGivesSameVoxelsWhateverTheThreadCount)
{
  lumen::PhantomParameters params;
  params.Dimensions = { { 48, 40, 36 } };
  const auto a = lumen::MakePhantom(params);
  lumen::Phantom b;
  vtkSMPTools::Config single;
  single.MaxNumberOfThreads = 1;
  vtkSMPTools::LocalScope(single, [&] { b = lumen::MakePhantom(params); });
  const size_t bytes = a.Image->GetNumberOfPoints() * sizeof(short);
  EXPECT_EQ(std::memcmp(HU(a), HU(b), bytes), 0);
  EXPECT_EQ(std::memcmp(Labels(a), Labels(b), a.Image->GetNumberOfPoints()), 0);

  params.Seed += 1;
  const auto c = lumen::MakePhantom(params);
  EXPECT_NE(std::memcmp(HU(a), HU(c), bytes), 0);
  EXPECT_EQ(std::memcmp(Labels(a), Labels(c), a.Image->GetNumberOfPoints()), 0);
}

TEST(Phantom, SmallGridKeepsEveryStructure)
{
  lumen::PhantomParameters params;
  params.Dimensions = { { 64, 64, 50 } };
  const auto p = lumen::MakePhantom(params);
  EXPECT_EQ(ValuesByLabel(p).size(), 5u);
  double bounds[6], full[6];
  p.Image->GetBounds(bounds);
  DefaultPhantom().Image->GetBounds(full);
  // Same physical field, coarser voxels.
  EXPECT_NEAR(bounds[1] - bounds[0] + p.Image->GetSpacing()[0], 179.2, 1e-9);
  EXPECT_NEAR(full[1] - full[0] + DefaultPhantom().Image->GetSpacing()[0], 179.2, 1e-9);
}

TEST(Phantom, RejectsAbsurdParameters)
{
  lumen::PhantomParameters params;
  params.Dimensions = { { 4, 64, 64 } };
  EXPECT_THROW(lumen::MakePhantom(params), lumen::Error);
  params.Dimensions = { { 64, 64, 64 } };
  params.Extent[1] = -1.0;
  EXPECT_THROW(lumen::MakePhantom(params), lumen::Error);
  params.Extent[1] = 100.0;
  params.NoiseSigma = -1.0;
  EXPECT_THROW(lumen::MakePhantom(params), lumen::Error);
}
