// Ray–box entry and exit where it is hardest: rays at grazing angles, along the volume's faces and
// edges, and through its corners. In a homogeneous box every ray's pixel is the closed form
// C·(1 − (1 − α)^(L/d₀)) of its own chord L, which the test computes independently in double
// precision, so a wrong entry or exit at any pixel shows as an error at that pixel. The mapper's
// domain is point-centred: the box runs from the first to the last voxel centre.
#include "lumenRayCastTestScene.h"

#include <gtest/gtest.h>

#include <vtkMath.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
using lumen::test::RayCastScene;
using lumen::test::Vec3;

constexpr int N = 12;         // voxels per axis, spacing 1, origin 0: the box is [0, 11]³
constexpr double Alpha = 0.2; // opacity per unit distance
const double Color[3] = { 0.8, 0.5, 0.3 };

vtkSmartPointer<vtkImageData> Box()
{
  return lumen::scenes::ConstantVolume(
    { { N, N, N } }, { { 1, 1, 1 } }, { { 0, 0, 0 } }, VTK_FLOAT, 100.0);
}

void Classify(RayCastScene& scene)
{
  scene.Opacity->AddPoint(0.0, Alpha);
  scene.Opacity->AddPoint(200.0, Alpha);
  scene.Color->AddRGBPoint(0.0, Color[0], Color[1], Color[2]);
  scene.Color->AddRGBPoint(200.0, Color[0], Color[1], Color[2]);
  scene.Mapper->SetEarlyRayTerminationOpacity(1.0);
  scene.Mapper->SetSampleDistance(0.37);
}

// Length of the line o + t·d (d unit) inside the closed box [0, N − 1]³.
double Chord(const Vec3& o, const Vec3& d)
{
  double t0 = -std::numeric_limits<double>::infinity();
  double t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] == 0.0)
    {
      if (o[a] < 0.0 || o[a] > N - 1.0)
      {
        return 0.0;
      }
      continue;
    }
    double ta = (0.0 - o[a]) / d[a];
    double tb = (N - 1.0 - o[a]) / d[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return std::max(0.0, t1 - t0);
}

struct Result
{
  double Worst = 0.0; // largest channel error against the closed form
  int Short = 0;      // rays with 0 < L < 1 voxel: those that clip an edge or a corner
  int Hits = 0;       // rays with L > 0
  int Misses = 0;     // rays with L = 0
  bool Finite = true; // every channel finite and in [0, 1]
};

Result CheckView(RayCastScene& scene, const Vec3& direction, const Vec3& up, double scale, int size)
{
  const Vec3 centre = { { 0.5 * (N - 1), 0.5 * (N - 1), 0.5 * (N - 1) } };
  scene.LookParallel(centre, direction, up, scale);
  Vec3 d = direction;
  vtkMath::Normalize(d.data());
  const auto image = scene.Render(size, size);
  Result r;
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      const double length = Chord(scene.PixelCentre(i, j, size, size), d);
      const double a = 1.0 - std::pow(1.0 - Alpha, length);
      const float* p = image.At(i, j);
      for (int c = 0; c < 4; ++c)
      {
        r.Finite = r.Finite && std::isfinite(p[c]) && p[c] >= 0.f && p[c] <= 1.f;
        const double expected = c < 3 ? Color[c] * a : a;
        r.Worst = std::max(r.Worst, std::abs(p[c] - expected));
      }
      r.Short += length > 0.0 && length < 1.0;
      r.Hits += length > 0.0;
      r.Misses += length == 0.0;
    }
  }
  return r;
}
}

// Oblique views whose pixel grids cut the box's edges and corners at every distance: the short
// chords there (a fraction of a voxel) must give their own closed form, as the long ones do.
TEST(RayCastBoxEdges, ObliqueRaysMatchTheirChords)
{
  auto volume = Box();
  RayCastScene scene(volume);
  Classify(scene);
  const Vec3 directions[] = { { { 1, 1, 0 } }, { { 1, 1, 1 } }, { { -1, 0.5, 0.25 } },
    { { 0.3, -1, 0.05 } }, { { 1, 1e-7, 0 } }, { { 1e-9, 1e-9, -1 } } };
  double worst = 0.0;
  int shortChords = 0;
  for (const Vec3& d : directions)
  {
    const Vec3 up = std::abs(d[2]) > 0.9 ? Vec3{ { 0, 1, 0 } } : Vec3{ { 0, 0, 1 } };
    // The whole box and a margin: the silhouette's border pixels graze faces and edges.
    const Result r = CheckView(scene, d, up, 0.6 * std::sqrt(3.0) * (N - 1), 97);
    EXPECT_TRUE(r.Finite) << "direction " << d[0] << ' ' << d[1] << ' ' << d[2];
    EXPECT_LT(r.Worst, 1e-4) << "direction " << d[0] << ' ' << d[1] << ' ' << d[2];
    EXPECT_GT(r.Hits, 0);
    EXPECT_GT(r.Misses, 0);
    worst = std::max(worst, r.Worst);
    shortChords += r.Short;
  }
  // The views really do test short chords: dozens of rays clip edges and corners.
  EXPECT_GT(shortChords, 50);
  lumen::test::ReportMeasured("oblique chords, worst |error| against the closed form", worst);
}

// Axis-aligned views whose outermost rays run exactly along the box's faces (and, at the image
// corners, along its edges): a ray on the boundary of the closed box belongs to it and crosses its
// full length; the ring of rays one voxel outside crosses nothing.
TEST(RayCastBoxEdges, RaysAlongFacesAndEdgesHit)
{
  auto volume = Box();
  RayCastScene scene(volume);
  Classify(scene);
  struct View
  {
    Vec3 Direction, Up;
  };
  const View views[] = { { { { 0, 0, -1 } }, { { 0, 1, 0 } } },
    { { { 0, 0, 1 } }, { { 1, 0, 0 } } }, { { { 1, 0, 0 } }, { { 0, 0, 1 } } },
    { { { 0, -1, 0 } }, { { 1, 0, 0 } } } };
  for (const View& view : views)
  {
    // N + 2 pixels of one voxel each: centres at −1, 0, …, N − 1, N across the image, so the
    // pixels 1 … N hit (those at 1 and N on the faces) and the outer ring misses by one voxel.
    const int size = N + 2;
    const Vec3 centre = { { 0.5 * (N - 1), 0.5 * (N - 1), 0.5 * (N - 1) } };
    scene.LookParallel(centre, view.Direction, view.Up, 0.5 * size);
    const auto image = scene.Render(size, size);
    const double full = 1.0 - std::pow(1.0 - Alpha, N - 1.0);
    double worst = 0.0;
    for (int j = 0; j < size; ++j)
    {
      for (int i = 0; i < size; ++i)
      {
        const bool inside = i >= 1 && i <= N && j >= 1 && j <= N;
        const float* p = image.At(i, j);
        for (int c = 0; c < 4; ++c)
        {
          const double expected = inside ? (c < 3 ? Color[c] * full : full) : 0.0;
          worst = std::max(worst, std::abs(p[c] - expected));
        }
      }
    }
    EXPECT_LT(worst, 1e-4) << "direction " << view.Direction[0] << ' ' << view.Direction[1] << ' '
                           << view.Direction[2];
  }
}
