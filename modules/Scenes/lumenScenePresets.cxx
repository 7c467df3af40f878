#include "lumenScenePresets.h"

lumen::Preset lumen::scenes::PhantomMinIPPreset()
{
  return ParsePreset(R"({ "name": "minip-test",
    "color": [[-200, 0, 0, 0], [120, 1, 1, 1]], "opacity": [[-600, 0], [-400, 1]],
    "interpolation": "linear", "blend": "minip" })",
    "minip-test");
}

lumen::Preset lumen::scenes::PhantomAveragePreset()
{
  return ParsePreset(R"({ "name": "average-test",
    "color": [[-700, 0, 0, 0], [-100, 1, 1, 1]], "opacity": [[-950, 0], [-800, 1]],
    "interpolation": "linear", "blend": "average" })",
    "average-test");
}

lumen::Preset lumen::scenes::PhantomAdditivePreset()
{
  return ParsePreset(R"({ "name": "additive-test",
    "color": [[150, 0.8, 0.2, 0.1], [400, 1, 0.9, 0.8], [3071, 1, 1, 1]],
    "opacity": [[150, 0], [350, 0.03], [1000, 0.015], [3071, 0.02]],
    "interpolation": "linear", "blend": "additive" })",
    "additive-test");
}

lumen::Preset lumen::scenes::SteepShellPreset(bool shade)
{
  Preset p;
  p.Name = "shell";
  p.Color = { { 90, 1, 0.8, 0.5 }, { 110, 0.5, 0.8, 1 } };
  p.Opacity = { { 96, 0 }, { 100, 0.9 }, { 104, 0 } };
  p.InterpolationMode = Interpolation::Linear;
  p.Shade = shade;
  return p;
}

lumen::Preset lumen::scenes::ConstantPreset(
  double lo, double hi, double alpha, double r, double g, double b)
{
  Preset p;
  p.Name = "constant-test";
  p.Color = { { lo, r, g, b }, { hi, r, g, b } };
  p.Opacity = { { lo - 1e-3, 0.0 }, { lo, alpha }, { hi, alpha }, { hi + 1e-3, 0.0 } };
  p.InterpolationMode = Interpolation::Linear;
  p.Shade = false;
  return p;
}
