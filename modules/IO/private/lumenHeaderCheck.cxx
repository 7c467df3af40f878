#include "lumenHeaderCheck.h"

#include "lumenError.h"
#include "lumenMemoryLimit.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <sys/stat.h>

std::string lumen::ReadFilePrefix(const std::string& path, std::size_t maxBytes)
{
  std::ifstream in(path, std::ios::binary);
  std::string text(maxBytes, '\0');
  in.read(&text[0], static_cast<std::streamsize>(maxBytes));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

std::int64_t lumen::RegularFileSize(const std::string& path)
{
  struct stat info;
  if (stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode))
    return -1;
  return static_cast<std::int64_t>(info.st_size);
}

std::string lumen::FolderOf(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string lumen::ResolveBeside(const std::string& folder, const std::string& name)
{
  return !name.empty() && name[0] == '/' ? name : folder + name;
}

std::vector<std::string> lumen::Tokens(const std::string& text)
{
  std::istringstream is(text);
  std::vector<std::string> tokens;
  std::string token;
  while (is >> token)
    tokens.push_back(token);
  return tokens;
}

std::string lumen::LowerCase(std::string text)
{
  std::transform(
    text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

std::string lumen::Trim(const std::string& text)
{
  const auto begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos)
    return "";
  const auto end = text.find_last_not_of(" \t\r\n");
  return text.substr(begin, end - begin + 1);
}

bool lumen::ParseDecimal(const std::string& token, double& value, bool allowNonFinite)
{
  const std::string t = LowerCase(token);
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-'))
    ++i;
  const std::string rest = t.substr(i);
  if (rest == "nan" || rest == "inf" || rest == "infinity")
  {
    if (!allowNonFinite)
      return false;
    value = rest == "nan" ? std::nan("") : (t[0] == '-' ? -HUGE_VAL : HUGE_VAL);
    return true;
  }
  std::size_t digits = 0;
  while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i])))
    ++i, ++digits;
  if (i < t.size() && t[i] == '.')
  {
    ++i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i])))
      ++i, ++digits;
  }
  if (digits == 0)
    return false;
  if (i < t.size() && t[i] == 'e')
  {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-'))
      ++i;
    std::size_t exponent = 0;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i])))
      ++i, ++exponent;
    if (exponent == 0)
      return false;
  }
  if (i != t.size())
    return false;
  value = std::strtod(t.c_str(), nullptr);
  return true;
}

bool lumen::ParseInteger(const std::string& token, std::int64_t& value)
{
  double v = 0;
  if (!ParseDecimal(token, v, false) || v != std::floor(v) || std::fabs(v) > 9.0e18)
    return false;
  value = static_cast<std::int64_t>(v);
  return true;
}

std::string lumen::DescribeBinaryByte(const std::string& text, std::size_t offset)
{
  const auto line = 1 + std::count(text.begin(), text.begin() + offset, '\n');
  return "line " + std::to_string(line);
}

std::size_t lumen::FindBinaryByte(const std::string& text, std::size_t end)
{
  for (std::size_t i = 0; i < end && i < text.size(); ++i)
  {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 && c != '\t' && c != '\r' && c != '\n')
      return i;
  }
  return std::string::npos;
}

std::uint64_t lumen::CheckGrid(const std::string& path, const VoxelGrid& grid)
{
  static const char* axis[3] = { "x", "y", "z" };
  for (int i = 0; i < 3; ++i)
  {
    if (grid.Dims[i] < 1)
    {
      throw Error(path + ": the header gives " + std::to_string(grid.Dims[i]) + " voxels along " +
        axis[i] + " (at least 1 needed)");
    }
    if (grid.Dims[i] > INT_MAX)
    {
      throw Error(path + ": the header gives " + std::to_string(grid.Dims[i]) + " voxels along " +
        axis[i] + ", more than VTK's extents hold (" + std::to_string(INT_MAX) + ")");
    }
  }
  CheckOneComponent(path, grid.Components);
  return CheckVolumeMemory(path, grid.Dims, grid.Components, grid.BytesPerValue);
}

void lumen::CheckDataBytes(
  const std::string& dataPath, std::uint64_t offset, std::uint64_t expected)
{
  const std::int64_t size = RegularFileSize(dataPath);
  if (size < 0)
    throw Error(dataPath + ": no such data file");
  const std::uint64_t available =
    static_cast<std::uint64_t>(size) > offset ? static_cast<std::uint64_t>(size) - offset : 0;
  if (available < expected)
  {
    throw Error(dataPath + ": truncated: " + std::to_string(available) +
      " bytes of voxel data where the header promises " + std::to_string(expected));
  }
}

void lumen::CheckOneComponent(const std::string& path, std::int64_t components)
{
  if (components != 1)
  {
    throw Error(path + ": " + std::to_string(components) +
      "-component volumes are not supported (expected one scalar per voxel)");
  }
}

void lumen::CheckAsciiValues(const std::string& path, std::uint64_t offset, std::uint64_t needed)
{
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(offset));
  std::uint64_t found = 0;
  std::string token;
  // Tokens are read a character at a time with a length cap, so binary data without blanks
  // cannot grow a string without bound.
  auto check = [&]()
  {
    double value;
    if (token.size() > 64 || !ParseDecimal(token, value, true))
    {
      throw Error(path + ": ASCII voxel data: '" + token.substr(0, 32) + "' at value " +
        std::to_string(found + 1) + " is not a number");
    }
    ++found;
    token.clear();
  };
  std::streambuf* buffer = in.rdbuf();
  while (found < needed && in)
  {
    const int c = buffer->sbumpc();
    if (c == std::char_traits<char>::eof())
      break;
    if (std::isspace(c))
    {
      if (!token.empty())
        check();
      continue;
    }
    token.push_back(static_cast<char>(c));
    if (token.size() > 64)
      check();
  }
  if (found < needed && !token.empty())
    check();
  if (found < needed)
  {
    throw Error(path + ": truncated: " + std::to_string(found) +
      " ASCII values where the header promises " + std::to_string(needed));
  }
}
