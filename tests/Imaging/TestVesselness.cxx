// Vesselness (Frangi 1998): eigenvalues against known spectra; on synthetic tubes the response
// is largest on the axis and at the scale sqrt(2) σ nearest the radius; plates and blobs
// respond little.
#include "lumenError.h"
#include "lumenSceneVolumes.h"
#include "lumenVesselness.h"
#include "lumenVoxelValues.h"

#include <vtkImageData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using lumen::scenes::MakeVolume;
using lumen::test::Values;

namespace
{
const int N = 48;           // voxels across
const double Spacing = 0.5; // mm, isotropic in-plane
const double ZSpacing = 0.8;

// Fraction of voxel (i, j) inside a disc of radius r mm about the volume's axis (4×4 samples).
double DiscCoverage(int i, int j, double r)
{
  const double c = 0.5 * (N - 1);
  int inside = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
    {
      const double x = (i - c + (a + 0.5) / 4 - 0.5) * Spacing;
      const double y = (j - c + (b + 0.5) / 4 - 0.5) * Spacing;
      inside += x * x + y * y <= r * r;
    }
  return inside / 16.0;
}

// A bright tube (100 on 0) along z through the centre of an N × N × 16 volume; the border
// reflection makes it endless along z.
vtkSmartPointer<vtkImageData> Tube(double radius)
{
  return MakeVolume({ { N, N, 16 } }, { { Spacing, Spacing, ZSpacing } }, VTK_FLOAT,
    [radius](int i, int j, int) { return 100.0 * DiscCoverage(i, j, radius); });
}

std::vector<double> Scales()
{
  std::vector<double> s;
  for (double v = 0.5; v <= 4.01; v += 0.25)
    s.push_back(v);
  return s;
}

double At(vtkImageData* image, int i, int j, int k)
{
  return image->GetScalarComponentAsDouble(i, j, k, 0);
}
}

TEST(Vesselness, EigenvaluesOfARotatedDiagonalMatrix)
{
  // R diag(-7, 2, 0.5) Rᵀ with R a rotation by 30° about z then 40° about x.
  const double a = 30 * M_PI / 180, b = 40 * M_PI / 180;
  const double rz[3][3] = { { cos(a), -sin(a), 0 }, { sin(a), cos(a), 0 }, { 0, 0, 1 } };
  const double rx[3][3] = { { 1, 0, 0 }, { 0, cos(b), -sin(b) }, { 0, sin(b), cos(b) } };
  double r[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        r[i][j] += rx[i][k] * rz[k][j];
  const double d[3] = { -7, 2, 0.5 };
  double m[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        m[i][j] += r[i][k] * d[k] * r[j][k];
  const auto e =
    lumen::SymmetricEigenvaluesByMagnitude(m[0][0], m[1][1], m[2][2], m[0][1], m[0][2], m[1][2]);
  EXPECT_NEAR(e[0], 0.5, 1e-9);
  EXPECT_NEAR(e[1], 2, 1e-9);
  EXPECT_NEAR(e[2], -7, 1e-9);
  const auto diagonal = lumen::SymmetricEigenvaluesByMagnitude(3, -1, 2, 0, 0, 0);
  EXPECT_NEAR(diagonal[0], -1, 1e-12);
  EXPECT_NEAR(diagonal[1], 2, 1e-12);
  EXPECT_NEAR(diagonal[2], 3, 1e-12);
}

TEST(Vesselness, FrangiFormulaOnIdealSpectra)
{
  // An ideal line (0, -1, -1): R_A = 1, R_B = 0.
  const double line = lumen::FrangiVesselness({ { 0, -1, -1 } }, 0.5, 0.5, 1.0);
  EXPECT_NEAR(line, (1 - std::exp(-2.0)) * (1 - std::exp(-1.0)), 1e-12);
  // A blob (-1, -1, -1): R_B = 1.
  EXPECT_NEAR(lumen::FrangiVesselness({ { -1, -1, -1 } }, 0.5, 0.5, 1.0),
    (1 - std::exp(-2.0)) * std::exp(-2.0) * (1 - std::exp(-1.5)), 1e-12);
  // Dark tubes and saddles: 0.
  EXPECT_EQ(lumen::FrangiVesselness({ { 0, 1, 1 } }, 0.5, 0.5, 1.0), 0.0);
  EXPECT_EQ(lumen::FrangiVesselness({ { 0, -1, 1 } }, 0.5, 0.5, 1.0), 0.0);
}

TEST(Vesselness, LargestOnTheAxisAtTheScaleOfTheRadius)
{
  const auto scales = Scales();
  for (double radius : { 1.5, 2.5, 4.0 })
  {
    auto tube = Tube(radius);
    lumen::VesselnessParameters p;
    p.Scales = scales;
    p.C = 20;
    const auto v = lumen::Vesselness(tube, p);
    const int c = N / 2; // the axis lies between voxels N/2 - 1 and N/2
    const int k = 8;
    // The largest response of the middle slice lies on one of the four voxels around the axis.
    double best = -1;
    int bi = -1, bj = -1;
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i)
        if (At(v.Response, i, j, k) > best)
        {
          best = At(v.Response, i, j, k);
          bi = i;
          bj = j;
        }
    EXPECT_TRUE((bi == c || bi == c - 1) && (bj == c || bj == c - 1))
      << "radius " << radius << ": largest at " << bi << ", " << bj;
    EXPECT_GT(best, 0.5) << "radius " << radius;
    // It falls off across the tube: well inside the wall it is lower than on the axis.
    EXPECT_LT(At(v.Response, c + static_cast<int>(radius / Spacing), c, k), best);
    // The scale of the maximum on the axis: the one whose sqrt(2) σ is nearest the radius
    // (within one step of the scale list).
    const double sigma = At(v.Scale, c, c, k);
    double nearest = scales[0];
    for (double s : scales)
      if (std::abs(std::sqrt(2.0) * s - radius) < std::abs(std::sqrt(2.0) * nearest - radius))
        nearest = s;
    EXPECT_NEAR(sigma, nearest, 0.25 + 1e-9) << "radius " << radius;
  }
}

TEST(Vesselness, AnyDirectionAndAnisotropicSpacing)
{
  // A tube of radius 2 mm through the centre of a 40³ volume at 0.45 × 0.5 × 0.6 mm, along x,
  // along y, along z and along the diagonal (1, 1, 1), each voxel covered by 3³ samples. The
  // response on the axis is the same for every direction to within 10 %, and the scale is the
  // one nearest r / sqrt(2).
  const std::array<double, 3> spacing{ { 0.45, 0.5, 0.6 } };
  const double r = 2.0;
  std::vector<double> onAxis;
  for (const std::array<double, 3> d : { std::array<double, 3>{ { 1, 0, 0 } },
         std::array<double, 3>{ { 0, 1, 0 } }, std::array<double, 3>{ { 0, 0, 1 } },
         std::array<double, 3>{ { 1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 1 / std::sqrt(3.0) } } })
  {
    auto image = MakeVolume({ { 40, 40, 40 } }, spacing, VTK_FLOAT,
      [&](int i, int j, int k)
      {
        int inside = 0;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            for (int c = 0; c < 3; ++c)
            {
              const double p[3] = { (i - 19.5 + (a - 1) / 3.0) * spacing[0],
                (j - 19.5 + (b - 1) / 3.0) * spacing[1], (k - 19.5 + (c - 1) / 3.0) * spacing[2] };
              const double along = p[0] * d[0] + p[1] * d[1] + p[2] * d[2];
              const double q[3] = { p[0] - along * d[0], p[1] - along * d[1], p[2] - along * d[2] };
              inside += q[0] * q[0] + q[1] * q[1] + q[2] * q[2] <= r * r;
            }
        return 100.0 * inside / 27.0;
      });
    lumen::VesselnessParameters p;
    p.Scales = { 1.0, 1.4, 2.0 };
    p.C = 20;
    const auto v = lumen::Vesselness(image, p);
    // Voxel (20, 20, 20) lies half a voxel from the centre along each axis: on or beside the axis.
    onAxis.push_back(At(v.Response, 20, 20, 20));
    EXPECT_FLOAT_EQ(At(v.Scale, 20, 20, 20), 1.4) << d[0] << "," << d[1] << "," << d[2];
  }
  for (double value : onAxis)
  {
    EXPECT_GT(value, 0.5);
    EXPECT_NEAR(value, onAxis[2], 0.1 * onAxis[2]);
  }
}

TEST(Vesselness, PlatesAndBlobsRespondLittle)
{
  lumen::VesselnessParameters p;
  p.Scales = { 1.0, 1.5, 2.0 };
  p.C = 20;
  const double r = 2.0;
  const double tube = [&]
  {
    const auto v = lumen::Vesselness(Tube(r), p);
    return At(v.Response, N / 2, N / 2, 8);
  }();
  // A bright slab of thickness 2r across the volume (a plate).
  auto plate = MakeVolume({ { N, N, 16 } }, { { Spacing, Spacing, ZSpacing } }, VTK_FLOAT,
    [&](int i, int, int) { return std::abs((i - 0.5 * (N - 1)) * Spacing) <= r ? 100.0 : 0.0; });
  // A bright ball of radius 2r.
  auto blob = MakeVolume({ { N, N, 32 } }, { { Spacing, Spacing, Spacing } }, VTK_FLOAT,
    [&](int i, int j, int k)
    {
      const double x = (i - 0.5 * (N - 1)) * Spacing, y = (j - 0.5 * (N - 1)) * Spacing,
                   z = (k - 15.5) * Spacing;
      return x * x + y * y + z * z <= 4 * r * r ? 100.0 : 0.0;
    });
  // A plate has one large eigenvalue: R_A = 0 everywhere, so almost nothing anywhere.
  const auto onPlate = Values(lumen::Vesselness(plate, p).Response);
  EXPECT_LT(*std::max_element(onPlate.begin(), onPlate.end()), 0.05 * tube);
  // A blob has three equal ones at its centre: R_B = 1 gives at most exp(-2) = 0.135. (On the
  // shell where the radial profile inflects, λ1 crosses 0 and the two tangential eigenvalues
  // look like a tube's: Frangi's filter responds there, a known limit, see docs/segmentation.md.)
  const auto onBlob = lumen::Vesselness(blob, p);
  EXPECT_LT(At(onBlob.Response, N / 2, N / 2, 16), 0.2 * tube);
  EXPECT_LT(At(onBlob.Response, N / 2, N / 2, 16), std::exp(-2.0));
}

TEST(Vesselness, AutomaticCIsHalfTheLargestStructureness)
{
  auto tube = Tube(2.0);
  lumen::VesselnessParameters p;
  p.Scales = { 1.5 };
  const auto v = lumen::Vesselness(tube, p);
  // For a disc of contrast 100 the σ²-normalised eigenvalues across the axis are
  // -(100/2) (r²/σ²) exp(-r²/2σ²) each, -36.5 at r = 2, σ = 1.5: S = 51.7 on the axis, the
  // largest anywhere (a wall's σ² f'' peaks at 100 / sqrt(2πe) = 24), so c ≈ 25.8.
  EXPECT_GT(v.C, 22);
  EXPECT_LT(v.C, 30);
}

TEST(Vesselness, BadParametersAreErrors)
{
  auto tube = Tube(2.0);
  lumen::VesselnessParameters p;
  p.Scales = {};
  EXPECT_THROW(lumen::Vesselness(tube, p), lumen::Error);
  p.Scales = { 1, -2 };
  EXPECT_THROW(lumen::Vesselness(tube, p), lumen::Error);
  p.Scales = { 1 };
  p.Alpha = 0;
  EXPECT_THROW(lumen::Vesselness(tube, p), lumen::Error);
  p.Alpha = 0.5;
  p.C = -1;
  EXPECT_THROW(lumen::Vesselness(tube, p), lumen::Error);
  auto flat =
    lumen::scenes::ConstantVolume({ { 8, 8, 8 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } }, VTK_SHORT, 7);
  EXPECT_THROW(lumen::Vesselness(flat, {}), lumen::Error); // no automatic c for a constant image
}

TEST(Vesselness, AbsurdScalesAreNamedAsSuch)
{
  // Scales far below the voxels or beyond the volume used to end in "the image is constant".
  auto tube = Tube(2.0);
  const double smallest = std::min(Spacing, ZSpacing);
  const struct
  {
    double Scale;
    const char* Message;
  } cases[] = {
    { 1e-9, "vesselness: scale 1e-09 mm is absurd for voxels of " },
    { 0.09 * smallest, "mm is absurd for voxels of " },
    { 1e6, "vesselness: scale 1e+06 mm is absurd for a volume " },
  };
  for (const auto& c : cases)
  {
    lumen::VesselnessParameters p;
    p.Scales = { 1.0, c.Scale };
    std::string message;
    try
    {
      lumen::Vesselness(tube, p);
    }
    catch (const lumen::Error& e)
    {
      message = e.what();
    }
    EXPECT_NE(message.find(c.Message), std::string::npos) << c.Scale << ": " << message;
    EXPECT_EQ(message.find("constant"), std::string::npos) << message;
  }
}
