// The segment table and its JSON file (the --segments file).
#include "lumenTestSupport.h"

#include "lumenError.h"
#include "lumenSegmentTable.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace
{
const char* Example = R"({
  "name": "example", "description": "two segments",
  "segments": [
    {"id": 3, "name": "vessel", "color": [1, 0.25, 0.125], "visible": true,
     "transfer_function": {"color": [[0, 1, 0, 0], [400, 1, 0.5, 0.25]],
       "opacity": [[0, 0], [250, 0.5], [400, 0.875]], "gradient_opacity": [[0, 0.25], [100, 1]],
       "scalar_opacity_unit_distance": 2.5, "shade": true}},
    {"id": 65535, "name": "last", "visible": false,
     "transfer_function": {"color": [[0, 0, 0, 1]], "opacity": [[0, 0.125]]}}
  ]})";

void ExpectError(const std::string& json, const std::string& fragment)
{
  try
  {
    lumen::ParseSegmentTable(json, "t.json");
    ADD_FAILURE() << "no error for " << json;
  }
  catch (const lumen::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
      << e.what() << " (expected '" << fragment << "')";
  }
}

std::string WithSegment(const std::string& segment)
{
  return R"({"segments": [)" + segment + "]}";
}
}

TEST(SegmentTable, ParsesEveryField)
{
  const lumen::SegmentTable t = lumen::ParseSegmentTable(Example, "t.json");
  EXPECT_EQ(t.Name, "example");
  EXPECT_EQ(t.Description, "two segments");
  ASSERT_EQ(t.Segments.size(), 2u);
  const lumen::Segment& v = t.Segments[0];
  EXPECT_EQ(v.Id, 3);
  EXPECT_EQ(v.Name, "vessel");
  EXPECT_EQ(v.Color[1], 0.25);
  EXPECT_TRUE(v.Visible);
  ASSERT_EQ(v.TransferFunction.Color.size(), 2u);
  EXPECT_EQ(v.TransferFunction.Color[1].G, 0.5);
  ASSERT_EQ(v.TransferFunction.Opacity.size(), 3u);
  EXPECT_EQ(v.TransferFunction.Opacity[2].Alpha, 0.875);
  ASSERT_EQ(v.TransferFunction.GradientOpacity.size(), 2u);
  EXPECT_EQ(v.TransferFunction.ScalarOpacityUnitDistance, 2.5);
  EXPECT_TRUE(v.TransferFunction.Shade);
  const lumen::Segment& last = t.Segments[1];
  EXPECT_EQ(last.Id, 65535);
  EXPECT_FALSE(last.Visible);
  EXPECT_FALSE(last.TransferFunction.Shade); // the preset default
  EXPECT_EQ(last.Color[0], 1.0);             // the default colour
  EXPECT_EQ(t.Find(3), &t.Segments[0]);
  EXPECT_EQ(t.Find(4), nullptr);
}

TEST(SegmentTable, RoundTripsThroughJsonAndFiles)
{
  const lumen::SegmentTable a = lumen::ParseSegmentTable(Example, "t.json");
  const std::string text = lumen::WriteSegmentTable(a);
  const lumen::SegmentTable b = lumen::ParseSegmentTable(text, "written");
  EXPECT_EQ(lumen::WriteSegmentTable(b), text);
  ASSERT_EQ(b.Segments.size(), a.Segments.size());
  for (size_t i = 0; i < a.Segments.size(); ++i)
  {
    const auto& x = a.Segments[i];
    const auto& y = b.Segments[i];
    EXPECT_EQ(x.Id, y.Id);
    EXPECT_EQ(x.Name, y.Name);
    EXPECT_EQ(x.Color, y.Color);
    EXPECT_EQ(x.Visible, y.Visible);
    EXPECT_EQ(x.TransferFunction.Shade, y.TransferFunction.Shade);
    EXPECT_EQ(
      x.TransferFunction.ScalarOpacityUnitDistance, y.TransferFunction.ScalarOpacityUnitDistance);
    ASSERT_EQ(x.TransferFunction.Opacity.size(), y.TransferFunction.Opacity.size());
    for (size_t p = 0; p < x.TransferFunction.Opacity.size(); ++p)
    {
      EXPECT_EQ(x.TransferFunction.Opacity[p].Value, y.TransferFunction.Opacity[p].Value);
      EXPECT_EQ(x.TransferFunction.Opacity[p].Alpha, y.TransferFunction.Opacity[p].Alpha);
    }
    EXPECT_EQ(x.TransferFunction.GradientOpacity.size(), y.TransferFunction.GradientOpacity.size());
  }
  const std::string path =
    lumen::test::OutputDirectory() + "/" + lumen::test::CurrentTestName() + ".json";
  lumen::WriteSegmentTableFile(a, path);
  EXPECT_EQ(lumen::WriteSegmentTable(lumen::ReadSegmentTableFile(path)), text);
}

TEST(SegmentTable, RejectsUnknownKeysAndBadValues)
{
  const std::string tf = R"("transfer_function": {"color": [[0, 1, 1, 1]], "opacity": [[0, 1]]})";
  ExpectError(R"({"segments": [], "extra": 1})", "key 'extra': unknown key");
  ExpectError(R"({"name": "x"})", "segments: expected an array");
  ExpectError(WithSegment(R"({"id": 1, "colour": [1, 1, 1], )" + tf + "}"),
    "segments[0].'colour': unknown key");
  ExpectError(WithSegment(R"({"id": 0, )" + tf + "}"), "0 is outside 1..65535");
  ExpectError(WithSegment(R"({"id": 65536, )" + tf + "}"), "65536 is outside 1..65535");
  ExpectError(WithSegment(R"({"id": 1.5, )" + tf + "}"), "expected an integer label");
  ExpectError(WithSegment(R"({"id": 2, )" + tf + R"(}, {"id": 2, )" + tf + "}"),
    "segments[1].id: label 2 appears twice");
  ExpectError(WithSegment(R"({"id": 1, "color": [1, 2, 0], )" + tf + "}"), "segments[0].color");
  ExpectError(WithSegment(R"({"id": 1, "visible": 1, )" + tf + "}"), "expected true or false");
  ExpectError(WithSegment(R"({"id": 1})"), "segments[0].transfer_function: missing");
  // The preset format's rules hold inside, and keys that are the scene's are refused.
  ExpectError(WithSegment(R"({"id": 1, "transfer_function": {"color": [[0, 1, 1, 1]]}})"),
    "opacity: missing");
  ExpectError(WithSegment(R"({"id": 1, "transfer_function": {"color": [[0, 1, 1, 1]],
    "opacity": [[5, 1], [2, 0]]}})"),
    "must increase strictly");
  ExpectError(WithSegment(R"({"id": 1, "transfer_function": {"color": [[0, 1, 1, 1]],
    "opacity": [[0, 1]], "blend": "mip"}})"),
    "transfer_function.'blend': unknown key");
  ExpectError("{\"segments\": [", "malformed JSON");
}

TEST(SegmentTable, MissingFileIsAnError)
{
  try
  {
    lumen::ReadSegmentTableFile("/nonexistent/segments.json");
    ADD_FAILURE() << "no error";
  }
  catch (const lumen::Error& e)
  {
    EXPECT_NE(
      std::string(e.what()).find("/nonexistent/segments.json: cannot open"), std::string::npos)
      << e.what();
  }
}

// The shipped tables parse (lumen-render --segments resources/segments/NAME.json).
TEST(SegmentTable, ShippedTablesParse)
{
  for (const char* name : { "phantom-vessels", "phantom-bone" })
  {
    const auto t = lumen::ReadSegmentTableFile(
      std::string(LUMEN_SOURCE_DIR) + "/resources/segments/" + name + ".json");
    EXPECT_EQ(t.Name, name);
    EXPECT_EQ(t.Segments.size(), 4u) << name;
  }
}

// Bounded reads and parses (issue 16): regular files only, a size limit, every error naming the
// file, and tables up to the 65535 ids parsed in linear time.
namespace
{
std::string TablePath(const std::string& suffix)
{
  return lumen::test::OutputDirectory() + "/" + lumen::test::CurrentTestName() + "-" +
    std::to_string(::getpid()) + suffix;
}

std::string ReadError(const std::string& path)
{
  try
  {
    lumen::ReadSegmentTableFile(path);
  }
  catch (const lumen::Error& e)
  {
    return e.what();
  }
  return "";
}

// A table of segments 1..n, each with a two-point transfer function.
std::string ManySegments(int n)
{
  std::string text = R"({"segments": [)";
  for (int id = 1; id <= n; ++id)
  {
    text += std::string(id > 1 ? "," : "") + R"({"id": )" + std::to_string(id) +
      R"(, "transfer_function": {"color": [[0, 1, 0, 0], [100, 1, 1, 1]], "opacity": [[0, 0], [100, 0.5]]}})";
  }
  return text + "]}";
}
}

TEST(SegmentTableLimits, OnlyRegularFilesAreRead)
{
  const std::string fifo = TablePath(".fifo");
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string e = ReadError(fifo);
  EXPECT_NE(e.find("segments " + fifo + ": not a regular file (a FIFO)"), std::string::npos) << e;
  ::unlink(fifo.c_str());
  const std::string zero = ReadError("/dev/zero");
  EXPECT_NE(zero.find("segments /dev/zero: not a regular file"), std::string::npos) << zero;
  const std::string dir = ReadError(lumen::test::OutputDirectory());
  EXPECT_NE(dir.find("not a regular file (a directory)"), std::string::npos) << dir;
}

TEST(SegmentTableLimits, FilesOverTheSizeLimitAreRefused)
{
  const std::string big = TablePath(".json");
  std::ofstream(big).close();
  ASSERT_EQ(::truncate(big.c_str(), 17 << 20), 0); // sparse: nothing is written or read
  const std::string e = ReadError(big);
  EXPECT_NE(e.find("segments " + big + ": larger than the 16 MiB limit"), std::string::npos) << e;
  ::unlink(big.c_str());
  ExpectError(std::string(lumen::MaximumSegmentTableBytes + 1, ' '), "t.json: text:");
}

TEST(SegmentTableLimits, DeepNestingIsAnErrorNamingTheTable)
{
  ExpectError(std::string(5000, '[') + std::string(5000, ']'),
    "segments t.json: malformed JSON: Exceeded stackLimit");
  ExpectError(R"({"segments": )" + std::string(3000, '[') + std::string(3000, ']') + "}",
    "nested deeper than 1000 levels");
  // A segment's transfer function: its errors name the table and the segment.
  ExpectError(WithSegment(R"({"id": 1, "transfer_function": {"color": [[0, 1, 1, 1]],
    "opacity": [[0, 1], [0, 2]]}})"),
    "t.json segments[0].transfer_function: opacity[1]");
  const std::string path = TablePath(".json");
  std::ofstream(path) << std::string(5000, '[') << std::string(5000, ']');
  EXPECT_NE(ReadError(path).find("segments " + path + ": malformed JSON"), std::string::npos)
    << ReadError(path);
  ::unlink(path.c_str());
}

// Every id in one table: parsed (the duplicate check is not a search per segment), and a
// duplicate at the end still found.
TEST(SegmentTableLimits, AllIdsParse)
{
  const std::string text = ManySegments(65535);
  const auto table = lumen::ParseSegmentTable(text, "all.json");
  ASSERT_EQ(table.Segments.size(), 65535u);
  EXPECT_EQ(table.Segments.back().Id, 65535);
  EXPECT_DOUBLE_EQ(table.Segments[41].TransferFunction.Opacity[1].Alpha, 0.5);
  const std::string extra =
    R"(, {"id": 7, "transfer_function": {"color": [[0, 1, 1, 1]], "opacity": [[0, 1]]}}]})";
  ExpectError(text.substr(0, text.size() - 2) + extra, "segments: 65536 segments");
  const std::string hundred = ManySegments(100);
  ExpectError(
    hundred.substr(0, hundred.size() - 2) + extra, "segments[100].id: label 7 appears twice");
}
