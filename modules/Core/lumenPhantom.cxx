#include "lumenPhantom.h"

#include "lumenError.h"

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>
#include <vtkShortArray.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
using Vec3 = std::array<double, 3>;

double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Signed distance to a tapered tube (approximate: the radius is taken at the closest point of
// the axis). Negative inside.
double TubeDistance(const lumen::PhantomVesselSegment& s, const Vec3& p)
{
  const Vec3 axis{ s.End[0] - s.Start[0], s.End[1] - s.Start[1], s.End[2] - s.Start[2] };
  const Vec3 rel{ p[0] - s.Start[0], p[1] - s.Start[1], p[2] - s.Start[2] };
  const double t = std::clamp(Dot(rel, axis) / Dot(axis, axis), 0.0, 1.0);
  const Vec3 d{ rel[0] - t * axis[0], rel[1] - t * axis[1], rel[2] - t * axis[2] };
  double radius = s.StartRadius + t * (s.EndRadius - s.StartRadius);
  if (s.StenosisDepth > 0.0)
  {
    const double u = (t - s.StenosisPosition) / s.StenosisWidth;
    radius *= 1.0 - s.StenosisDepth * std::exp(-u * u);
  }
  return std::sqrt(Dot(d, d)) - radius;
}

// Coverage of a voxel of width `w` by a shape at signed distance d from the voxel centre.
double Coverage(double d, double w)
{
  return std::clamp(0.5 - d / w, 0.0, 1.0);
}

// SplitMix64: a counter-based generator, so each voxel's noise depends on its index alone.
std::uint64_t Mix(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double Gaussian(std::uint64_t seed, std::uint64_t index)
{
  const std::uint64_t a = Mix(seed ^ Mix(2 * index));
  const std::uint64_t b = Mix(seed ^ Mix(2 * index + 1));
  const double u1 = (static_cast<double>(a >> 11) + 1.0) * 0x1.0p-53; // (0, 1]
  const double u2 = static_cast<double>(b >> 11) * 0x1.0p-53;         // [0, 1)
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

// Throws lumen::Error for dimensions, extents or a noise level that MakePhantom cannot use.
void CheckParameters(const lumen::PhantomParameters& parameters)
{
  for (int d = 0; d < 3; ++d)
  {
    if (parameters.Dimensions[d] < 8 || parameters.Dimensions[d] > 4096)
    {
      throw lumen::Error(
        "phantom: dimension " + std::to_string(parameters.Dimensions[d]) + " is outside [8, 4096]");
    }
    if (!(parameters.Extent[d] > 0.0) || !std::isfinite(parameters.Extent[d]))
    {
      throw lumen::Error("phantom: extent must be positive and finite");
    }
  }
  if (!(parameters.NoiseSigma >= 0.0))
  {
    throw lumen::Error("phantom: noise sigma must not be negative");
  }
}

// Distance along z to the nearest vertebral body's slab (the same for a whole plane of z).
double VertebraSlabDistance(const lumen::PhantomGeometry& g, double z)
{
  double slab = std::numeric_limits<double>::max();
  for (double c : g.VertebraCentresZ)
  {
    slab = std::min(slab, std::abs(z - c) - 0.5 * g.VertebraHeight);
  }
  return slab;
}

// Signed distances (mm, negative inside) from one point to each of the phantom's shapes.
struct ShapeDistances
{
  double Body, Kidney, Bone, Cancellous, Vessel, Aneurysm, Lumen;
};

// The distances at p, with `slab` its VertebraSlabDistance.
ShapeDistances DistancesAt(const lumen::PhantomGeometry& g, const Vec3& p, double slab)
{
  const double x = p[0], y = p[1], z = p[2];
  ShapeDistances d;
  // Body: elliptic cylinder, distance approximated by the scaled radial excess.
  const double ex = x / g.BodySemiAxisX, ey = y / g.BodySemiAxisY;
  const double er = std::sqrt(ex * ex + ey * ey);
  d.Body = (er - 1.0) * std::min(g.BodySemiAxisX, g.BodySemiAxisY);

  d.Kidney = std::numeric_limits<double>::max();
  for (const auto& c : g.KidneyCentre)
  {
    const double kx = (x - c[0]) / g.KidneySemiAxes[0];
    const double ky = (y - c[1]) / g.KidneySemiAxes[1];
    const double kz = (z - c[2]) / g.KidneySemiAxes[2];
    const double kr = std::sqrt(kx * kx + ky * ky + kz * kz);
    d.Kidney = std::min(d.Kidney, (kr - 1.0) * g.KidneySemiAxes[1]);
  }

  // Vertebral bodies: intersection of a cylinder and the slabs.
  const double radial = std::hypot(x - g.SpineX, y - g.SpineY) - g.VertebraRadius;
  d.Bone = std::max(radial, slab);
  d.Cancellous = d.Bone + g.CorticalThickness;

  d.Vessel = TubeDistance(g.Vessels[0], p);
  for (size_t v = 1; v < g.Vessels.size(); ++v)
  {
    d.Vessel = std::min(d.Vessel, TubeDistance(g.Vessels[v], p));
  }
  const Vec3 a{ x - g.AneurysmCentre[0], y - g.AneurysmCentre[1], z - g.AneurysmCentre[2] };
  d.Aneurysm = std::sqrt(Dot(a, a)) - g.AneurysmRadius;
  d.Lumen = std::min(d.Vessel, d.Aneurysm);
  return d;
}

// The HU value at p before noise: the materials mixed from the outside in, each by its
// coverage of a voxel of width w.
double MixMaterials(
  const lumen::PhantomMaterials& m, const ShapeDistances& d, const Vec3& p, double w)
{
  const double x = p[0], y = p[1], z = p[2];
  const double softTissue =
    m.SoftTissue + 8.0 * std::sin(x / 13.0) * std::cos(y / 17.0) * std::sin(z / 29.0);
  double value = m.Air;
  value += (softTissue - value) * Coverage(d.Body, w);
  value += (m.Kidney - value) * Coverage(d.Kidney, w) * Coverage(d.Body, w);
  value += (m.CorticalBone - value) * Coverage(d.Bone, w);
  value += (m.CancellousBone - value) * Coverage(d.Cancellous, w);
  value += (m.Contrast - value) * Coverage(d.Lumen, w);
  return value;
}

// The ground-truth label of a voxel centre: vessel, aneurysm, bone, soft tissue or air.
unsigned char LabelOf(const ShapeDistances& d)
{
  if (d.Vessel < 0.0)
  {
    return lumen::LabelVessel;
  }
  if (d.Aneurysm < 0.0)
  {
    return lumen::LabelAneurysm;
  }
  if (d.Bone < 0.0)
  {
    return lumen::LabelBone;
  }
  if (d.Body < 0.0)
  {
    return lumen::LabelSoftTissue;
  }
  return lumen::LabelAir;
}
}

lumen::PhantomGeometry lumen::MakePhantomGeometry(const PhantomParameters& parameters)
{
  // Shapes are laid out for the default 179.2 x 179.2 x 250 mm field and scaled with Extent.
  const double sx = parameters.Extent[0] / 179.2;
  const double sy = parameters.Extent[1] / 179.2;
  const double sz = parameters.Extent[2] / 250.0;
  const double sr = std::min(sx, sy);
  auto P = [&](double x, double y, double z) { return Vec3{ x * sx, y * sy, z * sz }; };

  PhantomGeometry g;
  g.BodySemiAxisX = 80.0 * sx;
  g.BodySemiAxisY = 62.0 * sy;
  g.KidneyCentre = { { P(-52, 22, 22), P(54, 22, 18) } };
  g.KidneySemiAxes = { { 17.0 * sx, 14.0 * sy, 40.0 * sz } };
  g.SpineX = 0.0;
  g.SpineY = 32.0 * sy;
  g.VertebraRadius = 15.0 * sr;
  g.VertebraHeight = 24.0 * sz;
  g.DiscHeight = 7.0 * sz;
  g.CorticalThickness = 2.5 * sr;
  for (int i = -4; i <= 3; ++i)
  {
    g.VertebraCentresZ.push_back((i + 0.5) * (g.VertebraHeight + g.DiscHeight));
  }
  // Aorta anterior to the spine, from the top of the field to the bifurcation.
  g.Vessels.push_back({ P(0, 2, 130), P(0, 2, -40), 10.0 * sr, 9.0 * sr });
  // Common iliac arteries.
  g.Vessels.push_back({ P(0, 2, -40), P(-38, 12, -130), 6.5 * sr, 5.5 * sr });
  g.Vessels.push_back({ P(0, 2, -40), P(38, 12, -130), 6.5 * sr, 5.5 * sr });
  // Renal arteries; the left one has a 60 % stenosis halfway.
  PhantomVesselSegment leftRenal{ P(0, 2, 30), P(-44, 20, 24), 3.5 * sr, 3.0 * sr };
  leftRenal.StenosisDepth = 0.6;
  leftRenal.StenosisPosition = 0.5;
  leftRenal.StenosisWidth = 0.1;
  g.Vessels.push_back(leftRenal);
  g.Vessels.push_back({ P(0, 2, 26), P(46, 20, 20), 3.5 * sr, 3.0 * sr });
  // Superior mesenteric artery, leaving anteriorly and running down.
  g.Vessels.push_back({ P(0, 2, 50), P(0, -30, 30), 4.0 * sr, 3.5 * sr });
  g.Vessels.push_back({ P(0, -30, 30), P(6, -40, -40), 3.5 * sr, 2.5 * sr });
  // Saccular aneurysm on the right side of the infrarenal aorta.
  g.AneurysmCentre = P(15, -2, -5);
  g.AneurysmRadius = 11.0 * sr;
  return g;
}

lumen::Phantom lumen::MakePhantom(const PhantomParameters& parameters)
{
  CheckParameters(parameters);
  Phantom phantom;
  phantom.Geometry = MakePhantomGeometry(parameters);
  const PhantomGeometry& g = phantom.Geometry;
  const PhantomMaterials& m = parameters.Materials;

  const auto& dims = parameters.Dimensions;
  const Vec3 spacing{ parameters.Extent[0] / dims[0], parameters.Extent[1] / dims[1],
    parameters.Extent[2] / dims[2] };
  const double w = (spacing[0] + spacing[1] + spacing[2]) / 3.0;
  const vtkIdType count = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];

  auto makeImage = [&](vtkDataArray* scalars)
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(dims[0], dims[1], dims[2]);
    image->SetSpacing(spacing[0], spacing[1], spacing[2]);
    image->SetOrigin(parameters.Origin[0], parameters.Origin[1], parameters.Origin[2]);
    image->GetPointData()->SetScalars(scalars);
    return image;
  };
  auto hu = vtkSmartPointer<vtkShortArray>::New();
  hu->SetName("HU");
  hu->SetNumberOfValues(count);
  auto labels = vtkSmartPointer<vtkUnsignedCharArray>::New();
  labels->SetName("labels");
  labels->SetNumberOfValues(count);
  short* huData = hu->GetPointer(0);
  unsigned char* labelData = labels->GetPointer(0);

  vtkSMPTools::For(0, dims[2],
    [&](vtkIdType zBegin, vtkIdType zEnd)
    {
      for (vtkIdType k = zBegin; k < zEnd; ++k)
      {
        const double z = (k + 0.5) * spacing[2] - 0.5 * parameters.Extent[2];
        const double slab = VertebraSlabDistance(g, z);
        for (int j = 0; j < dims[1]; ++j)
        {
          const double y = (j + 0.5) * spacing[1] - 0.5 * parameters.Extent[1];
          for (int i = 0; i < dims[0]; ++i)
          {
            const double x = (i + 0.5) * spacing[0] - 0.5 * parameters.Extent[0];
            const Vec3 p{ x, y, z };
            const ShapeDistances d = DistancesAt(g, p, slab);
            double value = MixMaterials(m, d, p, w);
            const vtkIdType index = (k * dims[1] + j) * static_cast<vtkIdType>(dims[0]) + i;
            if (parameters.NoiseSigma > 0.0)
            {
              value += parameters.NoiseSigma *
                Gaussian(parameters.Seed, static_cast<std::uint64_t>(index));
            }
            huData[index] = static_cast<short>(std::lround(std::clamp(value, -32768.0, 32767.0)));
            labelData[index] = LabelOf(d);
          }
        }
      }
    });

  phantom.Image = makeImage(hu);
  phantom.Labels = makeImage(labels);
  return phantom;
}
