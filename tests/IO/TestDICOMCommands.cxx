// lumen-info, lumen-convert and lumen-render --input on DICOM folders (ARCHITECTURE.md contract).
#include "lumenDICOMTestSupport.h"
#include "lumenStderrCapture.h"
#include "lumenTestSupport.h"
#include "lumenVolumeFileReader.h"

#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtk_jsoncpp.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include <sys/stat.h>
#include <unistd.h>

using namespace lumen;
using namespace lumen::test;

namespace
{
// Two series (a 3-slice axial one and a 4-slice one with a tilt) and a text file.
std::string TwoSeriesFolder()
{
  const std::string dir = FreshDirectory("commands");
  SyntheticSeries a;
  a.Directory = dir;
  a.Prefix = "a";
  a.SeriesNumber = 1;
  a.SeriesUID = "1.2.826.0.1.3680043.2.1125.7.1";
  SyntheticSeries b = a;
  b.Prefix = "b";
  b.SeriesNumber = 2;
  b.SeriesUID = "1.2.826.0.1.3680043.2.1125.7.2";
  b.Positions = { { { 0, 0, 0 } }, { { 0, 0.5, 2 } }, { { 0, 1.0, 4 } }, { { 0, 1.5, 6 } } };
  WriteSyntheticSeries(a);
  WriteSyntheticSeries(b);
  std::ofstream(dir + "/readme.txt") << "not DICOM\n";
  return dir;
}

Json::Value Parse(const std::string& text)
{
  Json::CharReaderBuilder builder;
  std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
  Json::Value root;
  std::string errors;
  EXPECT_TRUE(reader->parse(text.data(), text.data() + text.size(), &root, &errors)) << errors;
  return root;
}

int Lines(const std::string& text)
{
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// A one-slice series in `syntax` whose codestream (found by `marker`) has 30 bytes overwritten
// with 0xFF 60 bytes after its start: the file stays structurally whole, and the decoder inside
// GDCM (OpenJPEG, libjpeg) fails on it and prints its own lines to stderr.
std::string CorruptCodestream(
  const std::string& name, const char* syntax, const std::string& marker)
{
  SyntheticSeries s;
  s.Directory = FreshDirectory(name);
  s.Columns = 40;
  s.Rows = 33;
  s.Positions = { { { 0, 0, 0 } } };
  s.TransferSyntax = syntax;
  const std::string file = WriteSyntheticSeries(s).front();
  std::ostringstream contents;
  contents << std::ifstream(file, std::ios::binary).rdbuf();
  std::string bytes = contents.str();
  const std::size_t at = bytes.find(marker);
  EXPECT_NE(at, std::string::npos) << file;
  EXPECT_GT(bytes.size(), at + 90) << file;
  if (at == std::string::npos || bytes.size() <= at + 90)
    return file;
  std::fill(bytes.begin() + static_cast<std::ptrdiff_t>(at + 60),
    bytes.begin() + static_cast<std::ptrdiff_t>(at + 90), '\xff');
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  return file;
}
}

TEST(DICOMCommands, InfoJsonListsAndReportsTheSelectedSeries)
{
  const std::string dir = TwoSeriesFolder();
  const ProcessResult r = RunProgram("lumen-info", { dir, "--json", "--series", "1" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  const Json::Value root = Parse(r.Out);
  ASSERT_EQ(root["series"].size(), 2u);
  EXPECT_EQ(root["selected"].asInt(), 1);
  const Json::Value& s = root["series"][1];
  EXPECT_EQ(s["uid"].asString(), "1.2.826.0.1.3680043.2.1125.7.2");
  EXPECT_EQ(s["modality"].asString(), "CT");
  EXPECT_EQ(s["files"].asInt(), 4);
  EXPECT_EQ(s["scalar_type"].asString(), "int16");
  EXPECT_EQ(s["dimensions"][0].asInt(), 7);
  EXPECT_EQ(s["dimensions"][1].asInt(), 5 + 3); // the tilt resampled onto a wider grid
  EXPECT_EQ(s["dimensions"][2].asInt(), 4);
  EXPECT_NEAR(s["spacing"][2].asDouble(), 2.0, 1e-4);
  EXPECT_EQ(s["direction"].size(), 9u);
  bool tilt = false, skipped = false;
  for (const auto& w : s["warnings"])
  {
    tilt = tilt || w.asString().find("gantry tilt") != std::string::npos;
    skipped =
      skipped || w.asString().find("readme.txt: skipped: not a DICOM file") != std::string::npos;
  }
  EXPECT_TRUE(tilt);
  EXPECT_TRUE(skipped);
  // By UID, the same series.
  const ProcessResult byUID =
    RunProgram("lumen-info", { dir, "--json", "--series", "1.2.826.0.1.3680043.2.1125.7.2" });
  ASSERT_EQ(byUID.ExitCode, 0) << byUID.Err;
  EXPECT_EQ(Parse(byUID.Out)["selected"].asInt(), 1);
  // Several series and none chosen: a list, nothing selected, the skipped files with reasons.
  const ProcessResult list = RunProgram("lumen-info", { dir, "--json" });
  ASSERT_EQ(list.ExitCode, 0) << list.Err;
  const Json::Value listed = Parse(list.Out);
  EXPECT_TRUE(listed["selected"].isNull());
  ASSERT_EQ(listed["skipped"].size(), 1u);
  EXPECT_EQ(listed["skipped"][0]["file"].asString(), dir + "/readme.txt");
  EXPECT_NE(listed["skipped"][0]["reason"].asString().find("not a DICOM file"), std::string::npos);
  const ProcessResult text = RunProgram("lumen-info", { dir });
  ASSERT_EQ(text.ExitCode, 0) << text.Err;
  EXPECT_NE(text.Out.find("skipped: " + dir + "/readme.txt: not a DICOM file"), std::string::npos)
    << text.Out;
}

TEST(DICOMCommands, InfoText)
{
  const std::string dir = TwoSeriesFolder();
  const ProcessResult r = RunProgram("lumen-info", { dir, "--series", "0" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  EXPECT_NE(r.Out.find("2 series, 1 files skipped"), std::string::npos) << r.Out;
  EXPECT_NE(r.Out.find("dimensions: 7 5 3"), std::string::npos) << r.Out;
  EXPECT_NE(r.Out.find("scalar type: int16"), std::string::npos) << r.Out;
}

TEST(DICOMCommands, ErrorsAreOneLineAndNonZero)
{
  const std::string dir = TwoSeriesFolder();
  const std::string fifo = FreshDirectory("fifo") + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  struct Case
  {
    const char* Program;
    std::vector<std::string> Args;
    int Exit;
    const char* Says;
  };
  const std::vector<Case> cases = {
    { "lumen-info", { dir + "/absent" }, 1, "no such file or folder" },
    { "lumen-info", { fifo }, 1, "not a regular file or folder (a FIFO)" },
    { "lumen-info", { dir, "--series", "7" }, 1, "no series '7'" },
    { "lumen-info", { dir, "--series" }, 2, "--series: missing value" },
    { "lumen-info", { dir, "--bogus" }, 2, "--bogus: unknown option" },
    { "lumen-info", {}, 2, "missing PATH" },
    { "lumen-convert", { dir, OutputDirectory() + "/x.mha" }, 1, "choose one with --series" },
    { "lumen-convert", { dir, OutputDirectory() + "/x.png", "--series", "0" }, 2, "must end in" },
    { "lumen-convert", { dir }, 2, "missing OUT" },
    { "lumen-convert", { dir, "a.mha", "--frobnicate" }, 2, "unknown option" },
    { "lumen-convert", { dir + "/readme.txt", "a.mha" }, 1, "not a DICOM file" },
  };
  for (const auto& c : cases)
  {
    const ProcessResult r = RunProgram(c.Program, c.Args);
    EXPECT_EQ(r.ExitCode, c.Exit) << c.Program << " " << r.Err;
    EXPECT_EQ(r.Signal, 0);
    EXPECT_EQ(Lines(r.Err), 1) << r.Err;
    EXPECT_NE(r.Err.find(c.Says), std::string::npos) << r.Err;
  }
}

TEST(DICOMCommands, ConvertWritesTheLoadedVolume)
{
  const std::string dir = TwoSeriesFolder();
  for (const char* ext : { ".mha", ".vti" })
  {
    const std::string out = OutputDirectory() + "/dicom/converted" + ext;
    const ProcessResult r = RunProgram("lumen-convert", { dir, out, "--series", "0" });
    ASSERT_EQ(r.ExitCode, 0) << r.Err;
    auto image = ReadVolumeFile(out);
    SyntheticSeries a;
    a.SeriesNumber = 1;
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(CompareSlice(image, k, a, k), "") << ext;
    EXPECT_NEAR(image->GetSpacing()[2], 2.0, 1e-4);
  }
  // The tilted series: converted onto the resampled grid, with a warning on stderr.
  const std::string out = OutputDirectory() + "/dicom/tilted.mha";
  const ProcessResult r = RunProgram("lumen-convert", { dir, out, "--series", "1" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  EXPECT_NE(r.Err.find("warning: sheared stack"), std::string::npos) << r.Err;
  EXPECT_EQ(ReadVolumeFile(out)->GetDimensions()[1], 8);
}

// lumen-segment loads DICOM through the same loader and prints its warnings once it has written
// its result, as lumen-render does.
TEST(DICOMCommands, SegmentPrintsTheLoadersWarnings)
{
  const std::string dir = TwoSeriesFolder();
  const std::string out = OutputDirectory() + "/dicom/segment-tilted.mha";
  const ProcessResult r = RunProgram("lumen-segment",
    { "threshold", "--input", dir, "--series", "1", "--lower", "-100000", "--upper", "100000",
      "--out", out });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  EXPECT_NE(r.Err.find("lumen-segment: warning: sheared stack"), std::string::npos) << r.Err;
  EXPECT_NE(r.Err.find("readme.txt: skipped"), std::string::npos) << r.Err;
  EXPECT_EQ(ReadVolumeFile(out)->GetDimensions()[1], 8);
}

TEST(DICOMCommands, RenderTakesADICOMFolder)
{
  const std::string dir = TwoSeriesFolder();
  const std::string png = OutputDirectory() + "/dicom/render.png";
  const ProcessResult r = RunProgram(
    "lumen-render", { "--input", dir, "--series", "0", "--out", png, "--size", "64x64" });
  ASSERT_EQ(r.ExitCode, 0) << r.Err;
  // The folder's text file is reported as skipped; the axial series itself has no warning.
  EXPECT_NE(r.Err.find("lumen-render: warning: "), std::string::npos) << r.Err;
  EXPECT_NE(r.Err.find("readme.txt: skipped"), std::string::npos) << r.Err;
  EXPECT_EQ(r.Err.find("sheared"), std::string::npos) << r.Err;
  // The tilted series renders resampled, and says so.
  const ProcessResult tilted = RunProgram(
    "lumen-render", { "--input", dir, "--series", "1", "--out", png, "--size", "64x64" });
  ASSERT_EQ(tilted.ExitCode, 0) << tilted.Err;
  EXPECT_NE(tilted.Err.find("lumen-render: warning: sheared stack"), std::string::npos)
    << tilted.Err;
  const ProcessResult bad =
    RunProgram("lumen-render", { "--input", dir, "--out", png, "--size", "64x64" });
  EXPECT_EQ(bad.ExitCode, 1);
  EXPECT_NE(bad.Err.find("holds 2 series"), std::string::npos) << bad.Err;
  const ProcessResult noInput = RunProgram("lumen-render", { "--series", "0", "--out", png });
  EXPECT_EQ(noInput.ExitCode, 2);
}

TEST(DICOMCommands, DecoderOutputJoinsTheOneLineError)
{
  struct Codestream
  {
    const char* Name;
    const char* Syntax;
    std::string Marker;
  };
  const std::vector<Codestream> codestreams = {
    { "corrupt-j2k", "1.2.840.10008.1.2.4.90", std::string("\xff\x4f\xff\x51", 4) },
    { "corrupt-jpeg", "1.2.840.10008.1.2.4.70", std::string("\xff\xd8\xff", 3) },
  };
  for (const auto& c : codestreams)
  {
    const std::string file = CorruptCodestream(c.Name, c.Syntax, c.Marker);
    const std::string dir = file.substr(0, file.find_last_of('/'));
    const std::string png = OutputDirectory() + "/dicom/" + c.Name + ".png";
    const std::vector<std::pair<const char*, std::vector<std::string>>> runs = {
      { "lumen-info", { dir } },
      { "lumen-convert", { dir, OutputDirectory() + "/dicom/" + c.Name + ".mha" } },
      { "lumen-render", { "--input", dir, "--out", png, "--size", "32x32" } },
    };
    for (const auto& run : runs)
    {
      const ProcessResult r = RunProgram(run.first, run.second);
      EXPECT_EQ(r.ExitCode, 1) << c.Name << " " << run.first << ": " << r.Err;
      EXPECT_EQ(r.Signal, 0);
      EXPECT_EQ(Lines(r.Err), 1) << c.Name << " " << run.first << ": " << r.Err;
      EXPECT_NE(r.Err.find(file), std::string::npos) << r.Err;
      EXPECT_NE(r.Err.find("cannot be decoded"), std::string::npos) << r.Err;
      // The decoder's own text is kept, inside the one line.
      EXPECT_NE(r.Err.find("(the decoder reported: "), std::string::npos) << r.Err;
    }
  }
}

TEST(DICOMCommands, StderrCaptureSpansThreadsAndIsOneLine)
{
  std::string text;
  {
    StderrCapture capture;
    ASSERT_TRUE(capture.Active());
    StderrCapture nested; // one capture at a time: this one does nothing
    EXPECT_FALSE(nested.Active());
    EXPECT_EQ(nested.Finish(), "");
    std::vector<std::thread> threads;
    for (int k = 0; k < 4; ++k)
      threads.emplace_back(
        [k]()
        {
          const std::string line = "thread " + std::to_string(k) + "\n";
          EXPECT_EQ(write(2, line.data(), line.size()), static_cast<ssize_t>(line.size()));
        });
    for (auto& t : threads)
      t.join();
    std::cerr << "  repeated  \n\nrepeated\n";
    text = capture.Finish();
    EXPECT_FALSE(capture.Active());
    EXPECT_EQ(capture.Finish(), "");
  }
  for (int k = 0; k < 4; ++k)
    EXPECT_NE(text.find("thread " + std::to_string(k) + "\n"), std::string::npos) << text;
  const std::string line = OneLine(text);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_NE(line.find("; repeated"), std::string::npos) << line;
  EXPECT_EQ(line.find("repeated; repeated"), std::string::npos) << line;
  EXPECT_EQ(OneLine(std::string(1000, 'x'), 50), std::string(47, 'x') + "...");
  // stderr is back: a new capture works again.
  StderrCapture again;
  EXPECT_TRUE(again.Active());
}

TEST(DICOMCommands, StderrCaptureKeepsACrashMessage)
{
  // A crash (a GDCM assertion aborts) while capturing: the captured text reaches stderr.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(
    {
      StderrCapture capture;
      std::cerr << "gdcm: assertion failed before the crash\n";
      std::abort();
    },
    "assertion failed before the crash");
}
