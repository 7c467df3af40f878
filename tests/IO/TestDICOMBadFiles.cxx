// Bad files in DICOM series (issue 16, class 7 and the DICOM "out of memory"): zero padding after
// the pixel data loads; one bad file of a series is skipped and named, too many are refused; a
// header that promises more pixel data than the file holds is refused before anything is
// allocated for it; a FIFO is named as such. Every file is written by the test.
#include "lumenDICOMScanner.h"
#include "lumenDICOMSeriesLoader.h"
#include "lumenDICOMTestSupport.h"
#include "lumenError.h"

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace lumen;
using namespace lumen::test;

namespace
{
std::string ReadAll(const std::string& file)
{
  std::ostringstream contents;
  contents << std::ifstream(file, std::ios::binary).rdbuf();
  return contents.str();
}

void WriteAll(const std::string& file, const std::string& bytes)
{
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

// The error LoadDICOMSeries throws for `series` ("" when it loads).
std::string LoadError(const DICOMSeries& series)
{
  try
  {
    LoadDICOMSeries(series);
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return "";
}

// `slices` slices of 16 x 12 pixels, 2 mm apart, written in a fresh folder.
SyntheticSeries Stack(const std::string& name, int slices, const char* syntax)
{
  SyntheticSeries s;
  s.Directory = FreshDirectory(name);
  s.Columns = 16;
  s.Rows = 12;
  s.TransferSyntax = syntax;
  s.Positions.clear();
  for (int k = 0; k < slices; ++k)
    s.Positions.push_back({ { 1.0, 2.0, 2.0 * k } });
  return s;
}

// Bytes that make a file fail at load, not at scan: its header stays sound.
void Truncate(const std::string& file)
{
  std::filesystem::resize_file(file, std::filesystem::file_size(file) - 100);
}

void AppendJunk(const std::string& file)
{
  WriteAll(file, ReadAll(file) + std::string(64, '\x5a'));
}

// Overwrites the 2-byte US value of (0028,eeee) in an explicit VR little endian file.
void PatchUS(std::string& bytes, unsigned element, unsigned value)
{
  const std::string header = std::string("\x28\x00", 2) + char(element & 0xFF) +
    char(element >> 8) + "US" + std::string("\x02\x00", 2);
  const std::size_t at = bytes.find(header);
  ASSERT_NE(at, std::string::npos) << "(0028," << element << ")";
  bytes[at + 8] = char(value & 0xFF);
  bytes[at + 9] = char(value >> 8);
}

// The virtual memory this process uses now, in bytes.
rlim_t VirtualSize()
{
  std::ifstream statm("/proc/self/statm");
  unsigned long long pages = 0;
  statm >> pages;
  return static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
}
}

// Zero padding after the pixel data loads, voxel for voxel as without it, natively read and
// decoded by GDCM alike (2.5 MB of zeros after a frame, as seen in real exports).
TEST(DICOMBadFiles, ZeroPaddingAfterThePixelDataLoadsTheSameVoxels)
{
  for (const char* syntax : { "1.2.840.10008.1.2.1", "1.2.840.10008.1.2", "1.2.840.10008.1.2.2",
         "1.2.840.10008.1.2.5", "1.2.840.10008.1.2.4.80" })
  {
    SyntheticSeries s = Stack(std::string("padded-") + syntax, 3, syntax);
    const auto files = WriteSyntheticSeries(s);
    const DICOMVolume plain = LoadDICOMSeries(OnlySeries(s.Directory));
    for (const std::string& file : files)
      WriteAll(file, ReadAll(file) + std::string(std::size_t(2500) << 10, '\0'));
    const DICOMScanResult scan = ScanDICOM(s.Directory);
    EXPECT_TRUE(scan.Skipped.empty()) << syntax << ": " << scan.Skipped.front().Reason;
    ASSERT_EQ(scan.Series.size(), 1u) << syntax;
    const DICOMVolume padded = LoadDICOMSeries(scan.Series.front());
    EXPECT_EQ(padded.Warnings, plain.Warnings) << syntax;
    ASSERT_EQ(padded.Image->GetDimensions()[2], 3) << syntax;
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(CompareSlice(padded.Image, k, s, k), "") << syntax;
    vtkDataArray* a = plain.Image->GetPointData()->GetScalars();
    vtkDataArray* b = padded.Image->GetPointData()->GetScalars();
    ASSERT_EQ(a->GetDataType(), b->GetDataType());
    ASSERT_EQ(a->GetNumberOfValues(), b->GetNumberOfValues());
    EXPECT_EQ(std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
                static_cast<std::size_t>(a->GetNumberOfValues() * a->GetDataTypeSize())),
      0)
      << syntax;
  }
}

// One file of a series that fails at load (truncated pixel data, found before decoding; bytes
// after the pixel data that the structure check refuses; a codestream the decoder refuses) is
// skipped with a warning naming it; the series loads from the others, the gap reported as a
// missing slice and interpolated as one.
TEST(DICOMBadFiles, OneBadFileIsSkippedAndNamed)
{
  struct Case
  {
    const char* Name;
    const char* Syntax;
    void (*Spoil)(const std::string&);
  };
  const Case cases[] = { { "truncated", "1.2.840.10008.1.2.1", Truncate },
    { "junk", "1.2.840.10008.1.2.1", AppendJunk },
    { "rle-truncated", "1.2.840.10008.1.2.5", Truncate } };
  for (const Case& c : cases)
  {
    SyntheticSeries s = Stack(c.Name, 5, c.Syntax);
    const auto files = WriteSyntheticSeries(s);
    c.Spoil(files[2]);
    const DICOMSeries series = OnlySeries(s.Directory);
    ASSERT_EQ(series.NumberOfFiles, 5) << c.Name << ": the scan keeps the file in its series";
    DICOMVolume v;
    ASSERT_NO_THROW(v = LoadDICOMSeries(series)) << c.Name << ": " << LoadError(series);
    EXPECT_TRUE(AnyContains(v.Warnings, files[2] + ": ")) << c.Name;
    EXPECT_TRUE(AnyContains(v.Warnings, "skipped: the series is loaded without this file (1 of 5"))
      << c.Name;
    EXPECT_TRUE(AnyContains(v.Warnings, "missing slice")) << c.Name;
    for (const auto& w : v.Warnings)
      EXPECT_EQ(w.find('\n'), std::string::npos) << w;
    ASSERT_EQ(v.Image->GetDimensions()[2], 5) << c.Name;
    EXPECT_NEAR(v.Image->GetSpacing()[2], 2.0, 1e-6) << c.Name;
    for (int k : { 0, 1, 3, 4 })
      EXPECT_EQ(CompareSlice(v.Image, k, s, k), "") << c.Name << " slice " << k;
  }
}

// Every file bad, more than one in ten bad, or one slice left: one line naming a file.
TEST(DICOMBadFiles, TooManyBadFilesAreRefusedInOneLine)
{
  {
    SyntheticSeries s = Stack("all", 3, "1.2.840.10008.1.2.1");
    const auto files = WriteSyntheticSeries(s);
    for (const auto& f : files)
      Truncate(f);
    const std::string e = LoadError(OnlySeries(s.Directory));
    EXPECT_NE(e.find("none of its 3 files can be loaded"), std::string::npos) << e;
    EXPECT_NE(e.find(files[0] + ": truncated"), std::string::npos) << e;
    EXPECT_NE(e.find("and 2 more files that fail"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  {
    SyntheticSeries s = Stack("two-of-five", 5, "1.2.840.10008.1.2.1");
    const auto files = WriteSyntheticSeries(s);
    Truncate(files[1]);
    AppendJunk(files[3]);
    const std::string e = LoadError(OnlySeries(s.Directory));
    EXPECT_NE(
      e.find("2 of its 5 files cannot be loaded (at most 1 may be skipped)"), std::string::npos)
      << e;
    EXPECT_NE(e.find(files[1]), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  {
    SyntheticSeries s = Stack("one-of-two", 2, "1.2.840.10008.1.2.1");
    const auto files = WriteSyntheticSeries(s);
    Truncate(files[0]);
    const std::string e = LoadError(OnlySeries(s.Directory));
    EXPECT_NE(e.find("fewer than two slices remain"), std::string::npos) << e;
    EXPECT_NE(e.find(files[0]), std::string::npos) << e;
  }
  {
    // One file alone fails with its own error, as before.
    SyntheticSeries s = Stack("single", 1, "1.2.840.10008.1.2.1");
    const auto files = WriteSyntheticSeries(s);
    Truncate(files[0]);
    const std::string e = LoadError(OnlySeries(s.Directory));
    EXPECT_EQ(e.rfind(files[0] + ": truncated: ", 0), 0u) << e;
  }
}

// A header that promises 65535 x 65535 pixels over 384 bytes of pixel data is refused, naming
// the file and both sizes, before the 8 GiB volume is allocated: under an address-space limit
// of 4 GiB above what the process uses, the load gave "out of memory" before.
TEST(DICOMBadFiles, PixelDataShorterThanTheHeaderIsRefusedBeforeAllocating)
{
  SyntheticSeries s = Stack("promise", 2, "1.2.840.10008.1.2.1");
  const auto files = WriteSyntheticSeries(s);
  for (const auto& file : files)
  {
    std::string bytes = ReadAll(file);
    PatchUS(bytes, 0x0010, 65535); // Rows
    PatchUS(bytes, 0x0011, 65535); // Columns
    WriteAll(file, bytes);
  }
  const DICOMSeries series = OnlySeries(s.Directory);
  ASSERT_EQ(series.Columns, 65535);
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_AS, &old), 0);
  rlimit capped = old;
  capped.rlim_cur = std::min<rlim_t>(old.rlim_max, VirtualSize() + (rlim_t(4) << 30));
#if !defined(__SANITIZE_ADDRESS__) // AddressSanitizer reserves terabytes of address space
  ASSERT_EQ(::setrlimit(RLIMIT_AS, &capped), 0);
#endif
  const std::string e = LoadError(series);
  ::setrlimit(RLIMIT_AS, &old);
  EXPECT_NE(e.find(files[0] + ": truncated: "), std::string::npos) << e;
  EXPECT_NE(e.find(" bytes of pixel data where the header promises 8589672450"), std::string::npos)
    << e;
  EXPECT_EQ(e.find("out of memory"), std::string::npos) << e;
}

// A multi-frame file whose NumberOfFrames needs more pixel data than it holds is skipped by the
// scan with that reason (each frame is listed before any pixel is read).
TEST(DICOMBadFiles, ImpossibleNumberOfFramesIsSkippedByTheScan)
{
  SyntheticSeries s = Stack("frames", 3, "1.2.840.10008.1.2.1");
  s.MultiFrame = true;
  const std::string file = WriteSyntheticSeries(s).front();
  std::string bytes = ReadAll(file);
  const std::string header = std::string("\x28\x00\x08\x00", 4) + "IS";
  const std::size_t at = bytes.find(header);
  ASSERT_NE(at, std::string::npos);
  const unsigned length = static_cast<unsigned char>(bytes[at + 6]);
  ASSERT_GE(length, 2u);
  bytes.replace(at + 8, length, std::string(length, '9'));
  WriteAll(file, bytes);
  const DICOMScanResult scan = ScanDICOM(s.Directory);
  EXPECT_TRUE(scan.Series.empty());
  ASSERT_EQ(scan.Skipped.size(), 1u);
  EXPECT_NE(scan.Skipped.front().Reason.find("where the header promises"), std::string::npos)
    << scan.Skipped.front().Reason;
}

// A FIFO (or another special file) given as the path is named as what it is.
TEST(DICOMBadFiles, AFIFOIsNotAFileOrFolder)
{
  const std::string dir = FreshDirectory("fifo");
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try
  {
    ScanDICOM(fifo);
    FAIL() << "a FIFO scanned";
  }
  catch (const Error& e)
  {
    EXPECT_EQ(std::string(e.what()), fifo + ": not a regular file or folder (a FIFO)");
  }
  std::filesystem::create_symlink(dir + "/absent", dir + "/dangling");
  try
  {
    ScanDICOM(dir + "/dangling");
    FAIL() << "a dangling link scanned";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("a symbolic link to nothing"), std::string::npos)
      << e.what();
  }
  try
  {
    ScanDICOM(dir + "/absent");
    FAIL();
  }
  catch (const Error& e)
  {
    EXPECT_EQ(std::string(e.what()), dir + "/absent: no such file or folder");
  }
}
