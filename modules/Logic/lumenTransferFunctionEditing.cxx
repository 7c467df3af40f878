#include "lumenTransferFunctionEditing.h"

#include "lumenError.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
using lumen::TransferFunctionCurve;
namespace Editing = lumen::TransferFunctionEditing;

const char* Name(TransferFunctionCurve curve)
{
  switch (curve)
  {
    case TransferFunctionCurve::Opacity:
      return "opacity";
    case TransferFunctionCurve::GradientOpacity:
      return "gradient opacity";
    case TransferFunctionCurve::Color:
      break;
  }
  return "colour";
}

void RequireFinite(double x, const char* what)
{
  if (!std::isfinite(x))
  {
    throw lumen::Error(std::string("transfer function edit: the ") + what + " is not finite");
  }
}

std::vector<lumen::OpacityPoint>& OpacityList(lumen::Preset& preset, TransferFunctionCurve curve)
{
  switch (curve)
  {
    case TransferFunctionCurve::Opacity:
      return preset.Opacity;
    case TransferFunctionCurve::GradientOpacity:
      return preset.GradientOpacity;
    case TransferFunctionCurve::Color:
      break;
  }
  throw lumen::Error("transfer function edit: the colour curve has no opacity points");
}

const std::vector<lumen::OpacityPoint>& OpacityList(
  const lumen::Preset& preset, TransferFunctionCurve curve)
{
  return OpacityList(const_cast<lumen::Preset&>(preset), curve);
}

template <typename Point>
void RequireIndex(const std::vector<Point>& points, std::size_t index, TransferFunctionCurve curve)
{
  if (index >= points.size())
  {
    throw lumen::Error("transfer function edit: no " + std::string(Name(curve)) + " point " +
      std::to_string(index) + " (the curve has " + std::to_string(points.size()) + ")");
  }
}

// Inserts keeping the values sorted; a point at exactly that value is replaced.
template <typename Point>
std::size_t Insert(std::vector<Point>& points, const Point& point)
{
  const auto at = std::lower_bound(points.begin(), points.end(), point.Value,
    [](const Point& p, double value) { return p.Value < value; });
  const auto index = static_cast<std::size_t>(at - points.begin());
  if (at != points.end() && at->Value == point.Value)
  {
    *at = point;
  }
  else
  {
    points.insert(at, point);
  }
  return index;
}

// `value` clamped strictly between the neighbours of point `index` (and >= floor).
template <typename Point>
double ClampBetweenNeighbours(
  const std::vector<Point>& points, std::size_t index, double value, double floor)
{
  double lo = floor, hi = HUGE_VAL;
  if (index > 0)
  {
    const double prev = points[index - 1].Value;
    lo = std::max(lo, prev + Editing::MinimumGap(prev, value));
  }
  if (index + 1 < points.size())
  {
    const double next = points[index + 1].Value;
    hi = next - Editing::MinimumGap(next, value);
  }
  if (lo > hi)
  {
    return points[index].Value; // neighbours closer than two gaps: it stays where it is
  }
  return std::clamp(value, lo, hi);
}

double Clamp01(double x)
{
  return std::clamp(x, 0.0, 1.0);
}

double Floor(TransferFunctionCurve curve)
{
  return curve == TransferFunctionCurve::GradientOpacity ? 0.0 : -HUGE_VAL;
}

template <typename Point>
double Interpolate(const std::vector<Point>& points, double value, double (*get)(const Point&))
{
  if (value <= points.front().Value)
  {
    return get(points.front());
  }
  if (value >= points.back().Value)
  {
    return get(points.back());
  }
  const auto after = std::upper_bound(
    points.begin(), points.end(), value, [](double v, const Point& p) { return v < p.Value; });
  const Point& b = *after;
  const Point& a = *(after - 1);
  const double t = (value - a.Value) / (b.Value - a.Value);
  return get(a) + t * (get(b) - get(a));
}
}

double lumen::TransferFunctionEditing::MinimumGap(double a, double b)
{
  return 1e-6 * std::max({ 1.0, std::abs(a), std::abs(b) });
}

std::size_t lumen::TransferFunctionEditing::PointCount(
  const Preset& preset, TransferFunctionCurve curve)
{
  return curve == TransferFunctionCurve::Color ? preset.Color.size()
                                               : OpacityList(preset, curve).size();
}

std::size_t lumen::TransferFunctionEditing::MinimumPointCount(TransferFunctionCurve curve)
{
  return curve == TransferFunctionCurve::GradientOpacity ? 0 : MinimumPoints;
}

std::size_t lumen::TransferFunctionEditing::AddOpacityPoint(
  Preset& preset, TransferFunctionCurve curve, double value, double alpha)
{
  RequireFinite(value, "value");
  RequireFinite(alpha, "alpha");
  std::vector<OpacityPoint>& points = OpacityList(preset, curve);
  return Insert(points, OpacityPoint{ std::max(value, Floor(curve)), Clamp01(alpha) });
}

std::size_t lumen::TransferFunctionEditing::AddColorPoint(
  Preset& preset, double value, const std::array<double, 3>& rgb)
{
  RequireFinite(value, "value");
  for (double c : rgb)
  {
    RequireFinite(c, "colour component");
  }
  return Insert(
    preset.Color, ColorPoint{ value, Clamp01(rgb[0]), Clamp01(rgb[1]), Clamp01(rgb[2]) });
}

std::size_t lumen::TransferFunctionEditing::AddColorPoint(Preset& preset, double value)
{
  RequireFinite(value, "value");
  return AddColorPoint(preset, value, ColorAt(preset, value));
}

void lumen::TransferFunctionEditing::MoveOpacityPoint(
  Preset& preset, TransferFunctionCurve curve, std::size_t index, double value, double alpha)
{
  RequireFinite(value, "value");
  RequireFinite(alpha, "alpha");
  std::vector<OpacityPoint>& points = OpacityList(preset, curve);
  RequireIndex(points, index, curve);
  points[index].Value = ClampBetweenNeighbours(points, index, value, Floor(curve));
  points[index].Alpha = Clamp01(alpha);
}

void lumen::TransferFunctionEditing::MoveColorPoint(Preset& preset, std::size_t index, double value)
{
  RequireFinite(value, "value");
  RequireIndex(preset.Color, index, TransferFunctionCurve::Color);
  preset.Color[index].Value = ClampBetweenNeighbours(preset.Color, index, value, -HUGE_VAL);
}

void lumen::TransferFunctionEditing::SetPointColor(
  Preset& preset, std::size_t index, const std::array<double, 3>& rgb)
{
  for (double c : rgb)
  {
    RequireFinite(c, "colour component");
  }
  RequireIndex(preset.Color, index, TransferFunctionCurve::Color);
  ColorPoint& p = preset.Color[index];
  p.R = Clamp01(rgb[0]);
  p.G = Clamp01(rgb[1]);
  p.B = Clamp01(rgb[2]);
}

bool lumen::TransferFunctionEditing::RemovePoint(
  Preset& preset, TransferFunctionCurve curve, std::size_t index)
{
  if (curve == TransferFunctionCurve::Color)
  {
    RequireIndex(preset.Color, index, curve);
    if (preset.Color.size() <= MinimumPointCount(curve))
    {
      return false;
    }
    preset.Color.erase(preset.Color.begin() + static_cast<std::ptrdiff_t>(index));
    return true;
  }
  std::vector<OpacityPoint>& points = OpacityList(preset, curve);
  RequireIndex(points, index, curve);
  if (points.size() <= MinimumPointCount(curve))
  {
    return false;
  }
  points.erase(points.begin() + static_cast<std::ptrdiff_t>(index));
  return true;
}

std::optional<std::size_t> lumen::TransferFunctionEditing::PickOpacityPoint(const Preset& preset,
  TransferFunctionCurve curve, double value, double alpha, double valueTolerance,
  double alphaTolerance)
{
  if (!(valueTolerance > 0.0) || !(alphaTolerance > 0.0))
  {
    throw lumen::Error("transfer function pick: tolerances must be positive");
  }
  const std::vector<OpacityPoint>& points = OpacityList(preset, curve);
  std::optional<std::size_t> best;
  double bestDistance = 1.0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const double dv = (points[i].Value - value) / valueTolerance;
    const double da = (points[i].Alpha - alpha) / alphaTolerance;
    const double d = dv * dv + da * da;
    if (d <= bestDistance)
    {
      bestDistance = d;
      best = i;
    }
  }
  return best;
}

std::optional<std::size_t> lumen::TransferFunctionEditing::PickColorPoint(
  const Preset& preset, double value, double tolerance)
{
  if (!(tolerance > 0.0))
  {
    throw lumen::Error("transfer function pick: the tolerance must be positive");
  }
  std::optional<std::size_t> best;
  double bestDistance = tolerance;
  for (std::size_t i = 0; i < preset.Color.size(); ++i)
  {
    const double d = std::abs(preset.Color[i].Value - value);
    if (d <= bestDistance)
    {
      bestDistance = d;
      best = i;
    }
  }
  return best;
}

std::array<double, 3> lumen::TransferFunctionEditing::ColorAt(const Preset& preset, double value)
{
  if (preset.Color.empty())
  {
    return { { 1.0, 1.0, 1.0 } };
  }
  return { { Interpolate<ColorPoint>(preset.Color, value, [](const ColorPoint& p) { return p.R; }),
    Interpolate<ColorPoint>(preset.Color, value, [](const ColorPoint& p) { return p.G; }),
    Interpolate<ColorPoint>(preset.Color, value, [](const ColorPoint& p) { return p.B; }) } };
}

double lumen::TransferFunctionEditing::OpacityAt(
  const std::vector<OpacityPoint>& points, double value)
{
  if (points.empty())
  {
    return 1.0;
  }
  return Interpolate<OpacityPoint>(points, value, [](const OpacityPoint& p) { return p.Alpha; });
}
