// VTK XML image data that vtkXMLImageDataReader reads as garbage or zero-fills, written by the
// test (vtkXMLImageDataWriter in every data mode, then edited); and every valid mode loads.
#include "lumenError.h"
#include "lumenVolumeFileReader.h"
#include "lumenVolumeFileWriters.h"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataWriter.h>

using lumen::test::ReadBytes;
using lumen::test::ReadError;
using lumen::test::ReplaceFirst;
using lumen::test::VolumePath;
using lumen::test::WriteBytes;

namespace
{
// 11 x 3 x 2 int16: voxel n holds n - 30.
vtkSmartPointer<vtkImageData> Ramp()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(11, 3, 2);
  image->AllocateScalars(VTK_SHORT, 1);
  auto* v = static_cast<short*>(image->GetScalarPointer());
  for (int i = 0; i < 66; ++i)
    v[i] = static_cast<short>(i - 30);
  image->GetPointData()->GetScalars()->SetName("ramp");
  return image;
}

enum Mode
{
  Ascii,
  Binary,
  AppendedRaw,
  AppendedBase64
};

std::string Write(const std::string& name, Mode mode, bool zlib, bool header64 = false)
{
  const std::string path = VolumePath(name);
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(Ramp());
  if (mode == Ascii)
    writer->SetDataModeToAscii();
  else if (mode == Binary)
    writer->SetDataModeToBinary();
  else
  {
    writer->SetDataModeToAppended();
    writer->SetEncodeAppendedData(mode == AppendedBase64);
  }
  if (zlib)
    writer->SetCompressorTypeToZLib();
  else
    writer->SetCompressorTypeToNone();
  if (header64)
    writer->SetHeaderTypeToUInt64();
  EXPECT_EQ(writer->Write(), 1);
  return path;
}

void ExpectRamp(const std::string& path)
{
  auto image = lumen::ReadVolumeFile(path);
  for (int i = 0; i < 66; i += 13)
    EXPECT_EQ(image->GetPointData()->GetScalars()->GetComponent(i, 0), i - 30) << path;
}
}

TEST(VTIHeaders, EveryDataModeLoads)
{
  ExpectRamp(Write("ascii.vti", Ascii, false));
  for (bool zlib : { false, true })
    for (bool header64 : { false, true })
    {
      const std::string tag = std::string(zlib ? "-zlib" : "") + (header64 ? "-64" : "");
      ExpectRamp(Write("binary" + tag + ".vti", Binary, zlib, header64));
      ExpectRamp(Write("raw" + tag + ".vti", AppendedRaw, zlib, header64));
      ExpectRamp(Write("base64" + tag + ".vti", AppendedBase64, zlib, header64));
    }
}

TEST(VTIHeaders, CorruptBase64IsRefused)
{
  // VTK 9.1 decoded the stray characters as garbage voxels (exit 0).
  for (Mode mode : { Binary, AppendedBase64 })
  {
    const std::string path =
      Write(mode == Binary ? "corrupt-inline.vti" : "corrupt-appended.vti", mode, false);
    std::string text = ReadBytes(path);
    const auto start = mode == Binary ? text.find('>', text.find("format=\"binary\"")) + 1
                                      : text.find('_', text.find("<AppendedData")) + 1;
    const auto at = text.find_first_not_of(" \n", start) + 12;
    text[at] = '*';
    WriteBytes(path, text);
    EXPECT_NE(ReadError(path).find("corrupt base64 (character 0x2a"), std::string::npos) << path;
  }
}

TEST(VTIHeaders, ExtentsMustBeOrderedAndCovered)
{
  const std::string small = Write("small-piece.vti", AppendedRaw, false);
  WriteBytes(small,
    ReplaceFirst(ReadBytes(small), "WholeExtent=\"0 10 0 2 0 1\"", "WholeExtent=\"0 10 0 2 0 3\""));
  EXPECT_NE(ReadError(small).find("the pieces do not cover WholeExtent"), std::string::npos);

  const std::string inverted = Write("inverted.vti", AppendedRaw, false);
  std::string text = ReplaceFirst(ReadBytes(inverted), "\"0 10 0 2 0 1\"", "\"0 10 2 0 0 1\"");
  text = ReplaceFirst(text, "\"0 10 0 2 0 1\"", "\"0 10 2 0 0 1\"");
  WriteBytes(inverted, text);
  EXPECT_NE(ReadError(inverted).find("is inverted along y (2 > 0)"), std::string::npos);

  const std::string huge = Write("huge.vti", AppendedRaw, false);
  text = ReplaceFirst(ReadBytes(huge), "\"0 10 0 2 0 1\"", "\"0 99999 0 99999 0 99999\"");
  text = ReplaceFirst(text, "\"0 10 0 2 0 1\"", "\"0 99999 0 99999 0 99999\"");
  WriteBytes(huge, text);
  lumen::test::ScopedMemoryLimit limit("1G");
  EXPECT_NE(ReadError(huge).find("the header claims 1000000000000000 voxels"), std::string::npos);
}

TEST(VTIHeaders, DataMustMatchTheExtentInEveryEncoding)
{
  const std::string cut = Write("cut.vti", AppendedRaw, false);
  const std::string whole = ReadBytes(cut);
  WriteBytes(cut, whole.substr(0, whole.size() - 100));
  EXPECT_NE(ReadError(cut).find("truncated"), std::string::npos);

  // The size header of the appended array, 4 bytes after '_', made smaller.
  const std::string sized = Write("wrong-size.vti", AppendedRaw, false);
  std::string text = ReadBytes(sized);
  text[text.find('_', text.find("<AppendedData")) + 1] = 100;
  WriteBytes(sized, text);
  EXPECT_NE(
    ReadError(sized).find("holds 100 bytes where its extent and type need 132"), std::string::npos);

  // A corrupt zlib block (adler32 catches what inflate does not).
  const std::string zlib = Write("corrupt-zlib.vti", AppendedRaw, true);
  text = ReadBytes(zlib);
  const auto block = text.find('_', text.find("<AppendedData")) + 1 + 16;
  text[block + 4] = static_cast<char>(text[block + 4] ^ 0x55);
  WriteBytes(zlib, text);
  EXPECT_NE(ReadError(zlib).find("block 1"), std::string::npos);

  const std::string ascii = Write("few-ascii.vti", Ascii, false);
  WriteBytes(ascii, ReplaceFirst(ReadBytes(ascii), "-30 -29", "-30"));
  EXPECT_NE(
    ReadError(ascii).find("holds 65 ASCII values where its extent needs 66"), std::string::npos);
}
