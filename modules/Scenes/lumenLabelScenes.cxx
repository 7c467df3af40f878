#include "lumenLabelScenes.h"

#include <algorithm>
#include <cmath>
#include <string>

vtkSmartPointer<vtkImageData> lumen::scenes::LabelRampVolume()
{
  constexpr int n = LabelSceneSize;
  return MakeVolume({ { n, n, n } }, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } }, VTK_SHORT,
    [](int i, int j, int k)
    { return 100.0 + 4.0 * i + 2.0 * j + k + 30.0 * std::sin(0.4 * i) * std::cos(0.3 * k); });
}

vtkSmartPointer<vtkImageData> lumen::scenes::TwoBalls(int first, int second, int type)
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

lumen::scenes::BallLabelScene lumen::scenes::MakeBallLabelScene()
{
  constexpr int n = LabelSceneSize;
  BallLabelScene scene;
  scene.Volume =
    ConstantVolume({ { n, n, n } }, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } }, VTK_SHORT, 200.0);
  const Vec3 centre = scene.Centre;
  const double radius = scene.Radius;
  scene.Labels =
    MakeVolume({ { n, n, n } }, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } }, VTK_UNSIGNED_CHAR,
      [&](int i, int j, int k) { return VoxelDistance(i, j, k, centre) <= radius ? 1.0 : 0.0; });
  return scene;
}

lumen::Preset lumen::scenes::LabelRampPreset(double peak, bool shade)
{
  Preset p;
  p.Name = "test";
  p.Color = { { 100, 0.2, 0.4, 0.9 }, { 250, 0.9, 0.5, 0.1 } };
  p.Opacity = { { 100, 0.0 }, { 250, peak } };
  p.Shade = shade;
  p.InterpolationMode = Interpolation::Linear;
  return p;
}

lumen::Preset lumen::scenes::TransparentPreset()
{
  Preset p = LabelRampPreset(0.0, false);
  p.Opacity = { { 0, 0.0 }, { 1000, 0.0 } };
  return p;
}

lumen::Segment lumen::scenes::MakeSegment(
  std::uint16_t id, const Preset& transferFunction, bool visible)
{
  Segment s;
  s.Id = id;
  s.Name = "segment " + std::to_string(id);
  s.Visible = visible;
  s.TransferFunction = transferFunction;
  return s;
}

lumen::SegmentTable lumen::scenes::EveryIdTable(const std::vector<Segment>& kept)
{
  SegmentTable table;
  table.Segments.reserve(65535);
  for (int id = 1; id <= 65535; ++id)
  {
    const auto own =
      std::find_if(kept.begin(), kept.end(), [id](const Segment& s) { return s.Id == id; });
    table.Segments.push_back(own != kept.end()
        ? *own
        : MakeSegment(static_cast<std::uint16_t>(id), LabelRampPreset(0.9, true)));
  }
  return table;
}
