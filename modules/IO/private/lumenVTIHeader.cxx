#include "lumenVTIHeader.h"

#include "lumenCappedInflate.h"
#include "lumenError.h"
#include "lumenHeaderCheck.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <vector>

namespace
{
using lumen::Error;

constexpr std::size_t MaxTagBytes = 64 * 1024;
// Base64 text kept per inline array to decode its binary header (the block table).
constexpr std::size_t MaxKeptBase64 = 1024 * 1024;

struct Array
{
  std::string Name;
  std::string Type;
  std::string Format;
  std::int64_t Components = 1;
  std::uint64_t Offset = 0; // appended
  bool Point = true;        // PointData, else CellData
  std::uint64_t AsciiValues = 0;
  std::string Base64; // the first MaxKeptBase64 characters of inline binary data
  std::uint64_t Base64Length = 0;
};

struct Piece
{
  std::int64_t Extent[6] = { 0, -1, 0, -1, 0, -1 };
  std::vector<Array> Arrays;
};

struct File
{
  std::string Compressor;
  int HeaderBytes = 4; // UInt32 or UInt64
  bool HaveWhole = false;
  std::int64_t Whole[6] = { 0, -1, 0, -1, 0, -1 };
  std::string ScalarsName;
  std::vector<Piece> Pieces;
  bool Appended = false;
  std::string AppendedEncoding = "raw";
  std::uint64_t AppendedStart = 0; // the byte after '_'
  std::uint64_t AppendedBase64End = 0;
};

int TypeSize(const std::string& type)
{
  static const std::pair<const char*, int> types[] = { { "Int8", 1 }, { "UInt8", 1 },
    { "Int16", 2 }, { "UInt16", 2 }, { "Int32", 4 }, { "UInt32", 4 }, { "Int64", 8 },
    { "UInt64", 8 }, { "Float32", 4 }, { "Float64", 8 } };
  for (const auto& t : types)
    if (type == t.first)
      return t.second;
  return 0;
}

bool IsBase64(int c)
{
  return std::isalnum(c) || c == '+' || c == '/' || c == '=';
}

std::vector<unsigned char> DecodeBase64(const std::string& text)
{
  static const std::string alphabet =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> out;
  unsigned value = 0;
  int bits = 0;
  for (char c : text)
  {
    if (c == '=')
      break;
    const auto at = alphabet.find(c);
    if (at == std::string::npos)
      continue;
    value = (value << 6) | static_cast<unsigned>(at);
    bits += 6;
    if (bits >= 8)
    {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((value >> bits) & 0xff));
    }
  }
  return out;
}

// Attributes of a tag's text: name="value" pairs.
std::map<std::string, std::string> Attributes(const std::string& tag)
{
  std::map<std::string, std::string> attributes;
  std::size_t at = tag.find_first_of(" \t\r\n");
  while (at != std::string::npos && at < tag.size())
  {
    const auto eq = tag.find('=', at);
    if (eq == std::string::npos)
      break;
    const auto quote = tag.find_first_of("\"'", eq);
    if (quote == std::string::npos)
      break;
    const auto close = tag.find(tag[quote], quote + 1);
    if (close == std::string::npos)
      break;
    attributes[lumen::Trim(tag.substr(at, eq - at))] = tag.substr(quote + 1, close - quote - 1);
    at = close + 1;
  }
  return attributes;
}

std::string NameOf(const std::string& tag)
{
  std::size_t end = 0;
  while (end < tag.size() && !std::isspace(static_cast<unsigned char>(tag[end])) && tag[end] != '/')
    ++end;
  return tag.substr(0, end);
}

void Numbers(const std::string& path, const std::string& what, const std::string& text,
  std::size_t count, double* values)
{
  const auto tokens = lumen::Tokens(text);
  if (tokens.size() != count)
  {
    throw Error(path + ": " + what + " has " + std::to_string(tokens.size()) + " values (" +
      std::to_string(count) + " expected)");
  }
  for (std::size_t i = 0; i < count; ++i)
    if (!lumen::ParseDecimal(tokens[i], values[i], true))
      throw Error(path + ": " + what + ": '" + tokens[i].substr(0, 32) + "' is not a number");
}

void Extent(
  const std::string& path, const std::string& what, const std::string& text, std::int64_t* extent)
{
  const auto tokens = lumen::Tokens(text);
  if (tokens.size() != 6)
    throw Error(
      path + ": " + what + " has " + std::to_string(tokens.size()) + " values (6 expected)");
  for (int i = 0; i < 6; ++i)
  {
    if (!lumen::ParseInteger(tokens[i], extent[i]) || extent[i] < -1000000000 ||
      extent[i] > 1000000000)
      throw Error(
        path + ": " + what + ": '" + tokens[i].substr(0, 32) + "' is not an extent index");
  }
  static const char* axis[3] = { "x", "y", "z" };
  for (int i = 0; i < 3; ++i)
  {
    if (extent[2 * i] > extent[2 * i + 1])
    {
      throw Error(path + ": " + what + " " + text.substr(0, 80) + " is inverted along " + axis[i] +
        " (" + std::to_string(extent[2 * i]) + " > " + std::to_string(extent[2 * i + 1]) + ")");
    }
  }
}

class Scanner
{
public:
  Scanner(const std::string& path)
    : Path(path)
    , In(path, std::ios::binary)
    , Buffer(In.rdbuf())
  {
  }

  void Run(File& file)
  {
    Array* open = nullptr; // the DataArray whose content is being read
    int nested = 0;        // elements open inside it
    bool point = true;
    int c;
    while ((c = this->Next()) != EOF)
    {
      if (c != '<')
      {
        if (open && nested == 0)
          this->Content(*open, c);
        continue;
      }
      const std::string tag = this->Tag();
      if (tag.empty() || tag[0] == '?' || tag[0] == '!')
        continue;
      if (tag[0] == '/')
      {
        if (NameOf(tag.substr(1)) == "DataArray")
          this->EndContent(open);
        else if (nested > 0)
          --nested;
        continue;
      }
      const std::string name = NameOf(tag);
      if (open)
      {
        // Elements inside a DataArray (InformationKey and its values) are not its data; a
        // DataArray or Piece that opens before the array closes ends it.
        if (name != "DataArray" && name != "Piece" && name != "AppendedData")
        {
          if (tag.back() != '/')
            ++nested;
          continue;
        }
        this->EndContent(open);
        nested = 0;
      }
      const auto attributes = Attributes(tag);
      auto get = [&](const char* key)
      {
        const auto it = attributes.find(key);
        return it == attributes.end() ? std::string() : it->second;
      };
      if (name == "VTKFile")
      {
        if (get("type") != "ImageData")
          throw Error(
            this->Path + ": VTKFile type '" + get("type").substr(0, 40) + "' is not ImageData");
        file.Compressor = get("compressor");
        const std::string header = get("header_type");
        if (header == "UInt64")
          file.HeaderBytes = 8;
        else if (!header.empty() && header != "UInt32")
          throw Error(
            this->Path + ": header_type '" + header.substr(0, 40) + "' (UInt32 or UInt64)");
      }
      else if (name == "ImageData")
      {
        if (attributes.count("WholeExtent"))
        {
          Extent(this->Path, "WholeExtent", get("WholeExtent"), file.Whole);
          file.HaveWhole = true;
        }
        double values[9];
        if (attributes.count("Origin"))
          Numbers(this->Path, "Origin", get("Origin"), 3, values);
        if (attributes.count("Spacing"))
          Numbers(this->Path, "Spacing", get("Spacing"), 3, values);
        if (attributes.count("Direction"))
          Numbers(this->Path, "Direction", get("Direction"), 9, values);
      }
      else if (name == "Piece")
      {
        file.Pieces.emplace_back();
        Extent(this->Path, "Piece Extent", get("Extent"), file.Pieces.back().Extent);
      }
      else if (name == "PointData" || name == "CellData")
      {
        point = name == "PointData";
        if (point && file.ScalarsName.empty())
          file.ScalarsName = get("Scalars");
      }
      else if (name == "DataArray" && !file.Pieces.empty())
      {
        Array a;
        a.Name = get("Name");
        a.Type = get("type");
        a.Format = get("format").empty() ? "ascii" : get("format");
        a.Point = point;
        if (attributes.count("NumberOfComponents") &&
          (!lumen::ParseInteger(get("NumberOfComponents"), a.Components) || a.Components < 1 ||
            a.Components > 1000000))
          throw Error(this->Path + ": DataArray '" + a.Name + "': NumberOfComponents '" +
            get("NumberOfComponents").substr(0, 32) + "'");
        std::int64_t offset = 0;
        if (a.Format == "appended" && (!lumen::ParseInteger(get("offset"), offset) || offset < 0))
          throw Error(this->Path + ": DataArray '" + a.Name + "': offset '" +
            get("offset").substr(0, 32) + "'");
        a.Offset = static_cast<std::uint64_t>(offset);
        file.Pieces.back().Arrays.push_back(a);
        if (tag.back() != '/')
          open = &file.Pieces.back().Arrays.back();
      }
      else if (name == "AppendedData")
      {
        file.Appended = true;
        if (!get("encoding").empty())
          file.AppendedEncoding = get("encoding");
        while ((c = this->Next()) != EOF && c != '_')
          if (!std::isspace(c))
            throw Error(this->Path + ": AppendedData does not start with '_'");
        file.AppendedStart = this->Position;
        if (file.AppendedEncoding == "base64")
          this->ScanBase64Section(file);
        return; // raw bytes follow
      }
    }
  }

private:
  int Next()
  {
    const int c = this->Buffer->sbumpc();
    if (c != EOF)
      ++this->Position;
    return c;
  }

  std::string Tag()
  {
    std::string tag;
    int c;
    char quote = 0;
    while ((c = this->Next()) != EOF)
    {
      if (quote)
      {
        if (c == quote)
          quote = 0;
      }
      else if (c == '"' || c == '\'')
        quote = static_cast<char>(c);
      else if (c == '>')
      {
        if (tag.compare(0, 3, "!--") != 0 ||
          (tag.size() >= 5 && tag.compare(tag.size() - 2, 2, "--") == 0))
          return tag;
      }
      tag.push_back(static_cast<char>(c));
      if (tag.size() > MaxTagBytes)
        throw Error(this->Path + ": an XML tag longer than 64 KiB (not VTK XML image data)");
    }
    throw Error(this->Path + ": the XML ends inside a tag");
  }

  void Content(Array& a, int c)
  {
    if (a.Format == "ascii")
    {
      if (std::isspace(c))
        this->EndToken(a);
      else if (this->Token.size() < 64)
        this->Token.push_back(static_cast<char>(c));
      else
        throw Error(this->Path + ": DataArray '" + a.Name + "': ASCII value '" +
          this->Token.substr(0, 32) + "...' is not a number");
    }
    else if (a.Format == "binary" && !std::isspace(c))
    {
      if (!IsBase64(c))
      {
        throw Error(this->Path + ": DataArray '" + a.Name + "': corrupt base64 (character 0x" +
          Hex(c) + " at byte " + std::to_string(this->Position - 1) + ")");
      }
      ++a.Base64Length;
      if (a.Base64.size() < MaxKeptBase64)
        a.Base64.push_back(static_cast<char>(c));
    }
  }

  void EndToken(Array& a)
  {
    if (this->Token.empty())
      return;
    double v;
    if (!lumen::ParseDecimal(this->Token, v, true))
      throw Error(this->Path + ": DataArray '" + a.Name + "': ASCII value '" +
        this->Token.substr(0, 32) + "' is not a number");
    ++a.AsciiValues;
    this->Token.clear();
  }

  void EndContent(Array*& open)
  {
    if (open)
      this->EndToken(*open);
    open = nullptr;
  }

  void ScanBase64Section(File& file)
  {
    int c;
    while ((c = this->Next()) != EOF && c != '<')
    {
      if (!std::isspace(c) && !IsBase64(c))
      {
        throw Error(this->Path + ": AppendedData: corrupt base64 (character 0x" + Hex(c) +
          " at byte " + std::to_string(this->Position - 1) + ")");
      }
    }
    file.AppendedBase64End = this->Position - (c == '<' ? 1 : 0);
  }

  static std::string Hex(int c)
  {
    char text[8];
    std::snprintf(text, sizeof text, "%02x", c & 0xff);
    return text;
  }

  std::string Path;
  std::ifstream In;
  std::streambuf* Buffer;
  std::uint64_t Position = 0;
  std::string Token;
};

std::uint64_t Header(const std::vector<unsigned char>& bytes, std::size_t index, int size)
{
  std::uint64_t v = 0;
  for (int b = size - 1; b >= 0; --b)
    v = (v << 8) | bytes[index * size + b];
  return v;
}

// Pieces must lie in WholeExtent and cover it: VTK zero-fills what no piece holds.
void CheckPieces(const std::string& path, const File& file)
{
  if (file.Pieces.empty())
    throw Error(path + ": no Piece in the file");
  std::vector<std::int64_t> cuts[3];
  for (const auto& p : file.Pieces)
  {
    for (int i = 0; i < 3; ++i)
    {
      if (p.Extent[2 * i] < file.Whole[2 * i] || p.Extent[2 * i + 1] > file.Whole[2 * i + 1])
        throw Error(path + ": a Piece's Extent lies outside WholeExtent");
      cuts[i].push_back(p.Extent[2 * i]);
      cuts[i].push_back(p.Extent[2 * i + 1] + 1);
    }
  }
  if (file.Pieces.size() > 256)
    throw Error(path + ": more than 256 pieces in one file");
  for (auto& c : cuts)
  {
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  for (int i = 0; i < 3; ++i)
  {
    if (cuts[i].front() > file.Whole[2 * i] || cuts[i].back() < file.Whole[2 * i + 1] + 1)
      throw Error(
        path + ": the pieces do not cover WholeExtent (VTK would fill the rest with zeros)");
  }
  // Every cell of the grid the piece boundaries make must lie in a piece.
  for (std::size_t x = 0; x + 1 < cuts[0].size(); ++x)
    for (std::size_t y = 0; y + 1 < cuts[1].size(); ++y)
      for (std::size_t z = 0; z + 1 < cuts[2].size(); ++z)
      {
        const std::int64_t at[3] = { cuts[0][x], cuts[1][y], cuts[2][z] };
        bool covered = false;
        for (const auto& p : file.Pieces)
        {
          covered = true;
          for (int i = 0; i < 3 && covered; ++i)
            covered = at[i] >= p.Extent[2 * i] && at[i] <= p.Extent[2 * i + 1];
          if (covered)
            break;
        }
        if (!covered)
          throw Error(
            path + ": the pieces do not cover WholeExtent (VTK would fill the rest with zeros)");
      }
}

// The block table of compressed data: the uncompressed total, and each block's sizes.
struct Blocks
{
  std::uint64_t Count = 0, Size = 0, Last = 0;
  std::vector<std::uint64_t> Compressed;
  std::uint64_t Uncompressed() const
  {
    return Count == 0 ? 0 : (Count - 1) * Size + (Last ? Last : Size);
  }
};

std::string ArrayName(const Array& a)
{
  return "DataArray '" + a.Name.substr(0, 60) + "'";
}

void CheckSize(const std::string& path, const Array& a, std::uint64_t found, std::uint64_t expected)
{
  if (found != expected)
  {
    throw Error(path + ": " + ArrayName(a) + " holds " + std::to_string(found) +
      " bytes where its extent and type need " + std::to_string(expected));
  }
}

std::vector<unsigned char> ReadBytes(std::ifstream& in, std::uint64_t at, std::size_t n)
{
  std::vector<unsigned char> bytes(n);
  in.seekg(static_cast<std::streamoff>(at));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(n));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

void CheckAppendedRaw(
  const std::string& path, const File& file, const Array& a, std::uint64_t expected)
{
  std::ifstream in(path, std::ios::binary);
  const std::uint64_t size = static_cast<std::uint64_t>(lumen::RegularFileSize(path));
  const std::uint64_t at = file.AppendedStart + a.Offset;
  const int h = file.HeaderBytes;
  auto header = ReadBytes(in, at, static_cast<std::size_t>(h) * (file.Compressor.empty() ? 1 : 3));
  if (header.size() < static_cast<std::size_t>(h) * (file.Compressor.empty() ? 1 : 3))
    throw Error(path + ": " + ArrayName(a) + ": its appended data lies past the end of the file");
  if (file.Compressor.empty())
  {
    CheckSize(path, a, Header(header, 0, h), expected);
    if (at + h + expected > size)
      throw Error(path + ": truncated: " + ArrayName(a) + " ends past the end of the file");
    return;
  }
  Blocks b;
  b.Count = Header(header, 0, h);
  b.Size = Header(header, 1, h);
  b.Last = Header(header, 2, h);
  if (b.Count > expected + 1 || b.Count * static_cast<std::uint64_t>(h) > size)
    throw Error(
      path + ": " + ArrayName(a) + ": a block table of " + std::to_string(b.Count) + " blocks");
  CheckSize(path, a, b.Uncompressed(), expected);
  const auto table = ReadBytes(in, at + 3 * h, static_cast<std::size_t>(b.Count * h));
  if (table.size() < b.Count * h)
    throw Error(
      path + ": truncated: " + ArrayName(a) + "'s block table ends past the end of the file");
  std::uint64_t block = at + (3 + b.Count) * h;
  for (std::uint64_t i = 0; i < b.Count; ++i)
  {
    const std::uint64_t compressed = Header(table, static_cast<std::size_t>(i), h);
    if (block + compressed > size)
      throw Error(path + ": truncated: " + ArrayName(a) + "'s block " + std::to_string(i + 1) +
        " ends past the end of the file");
    if (file.Compressor == "vtkZLibDataCompressor")
    {
      const std::uint64_t want = i + 1 == b.Count && b.Last ? b.Last : b.Size;
      lumen::InflateCapped(path, block, static_cast<std::int64_t>(compressed), want,
        ArrayName(a) + " block " + std::to_string(i + 1));
    }
    block += compressed;
  }
}

// Inline binary and appended base64: the header decoded from the base64 text, the lengths
// compared with what the text holds.
void CheckBase64(const std::string& path, const File& file, const Array& a, const std::string& text,
  std::uint64_t available, std::uint64_t expected)
{
  const int h = file.HeaderBytes;
  auto chars = [](std::uint64_t bytes) { return (bytes + 2) / 3 * 4; };
  if (file.Compressor.empty())
  {
    const auto bytes = DecodeBase64(text.substr(0, static_cast<std::size_t>(chars(h))));
    if (bytes.size() < static_cast<std::size_t>(h))
      throw Error(path + ": truncated: " + ArrayName(a) + " has no size header");
    CheckSize(path, a, Header(bytes, 0, h), expected);
    if (available < chars(h + expected) - 3)
      throw Error(path + ": truncated: " + ArrayName(a) +
        " holds fewer base64 characters than its size needs");
    return;
  }
  // The compressed block table is encoded on its own, before the blocks.
  auto first = DecodeBase64(text.substr(0, static_cast<std::size_t>(chars(3 * h))));
  if (first.size() < static_cast<std::size_t>(3 * h))
    throw Error(path + ": truncated: " + ArrayName(a) + " has no block table");
  Blocks b;
  b.Count = Header(first, 0, h);
  b.Size = Header(first, 1, h);
  b.Last = Header(first, 2, h);
  if (b.Count > expected + 1 || chars((3 + b.Count) * h) > text.size())
    throw Error(
      path + ": " + ArrayName(a) + ": a block table of " + std::to_string(b.Count) + " blocks");
  CheckSize(path, a, b.Uncompressed(), expected);
  const auto table =
    DecodeBase64(text.substr(0, static_cast<std::size_t>(chars((3 + b.Count) * h))));
  std::uint64_t total = 0;
  for (std::uint64_t i = 0; i < b.Count; ++i)
    total += Header(table, static_cast<std::size_t>(3 + i), h);
  if (available < chars((3 + b.Count) * h) + chars(total) - 3)
    throw Error(path + ": truncated: " + ArrayName(a) +
      " holds fewer base64 characters than its blocks need");
}

std::string AppendedBase64(
  const std::string& path, const File& file, const Array& a, std::uint64_t& available)
{
  std::ifstream in(path, std::ios::binary);
  const std::uint64_t at = file.AppendedStart + a.Offset;
  if (at > file.AppendedBase64End)
    throw Error(path + ": " + ArrayName(a) + ": its offset lies past the appended data");
  available = file.AppendedBase64End - at;
  const auto bytes =
    ReadBytes(in, at, static_cast<std::size_t>(std::min<std::uint64_t>(available, MaxKeptBase64)));
  std::string text;
  for (unsigned char c : bytes)
    if (!std::isspace(c))
      text.push_back(static_cast<char>(c));
  return text;
}

void CheckArrays(const std::string& path, const File& file)
{
  for (const auto& p : file.Pieces)
  {
    std::uint64_t points = 1, cells = 1;
    for (int i = 0; i < 3; ++i)
    {
      const std::uint64_t n = static_cast<std::uint64_t>(p.Extent[2 * i + 1] - p.Extent[2 * i] + 1);
      points *= n;
      cells *= n > 1 ? n - 1 : 1;
    }
    for (const auto& a : p.Arrays)
    {
      const int size = TypeSize(a.Type);
      if (size == 0)
        throw Error(
          path + ": " + ArrayName(a) + ": type '" + a.Type.substr(0, 32) + "' is not supported");
      const std::uint64_t values =
        (a.Point ? points : cells) * static_cast<std::uint64_t>(a.Components);
      const std::uint64_t expected = values * static_cast<std::uint64_t>(size);
      if (a.Format == "ascii")
      {
        if (a.AsciiValues != values)
        {
          throw Error(path + ": " + ArrayName(a) + " holds " + std::to_string(a.AsciiValues) +
            " ASCII values where its extent needs " + std::to_string(values));
        }
      }
      else if (a.Format == "binary")
        CheckBase64(path, file, a, a.Base64, a.Base64Length, expected);
      else if (a.Format == "appended")
      {
        if (!file.Appended)
          throw Error(path + ": " + ArrayName(a) + " is appended but the file has no AppendedData");
        if (file.AppendedEncoding == "base64")
        {
          std::uint64_t available = 0;
          const std::string text = AppendedBase64(path, file, a, available);
          CheckBase64(path, file, a, text, available, expected);
        }
        else
          CheckAppendedRaw(path, file, a, expected);
      }
      else
        throw Error(path + ": " + ArrayName(a) + ": format '" + a.Format.substr(0, 32) +
          "' (ascii, binary or appended)");
    }
  }
}
}

void lumen::CheckVTIFile(const std::string& path)
{
  File file;
  Scanner(path).Run(file);
  if (!file.HaveWhole)
    throw Error(path + ": no ImageData WholeExtent (not VTK XML image data)");
  CheckPieces(path, file);
  // The grid VTK allocates, with the active scalars' components and type.
  VoxelGrid grid;
  for (int i = 0; i < 3; ++i)
    grid.Dims[i] = file.Whole[2 * i + 1] - file.Whole[2 * i] + 1;
  for (const auto& a : file.Pieces.front().Arrays)
  {
    if (a.Point && a.Name == file.ScalarsName)
    {
      grid.Components = a.Components;
      grid.BytesPerValue = std::max(TypeSize(a.Type), 1);
    }
  }
  CheckGrid(path, grid);
  CheckArrays(path, file);
}
