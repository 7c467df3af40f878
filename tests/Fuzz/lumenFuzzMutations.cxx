#include "lumenFuzzMutations.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

namespace
{
using lumen::fuzz::Bytes;

std::size_t Place(std::size_t size, std::mt19937& random)
{
  const std::size_t head = std::min<std::size_t>(size, 2048);
  return random() % 2 ? random() % head : random() % size;
}

// The byte-level mutations (the DICOM replay's from the start): kinds 0 to 5.
Bytes MutateBytes(Bytes v, unsigned kind, std::mt19937& random, std::string& what)
{
  const std::size_t at = Place(v.size(), random);
  if (kind == 0)
  {
    const int flips = 1 + static_cast<int>(random() % 4);
    for (int f = 0; f < flips; ++f)
      v[Place(v.size(), random)] ^= static_cast<std::uint8_t>(1u << (random() % 8));
    what = std::to_string(flips) + " bit flips";
  }
  else if (kind == 1)
  {
    static const std::uint8_t runs[][4] = { { 0xFF, 0xFF, 0xFF, 0xFF }, { 0, 0, 0, 0 },
      { 0xFE, 0xFF, 0x00, 0xE0 }, { 0xFE, 0xFF, 0xDD, 0xE0 }, { 0xFE, 0xFF, 0x0D, 0xE0 },
      { 0x00, 0x00, 0x00, 0x80 }, { 0xFF, 0x7F, 0, 0 }, { 'S', 'Q', 0, 0 }, { 'U', 'N', 0, 0 },
      { 'O', 'B', 0, 0 } };
    const auto& run = runs[random() % std::size(runs)];
    for (std::size_t i = 0; i < 4 && at + i < v.size(); ++i)
      v[at + i] = run[i];
    what = "4 bytes overwritten at " + std::to_string(at);
  }
  else if (kind == 2)
  {
    v.resize(at);
    what = "cut to " + std::to_string(at) + " bytes";
  }
  else if (kind == 3)
  {
    const std::size_t n = 1 + random() % 16;
    Bytes insert(n);
    for (auto& b : insert)
      b = static_cast<std::uint8_t>(random());
    v.insert(v.begin() + static_cast<std::ptrdiff_t>(at), insert.begin(), insert.end());
    what = std::to_string(n) + " bytes inserted at " + std::to_string(at);
  }
  else if (kind == 4)
  {
    const std::size_t n = std::min<std::size_t>(1 + random() % 16, v.size() - at);
    v.erase(
      v.begin() + static_cast<std::ptrdiff_t>(at), v.begin() + static_cast<std::ptrdiff_t>(at + n));
    what = std::to_string(n) + " bytes deleted at " + std::to_string(at);
  }
  else
  {
    v[at] = static_cast<std::uint8_t>(random());
    what = "byte " + std::to_string(at) + " replaced";
  }
  return v;
}

bool NumberByte(std::uint8_t c)
{
  return std::isdigit(c) || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E';
}

// A number of the text header (the first 4 KiB) replaced by an extreme one.
Bytes ReplaceNumber(Bytes v, std::mt19937& random, std::string& what)
{
  static const char* const numbers[] = { "0", "-1", "1", "2", "3", "4", "5", "7", "9", "255", "256",
    "-0", "0.5", "65535", "65536", "2147483647", "2147483648", "-2147483649", "4294967296",
    "9223372036854775807", "18446744073709551616", "1e19", "1e300", "-1e300", "1e-300", "nan",
    "inf", "-inf", "1e999", "00000000000000000000001" };
  // Numbers: maximal runs of digits, '.', signs and exponents that start with a digit or with a
  // minus before one; [start, stop) pairs.
  std::vector<std::pair<std::size_t, std::size_t>> found;
  const std::size_t end = std::min<std::size_t>(v.size(), 4096);
  for (std::size_t i = 0; i < end; ++i)
  {
    const bool starts =
      std::isdigit(v[i]) || (v[i] == '-' && i + 1 < v.size() && std::isdigit(v[i + 1]));
    if (!starts || (i > 0 && (std::isdigit(v[i - 1]) || v[i - 1] == '.')))
      continue;
    std::size_t stop = i + 1;
    while (stop < v.size() && NumberByte(v[stop]))
      ++stop;
    found.emplace_back(i, stop);
    i = stop;
  }
  if (found.empty())
    return MutateBytes(v, 5, random, what);
  const auto [at, stop] = found[random() % found.size()];
  const char* number = numbers[random() % std::size(numbers)];
  v.erase(
    v.begin() + static_cast<std::ptrdiff_t>(at), v.begin() + static_cast<std::ptrdiff_t>(stop));
  v.insert(v.begin() + static_cast<std::ptrdiff_t>(at), number, number + std::strlen(number));
  what = "number at " + std::to_string(at) + " set to " + number;
  return v;
}

// A line of the header deleted, duplicated or cut short (its newline and everything after it
// gone, as in a header without a final newline).
Bytes LineOperation(Bytes v, std::mt19937& random, std::string& what)
{
  std::vector<std::size_t> starts{ 0 };
  const std::size_t end = std::min<std::size_t>(v.size(), 4096);
  for (std::size_t i = 0; i + 1 < end; ++i)
    if (v[i] == '\n')
      starts.push_back(i + 1);
  const std::size_t line = random() % starts.size();
  const std::size_t begin = starts[line];
  std::size_t stop = begin;
  while (stop < v.size() && v[stop] != '\n')
    ++stop;
  const std::size_t withNewline = std::min(stop + 1, v.size());
  const unsigned kind = random() % 3;
  if (kind == 0)
  {
    v.erase(v.begin() + static_cast<std::ptrdiff_t>(begin),
      v.begin() + static_cast<std::ptrdiff_t>(withNewline));
    what = "line " + std::to_string(line) + " deleted";
  }
  else if (kind == 1)
  {
    const Bytes copy(v.begin() + static_cast<std::ptrdiff_t>(begin),
      v.begin() + static_cast<std::ptrdiff_t>(withNewline));
    v.insert(v.begin() + static_cast<std::ptrdiff_t>(withNewline), copy.begin(), copy.end());
    what = "line " + std::to_string(line) + " duplicated";
  }
  else
  {
    v.resize(stop);
    what = "cut at the end of line " + std::to_string(line) + " (no newline)";
  }
  return v;
}

// A dictionary token inserted at a line start, or written over bytes.
Bytes InsertToken(
  Bytes v, const std::vector<Bytes>& tokens, std::mt19937& random, std::string& what)
{
  if (tokens.empty())
    return MutateBytes(v, 3, random, what);
  const Bytes& token = tokens[random() % tokens.size()];
  std::size_t at = Place(v.size(), random);
  if (random() % 2)
  {
    while (at > 0 && v[at - 1] != '\n')
      --at;
    v.insert(v.begin() + static_cast<std::ptrdiff_t>(at), token.begin(), token.end());
    what = "token of " + std::to_string(token.size()) + " bytes inserted at " + std::to_string(at);
  }
  else
  {
    for (std::size_t i = 0; i < token.size() && at + i < v.size(); ++i)
      v[at + i] = token[i];
    what = "token of " + std::to_string(token.size()) + " bytes written at " + std::to_string(at);
  }
  return v;
}

// A little-endian integer or float field of a binary header (the first `bytes`) overwritten.
Bytes OverwriteField(Bytes v, std::size_t bytes, std::mt19937& random, std::string& what)
{
  static const std::int64_t integers[] = { 0, -1, 1, 2, 3, 4, 5, 7, 8, 255, 256, 32767, -32768,
    65535, 2147483647, -2147483647 - 1, 4294967295LL, 1LL << 40, 348, 352, 540, 1000000 };
  static const double reals[] = { 0.0, -1.0, -0.0, 1e-300, 1e300, 1e30f, -1e30f, 0.5 };
  const unsigned width = 2u << (random() % 3); // 2, 4 or 8 bytes
  const std::size_t span = std::min(bytes, v.size());
  if (span < width)
    return MutateBytes(v, 5, random, what);
  const std::size_t at = (random() % (span - width + 1)) & ~std::size_t(1);
  std::uint8_t field[8] = {};
  const unsigned choice = random() % (std::size(integers) + std::size(reals) + 2);
  if (choice < std::size(integers))
  {
    const std::uint64_t x = static_cast<std::uint64_t>(integers[choice]);
    for (unsigned i = 0; i < 8; ++i)
      field[i] = static_cast<std::uint8_t>(x >> (8 * i));
    what = std::to_string(width) + "-byte field at " + std::to_string(at) + " set to " +
      std::to_string(integers[choice]);
  }
  else
  {
    const std::size_t r = choice - std::size(integers);
    const double d = r < std::size(reals)
      ? reals[r]
      : (r == std::size(reals) ? std::numeric_limits<double>::quiet_NaN()
                               : std::numeric_limits<double>::infinity());
    const float f = static_cast<float>(d);
    if (width == 8)
      std::memcpy(field, &d, 8);
    else
      std::memcpy(field, &f, 4);
    what = std::to_string(width) + "-byte field at " + std::to_string(at) + " set to the float " +
      std::to_string(d);
  }
  std::memcpy(v.data() + at, field, width);
  return v;
}
}

std::vector<Bytes> lumen::fuzz::ReadDictionary(const std::string& path)
{
  std::ifstream in(path);
  std::vector<Bytes> tokens;
  std::string line;
  while (std::getline(in, line))
  {
    const auto open = line.find('"');
    const auto close = line.rfind('"');
    if (line.empty() || line[0] == '#' || open == std::string::npos || close <= open)
      continue;
    Bytes token;
    for (std::size_t i = open + 1; i < close; ++i)
    {
      if (line[i] == '\\' && i + 1 < close && line[i + 1] == 'x' && i + 3 < close)
      {
        token.push_back(static_cast<std::uint8_t>(std::stoi(line.substr(i + 2, 2), nullptr, 16)));
        i += 3;
      }
      else if (line[i] == '\\' && i + 1 < close)
        token.push_back(static_cast<std::uint8_t>(line[++i]));
      else
        token.push_back(static_cast<std::uint8_t>(line[i]));
    }
    if (!token.empty())
      tokens.push_back(token);
  }
  return tokens;
}

lumen::fuzz::Bytes lumen::fuzz::Mutate(
  const Bytes& seed, const MutationSettings& settings, std::mt19937& random, std::string& what)
{
  if (seed.empty())
    return seed;
  // Byte-level kinds 0-5; the text kinds (6-8) and the field kind (9) three times as often
  // each as one byte-level kind when they are on.
  std::vector<unsigned> kinds{ 0, 1, 2, 3, 4, 5 };
  if (settings.Text)
    kinds.insert(kinds.end(), { 6, 6, 6, 7, 7, 7, 8, 8, 8 });
  else if (!settings.Tokens.empty())
    kinds.insert(kinds.end(), { 8, 8 });
  if (settings.FieldBytes > 0)
    kinds.insert(kinds.end(), { 9, 9, 9, 9, 9, 9 });
  const unsigned kind = kinds[random() % kinds.size()];
  if (kind == 6)
    return ReplaceNumber(seed, random, what);
  if (kind == 7)
    return LineOperation(seed, random, what);
  if (kind == 8)
    return InsertToken(seed, settings.Tokens, random, what);
  if (kind == 9)
    return OverwriteField(seed, settings.FieldBytes, random, what);
  return MutateBytes(seed, kind, random, what);
}
