#include "lumenPreset.h"

#include "lumenError.h"
#include "lumenTextFile.h"

#include <vtk_jsoncpp.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <set>
#include <sstream>

namespace
{
struct NamedBlend
{
  const char* Name;
  lumen::BlendMode Mode;
};
const NamedBlend BlendNames[] = { { "composite", lumen::BlendMode::Composite },
  { "mip", lumen::BlendMode::MaximumIntensity }, { "minip", lumen::BlendMode::MinimumIntensity },
  { "average", lumen::BlendMode::AverageIntensity }, { "additive", lumen::BlendMode::Additive },
  { "isosurface", lumen::BlendMode::IsoSurface } };

struct NamedInterpolation
{
  const char* Name;
  lumen::Interpolation Mode;
};
const NamedInterpolation InterpolationNames[] = { { "nearest", lumen::Interpolation::Nearest },
  { "linear", lumen::Interpolation::Linear }, { "cubic", lumen::Interpolation::Cubic } };

class Parser
{
public:
  explicit Parser(std::string source)
    : Source(std::move(source))
  {
  }

  [[noreturn]] void Fail(const std::string& where, const std::string& what) const
  {
    throw lumen::Error("preset " + this->Source + ": " + where + ": " + what);
  }

  double Number(const Json::Value& v, const std::string& where, double lo, double hi) const
  {
    if (!v.isNumeric())
    {
      this->Fail(where, "expected a number");
    }
    const double x = v.asDouble();
    if (!std::isfinite(x) || x < lo || x > hi)
    {
      std::ostringstream os;
      os << "value " << x << " is outside [" << lo << ", " << hi << "]";
      this->Fail(where, os.str());
    }
    return x;
  }

  std::vector<double> Tuple(
    const Json::Value& v, const std::string& where, Json::ArrayIndex size) const
  {
    if (!v.isArray() || v.size() != size)
    {
      this->Fail(where, "expected an array of " + std::to_string(size) + " numbers");
    }
    std::vector<double> out;
    for (Json::ArrayIndex i = 0; i < size; ++i)
    {
      out.push_back(this->Number(v[i], where + "[" + std::to_string(i) + "]", -1e300, 1e300));
    }
    return out;
  }

  // A list of at most `maximum` control points [value, c1, ..., cN] with values strictly
  // increasing and the components in [0, 1].
  std::vector<std::vector<double>> Points(
    const Json::Value& v, const std::string& key, Json::ArrayIndex size, std::size_t maximum) const
  {
    if (!v.isArray() || v.empty())
    {
      this->Fail(key, "expected a non-empty array of control points");
    }
    if (v.size() > maximum)
    {
      this->Fail(key,
        std::to_string(v.size()) + " control points; a transfer function takes at most " +
          std::to_string(maximum));
    }
    std::vector<std::vector<double>> points;
    for (Json::ArrayIndex i = 0; i < v.size(); ++i)
    {
      const std::string where = key + "[" + std::to_string(i) + "]";
      auto p = this->Tuple(v[i], where, size);
      for (size_t c = 1; c < p.size(); ++c)
      {
        if (p[c] < 0.0 || p[c] > 1.0)
        {
          std::ostringstream os;
          os << "component " << p[c] << " is outside [0, 1]";
          this->Fail(where, os.str());
        }
      }
      if (!points.empty() && !(p[0] > points.back()[0]))
      {
        this->Fail(where, "control point values must increase strictly");
      }
      points.push_back(p);
    }
    return points;
  }

  // Fails on a top-level key that no preset has.
  void CheckKnownKeys(const Json::Value& root) const
  {
    static const std::set<std::string> known = { "name", "description", "color", "opacity",
      "gradient_opacity", "transfer_function_2d", "scalar_opacity_unit_distance", "shade",
      "ambient", "diffuse", "specular", "specular_power", "interpolation", "blend", "iso_contour" };
    for (const auto& key : root.getMemberNames())
    {
      if (!known.count(key))
      {
        this->Fail("key '" + key + "'", "unknown key");
      }
    }
  }

  // The optional string `key` into `out`.
  void Text(const Json::Value& root, const char* key, std::string& out) const
  {
    if (root.isMember(key))
    {
      if (!root[key].isString())
      {
        this->Fail(key, "expected a string");
      }
      out = root[key].asString();
    }
  }

  // The 1D transfer functions: colour and opacity (required), gradient opacity (optional).
  void TransferFunctions(const Json::Value& root, lumen::Preset& preset) const
  {
    if (!root.isMember("color"))
    {
      this->Fail("color", "missing (a preset needs colour and opacity control points)");
    }
    if (!root.isMember("opacity"))
    {
      this->Fail("opacity", "missing (a preset needs colour and opacity control points)");
    }
    for (const auto& c : this->Points(root["color"], "color", 4, lumen::MaximumColorPoints))
    {
      preset.Color.push_back({ c[0], c[1], c[2], c[3] });
    }
    for (const auto& o : this->Points(root["opacity"], "opacity", 2, lumen::MaximumOpacityPoints))
    {
      preset.Opacity.push_back({ o[0], o[1] });
    }
    if (root.isMember("gradient_opacity"))
    {
      for (const auto& o :
        this->Points(root["gradient_opacity"], "gradient_opacity", 2, lumen::MaximumOpacityPoints))
      {
        if (o[0] < 0.0)
        {
          this->Fail("gradient_opacity", "gradient magnitudes must not be negative");
        }
        preset.GradientOpacity.push_back({ o[0], o[1] });
      }
    }
  }

  // Fails unless the object `v` at `where` has exactly the keys `keys`; `prefix` + key names a
  // missing one.
  void ExactKeys(const Json::Value& v, const std::string& where, const std::string& prefix,
    std::initializer_list<const char*> keys) const
  {
    for (const auto& key : v.getMemberNames())
    {
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; }))
      {
        this->Fail(where + ".'" + key + "'", "unknown key");
      }
    }
    for (const char* key : keys)
    {
      if (!v.isMember(key))
      {
        this->Fail(prefix + key, "missing");
      }
    }
  }

  // One region of the 2D transfer function, at `where`.
  lumen::TransferFunction2DRegion Region(const Json::Value& r, const std::string& where) const
  {
    if (!r.isObject())
    {
      this->Fail(where, "expected an object with value, gradient, color and opacity");
    }
    this->ExactKeys(r, where, where + ".", { "value", "gradient", "color", "opacity" });
    const auto value = this->Tuple(r["value"], where + ".value", 2);
    const auto gradient = this->Tuple(r["gradient"], where + ".gradient", 2);
    const auto color = this->Tuple(r["color"], where + ".color", 3);
    const double alpha = this->Number(r["opacity"], where + ".opacity", 0.0, 1.0);
    if (!(value[0] < value[1]) || !(gradient[0] < gradient[1]) || gradient[0] < 0.0)
    {
      this->Fail(where, "ranges must be [low, high] with low < high and gradients >= 0");
    }
    for (double c : color)
    {
      if (c < 0.0 || c > 1.0)
      {
        this->Fail(where + ".color", "components must lie in [0, 1]");
      }
    }
    return { value[0], value[1], gradient[0], gradient[1], color[0], color[1], color[2], alpha };
  }

  // The optional 2D transfer function: a non-empty list of regions.
  void TransferFunction2D(const Json::Value& root, lumen::Preset& preset) const
  {
    if (!root.isMember("transfer_function_2d"))
    {
      return;
    }
    const Json::Value& regions = root["transfer_function_2d"];
    if (!regions.isArray() || regions.empty())
    {
      this->Fail("transfer_function_2d", "expected a non-empty array of regions");
    }
    if (regions.size() > lumen::MaximumTransferFunction2DRegions)
    {
      this->Fail("transfer_function_2d",
        std::to_string(regions.size()) + " regions; a 2D transfer function takes at most " +
          std::to_string(lumen::MaximumTransferFunction2DRegions));
    }
    for (Json::ArrayIndex i = 0; i < regions.size(); ++i)
    {
      preset.TransferFunction2D.push_back(
        this->Region(regions[i], "transfer_function_2d[" + std::to_string(i) + "]"));
    }
  }

  // The optional Levoy iso-contour opacity.
  void IsoContour(const Json::Value& root, lumen::Preset& preset) const
  {
    if (!root.isMember("iso_contour"))
    {
      return;
    }
    const Json::Value& c = root["iso_contour"];
    if (!c.isObject())
    {
      this->Fail("iso_contour", "expected an object with value, opacity and radius");
    }
    this->ExactKeys(c, "iso_contour", "iso_contour.", { "value", "opacity", "radius" });
    preset.IsoContour =
      lumen::IsoContourSettings{ this->Number(c["value"], "iso_contour.value", -1e300, 1e300),
        this->Number(c["opacity"], "iso_contour.opacity", 0.0, 1.0),
        this->Number(c["radius"], "iso_contour.radius", 1e-9, 1e9) };
  }

  // The optional number `key` in [lo, hi] into `out`.
  void OptionalNumber(
    const Json::Value& root, const char* key, double lo, double hi, double& out) const
  {
    if (root.isMember(key))
    {
      out = this->Number(root[key], key, lo, hi);
    }
  }

  // The optional unit distance, shading and lighting coefficients.
  void Shading(const Json::Value& root, lumen::Preset& preset) const
  {
    this->OptionalNumber(
      root, "scalar_opacity_unit_distance", 1e-6, 1e6, preset.ScalarOpacityUnitDistance);
    if (root.isMember("shade"))
    {
      if (!root["shade"].isBool())
      {
        this->Fail("shade", "expected true or false");
      }
      preset.Shade = root["shade"].asBool();
    }
    this->OptionalNumber(root, "ambient", 0.0, 1.0, preset.Ambient);
    this->OptionalNumber(root, "diffuse", 0.0, 1.0, preset.Diffuse);
    this->OptionalNumber(root, "specular", 0.0, 1.0, preset.Specular);
    this->OptionalNumber(root, "specular_power", 0.0, 128.0, preset.SpecularPower);
  }

  // The optional interpolation and blend modes, by name.
  void Modes(const Json::Value& root, lumen::Preset& preset) const
  {
    if (root.isMember("interpolation"))
    {
      lumen::Interpolation mode;
      if (!root["interpolation"].isString() ||
        !lumen::FromString(root["interpolation"].asString(), mode))
      {
        this->Fail("interpolation", "expected \"nearest\", \"linear\" or \"cubic\"");
      }
      preset.InterpolationMode = mode;
    }
    if (root.isMember("blend"))
    {
      lumen::BlendMode mode;
      if (!root["blend"].isString() || !lumen::FromString(root["blend"].asString(), mode))
      {
        this->Fail("blend", "expected composite, mip, minip, average, additive or isosurface");
      }
      preset.Blend = mode;
    }
  }

  std::string Source;
};

// Parses `json` strictly into an object; malformed JSON is an error with jsoncpp's location.
// jsoncpp throws (rather than reports) past its stack limit of 1000 levels: that too becomes an
// error naming the source.
Json::Value ReadJson(const std::string& json, const std::string& source, const Parser& p)
{
  if (json.size() > lumen::MaximumPresetBytes)
  {
    p.Fail("text",
      std::to_string(json.size()) + " bytes, over the " +
        lumen::DescribeBytes(lumen::MaximumPresetBytes) + " limit of a preset");
  }
  Json::CharReaderBuilder builder;
  Json::CharReaderBuilder::strictMode(&builder.settings_);
  std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
  Json::Value root;
  std::string errors;
  bool parsed = false;
  try
  {
    parsed = reader->parse(json.data(), json.data() + json.size(), &root, &errors);
  }
  catch (const Json::Exception& e)
  {
    const std::string what = e.what();
    throw lumen::Error("preset " + source + ": malformed JSON: " + what +
      (what.find("stackLimit") != std::string::npos ? " (nested deeper than 1000 levels)" : ""));
  }
  if (!parsed)
  {
    // jsoncpp reports "* Line 3, Column 5\n  Missing ',' ...": keep its first two lines.
    std::istringstream lines(errors);
    std::string first, second;
    std::getline(lines, first);
    std::getline(lines, second);
    auto trim = [](std::string s)
    {
      const auto b = s.find_first_not_of(" *");
      return b == std::string::npos ? std::string() : s.substr(b);
    };
    throw lumen::Error(
      "preset " + source + ": malformed JSON: " + trim(first) + ": " + trim(second));
  }
  if (!root.isObject())
  {
    p.Fail("top level", "expected a JSON object");
  }
  return root;
}
}

const char* lumen::ToString(BlendMode mode)
{
  for (const auto& b : BlendNames)
  {
    if (b.Mode == mode)
    {
      return b.Name;
    }
  }
  return "unknown";
}

const char* lumen::ToString(Interpolation mode)
{
  for (const auto& i : InterpolationNames)
  {
    if (i.Mode == mode)
    {
      return i.Name;
    }
  }
  return "unknown";
}

bool lumen::FromString(const std::string& text, BlendMode& mode)
{
  for (const auto& b : BlendNames)
  {
    if (text == b.Name)
    {
      mode = b.Mode;
      return true;
    }
  }
  return false;
}

bool lumen::FromString(const std::string& text, Interpolation& mode)
{
  for (const auto& i : InterpolationNames)
  {
    if (text == i.Name)
    {
      mode = i.Mode;
      return true;
    }
  }
  return false;
}

lumen::Preset lumen::ParsePreset(const std::string& json, const std::string& source)
{
  const Parser p(source);
  const Json::Value root = ReadJson(json, source, p);
  Preset preset;
  try
  {
    p.CheckKnownKeys(root);
    p.Text(root, "name", preset.Name);
    p.Text(root, "description", preset.Description);
    p.TransferFunctions(root, preset);
    p.TransferFunction2D(root, preset);
    p.IsoContour(root, preset);
    p.Shading(root, preset);
    p.Modes(root, preset);
  }
  catch (const Json::Exception& e)
  {
    // The checks ask jsoncpp for a type before each conversion; should one still throw, it is
    // this preset's error.
    p.Fail("value", e.what());
  }
  return preset;
}

lumen::Preset lumen::ReadPresetFile(const std::string& path)
{
  return ParsePreset(ReadTextFile(path, "preset", MaximumPresetBytes), path);
}

std::string lumen::WritePreset(const Preset& preset)
{
  Json::Value root(Json::objectValue);
  root["name"] = preset.Name;
  if (!preset.Description.empty())
  {
    root["description"] = preset.Description;
  }
  auto& color = root["color"] = Json::Value(Json::arrayValue);
  for (const auto& c : preset.Color)
  {
    Json::Value point(Json::arrayValue);
    point.append(c.Value);
    point.append(c.R);
    point.append(c.G);
    point.append(c.B);
    color.append(point);
  }
  auto opacityList = [](const std::vector<OpacityPoint>& points)
  {
    Json::Value list(Json::arrayValue);
    for (const auto& o : points)
    {
      Json::Value point(Json::arrayValue);
      point.append(o.Value);
      point.append(o.Alpha);
      list.append(point);
    }
    return list;
  };
  root["opacity"] = opacityList(preset.Opacity);
  if (!preset.GradientOpacity.empty())
  {
    root["gradient_opacity"] = opacityList(preset.GradientOpacity);
  }
  if (!preset.TransferFunction2D.empty())
  {
    auto& regions = root["transfer_function_2d"] = Json::Value(Json::arrayValue);
    for (const auto& r : preset.TransferFunction2D)
    {
      Json::Value region(Json::objectValue);
      region["value"].append(r.ValueMin);
      region["value"].append(r.ValueMax);
      region["gradient"].append(r.GradientMin);
      region["gradient"].append(r.GradientMax);
      region["color"].append(r.R);
      region["color"].append(r.G);
      region["color"].append(r.B);
      region["opacity"] = r.Alpha;
      regions.append(region);
    }
  }
  if (preset.IsoContour)
  {
    root["iso_contour"]["value"] = preset.IsoContour->Value;
    root["iso_contour"]["opacity"] = preset.IsoContour->Opacity;
    root["iso_contour"]["radius"] = preset.IsoContour->Radius;
  }
  root["scalar_opacity_unit_distance"] = preset.ScalarOpacityUnitDistance;
  root["shade"] = preset.Shade;
  root["ambient"] = preset.Ambient;
  root["diffuse"] = preset.Diffuse;
  root["specular"] = preset.Specular;
  root["specular_power"] = preset.SpecularPower;
  if (preset.InterpolationMode)
  {
    root["interpolation"] = ToString(*preset.InterpolationMode);
  }
  if (preset.Blend)
  {
    root["blend"] = ToString(*preset.Blend);
  }
  Json::StreamWriterBuilder writer;
  writer["indentation"] = "  ";
  writer["precision"] = 17;
  return Json::writeString(writer, root) + "\n";
}
