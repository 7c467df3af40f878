// The ray caster places voxels where the direction matrix puts them in world space.
#include "lumenRayCastTestScene.h"

#include <gtest/gtest.h>

#include <vtkMatrix3x3.h>

namespace
{
// Centre of mass (in pixels) of the alpha of an image.
std::array<double, 2> Centroid(const lumen::test::RGBAImage& image)
{
  double sx = 0, sy = 0, s = 0;
  for (int j = 0; j < image.Height; ++j)
  {
    for (int i = 0; i < image.Width; ++i)
    {
      const double a = image.At(i, j)[3];
      sx += a * i;
      sy += a * j;
      s += a;
    }
  }
  return { { sx / s, sy / s } };
}

// A 32³ volume, 1 mm voxels, with a bright cube in its +i, +j corner.
vtkSmartPointer<vtkImageData> Corner()
{
  return lumen::scenes::MakeVolume({ { 32, 32, 32 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } }, VTK_FLOAT,
    [](int i, int j, int) { return (i >= 20 && i < 28 && j >= 20 && j < 28) ? 1.0 : 0.0; });
}

lumen::test::RGBAImage Render(vtkImageData* volume, const lumen::test::Vec3& focal)
{
  lumen::test::RayCastScene scene(volume);
  scene.Color->AddRGBPoint(0, 1, 1, 1);
  scene.Color->AddRGBPoint(1, 1, 1, 1);
  scene.Opacity->AddPoint(0, 0);
  scene.Opacity->AddPoint(1, 0.5);
  scene.LookParallel(focal, { { 0, 0, -1 } }, { { 0, 1, 0 } }, 40.0);
  return scene.Render(64, 64);
}
}

TEST(RayCastDirection, AMirroredDirectionMirrorsTheImage)
{
  auto plain = Corner();
  const auto a = Centroid(Render(plain, { { 0, 0, 15.5 } }));
  // Identity: the cube is at world x, y in [20, 27], right of and above the focal point.
  EXPECT_GT(a[0], 32);
  EXPECT_GT(a[1], 32);

  auto mirrored = Corner();
  const double d[9] = { -1, 0, 0, 0, -1, 0, 0, 0, 1 };
  mirrored->SetDirectionMatrix(d);
  const auto b = Centroid(Render(mirrored, { { 0, 0, 15.5 } }));
  // Mirrored about the origin in x and y: the cube is left of and below the focal point, at the
  // mirrored pixel position.
  EXPECT_NEAR(b[0], 63 - a[0], 0.05);
  EXPECT_NEAR(b[1], 63 - a[1], 0.05);
}

TEST(RayCastDirection, ARotatedDirectionRotatesTheImage)
{
  auto rotated = Corner();
  const double quarter[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 }; // i -> +y, j -> -x
  rotated->SetDirectionMatrix(quarter);
  const auto a = Centroid(Render(Corner(), { { 0, 0, 15.5 } }));
  const auto b = Centroid(Render(rotated, { { 0, 0, 15.5 } }));
  // World x = −j, y = i: the centroid (x, y) of the plain image becomes (−y, x).
  EXPECT_NEAR(b[0] - 31.5, -(a[1] - 31.5), 0.05);
  EXPECT_NEAR(b[1] - 31.5, a[0] - 31.5, 0.05);
}
