#include "lumenMetaImageHeader.h"

#include "lumenCappedInflate.h"
#include "lumenError.h"
#include "lumenHeaderCheck.h"
#include "lumenReaderSupport.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkMetaImageReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnsignedIntArray.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace
{
using lumen::Error;

// MetaIO reads names and values of at most 500 characters (MET_Read).
constexpr std::size_t MaxLineLength = 500;

// The element types vtkMetaImageReader maps, with MetaIO's MET_ValueTypeSize.
int ElementTypeSize(const std::string& type)
{
  static const std::pair<const char*, int> sizes[] = { { "MET_CHAR", 1 }, { "MET_UCHAR", 1 },
    { "MET_SHORT", 2 }, { "MET_USHORT", 2 }, { "MET_INT", 4 }, { "MET_UINT", 4 }, { "MET_LONG", 4 },
    { "MET_ULONG", 4 }, { "MET_FLOAT", 4 }, { "MET_DOUBLE", 8 } };
  std::string base = type;
  if (base.size() > 6 && base.compare(base.size() - 6, 6, "_ARRAY") == 0 &&
    base != "MET_FLOAT_ARRAY" && base != "MET_DOUBLE_ARRAY")
    base.resize(base.size() - 6); // vtkMetaImageReader maps MET_SHORT_ARRAY as MET_SHORT
  for (const auto& s : sizes)
    if (base == s.first)
      return s.second;
  return 0;
}

// Fields MetaIO reads as NDims numbers (or NDims x NDims for the matrices).
bool DependsOnNDims(const std::string& key)
{
  static const char* keys[] = { "DimSize", "ImagePosition", "SequenceID", "ElementSize", "Position",
    "Origin", "Offset", "TransformMatrix", "Rotation", "Orientation", "CenterOfRotation",
    "ElementSpacing" };
  for (const char* k : keys)
    if (key == k)
      return true;
  return false;
}

bool IsMatrix(const std::string& key)
{
  return key == "TransformMatrix" || key == "Rotation" || key == "Orientation";
}

// Single numbers MetaIO reads with operator>>.
bool IsNumber(const std::string& key)
{
  static const char* keys[] = { "NDims", "HeaderSize", "ElementMin", "ElementMax",
    "ElementNumberOfChannels", "ElementNBits", "ElementToIntensityFunctionSlope",
    "ElementToIntensityFunctionOffset", "ID", "ParentID", "CompressedDataSize" };
  for (const char* k : keys)
    if (key == k)
      return true;
  return false;
}

bool IsTrue(const std::string& value)
{
  return !value.empty() && (value[0] == 'T' || value[0] == 't' || value[0] == '1');
}

std::vector<double> Numbers(
  const std::string& path, const std::string& key, const std::string& value, std::size_t count)
{
  const auto tokens = lumen::Tokens(value);
  std::vector<double> numbers;
  for (const auto& t : tokens)
  {
    double v;
    if (!lumen::ParseDecimal(t, v, false))
    {
      throw Error(path + ": " + key + " = " + value.substr(0, 80) + ": '" + t.substr(0, 32) +
        "' is not a number MetaIO can read");
    }
    numbers.push_back(v);
  }
  if (numbers.size() != count)
  {
    throw Error(path + ": " + key + " has " + std::to_string(numbers.size()) +
      " values where the header's NDims needs " + std::to_string(count));
  }
  return numbers;
}

std::int64_t Integer(const std::string& path, const std::string& key, const std::string& value)
{
  std::int64_t n;
  if (!lumen::ParseInteger(lumen::Trim(value), n))
    throw Error(path + ": " + key + " = " + value.substr(0, 80) + ": not an integer");
  return n;
}

// The header lines up to ElementDataFile, as MetaIO splits them.
void ParseFields(const std::string& path, const std::string& text, lumen::MetaImageHeader& header)
{
  std::size_t at = 0;
  int line = 0;
  bool haveNDims = false;
  while (at < text.size())
  {
    ++line;
    auto end = text.find('\n', at);
    const bool last = end == std::string::npos;
    if (last)
      end = text.size();
    std::string content = text.substr(at, end - at);
    at = last ? end : end + 1;
    if (!content.empty() && content.back() == '\r')
      content.pop_back();
    if (lumen::FindBinaryByte(content, content.size()) != std::string::npos)
    {
      throw Error(path + ": binary data in the header at line " + std::to_string(line) +
        " (not a MetaImage header)");
    }
    if (lumen::Trim(content).empty())
      continue;
    if (content.size() > MaxLineLength)
    {
      throw Error(path + ": header line " + std::to_string(line) + " is longer than the " +
        std::to_string(MaxLineLength) + " characters MetaIO reads");
    }
    const auto separator = content.find_first_of("=:");
    if (separator == std::string::npos)
    {
      throw Error(path + ": header line " + std::to_string(line) + " '" +
        lumen::Trim(content).substr(0, 60) + "' is not 'Key = Value'");
    }
    const std::string key = lumen::Trim(content.substr(0, separator));
    const std::string value = lumen::Trim(content.substr(separator + 1));
    if (key == "NDims")
      haveNDims = true;
    else if (DependsOnNDims(key) && !haveNDims)
      throw Error(path + ": " + key + " comes before NDims (MetaIO needs NDims first)");
    header.Fields[key] = value;
    if (key == "ElementDataFile")
    {
      header.DataOffset = at;
      return;
    }
  }
  throw Error(path + ": no ElementDataFile line in the first " +
    std::to_string(lumen::MaxTextHeaderBytes / 1024) + " KiB (not a MetaImage header)");
}

std::string Field(const lumen::MetaImageHeader& header, const std::string& key)
{
  const auto it = header.Fields.find(key);
  return it == header.Fields.end() ? std::string() : it->second;
}

void CheckValues(const std::string& path, lumen::MetaImageHeader& header)
{
  for (const char* required : { "NDims", "DimSize", "ElementType" })
    if (!header.Fields.count(required))
      throw Error(path + ": the header has no " + std::string(required));
  const std::int64_t ndims = Integer(path, "NDims", Field(header, "NDims"));
  if (ndims < 1 || ndims > 3)
  {
    throw Error(
      path + ": NDims = " + std::to_string(ndims) + ": only 1 to 3 dimensions are supported");
  }
  header.NDims = static_cast<int>(ndims);
  for (const auto& field : header.Fields)
  {
    if (DependsOnNDims(field.first))
    {
      const std::size_t n = static_cast<std::size_t>(ndims);
      Numbers(path, field.first, field.second, IsMatrix(field.first) ? n * n : n);
    }
    else if (IsNumber(field.first))
    {
      double v;
      if (!lumen::ParseDecimal(field.second, v, false))
      {
        throw Error(path + ": " + field.first + " = " + field.second.substr(0, 80) +
          ": not a number MetaIO can read");
      }
    }
  }
  const auto dims = Numbers(path, "DimSize", Field(header, "DimSize"), header.NDims);
  for (int i = 0; i < header.NDims; ++i)
  {
    if (dims[i] != static_cast<double>(static_cast<std::int64_t>(dims[i])))
      throw Error(path + ": DimSize = " + Field(header, "DimSize") + ": not integers");
    header.Dims[i] = static_cast<std::int64_t>(dims[i]);
  }
  const std::string spacingKey = header.Fields.count("ElementSpacing") ? "ElementSpacing"
    : header.Fields.count("ElementSize")                               ? "ElementSize"
                                                                       : "";
  if (!spacingKey.empty())
  {
    const auto spacing = Numbers(path, spacingKey, Field(header, spacingKey), header.NDims);
    for (int i = 0; i < header.NDims; ++i)
      header.Spacing[i] = spacing[i];
  }
  header.ElementType = Field(header, "ElementType");
  if (header.ElementType == "MET_LONG_LONG" || header.ElementType == "MET_ULONG_LONG")
  {
    throw Error(path + ": ElementType " + header.ElementType +
      " (64-bit integers) is not supported: VTK 9.1's MetaImage reader has no type for it and "
      "corrupts memory");
  }
  header.TypeSize = ElementTypeSize(header.ElementType);
  if (header.TypeSize == 0)
  {
    throw Error(path + ": ElementType '" + header.ElementType.substr(0, 40) +
      "' is not supported (MET_CHAR, MET_UCHAR, MET_SHORT, MET_USHORT, MET_INT, MET_UINT, "
      "MET_LONG, MET_ULONG, MET_FLOAT or MET_DOUBLE)");
  }
}

// LIST: one slice file name per line after the header; MetaIO skips a last line without a
// newline and leaves a slice it cannot open uninitialised, so both are refused here.
void CheckListSlices(const std::string& path, const lumen::MetaImageHeader& header,
  std::int64_t channels, std::int64_t headerSize)
{
  const auto words = lumen::Tokens(Field(header, "ElementDataFile"));
  int fileDims = header.NDims - 1;
  if (words.size() > 1)
  {
    std::int64_t d;
    if (lumen::ParseInteger(words[1], d) && d > 0 && d <= header.NDims)
      fileDims = static_cast<int>(d);
  }
  std::int64_t files = 1;
  std::uint64_t sliceBytes = static_cast<std::uint64_t>(header.TypeSize * channels);
  for (int i = 0; i < header.NDims; ++i)
  {
    if (i >= fileDims)
      files *= header.Dims[i];
    else
      sliceBytes *= static_cast<std::uint64_t>(header.Dims[i]);
  }
  const std::string list =
    lumen::ReadFilePrefix(path, header.DataOffset + 16 * lumen::MaxTextHeaderBytes)
      .substr(header.DataOffset);
  const std::string folder = lumen::FolderOf(path);
  std::size_t at = 0;
  for (std::int64_t i = 0; i < files; ++i)
  {
    const auto end = list.find('\n', at);
    if (end == std::string::npos)
    {
      throw Error(path + ": ElementDataFile = LIST names " + std::to_string(i) + " of the " +
        std::to_string(files) + " slice files the header needs");
    }
    const std::string name = lumen::Trim(list.substr(at, end - at));
    at = end + 1;
    const std::string slice = lumen::ResolveBeside(folder, name);
    if (lumen::RegularFileSize(slice) < 0)
    {
      throw Error(path + ": LIST slice " + std::to_string(i + 1) + " '" + name.substr(0, 200) +
        "': no such file");
    }
    lumen::CheckDataBytes(
      slice, headerSize > 0 ? static_cast<std::uint64_t>(headerSize) : 0, sliceBytes);
  }
}

void CheckData(const std::string& path, const lumen::MetaImageHeader& header)
{
  std::int64_t channels = 1;
  if (header.Fields.count("ElementNumberOfChannels"))
    channels = Integer(path, "ElementNumberOfChannels", Field(header, "ElementNumberOfChannels"));
  lumen::VoxelGrid grid;
  std::copy(header.Dims, header.Dims + 3, grid.Dims);
  grid.Components = channels;
  grid.BytesPerValue = header.TypeSize;
  const std::uint64_t expected = lumen::CheckGrid(path, grid);

  const std::int64_t headerSize = header.Fields.count("HeaderSize")
    ? Integer(path, "HeaderSize", Field(header, "HeaderSize"))
    : 0;
  if (headerSize < -1)
    throw Error(path + ": HeaderSize = " + std::to_string(headerSize) + " (expected -1 or more)");
  const bool compressed = IsTrue(Field(header, "CompressedData"));
  const bool binary = !header.Fields.count("BinaryData") || IsTrue(Field(header, "BinaryData"));
  const std::string dataFile = Field(header, "ElementDataFile");
  if (dataFile.find('%') != std::string::npos)
  {
    throw Error(path + ": ElementDataFile = " + dataFile.substr(0, 80) +
      ": file-name patterns are not supported (name one data file, or use LIST)");
  }
  if (dataFile.compare(0, 4, "LIST") == 0)
  {
    if (compressed || !binary)
      throw Error(
        path + ": ElementDataFile = LIST is supported for uncompressed binary slices only");
    CheckListSlices(path, header, channels, headerSize);
    return;
  }
  const bool local = dataFile == "LOCAL" || dataFile == "Local" || dataFile == "local";
  if (dataFile.empty())
    throw Error(path + ": ElementDataFile is empty");
  const std::string dataPath = local ? path : lumen::ResolveBeside(lumen::FolderOf(path), dataFile);
  const std::int64_t size = lumen::RegularFileSize(dataPath);
  if (size < 0)
    throw Error(path + ": ElementDataFile '" + dataFile.substr(0, 200) + "': no such file");
  std::uint64_t start = local ? header.DataOffset : 0;
  if (headerSize > 0)
    start = static_cast<std::uint64_t>(headerSize);
  if (!compressed)
  {
    if (headerSize == -1)
      start = static_cast<std::uint64_t>(size) > expected
        ? static_cast<std::uint64_t>(size) - expected
        : 0;
    if (binary)
      lumen::CheckDataBytes(dataPath, start, expected);
    else
      lumen::CheckAsciiValues(
        dataPath, start, expected / static_cast<std::uint64_t>(header.TypeSize));
    return;
  }
  if (!binary)
    throw Error(path + ": CompressedData needs BinaryData = True");
  const std::int64_t compressedSize = header.Fields.count("CompressedDataSize")
    ? Integer(path, "CompressedDataSize", Field(header, "CompressedDataSize"))
    : 0;
  if (compressedSize < 0)
    throw Error(path + ": CompressedDataSize = " + std::to_string(compressedSize) + " is negative");
  if (compressedSize == 0)
  {
    // Without CompressedDataSize MetaIO inflates the whole data stream from its first byte.
    if (local)
      throw Error(path +
        ": compressed LOCAL data needs CompressedDataSize (MetaIO would inflate the header)");
    start = 0;
  }
  else if (headerSize == -1)
    throw Error(path + ": HeaderSize = -1 cannot be combined with CompressedData");
  if (compressedSize > 0 &&
    start + static_cast<std::uint64_t>(compressedSize) > static_cast<std::uint64_t>(size))
  {
    throw Error(dataPath + ": truncated: " +
      std::to_string(
        static_cast<std::uint64_t>(size) > start ? static_cast<std::uint64_t>(size) - start : 0) +
      " bytes of compressed data where CompressedDataSize promises " +
      std::to_string(compressedSize));
  }
  lumen::InflateCapped(dataPath, start, compressedSize > 0 ? compressedSize : -1, expected,
    "the compressed voxel data");
}

// MetaIO reads MET_LONG and MET_ULONG as 4-byte values (MET_ValueTypeSize) into VTK's 8-byte
// long array: the first half of the buffer holds the voxels.
void FixLongVoxels(vtkImageData* image, const std::string& type)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const vtkIdType n = scalars->GetNumberOfTuples() * scalars->GetNumberOfComponents();
  vtkSmartPointer<vtkDataArray> fixed;
  if (type == "MET_LONG" || type == "MET_LONG_ARRAY")
    fixed = vtkSmartPointer<vtkIntArray>::New();
  else
    fixed = vtkSmartPointer<vtkUnsignedIntArray>::New();
  fixed->SetNumberOfComponents(scalars->GetNumberOfComponents());
  fixed->SetNumberOfTuples(scalars->GetNumberOfTuples());
  std::memcpy(
    fixed->GetVoidPointer(0), scalars->GetVoidPointer(0), static_cast<std::size_t>(n) * 4);
  fixed->SetName(scalars->GetName());
  image->GetPointData()->SetScalars(fixed);
}
}

lumen::MetaImageHeader lumen::CheckMetaImageHeader(const std::string& path)
{
  const std::string text = ReadFilePrefix(path, MaxTextHeaderBytes);
  MetaImageHeader header;
  ParseFields(path, text, header);
  CheckValues(path, header);
  CheckData(path, header);
  return header;
}

vtkSmartPointer<vtkImageData> lumen::ReadMetaImage(const std::string& path)
{
  const MetaImageHeader header = CheckMetaImageHeader(path);
  vtkNew<vtkMetaImageReader> reader;
  reader->SetFileName(path.c_str());
  UpdateReader(path, reader, true);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  if (!image->GetPointData()->GetScalars())
    return image;
  if (header.TypeSize == 4 && image->GetPointData()->GetScalars()->GetDataTypeSize() == 8)
    FixLongVoxels(image, header.ElementType);
  // vtkMetaImageReader takes |ElementSpacing|; the sign is the geometry policy's to judge.
  image->SetSpacing(header.Spacing);
  for (const char* key : { "TransformMatrix", "Rotation", "Orientation" })
  {
    const auto it = header.Fields.find(key);
    if (it == header.Fields.end() || header.NDims != 3)
      continue;
    std::vector<double> v;
    for (const auto& t : Tokens(it->second))
      v.push_back(std::strtod(t.c_str(), nullptr));
    // MetaImage stores the matrix column by column: the first three are the i axis.
    SetDirectionColumns(
      image, { { { v[0], v[1], v[2] }, { v[3], v[4], v[5] }, { v[6], v[7], v[8] } } });
  }
  return image;
}
