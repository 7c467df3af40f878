#include "lumenLabelTestScenes.h"

#include <algorithm>
#include <cmath>
#include <string>

vtkSmartPointer<vtkImageData> lumen::test::LabelRampVolume()
{
  constexpr int n = LabelSceneSize;
  return MakeVolume({ { n, n, n } }, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } }, VTK_SHORT,
    [](int i, int j, int k)
    { return 100.0 + 4.0 * i + 2.0 * j + k + 30.0 * std::sin(0.4 * i) * std::cos(0.3 * k); });
}

double lumen::test::VoxelDistance(double i, double j, double k, const Vec3& c)
{
  return std::sqrt((i - c[0]) * (i - c[0]) + (j - c[1]) * (j - c[1]) + (k - c[2]) * (k - c[2]));
}

vtkSmartPointer<vtkImageData> lumen::test::TwoBalls(int first, int second, int type)
{
  constexpr int n = LabelSceneSize;
  const Vec3 a{ { 11.0, 16.0, 15.0 } }, b{ { 20.0, 15.5, 16.5 } };
  return MakeVolume({ { n, n, n } }, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } }, type,
    [&](int i, int j, int k)
    {
      const double da = VoxelDistance(i, j, k, a), db = VoxelDistance(i, j, k, b);
      if (std::min(da, db) > 7.0)
      {
        return 0.0;
      }
      return static_cast<double>(da <= db ? first : second);
    });
}

lumen::Preset lumen::test::LabelRampPreset(double peak, bool shade)
{
  Preset p;
  p.Name = "test";
  p.Color = { { 100, 0.2, 0.4, 0.9 }, { 250, 0.9, 0.5, 0.1 } };
  p.Opacity = { { 100, 0.0 }, { 250, peak } };
  p.Shade = shade;
  p.InterpolationMode = Interpolation::Linear;
  return p;
}

lumen::Preset lumen::test::TransparentPreset()
{
  Preset p = LabelRampPreset(0.0, false);
  p.Opacity = { { 0, 0.0 }, { 1000, 0.0 } };
  return p;
}

lumen::Segment lumen::test::MakeSegment(
  std::uint16_t id, const Preset& transferFunction, bool visible)
{
  Segment s;
  s.Id = id;
  s.Name = "segment " + std::to_string(id);
  s.Visible = visible;
  s.TransferFunction = transferFunction;
  return s;
}

lumen::test::BallError lumen::test::MeasureBall(int width, int height,
  const std::function<double(int, int)>& opacity, double pixelsPerVoxel, double radius,
  double alpha, double band)
{
  double edge = 0.0, disk = 0.0;
  int edgeCount = 0, diskCount = 0;
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const double x = (i + 0.5 - width / 2.0) / pixelsPerVoxel;
      const double y = (j + 0.5 - height / 2.0) / pixelsPerVoxel;
      const double r = std::sqrt(x * x + y * y);
      if (r > radius + band)
      {
        continue;
      }
      const double chord = r < radius ? 2.0 * std::sqrt(radius * radius - r * r) : 0.0;
      const double e = opacity(i, j) - (1.0 - std::pow(1.0 - alpha, chord));
      disk += e * e;
      ++diskCount;
      if (std::abs(r - radius) <= band)
      {
        edge += e * e;
        ++edgeCount;
      }
    }
  }
  return { std::sqrt(edge / std::max(edgeCount, 1)), std::sqrt(disk / std::max(diskCount, 1)) };
}
