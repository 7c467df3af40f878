#include "lumenSegmentTable.h"

#include "lumenError.h"
#include "lumenTextFile.h"

#include <vtk_jsoncpp.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <vector>

namespace
{
// The preset keys that classify a sample; the others are the scene's.
const std::set<std::string> TransferFunctionKeys = { "color", "opacity", "gradient_opacity",
  "scalar_opacity_unit_distance", "shade" };

[[noreturn]] void Fail(const std::string& source, const std::string& where, const std::string& what)
{
  throw lumen::Error("segments " + source + ": " + where + ": " + what);
}

// Strict JSON; jsoncpp throws (rather than reports) past its stack limit of 1000 levels, which
// becomes an error naming the source as well.
Json::Value ParseJson(const std::string& text, const std::string& source)
{
  if (text.size() > lumen::MaximumSegmentTableBytes)
  {
    Fail(source, "text",
      std::to_string(text.size()) + " bytes, over the " +
        lumen::DescribeBytes(lumen::MaximumSegmentTableBytes) + " limit of a segment table");
  }
  Json::CharReaderBuilder builder;
  Json::CharReaderBuilder::strictMode(&builder.settings_);
  std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
  Json::Value root;
  std::string errors;
  bool parsed = false;
  try
  {
    parsed = reader->parse(text.data(), text.data() + text.size(), &root, &errors);
  }
  catch (const Json::Exception& e)
  {
    const std::string what = e.what();
    Fail(source, "malformed JSON",
      what +
        (what.find("stackLimit") != std::string::npos ? " (nested deeper than 1000 levels)" : ""));
  }
  if (!parsed)
  {
    std::string line = errors.substr(0, errors.find('\n'));
    const auto b = line.find_first_not_of(" *");
    Fail(source, "malformed JSON", b == std::string::npos ? errors : line.substr(b));
  }
  return root;
}

std::string Compact(const Json::Value& value)
{
  Json::StreamWriterBuilder writer;
  writer["indentation"] = "";
  writer["precision"] = 17;
  return Json::writeString(writer, value);
}

lumen::Segment ParseSegment(
  const Json::Value& v, const std::string& where, const std::string& source)
{
  if (!v.isObject())
  {
    Fail(source, where, "expected an object with id, name, color, visible and transfer_function");
  }
  static const std::set<std::string> known = { "id", "name", "color", "visible",
    "transfer_function" };
  for (const auto& key : v.getMemberNames())
  {
    if (!known.count(key))
    {
      Fail(source, where + ".'" + key + "'", "unknown key");
    }
  }
  lumen::Segment segment;
  if (!v.isMember("id") || !v["id"].isIntegral())
  {
    Fail(source, where + ".id", "expected an integer label in 1..65535");
  }
  const Json::LargestInt id = v["id"].asLargestInt();
  if (id < 1 || id > 65535)
  {
    Fail(source, where + ".id", std::to_string(id) + " is outside 1..65535");
  }
  segment.Id = static_cast<std::uint16_t>(id);
  if (v.isMember("name"))
  {
    if (!v["name"].isString())
    {
      Fail(source, where + ".name", "expected a string");
    }
    segment.Name = v["name"].asString();
  }
  if (v.isMember("color"))
  {
    const Json::Value& c = v["color"];
    if (!c.isArray() || c.size() != 3)
    {
      Fail(source, where + ".color", "expected [r, g, b] with components in [0, 1]");
    }
    for (Json::ArrayIndex i = 0; i < 3; ++i)
    {
      if (!c[i].isNumeric() || !(c[i].asDouble() >= 0.0 && c[i].asDouble() <= 1.0))
      {
        Fail(source, where + ".color", "expected [r, g, b] with components in [0, 1]");
      }
      segment.Color[i] = c[i].asDouble();
    }
  }
  if (v.isMember("visible"))
  {
    if (!v["visible"].isBool())
    {
      Fail(source, where + ".visible", "expected true or false");
    }
    segment.Visible = v["visible"].asBool();
  }
  if (!v.isMember("transfer_function"))
  {
    Fail(source, where + ".transfer_function", "missing");
  }
  const Json::Value& tf = v["transfer_function"];
  if (!tf.isObject())
  {
    Fail(source, where + ".transfer_function", "expected an object in the preset format");
  }
  for (const auto& key : tf.getMemberNames())
  {
    if (!TransferFunctionKeys.count(key))
    {
      Fail(source, where + ".transfer_function.'" + key + "'",
        "unknown key (a segment's transfer function takes color, opacity, gradient_opacity, "
        "scalar_opacity_unit_distance and shade)");
    }
  }
  // The preset parser checks the points and values with the presets' own rules.
  segment.TransferFunction =
    lumen::ParsePreset(Compact(tf), source + " " + where + ".transfer_function");
  return segment;
}

lumen::SegmentTable ParseTable(const Json::Value& root, const std::string& source)
{
  using lumen::Segment;
  using lumen::SegmentTable;
  if (!root.isObject())
  {
    Fail(source, "top level", "expected a JSON object");
  }
  for (const auto& key : root.getMemberNames())
  {
    if (key != "name" && key != "description" && key != "segments")
    {
      Fail(source, "key '" + key + "'", "unknown key");
    }
  }
  SegmentTable table;
  for (const char* key : { "name", "description" })
  {
    if (root.isMember(key))
    {
      if (!root[key].isString())
      {
        Fail(source, key, "expected a string");
      }
      (std::string(key) == "name" ? table.Name : table.Description) = root[key].asString();
    }
  }
  if (!root.isMember("segments") || !root["segments"].isArray())
  {
    Fail(source, "segments", "expected an array of segments");
  }
  const Json::Value& segments = root["segments"];
  if (segments.size() > 65535)
  {
    Fail(source, "segments",
      std::to_string(segments.size()) + " segments; ids are unique in 1..65535");
  }
  std::vector<bool> seen(65536, false); // a linear Find per segment would be quadratic
  table.Segments.reserve(segments.size());
  for (Json::ArrayIndex i = 0; i < segments.size(); ++i)
  {
    const std::string where = "segments[" + std::to_string(i) + "]";
    Segment segment = ParseSegment(segments[i], where, source);
    if (seen[segment.Id])
    {
      Fail(source, where + ".id", "label " + std::to_string(segment.Id) + " appears twice");
    }
    seen[segment.Id] = true;
    table.Segments.push_back(std::move(segment));
  }
  return table;
}
}

const lumen::Segment* lumen::SegmentTable::Find(std::uint16_t id) const
{
  for (const auto& s : this->Segments)
  {
    if (s.Id == id)
    {
      return &s;
    }
  }
  return nullptr;
}

lumen::Segment* lumen::SegmentTable::Find(std::uint16_t id)
{
  return const_cast<Segment*>(static_cast<const SegmentTable*>(this)->Find(id));
}

lumen::SegmentTable lumen::ParseSegmentTable(const std::string& json, const std::string& source)
{
  const Json::Value root = ParseJson(json, source);
  try
  {
    return ParseTable(root, source);
  }
  catch (const Json::Exception& e)
  {
    // Every conversion is preceded by a type check; should jsoncpp still throw, it is this
    // table's error.
    Fail(source, "value", e.what());
  }
}

lumen::SegmentTable lumen::ReadSegmentTableFile(const std::string& path)
{
  return ParseSegmentTable(ReadTextFile(path, "segments", MaximumSegmentTableBytes), path);
}

std::string lumen::WriteSegmentTable(const SegmentTable& table)
{
  Json::Value root(Json::objectValue);
  if (!table.Name.empty())
  {
    root["name"] = table.Name;
  }
  if (!table.Description.empty())
  {
    root["description"] = table.Description;
  }
  Json::Value& segments = root["segments"] = Json::Value(Json::arrayValue);
  for (const auto& s : table.Segments)
  {
    Json::Value segment(Json::objectValue);
    segment["id"] = static_cast<Json::UInt>(s.Id);
    segment["name"] = s.Name;
    for (double c : s.Color)
    {
      segment["color"].append(c);
    }
    segment["visible"] = s.Visible;
    // The preset writer's text, without the keys that are the scene's.
    Json::Value tf = ParseJson(WritePreset(s.TransferFunction), "(written)");
    for (const auto& key : tf.getMemberNames())
    {
      if (!TransferFunctionKeys.count(key))
      {
        tf.removeMember(key);
      }
    }
    segment["transfer_function"] = tf;
    segments.append(segment);
  }
  Json::StreamWriterBuilder writer;
  writer["indentation"] = "  ";
  writer["precision"] = 17;
  return Json::writeString(writer, root) + "\n";
}

void lumen::WriteSegmentTableFile(const SegmentTable& table, const std::string& path)
{
  std::ofstream out(path, std::ios::binary);
  out << WriteSegmentTable(table);
  out.close();
  if (!out)
  {
    throw lumen::Error("segments " + path + ": cannot write the file");
  }
}
