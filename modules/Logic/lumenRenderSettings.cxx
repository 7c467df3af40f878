#include "lumenRenderSettings.h"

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
