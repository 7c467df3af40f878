// NRRD headers that VTK 9.1's vtkNrrdReader loops on or reads as garbage, written by the test.
#include "lumenError.h"
#include "lumenVolumeFileReader.h"
#include "lumenVolumeFileWriters.h"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

using lumen::test::Gzip;
using lumen::test::Int16Ramp;
using lumen::test::ReadError;
using lumen::test::VolumePath;
using lumen::test::WriteBytes;

namespace
{
std::string Header(const std::string& sizes, const std::string& extra = "")
{
  return "NRRD0004\ntype: short\ndimension: 3\nsizes: " + sizes + "\nendian: little\n" + extra;
}
}

TEST(NrrdHeaders, ValidAttachedDetachedAndGzipLoad)
{
  const std::string ramp = Int16Ramp(11 * 3 * 2);
  const std::string raw = VolumePath("ramp.nrrd");
  WriteBytes(raw, Header("11 3 2", "encoding: raw\n\n") + ramp);
  EXPECT_EQ(lumen::ReadVolumeFile(raw)->GetPointData()->GetScalars()->GetComponent(65, 0), 65);

  const std::string gz = VolumePath("ramp-gz.nrrd");
  WriteBytes(gz, Header("11 3 2", "encoding: gzip\n\n") + Gzip(ramp));
  EXPECT_EQ(lumen::ReadVolumeFile(gz)->GetPointData()->GetScalars()->GetComponent(40, 0), 40);

  WriteBytes(VolumePath("ramp.raw"), ramp);
  const std::string detached = VolumePath("ramp.nhdr");
  WriteBytes(detached, Header("11 3 2", "encoding: raw\ndata file: ramp.raw\n"));
  EXPECT_EQ(lumen::ReadVolumeFile(detached)->GetPointData()->GetScalars()->GetComponent(7, 0), 7);
}

TEST(NrrdHeaders, ALastLineWithoutNewlineIsRefusedNotALoop)
{
  WriteBytes(VolumePath("loop.raw"), Int16Ramp(66));
  const std::string path = VolumePath("loop.nhdr");
  WriteBytes(path, Header("11 3 2", "encoding: raw\ndata file: loop.raw"));
  EXPECT_NE(ReadError(path).find("last line has no newline"), std::string::npos);

  const std::string binary = VolumePath("binary-header.nrrd");
  WriteBytes(
    binary, std::string("NRRD0004\ntype: short\0\0\0sizes: 11 3 2\n\n", 40) + Int16Ramp(66));
  EXPECT_NE(ReadError(binary).find("binary data in the header"), std::string::npos);

  const std::string pattern = VolumePath("pattern.nhdr");
  WriteBytes(pattern, Header("11 3 2", "encoding: raw\ndata file: slice%03d.raw 0 1 0\n"));
  EXPECT_NE(ReadError(pattern).find("a positive step"), std::string::npos);
}

TEST(NrrdHeaders, SizesMustBePositiveAndFit)
{
  const std::string zero = VolumePath("zero-sizes.nrrd");
  WriteBytes(zero, Header("0 0 0", "encoding: raw\n\n") + Int16Ramp(8));
  EXPECT_NE(ReadError(zero).find("sizes: 0 voxels"), std::string::npos);

  const std::string big = VolumePath("big-sizes.nrrd");
  WriteBytes(big, Header("5000000000 2 1", "encoding: raw\n\n") + Int16Ramp(8));
  EXPECT_NE(ReadError(big).find("sizes: 5000000000"), std::string::npos);

  const std::string count = VolumePath("count-sizes.nrrd");
  WriteBytes(count, Header("11 3", "encoding: raw\n\n") + Int16Ramp(33));
  EXPECT_NE(
    ReadError(count).find("sizes has 2 values where the dimension is 3"), std::string::npos);

  const std::string word = VolumePath("word-spacing.nrrd");
  WriteBytes(word, Header("11 3 2", "spacings: 1 abc 1\nencoding: raw\n\n") + Int16Ramp(66));
  EXPECT_NE(ReadError(word).find("spacings: 'abc' is not a number"), std::string::npos);

  lumen::test::ScopedMemoryLimit limit("1G");
  const std::string huge = VolumePath("huge.nrrd");
  WriteBytes(huge, Header("2000000000 2000000000 10", "encoding: raw\n\n"));
  EXPECT_NE(
    ReadError(huge).find("the header claims 40000000000000000000 voxels"), std::string::npos);
}

TEST(NrrdHeaders, DataMustHoldEveryVoxelInEveryEncoding)
{
  const std::string raw = VolumePath("short.nrrd");
  WriteBytes(raw, Header("11 3 2", "encoding: raw\n\n") + Int16Ramp(20));
  EXPECT_NE(ReadError(raw).find("truncated: 40 bytes"), std::string::npos);

  const std::string gz = VolumePath("short-gz.nrrd");
  WriteBytes(gz, Header("11 3 2", "encoding: gzip\n\n") + Gzip(Int16Ramp(20)));
  EXPECT_NE(ReadError(gz).find("ends after 40 of the 132 bytes"), std::string::npos);

  const std::string bomb = VolumePath("bomb-gz.nrrd");
  lumen::test::WriteBytes(
    bomb, Header("11 3 2", "encoding: gzip\n\n") + Gzip(std::string(32 << 20, '\0')));
  EXPECT_NE(ReadError(bomb).find("decompresses to more than the 132 bytes"), std::string::npos);

  const std::string missing = VolumePath("missing.nhdr");
  WriteBytes(missing, Header("11 3 2", "encoding: raw\ndata file: nowhere.raw\n"));
  EXPECT_NE(ReadError(missing).find("nowhere.raw: no such data file"), std::string::npos);

  WriteBytes(VolumePath("ascii.txt"), "1 2 3\n");
  const std::string ascii = VolumePath("ascii.nhdr");
  WriteBytes(ascii, Header("11 3 2", "encoding: ascii\ndata file: ascii.txt\n"));
  EXPECT_NE(
    ReadError(ascii).find("3 ASCII values where the header promises 66"), std::string::npos);
}
