#include "lumenSegmentTransferFunction.h"

#include <algorithm>
#include <cmath>

lumen::OpacityRamp lumen::OpacityRampOf(const Preset& preset)
{
  OpacityRamp ramp;
  const auto& points = preset.Opacity;
  if (points.empty())
  {
    return ramp;
  }
  ramp.Peak = 0.0;
  for (const OpacityPoint& p : points)
  {
    ramp.Peak = std::max(ramp.Peak, p.Alpha);
  }
  std::size_t first = 0;
  while (first < points.size() && points[first].Alpha <= 0.0)
  {
    ++first;
  }
  if (first == points.size())
  {
    ramp.Lower = points.front().Value;
    ramp.Upper = points.back().Value;
    return ramp;
  }
  ramp.Lower = points[first == 0 ? 0 : first - 1].Value;
  ramp.Upper = points.back().Value;
  for (const OpacityPoint& p : points)
  {
    if (p.Alpha >= ramp.Peak)
    {
      ramp.Upper = p.Value;
      break;
    }
  }
  return ramp;
}

void lumen::SetOpacityRamp(Preset& preset, const OpacityRamp& ramp)
{
  const double lower = ramp.Lower;
  double upper = ramp.Upper;
  if (!(upper > lower))
  {
    upper = lower + std::max(1e-6, 1e-6 * std::abs(lower));
  }
  const double peak = std::clamp(ramp.Peak, 0.0, 1.0);
  preset.Opacity = { { lower, 0.0 }, { upper, peak } };
}

void lumen::SetPeakOpacity(Preset& preset, double peak)
{
  peak = std::clamp(peak, 0.0, 1.0);
  double highest = 0.0;
  for (const OpacityPoint& p : preset.Opacity)
  {
    highest = std::max(highest, p.Alpha);
  }
  for (OpacityPoint& p : preset.Opacity)
  {
    p.Alpha = highest > 0.0 ? p.Alpha * peak / highest : peak;
  }
}

void lumen::SetUniformColor(Preset& preset, const std::array<double, 3>& color)
{
  double lower = 0.0, upper = 1.0;
  if (!preset.Color.empty())
  {
    lower = preset.Color.front().Value;
    upper = preset.Color.back().Value;
  }
  if (!(upper > lower))
  {
    upper = lower + 1.0;
  }
  preset.Color = { { lower, color[0], color[1], color[2] },
    { upper, color[0], color[1], color[2] } };
}

lumen::Preset lumen::DefaultSegmentFunction(
  double low, double high, const std::array<double, 3>& color)
{
  if (!(high > low))
  {
    high = low + 1.0;
  }
  Preset preset;
  preset.Color = { { low, color[0], color[1], color[2] }, { high, color[0], color[1], color[2] } };
  SetOpacityRamp(preset, { low + 0.2 * (high - low), high, 0.8 });
  preset.Shade = true;
  return preset;
}

std::array<double, 3> lumen::DefaultSegmentColor(int n)
{
  // HSV with s = 0.75, v = 0.95 at hue n * 0.618 (mod 1).
  const double hue = std::fmod(0.618034 * n, 1.0) * 6.0;
  const int sector = static_cast<int>(hue) % 6;
  const double f = hue - std::floor(hue);
  const double v = 0.95, p = v * 0.25, q = v * (1 - 0.75 * f), t = v * (1 - 0.75 * (1 - f));
  switch (sector)
  {
    case 0:
      return { { v, t, p } };
    case 1:
      return { { q, v, p } };
    case 2:
      return { { p, v, t } };
    case 3:
      return { { p, q, v } };
    case 4:
      return { { t, p, v } };
    default:
      return { { v, p, q } };
  }
}

bool lumen::HasUniformColor(const Preset& preset)
{
  for (const auto& p : preset.Color)
  {
    const auto& first = preset.Color.front();
    if (p.R != first.R || p.G != first.G || p.B != first.B)
    {
      return false;
    }
  }
  return true;
}

void lumen::SetSegmentColor(Segment& segment, const std::array<double, 3>& color)
{
  segment.Color = color;
  if (HasUniformColor(segment.TransferFunction))
  {
    SetUniformColor(segment.TransferFunction, color);
  }
}
