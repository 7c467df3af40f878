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
