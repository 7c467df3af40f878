// MetaImage headers that VTK 9.1's vtkMetaImageReader crashes on, reads wrongly or
// over-allocates on, each written by the test; and the cases that must load correctly.
#include "lumenCappedInflate.h"
#include "lumenError.h"
#include "lumenVolumeFileReader.h"
#include "lumenVolumeFileWriters.h"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>

#include <cstring>
#include <vector>

using lumen::test::ReadError;
using lumen::test::VolumePath;
using lumen::test::WriteBytes;

namespace
{
std::string Header(const std::string& type, const std::string& dims, const std::string& extra = "",
  const std::string& dataFile = "LOCAL")
{
  return "ObjectType = Image\nNDims = 3\nDimSize = " + dims + "\nElementType = " + type + "\n" +
    extra + "ElementDataFile = " + dataFile + "\n";
}

std::string Int32s(const std::vector<std::int32_t>& values)
{
  std::string bytes(4 * values.size(), '\0');
  std::memcpy(&bytes[0], values.data(), bytes.size());
  return bytes;
}
}

TEST(MetaImageHeaders, LongVoxelsAreFourByteIntegers)
{
  // MetaIO's MET_ValueTypeSize for MET_LONG and MET_ULONG is 4; VTK 9.1 showed pairs of them
  // as 8-byte values (about 6e12).
  const std::vector<std::int32_t> values = { -7, 1000, 3, -2000000000, 5, 6, 7, 8 };
  const std::string path = VolumePath("long.mha");
  WriteBytes(path, Header("MET_LONG", "2 2 2") + Int32s(values));
  auto image = lumen::ReadVolumeFile(path);
  EXPECT_EQ(image->GetScalarType(), VTK_INT);
  for (int i = 0; i < 8; ++i)
    EXPECT_EQ(image->GetPointData()->GetScalars()->GetComponent(i, 0), values[i]) << i;

  const std::string upath = VolumePath("ulong.mha");
  WriteBytes(upath, Header("MET_ULONG", "2 2 2") + Int32s({ 1, 2, 3, 4, 5, 6, 7, -1 }));
  auto unsignedImage = lumen::ReadVolumeFile(upath);
  EXPECT_EQ(unsignedImage->GetScalarType(), VTK_UNSIGNED_INT);
  EXPECT_EQ(unsignedImage->GetPointData()->GetScalars()->GetComponent(7, 0), 4294967295.0);
}

TEST(MetaImageHeaders, CrashingTypesAndDimensionsAreRefused)
{
  const std::string longLong = VolumePath("longlong.mha");
  WriteBytes(longLong, Header("MET_LONG_LONG", "2 2 2") + std::string(64, '\1'));
  EXPECT_NE(ReadError(longLong).find("MET_LONG_LONG"), std::string::npos);

  const std::string four = VolumePath("four.mha");
  WriteBytes(four,
    "ObjectType = Image\nNDims = 4\nDimSize = 2 2 2 2\nElementType = MET_UCHAR\n"
    "ElementDataFile = LOCAL\n" +
      std::string(16, '\0'));
  EXPECT_NE(ReadError(four).find("NDims = 4"), std::string::npos);

  const std::string unknown = VolumePath("unknown-type.mha");
  WriteBytes(unknown, Header("MET_FLOAT_MATRIX", "2 2 2") + std::string(64, '\0'));
  EXPECT_NE(ReadError(unknown).find("is not supported"), std::string::npos);

  const std::string channels = VolumePath("channels.mha");
  WriteBytes(channels,
    Header("MET_UCHAR", "2 2 2", "ElementNumberOfChannels = 3\n") + std::string(24, '\0'));
  EXPECT_NE(ReadError(channels).find("3-component"), std::string::npos);
}

TEST(MetaImageHeaders, NumbersMetaIOCannotReadAreRefusedInOneLine)
{
  // MetaIO's stream parsing stops at "nan" and then reports "DimSize required" on std::cerr.
  const std::string path = VolumePath("nan-spacing.mha");
  WriteBytes(
    path, Header("MET_UCHAR", "2 2 2", "ElementSpacing = nan 1 1\n") + std::string(8, '\0'));
  const std::string error = ReadError(path);
  EXPECT_NE(error.find("ElementSpacing"), std::string::npos) << error;
  EXPECT_EQ(error.find("DimSize required"), std::string::npos) << error;

  const std::string fraction = VolumePath("fraction.mha");
  WriteBytes(fraction, Header("MET_UCHAR", "2 2.5 2") + std::string(8, '\0'));
  EXPECT_NE(ReadError(fraction).find("not integers"), std::string::npos);

  const std::string order = VolumePath("order.mha");
  WriteBytes(order,
    "DimSize = 2 2 2\nNDims = 3\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n" +
      std::string(8, '\0'));
  EXPECT_NE(ReadError(order).find("before NDims"), std::string::npos);

  const std::string binary = VolumePath("binary.mha");
  WriteBytes(binary, std::string("NDims = 3\n\x01\x02garbage\nDimSize = 2 2 2\n", 30));
  EXPECT_NE(ReadError(binary).find("binary data in the header"), std::string::npos);

  const std::string noEnd = VolumePath("no-data-file.mha");
  WriteBytes(noEnd, "NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR");
  EXPECT_NE(ReadError(noEnd).find("no ElementDataFile"), std::string::npos);
}

TEST(MetaImageHeaders, SizesOverTheMemoryLimitNameTheVoxelCount)
{
  lumen::test::ScopedMemoryLimit limit("1G");
  const std::string huge = VolumePath("huge.mha");
  WriteBytes(huge, Header("MET_UCHAR", "100000 100000 100000") + std::string(8, '\0'));
  const std::string error = ReadError(huge);
  EXPECT_NE(error.find("the header claims 1000000000000000 voxels"), std::string::npos) << error;
  EXPECT_NE(error.find("over the limit of 1.00 GiB"), std::string::npos) << error;

  const std::string negative = VolumePath("negative.mha");
  WriteBytes(negative, Header("MET_UCHAR", "-2 2 2") + std::string(8, '\0'));
  EXPECT_NE(ReadError(negative).find("-2 voxels along x"), std::string::npos);
}

TEST(MetaImageHeaders, CompressedDataIsCheckedUnderACap)
{
  // 65536 x 65536 voxels claimed, 1000 bytes of data: refused before any 4 GiB allocation.
  lumen::test::ScopedMemoryLimit limit("16G");
  const std::string small = lumen::test::Zlib(std::string(16 << 20, '\0')).substr(0, 1000);
  const std::string claim = VolumePath("claims-4g.mha");
  WriteBytes(claim,
    Header("MET_UCHAR", "65536 65536 1",
      "CompressedData = True\nCompressedDataSize = " + std::to_string(small.size()) + "\n") +
      small);
  const std::string error = ReadError(claim);
  EXPECT_NE(error.find("the compressed voxel data"), std::string::npos) << error;

  // A bomb: 8 x 8 x 8 voxels promised, 64 MiB in the stream.
  const std::string bomb = lumen::test::Zlib(std::string(64 << 20, '\0'));
  const std::string bombPath = VolumePath("bomb.mha");
  const std::string bombHeader = Header("MET_UCHAR", "8 8 8",
    "CompressedData = True\nCompressedDataSize = " + std::to_string(bomb.size()) + "\n");
  WriteBytes(bombPath, bombHeader + bomb);
  EXPECT_NE(ReadError(bombPath).find("decompresses to more than the 512 bytes"), std::string::npos);

  // The pre-pass stopped at the cap: at most one 256 KiB step past the 512 bytes promised.
  std::uint64_t seen = 0;
  EXPECT_THROW(lumen::InflateCapped(bombPath, bombHeader.size(), -1, 512, "bomb",
                 [&](const unsigned char*, std::size_t n) { seen += n; }),
    lumen::Error);
  EXPECT_LE(seen, 512u);

  // Exactly the voxels: they load.
  const std::string ramp = lumen::test::Int16Ramp(4 * 3 * 2);
  const std::string packed = lumen::test::Zlib(ramp);
  const std::string goodPath = VolumePath("compressed.mha");
  WriteBytes(goodPath,
    Header("MET_SHORT", "4 3 2",
      "CompressedData = True\nCompressedDataSize = " + std::to_string(packed.size()) + "\n") +
      packed);
  auto image = lumen::ReadVolumeFile(goodPath);
  EXPECT_EQ(image->GetPointData()->GetScalars()->GetComponent(23, 0), 23);

  // A stream that ends short of the voxels.
  const std::string shortPath = VolumePath("compressed-short.mha");
  const std::string half = lumen::test::Zlib(ramp.substr(0, 20));
  WriteBytes(shortPath,
    Header("MET_SHORT", "4 3 2",
      "CompressedData = True\nCompressedDataSize = " + std::to_string(half.size()) + "\n") +
      half);
  EXPECT_NE(ReadError(shortPath).find("ends after 20 of the 48 bytes"), std::string::npos);
}

TEST(MetaImageHeaders, ListSlicesMustAllExist)
{
  const std::string ramp = lumen::test::Int16Ramp(4 * 3);
  WriteBytes(VolumePath("slice0.raw"), ramp);
  WriteBytes(VolumePath("slice1.raw"), ramp);
  const std::string good = VolumePath("list.mhd");
  WriteBytes(good, Header("MET_SHORT", "4 3 2", "", "LIST") + "slice0.raw\nslice1.raw\n");
  auto image = lumen::ReadVolumeFile(good);
  EXPECT_EQ(image->GetPointData()->GetScalars()->GetComponent(12 + 5, 0), 5);

  // A missing slice left its voxels uninitialised (exit 0).
  const std::string missing = VolumePath("list-missing.mhd");
  WriteBytes(missing, Header("MET_SHORT", "4 3 2", "", "LIST") + "slice0.raw\nslice9.raw\n");
  EXPECT_NE(ReadError(missing).find("LIST slice 2 'slice9.raw': no such file"), std::string::npos);

  const std::string few = VolumePath("list-few.mhd");
  WriteBytes(few, Header("MET_SHORT", "4 3 2", "", "LIST") + "slice0.raw\n");
  EXPECT_NE(ReadError(few).find("names 1 of the 2 slice files"), std::string::npos);

  const std::string pattern = VolumePath("pattern.mhd");
  WriteBytes(pattern, Header("MET_SHORT", "4 3 2", "", "slice%d.raw 0 1 0"));
  EXPECT_NE(ReadError(pattern).find("patterns are not supported"), std::string::npos);
}

TEST(MetaImageHeaders, ExternalAndAsciiDataMustHoldEveryVoxel)
{
  WriteBytes(VolumePath("short.raw"), std::string(10, '\0'));
  const std::string external = VolumePath("external-short.mhd");
  WriteBytes(external, Header("MET_SHORT", "4 3 2", "", "short.raw"));
  EXPECT_NE(ReadError(external).find("short.raw: truncated: 10 bytes"), std::string::npos);

  const std::string ascii = VolumePath("ascii-short.mha");
  WriteBytes(ascii, Header("MET_SHORT", "2 2 2", "BinaryData = False\n") + "1 2 3 4 5\n");
  EXPECT_NE(ReadError(ascii).find("5 ASCII values where the header promises 8"), std::string::npos);
}

TEST(MetaImageHeaders, SpacingAndDirectionReachTheImageAsWritten)
{
  // vtkMetaImageReader takes |ElementSpacing|; the geometry policy judges the sign.
  const std::string path = VolumePath("negative-spacing.mha");
  WriteBytes(path,
    Header(
      "MET_SHORT", "4 3 2", "ElementSpacing = -0.5 2 3\nTransformMatrix = 0 0 0 0 1 0 0 0 1\n") +
      lumen::test::Int16Ramp(24));
  auto image = lumen::ReadVolumeFile(path);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[0], -0.5);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[1], 2);
  // A zero column stays zero instead of becoming the identity's.
  EXPECT_DOUBLE_EQ(image->GetDirectionMatrix()->GetElement(0, 0), 0);
  EXPECT_DOUBLE_EQ(image->GetDirectionMatrix()->GetElement(1, 1), 1);
}
