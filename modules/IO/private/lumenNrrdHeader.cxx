#include "lumenNrrdHeader.h"

#include "lumenCappedInflate.h"
#include "lumenError.h"
#include "lumenHeaderCheck.h"
#include "lumenReaderSupport.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkNrrdReader.h>

#include <cctype>
#include <climits>
#include <cmath>
#include <cstdio>

namespace
{
using lumen::Error;

// vtkNrrdReader reads this much and looks for the blank line in it.
constexpr std::size_t VTKHeaderBuffer = 0x400000 - 1;

int TypeSize(const std::string& type)
{
  static const std::pair<const char*, int> types[] = { { "signed char", 1 }, { "int8", 1 },
    { "int8_t", 1 }, { "uchar", 1 }, { "unsigned char", 1 }, { "uint8", 1 }, { "uint8_t", 1 },
    { "short", 2 }, { "short int", 2 }, { "signed short", 2 }, { "signed short int", 2 },
    { "int16", 2 }, { "int16_t", 2 }, { "ushort", 2 }, { "unsigned short", 2 },
    { "unsigned short int", 2 }, { "uint16", 2 }, { "uint16_t", 2 }, { "int", 4 },
    { "signed int", 4 }, { "int32", 4 }, { "int32_t", 4 }, { "uint", 4 }, { "unsigned int", 4 },
    { "uint32", 4 }, { "uint32_t", 4 }, { "longlong", 8 }, { "long long", 8 },
    { "long long int", 8 }, { "signed long long", 8 }, { "signed long long int", 8 },
    { "int64", 8 }, { "int64_t", 8 }, { "ulonglong", 8 }, { "unsigned long long", 8 },
    { "unsigned long long int", 8 }, { "uint64", 8 }, { "uint64_t", 8 }, { "float", 4 },
    { "double", 8 } };
  for (const auto& t : types)
    if (type == t.first)
      return t.second;
  return 0;
}

// "(1,0,0)" as three numbers; false when it is not a vector of numbers.
bool ParseVector(const std::string& text, std::vector<double>& values)
{
  const std::string t = lumen::Trim(text);
  if (t.size() < 2 || t.front() != '(' || t.back() != ')')
    return false;
  values.clear();
  std::size_t at = 1;
  while (true)
  {
    const auto comma = t.find(',', at);
    const auto end = comma == std::string::npos ? t.size() - 1 : comma;
    double v;
    if (!lumen::ParseDecimal(lumen::Trim(t.substr(at, end - at)), v, true))
      return false;
    values.push_back(v);
    if (comma == std::string::npos)
      return true;
    at = comma + 1;
  }
}

struct Parsed
{
  int Dimension = 0;
  std::vector<std::int64_t> Sizes;
  std::vector<double> Spacings;
  int TypeSize = 0;
  std::string Encoding = "raw";
  std::vector<std::string> DataFiles;
  std::size_t HeaderEnd = 0; // where attached data starts
  bool BlankLine = false;
  lumen::NrrdHeader Header;
};

std::string Where(int line)
{
  return "header line " + std::to_string(line);
}

// "<format> <min> <max> <step> [<subdim>]": snprintf'd by VTK with one int; refused unless the
// format has exactly one integer conversion and the range is finite and forward.
void ExpandPattern(const std::string& path, const std::vector<std::string>& words, Parsed& p)
{
  const std::string& format = words[0];
  int conversions = 0;
  for (std::size_t i = 0; i < format.size(); ++i)
  {
    if (format[i] != '%')
      continue;
    if (i + 1 < format.size() && format[i + 1] == '%')
    {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < format.size() &&
      (std::isdigit(static_cast<unsigned char>(format[j])) || format[j] == '0'))
      ++j;
    if (j >= format.size() || (format[j] != 'd' && format[j] != 'i') || j - i > 4)
      throw Error(
        path + ": data file pattern '" + format.substr(0, 80) + "': only %d, %0Nd are supported");
    ++conversions;
    i = j;
  }
  std::int64_t min, max, step;
  if (conversions != 1 || !lumen::ParseInteger(words[1], min) ||
    !lumen::ParseInteger(words[2], max) || !lumen::ParseInteger(words[3], step))
    throw Error(path + ": data file pattern needs '<format with one %d> <min> <max> <step>'");
  if (step < 1 || min > max || min < INT_MIN / 2 || max > INT_MAX / 2 ||
    (max - min) / step >= 100000)
  {
    throw Error(path + ": data file pattern range " + words[1] + " " + words[2] + " " + words[3] +
      ": needs min <= max, a positive step and at most 100000 files");
  }
  for (std::int64_t i = min; i <= max; i += step)
  {
    char name[4096];
    std::snprintf(name, sizeof name, format.c_str(), static_cast<int>(i));
    p.DataFiles.push_back(name);
  }
}

// "sizes" and "spacings": one value per dimension, sizes 1 to INT_MAX, spacings numbers.
void ParseCounts(const std::string& path, const std::string& field, const std::string& value,
  int dimension, int line, Parsed& p)
{
  const auto tokens = lumen::Tokens(value);
  if (dimension < 1 || tokens.size() != static_cast<std::size_t>(dimension))
  {
    throw Error(path + ": " + field + " has " + std::to_string(tokens.size()) +
      " values where the dimension is " + std::to_string(dimension) + " (" + Where(line) + ")");
  }
  if (field == "spacings")
    p.Spacings.clear();
  else
    p.Sizes.clear();
  for (const auto& t : tokens)
  {
    if (field == "sizes")
    {
      std::int64_t n;
      if (!lumen::ParseInteger(t, n))
        throw Error(path + ": sizes: '" + t.substr(0, 32) + "' is not an integer");
      if (n < 1 || n > INT_MAX)
      {
        throw Error(path + ": sizes: " + t.substr(0, 32) + " voxels along an axis (1 to " +
          std::to_string(INT_MAX) + " needed)");
      }
      p.Sizes.push_back(n);
    }
    else
    {
      double v;
      if (!lumen::ParseDecimal(t, v, true))
        throw Error(path + ": spacings: '" + t.substr(0, 32) + "' is not a number");
      p.Spacings.push_back(v);
    }
  }
}

void ParseLines(const std::string& path, const std::string& text, Parsed& p)
{
  std::size_t at = 0;
  int line = 0;
  int dimension = 0;
  while (at < text.size())
  {
    ++line;
    auto end = text.find('\n', at);
    if (end == std::string::npos)
      end = text.size();
    const std::string rawLine = text.substr(at, end - at);
    const std::string content = lumen::Trim(rawLine);
    at = end + 1;
    if (line == 1)
    {
      if (content.compare(0, 4, "NRRD") != 0)
        throw Error(path + ": not a NRRD header (the first line is not NRRD000N)");
      continue;
    }
    if (rawLine.empty())
      break; // the blank line: VTK stops here
    if (content.empty() || content[0] == '#')
      continue;
    const auto colon = content.find(": ");
    if (colon == std::string::npos)
      continue; // key:=value pairs and other lines, which VTK ignores
    const std::string field = content.substr(0, colon);
    const std::string value = lumen::Trim(content.substr(colon + 2));
    if (field == "dimension" || field == "space dimension")
    {
      std::int64_t d;
      if (!lumen::ParseInteger(value, d) || d < 1 || d > 4)
        throw Error(path + ": " + field + ": '" + value.substr(0, 40) + "' (expected 1 to 4)");
      dimension = static_cast<int>(d);
      if (field == "dimension")
        p.Dimension = dimension;
    }
    else if (field == "space")
    {
      dimension = 3;
      p.Header.Space = lumen::LowerCase(value);
    }
    else if (field == "sizes" || field == "spacings")
      ParseCounts(path, field, value, dimension, line, p);
    else if (field == "type")
    {
      p.TypeSize = TypeSize(value);
      if (p.TypeSize == 0)
        throw Error(path + ": type '" + value.substr(0, 40) + "' is not supported");
    }
    else if (field == "encoding")
    {
      const std::string e = lumen::LowerCase(value);
      if (e == "raw")
        p.Encoding = "raw";
      else if (e == "ascii" || e == "txt" || e == "text")
        p.Encoding = "ascii";
      else if (e == "gzip" || e == "gz")
        p.Encoding = "gzip";
      else
        throw Error(
          path + ": encoding '" + value.substr(0, 40) + "' is not supported (raw, ascii or gzip)");
    }
    else if (field == "endian")
    {
      if (value != "little" && value != "big")
        throw Error(path + ": endian '" + value.substr(0, 40) + "' (expected little or big)");
    }
    else if (field == "data file" || field == "datafile")
    {
      const auto words = lumen::Tokens(value);
      if (words.empty())
        throw Error(path + ": data file is empty");
      if (words[0] == "LIST")
      {
        // One file per line to the end of the header.
        while (at < text.size())
        {
          auto e = text.find('\n', at);
          if (e == std::string::npos)
            e = text.size();
          // VTK keeps the line as it is (its trim() result is discarded).
          const std::string name = text.substr(at, e - at);
          at = e + 1;
          if (name.empty())
            break;
          p.DataFiles.push_back(name);
        }
        break;
      }
      if (words.size() >= 4)
        ExpandPattern(path, words, p);
      else
        p.DataFiles.push_back(value);
    }
    else if (field == "space origin")
    {
      if (!ParseVector(value, p.Header.Origin))
        throw Error(
          path + ": space origin '" + value.substr(0, 80) + "' is not a vector of numbers");
    }
    else if (field == "space directions")
    {
      // VTK takes each vector's length as the spacing, and 0 for "none".
      p.Spacings.clear();
      p.Header.Axes.clear();
      for (const auto& token : lumen::Tokens(value))
      {
        if (token == "none")
        {
          p.Spacings.push_back(0.0);
          continue;
        }
        std::vector<double> v;
        if (!ParseVector(token, v) || v.size() != 3)
        {
          throw Error(path + ": space directions: '" + token.substr(0, 80) +
            "' is not a vector of three numbers");
        }
        p.Header.Axes.push_back({ { v[0], v[1], v[2] } });
        p.Spacings.push_back(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
      }
    }
  }
}

// The header region as vtkNrrdReader finds it, refusing what would make it loop.
std::string HeaderRegion(const std::string& path, Parsed& p)
{
  const std::string buffer = lumen::ReadFilePrefix(path, VTKHeaderBuffer);
  std::size_t end = std::string::npos;
  for (std::size_t s = buffer.find('\n', 1); s != std::string::npos; s = buffer.find('\n', s + 1))
  {
    if (s + 1 < buffer.size() && buffer[s + 1] == '\n')
    {
      end = s + 2;
      break;
    }
    if (s + 2 < buffer.size() && buffer[s + 1] == '\r' && buffer[s + 2] == '\n')
    {
      end = s + 3;
      break;
    }
  }
  const std::size_t binary =
    lumen::FindBinaryByte(buffer, end == std::string::npos ? buffer.size() : end);
  if (binary != std::string::npos)
  {
    throw Error(path + ": binary data in the header at " +
      lumen::DescribeBinaryByte(buffer, binary) +
      " (not a NRRD header, or no blank line before the data)");
  }
  if (end != std::string::npos)
  {
    p.BlankLine = true;
    p.HeaderEnd = end;
    return buffer.substr(0, end);
  }
  if (static_cast<std::int64_t>(buffer.size()) < lumen::RegularFileSize(path))
    throw Error(path + ": no blank line ends the header in its first 4 MiB");
  if (!buffer.empty() && buffer.back() != '\n')
  {
    throw Error(path +
      ": the header's last line has no newline (VTK 9.1's NRRD reader would "
      "loop forever)");
  }
  p.HeaderEnd = buffer.size();
  return buffer;
}

void CheckData(const std::string& path, Parsed& p)
{
  if (p.Sizes.empty())
    throw Error(path + ": the header has no sizes");
  if (p.TypeSize == 0)
    throw Error(path + ": the header has no type");
  // vtkNrrdReader's guess: a first axis of 9 or fewer voxels (or a fourth axis, or a first
  // spacing of 0) holds vector components.
  std::vector<std::int64_t> dims = p.Sizes;
  std::int64_t components = 1;
  double firstSpacing = p.Spacings.empty() ? 1.0 : p.Spacings[0];
  if (dims.size() > 3 || dims[0] <= 9 || firstSpacing == 0)
  {
    components = dims[0];
    dims.erase(dims.begin());
    if (p.Sizes.size() == 3 && components != 1)
    {
      throw Error(path + ": vtkNrrdReader takes a first axis of " + std::to_string(components) +
        " voxels for vector components; scalar volumes need more than 9 voxels along x");
    }
  }
  lumen::VoxelGrid grid;
  for (std::size_t i = 0; i < 3; ++i)
    grid.Dims[i] = i < dims.size() ? dims[i] : 1;
  grid.Components = components;
  grid.BytesPerValue = p.TypeSize;
  const std::uint64_t expected = lumen::CheckGrid(path, grid);

  const std::string folder = lumen::FolderOf(path);
  std::vector<std::string> files;
  for (const auto& f : p.DataFiles)
    files.push_back(lumen::ResolveBeside(folder, f));
  if (files.empty() && !p.BlankLine)
    throw Error(path + ": the header names no data file and no blank line starts attached data");
  if (files.size() > 1 && static_cast<std::int64_t>(files.size()) != grid.Dims[2])
  {
    throw Error(path + ": " + std::to_string(files.size()) + " data files for " +
      std::to_string(grid.Dims[2]) + " slices");
  }
  if (p.Encoding == "gzip")
  {
    if (files.size() > 1)
      throw Error(
        path + ": gzip data in several files: VTK 9.1's NRRD reader reads only the first");
    if (expected > static_cast<std::uint64_t>(INT_MAX))
      throw Error(path + ": gzip data over 2 GiB: VTK 9.1's NRRD reader cannot read it");
    if (files.empty())
      lumen::InflateCapped(path, p.HeaderEnd, -1, expected, "the gzip data");
    else if (lumen::RegularFileSize(files[0]) < 0)
      throw Error(files[0] + ": no such data file");
    else
      lumen::InflateCapped(files[0], 0, -1, expected, "the gzip data");
    return;
  }
  if (p.Encoding == "ascii")
  {
    if (files.empty())
      throw Error(path +
        ": ASCII data attached to the header: VTK 9.1's NRRD reader reads it from the file's first "
        "byte");
    if (p.TypeSize == 1)
      throw Error(path + ": ASCII 8-bit data: VTK 9.1's NRRD reader reads characters, not numbers");
    const std::uint64_t values = expected / static_cast<std::uint64_t>(p.TypeSize);
    for (const auto& f : files)
    {
      if (lumen::RegularFileSize(f) < 0)
        throw Error(f + ": no such data file");
      lumen::CheckAsciiValues(f, 0, values / files.size());
    }
    return;
  }
  if (files.empty())
    lumen::CheckDataBytes(path, p.HeaderEnd, expected);
  for (const auto& f : files)
    lumen::CheckDataBytes(f, 0, expected / files.size());
}
}

lumen::NrrdHeader lumen::CheckNrrdHeader(const std::string& path)
{
  Parsed p;
  const std::string text = HeaderRegion(path, p);
  ParseLines(path, text, p);
  CheckData(path, p);
  return p.Header;
}

vtkSmartPointer<vtkImageData> lumen::ReadNrrd(const std::string& path)
{
  const NrrdHeader header = CheckNrrdHeader(path);
  vtkNew<vtkNrrdReader> reader;
  reader->SetFileName(path.c_str());
  UpdateReader(path, reader);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  // Anatomical spaces to LPS: RAS flips x and y, LAS flips y; others are taken as they are.
  const bool ras = header.Space == "right-anterior-superior" || header.Space == "ras";
  const bool las = header.Space == "left-anterior-superior" || header.Space == "las";
  const double flipX = ras ? -1.0 : 1.0;
  const double flipY = (ras || las) ? -1.0 : 1.0;
  if (header.Axes.size() == 3)
  {
    auto axes = header.Axes;
    for (auto& a : axes)
    {
      a[0] *= flipX;
      a[1] *= flipY;
    }
    SetDirectionColumns(image, { { axes[0], axes[1], axes[2] } });
    image->SetSpacing(
      std::sqrt(axes[0][0] * axes[0][0] + axes[0][1] * axes[0][1] + axes[0][2] * axes[0][2]),
      std::sqrt(axes[1][0] * axes[1][0] + axes[1][1] * axes[1][1] + axes[1][2] * axes[1][2]),
      std::sqrt(axes[2][0] * axes[2][0] + axes[2][1] * axes[2][1] + axes[2][2] * axes[2][2]));
  }
  if (header.Origin.size() == 3)
    image->SetOrigin(flipX * header.Origin[0], flipY * header.Origin[1], header.Origin[2]);
  return image;
}
