// Morphology against shapes whose result is known: a voxel dilated into the ball or box of the
// radius (anisotropic spacing), cubes eroded into cubes, and balls and shapes against brute
// force over the structuring element; fill holes on shells.
#include "lumenError.h"
#include "lumenMorphology.h"
#include "lumenSceneVolumes.h"
#include "lumenVoxelValues.h"

#include <vtkImageData.h>

#include <gtest/gtest.h>

#include <cmath>

using lumen::scenes::Hash01;
using lumen::scenes::MakeVolume;
using lumen::test::Foreground;

namespace
{
const std::array<double, 3> Aniso{ { 0.6, 0.9, 1.5 } };

std::vector<std::uint8_t> Grid(
  const std::array<int, 3>& n, const std::function<bool(int, int, int)>& f)
{
  std::vector<std::uint8_t> m;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        m.push_back(f(i, j, k));
  return m;
}

vtkSmartPointer<vtkImageData> Mask(const std::array<int, 3>& n, const std::array<double, 3>& s,
  const std::function<bool(int, int, int)>& f)
{
  return MakeVolume(
    n, s, VTK_UNSIGNED_CHAR, [&](int i, int j, int k) { return f(i, j, k) ? 1 : 0; });
}

// Brute-force ball dilation: some foreground voxel centre within r mm (inside the image).
std::vector<std::uint8_t> BruteDilate(const std::vector<std::uint8_t>& m,
  const std::array<int, 3>& n, const std::array<double, 3>& s, double r)
{
  const int w[3] = { int(r / s[0]) + 1, int(r / s[1]) + 1, int(r / s[2]) + 1 };
  std::vector<std::uint8_t> out(m.size(), 0);
  auto at = [&](int i, int j, int k) { return (std::size_t(k) * n[1] + j) * n[0] + i; };
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (int c = -w[2]; c <= w[2] && !out[at(i, j, k)]; ++c)
          for (int b = -w[1]; b <= w[1] && !out[at(i, j, k)]; ++b)
            for (int a = -w[0]; a <= w[0]; ++a)
            {
              const int x = i + a, y = j + b, z = k + c;
              if (x < 0 || y < 0 || z < 0 || x >= n[0] || y >= n[1] || z >= n[2])
                continue;
              const double d2 = a * a * s[0] * s[0] + b * b * s[1] * s[1] + c * c * s[2] * s[2];
              if (d2 <= r * r + 1e-9 && m[at(x, y, z)])
              {
                out[at(i, j, k)] = 1;
                break;
              }
            }
  return out;
}

std::vector<std::uint8_t> Inverted(std::vector<std::uint8_t> m)
{
  for (auto& v : m)
    v = !v;
  return m;
}

std::vector<std::uint8_t> BruteErode(const std::vector<std::uint8_t>& m,
  const std::array<int, 3>& n, const std::array<double, 3>& s, double r)
{
  return Inverted(BruteDilate(Inverted(m), n, s, r));
}

// An irregular shape: a ball, a slab and noise.
bool Shape(int i, int j, int k)
{
  const double x = i - 10, y = j - 9, z = k - 6;
  return x * x + y * y * 0.8 + z * z * 2 <= 40 || (j == 3 && i > 2 && i < 15) ||
    Hash01(i, j, k) < 0.04;
}
}

TEST(Morphology, DilatingAVoxelGivesTheBallOfTheRadius)
{
  const std::array<int, 3> n{ { 21, 15, 11 } };
  auto image = Mask(n, Aniso, [](int i, int j, int k) { return i == 10 && j == 7 && k == 5; });
  const double r = 2.75; // no voxel centre lies exactly on the sphere
  auto out = lumen::Morphology(
    image, lumen::MorphologyOperation::Dilate, lumen::StructuringElement::Ball, r);
  EXPECT_EQ(Foreground(out),
    Grid(n,
      [&](int i, int j, int k)
      {
        const double x = (i - 10) * Aniso[0], y = (j - 7) * Aniso[1], z = (k - 5) * Aniso[2];
        return x * x + y * y + z * z <= r * r;
      }));
}

TEST(Morphology, DilatingAVoxelGivesTheBoxOfTheRadius)
{
  const std::array<int, 3> n{ { 21, 15, 11 } };
  auto image = Mask(n, Aniso, [](int i, int j, int k) { return i == 10 && j == 7 && k == 5; });
  auto out = lumen::Morphology(
    image, lumen::MorphologyOperation::Dilate, lumen::StructuringElement::Box, 3.0, -1, 5);
  // floor(3 / 0.6) = 5, floor(3 / 0.9) = 3, floor(3 / 1.5) = 2 voxels either side.
  EXPECT_EQ(Foreground(out),
    Grid(n,
      [](int i, int j, int k)
      { return std::abs(i - 10) <= 5 && std::abs(j - 7) <= 3 && std::abs(k - 5) <= 2; }));
  EXPECT_EQ(out->GetScalarComponentAsDouble(10, 7, 5, 0), 5.0);
}

TEST(Morphology, ErodingACubeByABoxGivesTheSmallerCube)
{
  const std::array<int, 3> n{ { 20, 20, 20 } };
  auto image = Mask(n, { { 1, 1, 1 } },
    [](int i, int j, int k)
    { return i >= 3 && i <= 15 && j >= 4 && j <= 14 && k >= 2 && k <= 16; });
  auto out = lumen::Morphology(
    image, lumen::MorphologyOperation::Erode, lumen::StructuringElement::Box, 2.0);
  EXPECT_EQ(Foreground(out),
    Grid(n,
      [](int i, int j, int k)
      { return i >= 5 && i <= 13 && j >= 6 && j <= 12 && k >= 4 && k <= 14; }));
}

TEST(Morphology, BallOperationsMatchBruteForce)
{
  const std::array<int, 3> n{ { 21, 19, 13 } };
  const auto shape = Grid(n, Shape);
  auto image = Mask(n, Aniso, Shape);
  const double r = 1.9;
  const auto dilated = BruteDilate(shape, n, Aniso, r);
  const auto eroded = BruteErode(shape, n, Aniso, r);
  using Op = lumen::MorphologyOperation;
  const auto ball = lumen::StructuringElement::Ball;
  EXPECT_EQ(Foreground(lumen::Morphology(image, Op::Dilate, ball, r)), dilated);
  EXPECT_EQ(Foreground(lumen::Morphology(image, Op::Erode, ball, r)), eroded);
  EXPECT_EQ(
    Foreground(lumen::Morphology(image, Op::Open, ball, r)), BruteDilate(eroded, n, Aniso, r));
  EXPECT_EQ(
    Foreground(lumen::Morphology(image, Op::Close, ball, r)), BruteErode(dilated, n, Aniso, r));
}

TEST(Morphology, ZeroRadiusIsTheIdentityAndLabelsSelect)
{
  const std::array<int, 3> n{ { 12, 12, 12 } };
  auto labels = MakeVolume(n, { { 1, 1, 1 } }, VTK_UNSIGNED_SHORT,
    [](int i, int, int) { return i < 4 ? 0
                            : i < 8    ? 3
                                       : 300; });
  auto same = lumen::Morphology(
    labels, lumen::MorphologyOperation::Dilate, lumen::StructuringElement::Ball, 0.0, 300);
  EXPECT_EQ(Foreground(same), Grid(n, [](int i, int, int) { return i >= 8; }));
}

TEST(Morphology, FillHolesFillsEnclosedCavitiesOnly)
{
  const std::array<int, 3> n{ { 24, 24, 24 } };
  auto shell = [](int i, int j, int k)
  {
    const double d2 = (i - 11.5) * (i - 11.5) + (j - 11.5) * (j - 11.5) + (k - 11.5) * (k - 11.5);
    return d2 <= 81 && d2 > 36;
  };
  auto filled = lumen::FillHoles(Mask(n, { { 1, 1, 1 } }, shell));
  EXPECT_EQ(Foreground(filled),
    Grid(n,
      [](int i, int j, int k) {
        return (i - 11.5) * (i - 11.5) + (j - 11.5) * (j - 11.5) + (k - 11.5) * (k - 11.5) <= 81;
      }));
  // A hole through the shell (a channel along i to the border) keeps the cavity open.
  auto pierced = [&](int i, int j, int k)
  { return shell(i, j, k) && !(j == 11 && k == 11 && i > 11); };
  EXPECT_EQ(Foreground(lumen::FillHoles(Mask(n, { { 1, 1, 1 } }, pierced))), Grid(n, pierced));
}

TEST(Morphology, BadParametersAreErrors)
{
  auto mask = Mask({ { 5, 5, 5 } }, { { 1, 1, 1 } }, [](int, int, int) { return true; });
  using Op = lumen::MorphologyOperation;
  const auto ball = lumen::StructuringElement::Ball;
  EXPECT_THROW(lumen::Morphology(mask, Op::Dilate, ball, -1), lumen::Error);
  EXPECT_THROW(lumen::Morphology(mask, Op::Dilate, ball, std::nan("")), lumen::Error);
  EXPECT_THROW(lumen::Morphology(mask, Op::Dilate, ball, 1, -1, 0), lumen::Error);
  auto real =
    lumen::scenes::ConstantVolume({ { 5, 5, 5 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } }, VTK_FLOAT, 1);
  EXPECT_THROW(lumen::Morphology(real, Op::Dilate, ball, 1), lumen::Error); // not a label map
  EXPECT_THROW(lumen::FillHoles(real), lumen::Error);
}
