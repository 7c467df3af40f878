#include "lumenRenderSettings.h"

const char* lumen::ToString(Classification mode)
{
  return mode == Classification::Pre ? "pre" : "post";
}

const char* lumen::ToString(GradientMode mode)
{
  return mode == GradientMode::Central ? "central" : "forward";
}

bool lumen::FromString(const std::string& text, Classification& mode)
{
  if (text == "pre" || text == "post")
  {
    mode = text == "pre" ? Classification::Pre : Classification::Post;
    return true;
  }
  return false;
}

bool lumen::FromString(const std::string& text, GradientMode& mode)
{
  if (text == "central" || text == "forward")
  {
    mode = text == "central" ? GradientMode::Central : GradientMode::Forward;
    return true;
  }
  return false;
}

lumen::Preset lumen::EffectivePreset(const Preset& preset, const RenderSettings& settings)
{
  Preset effective = preset;
  if (settings.Blend)
  {
    effective.Blend = settings.Blend;
  }
  if (settings.InterpolationMode)
  {
    effective.InterpolationMode = settings.InterpolationMode;
  }
  if (settings.Shade)
  {
    effective.Shade = *settings.Shade;
  }
  return effective;
}
