// Maximum, minimum and average intensity projections, which classify the projected value, are
// exact on volumes with known values; the first-hit isosurface of an analytic sphere has the
// sphere's silhouette and Lambertian shading.
#include "lumenRayCastTestScene.h"

#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkContourValues.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace
{
using lumen::test::RayCastScene;
using lumen::test::Vec3;

// Opacity linear from 0.05 to 0.95 and colour (r linear up, g linear down, b 0.5) over
// [lo, hi]: the classification tables reproduce linear functions, so a pixel is an exact
// function of the projected value.
struct LinearClassification
{
  double Lo, Hi;
  void Apply(RayCastScene& scene) const
  {
    scene.Opacity->RemoveAllPoints();
    scene.Opacity->AddPoint(this->Lo, 0.05);
    scene.Opacity->AddPoint(this->Hi, 0.95);
    scene.Color->RemoveAllPoints();
    scene.Color->AddRGBPoint(this->Lo, 0.0, 1.0, 0.5);
    scene.Color->AddRGBPoint(this->Hi, 1.0, 0.0, 0.5);
  }
  void Expected(double value, double rgba[4]) const
  {
    const double t = (value - this->Lo) / (this->Hi - this->Lo);
    rgba[3] = 0.05 + 0.9 * t;
    rgba[0] = rgba[3] * t;
    rgba[1] = rgba[3] * (1.0 - t);
    rgba[2] = rgba[3] * 0.5;
  }
};

struct AxisView
{
  int Axis;
  Vec3 Direction;
  Vec3 Up;
};
const AxisView AxisViews[] = {
  { 2, { { 0, 0, -1 } }, { { 0, 1, 0 } } },
  { 0, { { 1, 0, 0 } }, { { 0, 0, 1 } } },
  { 1, { { 0, -1, 0 } }, { { 1, 0, 0 } } },
};

// A parallel view along an axis with one pixel per voxel column: isotropic spacing s in the
// image plane, an image of the cross-section's dimensions, pixel centres on voxel centres.
// Returns the image size. The border pixels' rays run along the faces of the volume's box, where
// rounding decides between hit and miss; the tests check the interior columns.
std::array<int, 2> FrameColumns(RayCastScene& scene, const AxisView& view)
{
  int dims[3];
  scene.Image->GetDimensions(dims);
  double b[6];
  scene.Image->GetBounds(b);
  const Vec3 centre = { { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) } };
  int upAxis = 0;
  while (view.Up[upAxis] == 0.0)
  {
    ++upAxis;
  }
  const int rightAxis = 3 - view.Axis - upAxis;
  scene.LookParallel(
    centre, view.Direction, view.Up, 0.5 * dims[upAxis] * scene.Image->GetSpacing()[upAxis]);
  return { { dims[rightAxis], dims[upAxis] } };
}

// The voxel column under pixel (i, j), from its world position.
std::array<int, 3> ColumnOf(RayCastScene& scene, int i, int j, const std::array<int, 2>& size)
{
  const Vec3 p = scene.PixelCentre(i, j, size[0], size[1]);
  const double* o = scene.Image->GetOrigin();
  const double* s = scene.Image->GetSpacing();
  std::array<int, 3> index;
  for (int a = 0; a < 3; ++a)
  {
    const double x = (p[a] - o[a]) / s[a];
    index[a] = static_cast<int>(std::lround(x));
  }
  return index;
}

// Random values in [−500, 1500] (a fixed linear congruential sequence).
vtkSmartPointer<vtkImageData> RandomVolume()
{
  std::uint64_t state = 12345;
  auto next = [&state]
  {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  std::vector<double> values(7 * 9 * 12);
  for (double& v : values)
  {
    v = -500.0 + 2000.0 * next();
  }
  return lumen::scenes::MakeVolume({ { 7, 9, 12 } }, { { 0.7, 0.7, 0.7 } }, { { 5.0, -3.0, 1.0 } },
    VTK_FLOAT, [&values](int i, int j, int k) { return values[(k * 9 + j) * 7 + i]; });
}

double Voxel(vtkImageData* image, const std::array<int, 3>& index)
{
  return image->GetScalarComponentAsDouble(index[0], index[1], index[2], 0);
}

// Max, min and the mean of the field along a column: the nearest-neighbour field gives each
// interior voxel one voxel of length and the two end voxels half a voxel (the domain ends at
// the end voxels' centres), i.e. the trapezoidal weights, which are also the exact mean of the
// trilinear field along a lattice line.
void ColumnProjections(
  vtkImageData* image, std::array<int, 3> index, int axis, double& max, double& min, double& mean)
{
  const int n = image->GetDimensions()[axis];
  max = -1e300;
  min = 1e300;
  double sum = 0.0;
  for (int k = 0; k < n; ++k)
  {
    index[axis] = k;
    const double v = Voxel(image, index);
    max = std::max(max, v);
    min = std::min(min, v);
    sum += (k == 0 || k == n - 1) ? 0.5 * v : v;
  }
  mean = sum / (n - 1);
}

double WorstPixelError(const float* pixel, const double expected[4])
{
  double worst = 0.0;
  for (int c = 0; c < 4; ++c)
  {
    worst = std::max(worst, std::abs(pixel[c] - expected[c]));
  }
  return worst;
}
}

// Nearest interpolation, parallel rays through voxel centres along each axis, half-voxel steps:
// every voxel of the column is sampled (the end voxels once, the others twice), so MIP and MinIP
// are the column's extremes and the average is its trapezoidal mean, for random voxel values.
TEST(RayCastProjection, NearestProjectionsAreExact)
{
  auto volume = RandomVolume();
  double range[2];
  volume->GetScalarRange(range);
  RayCastScene scene(volume);
  const LinearClassification tf{ range[0], range[1] };
  tf.Apply(scene);
  scene.Property->SetInterpolationTypeToNearest();
  scene.Mapper->SetSampleDistance(0.35);
  double worst = 0.0;
  for (const AxisView& view : AxisViews)
  {
    const auto size = FrameColumns(scene, view);
    for (int blend : { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND,
           vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, vtkVolumeMapper::AVERAGE_INTENSITY_BLEND })
    {
      scene.Mapper->SetBlendMode(blend);
      const auto image = scene.Render(size[0], size[1]);
      for (int j = 1; j + 1 < size[1]; ++j)
      {
        for (int i = 1; i + 1 < size[0]; ++i)
        {
          double max, min, mean, expected[4];
          ColumnProjections(volume, ColumnOf(scene, i, j, size), view.Axis, max, min, mean);
          tf.Expected(blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ? max
              : blend == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND       ? min
                                                                        : mean,
            expected);
          const double error = WorstPixelError(image.At(i, j), expected);
          worst = std::max(worst, error);
          ASSERT_LT(error, 1e-5) << "blend " << blend << " axis " << view.Axis << " pixel " << i
                                 << ", " << j;
        }
      }
    }
  }
  lumen::test::ReportMeasured("nearest MIP/MinIP/average, worst |error|", worst);
}

// Trilinear interpolation along lattice-aligned rays reads only the column under the ray. One
// column holds a 4-voxel plateau at the maximum and one at the minimum, so any sample lattice
// finer than 3 voxels meets both; steps dividing the voxel put segment ends on voxel centres,
// where the midpoint rule is exact for the piecewise-linear field: the average is the
// trapezoidal mean. int16 data, so the integer classification tables are used.
TEST(RayCastProjection, LinearProjectionsAlongLatticeLinesAreExact)
{
  const int line[20] = { 300, 250, 410, 520, 900, 900, 900, 900, 640, 80, -300, -300, -300, -300,
    -120, 15, 230, 199, 77, 150 };
  auto volume = lumen::scenes::MakeVolume({ { 6, 5, 20 } }, { { 0.5, 0.5, 1.2 } }, { { 0, 0, 0 } },
    VTK_SHORT, [&line](int i, int j, int k) { return (i == 2 && j == 3) ? line[k] : 100.0; });
  RayCastScene scene(volume);
  const LinearClassification tf{ -300.0, 900.0 };
  tf.Apply(scene);
  const AxisView view = AxisViews[0];
  // Looking along −z with view-up +y, pixel (i, j) is column (i, j); a 0.5 mm grid in-plane.
  const auto size = FrameColumns(scene, view);
  ASSERT_EQ(ColumnOf(scene, 2, 3, size)[0], 2);
  ASSERT_EQ(ColumnOf(scene, 2, 3, size)[1], 3);
  double worst = 0.0;
  for (double steps : { 0.37, 1.0, 0.5, 2.9 })
  {
    scene.Mapper->SetSampleDistance(steps * 1.2);
    const bool dividesVoxel = steps == 1.0 || steps == 0.5;
    for (int blend : { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND,
           vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, vtkVolumeMapper::AVERAGE_INTENSITY_BLEND })
    {
      if (blend == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND && !dividesVoxel)
      {
        continue;
      }
      scene.Mapper->SetBlendMode(blend);
      const auto image = scene.Render(size[0], size[1]);
      double max, min, mean, expected[4];
      ColumnProjections(volume, { { 2, 3, 0 } }, 2, max, min, mean);
      ASSERT_EQ(max, 900.0);
      ASSERT_EQ(min, -300.0);
      tf.Expected(blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ? max
          : blend == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND       ? min
                                                                    : mean,
        expected);
      double error = WorstPixelError(image.At(2, 3), expected);
      // Every other column is the constant background.
      double background[4];
      tf.Expected(100.0, background);
      for (int j = 1; j + 1 < size[1]; ++j)
      {
        for (int i = 1; i + 1 < size[0]; ++i)
        {
          if (i != 2 || j != 3)
          {
            error = std::max(error, WorstPixelError(image.At(i, j), background));
          }
        }
      }
      worst = std::max(worst, error);
      EXPECT_LT(error, 1e-5) << "blend " << blend << " step " << steps << " voxels "
                             << image.At(2, 3)[0] << " " << image.At(2, 3)[3] << " exp "
                             << expected[0] << " " << expected[3] << " bg " << image.At(0, 0)[3]
                             << " " << background[3];
    }
  }
  lumen::test::ReportMeasured("linear MIP/MinIP/average on lattice lines, worst |error|", worst);
}

namespace
{
// The distance |x − c| in mm on a 41³ grid of 0.5 mm voxels, c at the centre voxel.
vtkSmartPointer<vtkImageData> DistanceField()
{
  return lumen::scenes::MakeVolume({ { 41, 41, 41 } }, { { 0.5, 0.5, 0.5 } }, { { 0, 0, 0 } },
    VTK_FLOAT,
    [](int i, int j, int k)
    {
      return 0.5 *
        std::sqrt((i - 20.0) * (i - 20.0) + (j - 20.0) * (j - 20.0) + (k - 20.0) * (k - 20.0));
    });
}

const Vec3 SphereCentre = { { 10.0, 10.0, 10.0 } };

struct SphereView
{
  Vec3 Direction;
  Vec3 Up;
};
const SphereView SphereViews[] = {
  { { { 0, 0, -1 } }, { { 0, 1, 0 } } },
  { { { 1.0, 0.7, -0.4 } }, { { 0, 0, 1 } } },
  { { { -0.3, -1.0, 0.9 } }, { { 1, 0, 0 } } },
};

// Distance of pixel (i, j)'s ray from the sphere's centre, in mm.
double RayDistance(RayCastScene& scene, int i, int j, int size)
{
  const Vec3 p = scene.PixelCentre(i, j, size, size);
  double d[3];
  scene.Renderer->GetActiveCamera()->GetDirectionOfProjection(d);
  double w[3] = { p[0] - SphereCentre[0], p[1] - SphereCentre[1], p[2] - SphereCentre[2] };
  const double along = w[0] * d[0] + w[1] * d[1] + w[2] * d[2];
  for (int a = 0; a < 3; ++a)
  {
    w[a] -= along * d[a];
  }
  return std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
}
}

// The first hit of the iso-value R on the distance field is the sphere of radius R: every ray
// passing more than 0.05 voxel inside the silhouette hits, every ray more than 0.05 voxel outside
// misses, and the number of pixels hit is that of a disc of radius R ± 0.05 voxel on the same
// pixel lattice (the silhouette radius in pixels), for several R and view directions.
// (Trilinear interpolation of the convex distance field moves the surface inwards by at most
// h²/(4R), below 0.03 voxel for these radii.)
TEST(RayCastProjection, IsoSurfaceSilhouetteOfSphere)
{
  auto volume = DistanceField();
  RayCastScene scene(volume);
  scene.Opacity->AddPoint(0.0, 1.0);
  scene.Opacity->AddPoint(20.0, 1.0);
  scene.Color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  scene.Color->AddRGBPoint(20.0, 1.0, 1.0, 1.0);
  scene.Mapper->SetBlendMode(vtkVolumeMapper::ISOSURFACE_BLEND);
  scene.Mapper->SetSampleDistance(0.125); // a quarter voxel
  const double voxel = 0.5, tolerance = 0.05 * voxel;
  const int size = 96;
  double outermostHit = -1e9, innermostMiss = 1e9, worstRadius = 0.0;
  for (double radius : { 4.65, 6.3, 8.1 })
  {
    scene.Property->GetIsoSurfaceValues()->SetValue(0, radius);
    for (const SphereView& view : SphereViews)
    {
      scene.LookParallel(SphereCentre, view.Direction, view.Up, 1.15 * 8.1);
      const auto image = scene.Render(size, size);
      ASSERT_EQ(lumen::test::CheckPremultiplied(image), "");
      std::vector<double> distances;
      size_t hits = 0;
      for (int j = 0; j < size; ++j)
      {
        for (int i = 0; i < size; ++i)
        {
          const double rho = RayDistance(scene, i, j, size);
          distances.push_back(rho);
          const bool hit = image.At(i, j)[3] > 0.5f;
          hits += hit;
          if (hit)
          {
            outermostHit = std::max(outermostHit, (rho - radius) / voxel);
          }
          else
          {
            innermostMiss = std::min(innermostMiss, (rho - radius) / voxel);
          }
          EXPECT_FALSE(rho < radius - tolerance && !hit)
            << "R " << radius << ": missed the ray " << (radius - rho) / voxel << " voxel inside";
          EXPECT_FALSE(rho > radius + tolerance && hit)
            << "R " << radius << ": hit the ray " << (rho - radius) / voxel << " voxel outside";
        }
      }
      // A disc holding exactly the `hits` nearest pixel centres has a radius between the
      // hits-th and the (hits + 1)-th smallest distance.
      ASSERT_GT(hits, 0u);
      ASSERT_LT(hits, distances.size());
      std::sort(distances.begin(), distances.end());
      const double lo = distances[hits - 1], hi = distances[hits];
      EXPECT_GE(hi, radius - tolerance) << "silhouette radius in pixels, R " << radius;
      EXPECT_LE(lo, radius + tolerance) << "silhouette radius in pixels, R " << radius;
      const double off = std::max({ 0.0, radius - hi, lo - radius });
      worstRadius = std::max(worstRadius, off / voxel);
    }
  }
  lumen::test::ReportMeasured("iso sphere, silhouette radius off R by (voxels)", worstRadius);
  lumen::test::ReportMeasured("iso sphere, outermost hit at rho - R (voxels)", outermostHit);
  lumen::test::ReportMeasured("iso sphere, innermost miss at rho - R (voxels)", innermostMiss);
}

// With one headlight, ambient 0, diffuse 1 and no specular term, the shaded first hit is
// n·l = cos θ = √(1 − ρ²/R²) at distance ρ from the silhouette's centre; the normal comes from the
// field's gradient at the hit, so this checks the hit position and the gradient together.
TEST(RayCastProjection, IsoSurfaceShadingIsLambertian)
{
  auto volume = DistanceField();
  RayCastScene scene(volume);
  scene.Opacity->AddPoint(0.0, 1.0);
  scene.Opacity->AddPoint(20.0, 1.0);
  scene.Color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  scene.Color->AddRGBPoint(20.0, 1.0, 1.0, 1.0);
  scene.Property->ShadeOn();
  scene.Property->SetAmbient(0.0);
  scene.Property->SetDiffuse(1.0);
  scene.Property->SetSpecular(0.0);
  scene.Mapper->SetBlendMode(vtkVolumeMapper::ISOSURFACE_BLEND);
  scene.Mapper->SetSampleDistance(0.125);
  const double radius = 7.3;
  scene.Property->GetIsoSurfaceValues()->SetValue(0, radius);
  const int size = 48;
  double worst = 0.0;
  for (const SphereView& view : SphereViews)
  {
    scene.LookParallel(SphereCentre, view.Direction, view.Up, 1.1 * radius);
    const auto image = scene.Render(size, size);
    for (int j = 0; j < size; ++j)
    {
      for (int i = 0; i < size; ++i)
      {
        const double rho = RayDistance(scene, i, j, size);
        if (rho < 0.9 * radius)
        {
          const double expected = std::sqrt(1.0 - rho * rho / (radius * radius));
          const double error = std::abs(image.At(i, j)[0] - expected);
          worst = std::max(worst, error);
          EXPECT_LT(error, 0.01) << "pixel " << i << ", " << j << " rho " << rho;
        }
      }
    }
  }
  lumen::test::ReportMeasured("iso sphere Lambert shading, worst |error| within 0.9 R", worst);
}
