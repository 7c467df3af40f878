#include "lumenDICOMStructureCheck.h"

#include "lumenDICOMCodestreamCheck.h"

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <iterator>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace
{
constexpr std::uint32_t Undefined = 0xFFFFFFFFu;
constexpr std::uint32_t ItemTag = 0xFFFEE000u;
constexpr std::uint32_t ItemEndTag = 0xFFFEE00Du;
constexpr std::uint32_t SequenceEndTag = 0xFFFEE0DDu;
constexpr std::uint32_t PixelDataTag = 0x7FE00010u;
constexpr int MaxDepth = 32;
constexpr std::size_t MaxInflated = std::size_t(512) << 20;

struct Syntax
{
  bool Explicit = true;
  bool BigEndian = false;
};

const Syntax ImplicitLittle{ false, false };
const Syntax ExplicitLittle{ true, false };

bool KnownVR(const std::uint8_t* p)
{
  static const char* const vrs[] = { "AE", "AS", "AT", "CS", "DA", "DS", "DT", "FD", "FL", "IS",
    "LO", "LT", "OB", "OD", "OF", "OL", "OV", "OW", "PN", "SH", "SL", "SQ", "SS", "ST", "SV", "TM",
    "UC", "UI", "UL", "UN", "UR", "US", "UT", "UV" };
  return std::any_of(
    std::begin(vrs), std::end(vrs), [p](const char* vr) { return p[0] == vr[0] && p[1] == vr[1]; });
}

// The VRs with a 4-byte length (after 2 reserved bytes) in explicit syntaxes, PS3.5 7.1.2; GDCM's
// VR::VL32 is the same set. SV was missing here until the fuzz target found that GDCM asserts on an
// SV element written with a 2-byte length.
bool LongForm(const std::string& vr)
{
  static const char* const vrs[] = { "OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN",
    "UR", "UT", "UV" };
  return std::any_of(std::begin(vrs), std::end(vrs), [&vr](const char* v) { return vr == v; });
}

/**
 * The VR that GDCM's gdcm::Attribute reads of the image attributes, which asserts (aborts) when
 * an explicit VR element disagrees; "" when the tag is none of them.
 */
const char* DictionaryVR(std::uint32_t tag)
{
  struct Entry
  {
    std::uint32_t Tag;
    const char* VR;
  };
  static const Entry entries[] = { { 0x00080008u, "CS" }, { 0x00080016u, "UI" },
    { 0x00080060u, "CS" }, { 0x00180050u, "DS" }, { 0x00180088u, "DS" }, { 0x00181164u, "DS" },
    { 0x00200013u, "IS" }, { 0x00200032u, "DS" }, { 0x00200037u, "DS" }, { 0x00280002u, "US" },
    { 0x00280004u, "CS" }, { 0x00280006u, "US" }, { 0x00280008u, "IS" }, { 0x00280010u, "US" },
    { 0x00280011u, "US" }, { 0x00280030u, "DS" }, { 0x00280034u, "IS" }, { 0x00280100u, "US" },
    { 0x00280101u, "US" }, { 0x00280102u, "US" }, { 0x00280103u, "US" }, { 0x00281050u, "DS" },
    { 0x00281051u, "DS" }, { 0x00281052u, "DS" }, { 0x00281053u, "DS" }, { 0x00281054u, "LO" },
    { 0x00540081u, "US" } };
  for (const Entry& e : entries)
    if (e.Tag == tag)
      return e.VR;
  return "";
}

/** Whether `text` is `count` decimal numbers separated by backslashes (spaces allowed). */
bool DecimalValues(std::string text, std::size_t count)
{
  while (!text.empty() && (text.back() == '\0' || text.back() == ' '))
    text.pop_back();
  std::size_t values = 0, begin = 0;
  for (;;)
  {
    const std::size_t end = std::min(text.find('\\', begin), text.size());
    std::string part = text.substr(begin, end - begin);
    part.erase(0, part.find_first_not_of(' '));
    part.erase(part.find_last_not_of(' ') + 1);
    char* stop = nullptr;
    if (part.empty() || part.find_first_not_of("0123456789+-.eE") != std::string::npos)
      return false;
    std::strtod(part.c_str(), &stop);
    if (*stop != '\0')
      return false;
    ++values;
    if (end == text.size())
      break;
    begin = end + 1;
  }
  return values == count;
}

std::string TagText(std::uint32_t tag)
{
  char text[16];
  std::snprintf(text, sizeof(text), "(%04X,%04X)", tag >> 16, tag & 0xFFFFu);
  return text;
}

/** One pass over a byte range; the first problem found ends it. */
class Walker
{
public:
  Walker(const std::uint8_t* data, std::size_t size, std::string where)
    : Data(data)
    , Size(size)
    , Where(std::move(where))
  {
  }

  std::string Problem;
  int TopLevelElements = 0;        // complete elements of the outermost data set
  long long NativePixelBytes = -1; // the outermost (7FE0,0010) of defined length
  long long NativePixelOffset = -1;
  bool PixelDataSeen = false;           // the walk reached the outermost (7FE0,0010)
  bool PixelDataDone = false;           // ... and walked it whole
  std::size_t TrailingZeros = 0;        // zero bytes after the last outermost element
  lumen::DICOMFragments PixelFragments; // offset, length

  std::uint16_t U16(std::size_t at, const Syntax& s) const
  {
    const std::uint8_t* p = this->Data + at;
    return s.BigEndian ? static_cast<std::uint16_t>((p[0] << 8) | p[1])
                       : static_cast<std::uint16_t>(p[0] | (p[1] << 8));
  }

  std::uint32_t U32(std::size_t at, const Syntax& s) const
  {
    const std::uint8_t* p = this->Data + at;
    return s.BigEndian ? (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) |
        (std::uint32_t(p[2]) << 8) | p[3]
                       : (std::uint32_t(p[3]) << 24) | (std::uint32_t(p[2]) << 16) |
        (std::uint32_t(p[1]) << 8) | p[0];
  }

  std::uint32_t Tag(std::size_t at, const Syntax& s) const
  {
    return (std::uint32_t(this->U16(at, s)) << 16) | this->U16(at + 2, s);
  }

  bool Fail(const std::string& problem)
  {
    if (this->Problem.empty())
      this->Problem = problem;
    return false;
  }

  std::string Offset(std::size_t at) const { return "offset " + std::to_string(at) + this->Where; }

  /** A complete element header at `at` (8 bytes) before `end`. */
  bool HeaderFits(std::size_t at, std::size_t end, const char* what)
  {
    if (end - at >= 8)
      return true;
    return this->Fail(std::string("truncated ") + what + " at " + this->Offset(at) + " (" +
      std::to_string(end - at) + " bytes left)");
  }

  bool Fits(std::uint32_t tag, std::size_t length, std::size_t value, std::size_t end)
  {
    if (length <= end - value)
      return true;
    return this->Fail("element " + TagText(tag) + " length " + std::to_string(length) +
      " runs past the end of " +
      (end != this->Size        ? "its item or sequence"
          : this->Where.empty() ? "the file"
                                : "the data") +
      " at " + this->Offset(value) + " (" + std::to_string(end - value) + " bytes left)");
  }

  /**
   * The elements of a data set from `at` up to `end`; with `delimited`, up to an item
   * delimitation item instead, which is consumed.
   */
  bool DataSet(std::size_t& at, std::size_t end, const Syntax& s, int depth, bool delimited)
  {
    bool first = true;
    std::uint32_t previous = 0;
    while (at < end || delimited)
    {
      // Zero padding after the outermost data set (real exports append megabytes of zeros):
      // accepted once the pixel data has been walked whole, so that zeros cannot stand in for a
      // cut header or missing pixels.
      if (depth == 0 && !delimited && this->PixelDataDone && this->ZerosFrom(at, end))
      {
        this->TrailingZeros = end - at;
        at = end;
        break;
      }
      if (!this->HeaderFits(at, end, delimited ? "item (no item delimiter)" : "element header"))
        return false;
      const std::uint32_t tag = this->Tag(at, s);
      if ((tag >> 16) == 0xFFFE)
      {
        if (tag == ItemEndTag && delimited)
        {
          if (this->U32(at + 4, s) != 0)
            return this->Fail("item delimiter with length " + std::to_string(this->U32(at + 4, s)) +
              " at " + this->Offset(at));
          at += 8;
          return true;
        }
        return this->Fail(
          "unexpected " + TagText(tag) + " among the elements at " + this->Offset(at));
      }
      if (!first && tag <= previous)
        return this->Fail("element " + TagText(tag) + " at " + this->Offset(at) +
          " is out of order (after " + TagText(previous) + ")");
      first = false;
      previous = tag;
      std::string vr;
      std::size_t header = 8;
      std::uint32_t length = 0;
      if (s.Explicit)
      {
        if (!KnownVR(this->Data + at + 4))
          return this->Fail(
            "element " + TagText(tag) + " at " + this->Offset(at) + " has no valid VR");
        vr.assign(reinterpret_cast<const char*>(this->Data + at + 4), 2);
        const std::string expected = DictionaryVR(tag);
        if (!expected.empty() && vr != expected)
          return this->Fail("element " + TagText(tag) + " at " + this->Offset(at) + " has VR " +
            vr + " where DICOM defines " + expected);
        if (LongForm(vr))
        {
          if (end - at < 12)
            return this->Fail("truncated element " + TagText(tag) + " header at " +
              this->Offset(at) + " (" + std::to_string(end - at) + " bytes left)");
          length = this->U32(at + 8, s);
          header = 12;
        }
        else
          length = this->U16(at + 6, s);
      }
      else
        length = this->U32(at + 4, s);
      const std::size_t value = at + header;
      if (tag == PixelDataTag && depth == 0)
        this->PixelDataSeen = true;
      if (length == Undefined)
      {
        const std::string where = this->Offset(at);
        at = value;
        bool ok = false;
        if (!s.Explicit)
          ok = tag == PixelDataTag ? this->Fragments(at, end, s, tag, depth == 0)
                                   : this->Sequence(at, end, s, depth + 1, true, tag);
        else if (vr == "SQ")
          ok = this->Sequence(at, end, s, depth + 1, true, tag);
        else if (vr == "UN")
          ok = this->Sequence(at, end, ImplicitLittle, depth + 1, true, tag);
        else if ((vr == "OB" || vr == "OW") && tag == PixelDataTag)
          ok = this->Fragments(at, end, s, tag, depth == 0);
        else
          return this->Fail("element " + TagText(tag) + " (VR " + vr + ") at " + where +
            " has an undefined length");
        if (!ok)
          return false;
        if (depth == 0)
        {
          ++this->TopLevelElements;
          this->PixelDataDone = this->PixelDataDone || tag == PixelDataTag;
        }
        continue;
      }
      if (!this->Fits(tag, length, value, end))
        return false;
      // GDCM asserts (gdcmImageHelper.cxx ComputeZSpacingFromIPP) on an orientation or a
      // position that is not 6 or 3 numbers.
      if ((tag == 0x00200037u || tag == 0x00200032u) && length > 0 &&
        !DecimalValues(std::string(reinterpret_cast<const char*>(this->Data + value), length),
          tag == 0x00200037u ? 6 : 3))
        return this->Fail("element " + TagText(tag) + " at " + this->Offset(at) + " is not " +
          (tag == 0x00200037u ? "6" : "3") + " decimal numbers");
      if (tag == PixelDataTag && depth == 0)
      {
        this->NativePixelBytes = length;
        this->NativePixelOffset = static_cast<long long>(value);
      }
      const bool itemFirst = length >= 8 && this->Tag(value, s) == ItemTag;
      if (vr == "SQ" || (itemFirst && (!s.Explicit || vr == "UN")))
      {
        std::size_t inner = value;
        if (!this->Sequence(
              inner, value + length, vr == "UN" ? ImplicitLittle : s, depth + 1, false, tag))
          return false;
      }
      at = value + length;
      if (depth == 0)
      {
        ++this->TopLevelElements;
        this->PixelDataDone = this->PixelDataDone || tag == PixelDataTag;
      }
    }
    return true;
  }

  /** Whether every byte of [at, end) is zero. */
  bool ZerosFrom(std::size_t at, std::size_t end) const
  {
    return std::all_of(this->Data + at, this->Data + end, [](std::uint8_t b) { return b == 0; });
  }

  /** Items of a sequence: up to `end`, or with `delimited` up to its delimiter. */
  bool Sequence(std::size_t& at, std::size_t end, const Syntax& s, int depth, bool delimited,
    std::uint32_t owner)
  {
    if (depth > MaxDepth)
      return this->Fail(
        "sequences nested deeper than " + std::to_string(MaxDepth) + " at " + this->Offset(at));
    while (at < end || delimited)
    {
      if (end - at < 8)
        return this->Fail("the sequence " + TagText(owner) + " is cut at " + this->Offset(at) +
          " (" + (delimited ? "no sequence delimiter; " : "") + std::to_string(end - at) +
          " bytes left)");
      const std::uint32_t tag = this->Tag(at, s);
      const std::uint32_t length = this->U32(at + 4, s);
      if (tag == SequenceEndTag && delimited)
      {
        if (length != 0)
          return this->Fail(
            "sequence delimiter with length " + std::to_string(length) + " at " + this->Offset(at));
        at += 8;
        return true;
      }
      if (tag != ItemTag)
        return this->Fail(TagText(tag) + " at " + this->Offset(at) + " inside the sequence " +
          TagText(owner) + ", where an item belongs");
      at += 8;
      if (length == Undefined)
      {
        if (!this->DataSet(at, end, s, depth, true))
          return false;
        continue;
      }
      if (!this->Fits(tag, length, at, end))
        return false;
      std::size_t inner = at;
      if (!this->DataSet(inner, at + length, s, depth, false))
        return false;
      at += length;
    }
    return true;
  }

  /** Encapsulated pixel data: items of defined length (offset table, fragments), delimited. */
  bool Fragments(
    std::size_t& at, std::size_t end, const Syntax& s, std::uint32_t owner, bool topLevel)
  {
    std::size_t items = 0; // the first is the basic offset table
    for (;;)
    {
      if (end - at < 8)
        return this->Fail("the encapsulated pixel data " + TagText(owner) + " is cut at " +
          this->Offset(at) + " (no sequence delimiter; " + std::to_string(end - at) +
          " bytes left)");
      const std::uint32_t tag = this->Tag(at, s);
      const std::uint32_t length = this->U32(at + 4, s);
      if (tag == SequenceEndTag)
      {
        if (length != 0)
          return this->Fail(
            "sequence delimiter with length " + std::to_string(length) + " at " + this->Offset(at));
        if (items < 2)
          return this->Fail("the encapsulated pixel data " + TagText(owner) + " ending at " +
            this->Offset(at) + " has no fragment after its offset table");
        at += 8;
        return true;
      }
      if (tag != ItemTag)
        return this->Fail(TagText(tag) + " at " + this->Offset(at) +
          " inside the encapsulated pixel data, where a fragment belongs");
      if (length == Undefined)
        return this->Fail("pixel data fragment of undefined length at " + this->Offset(at));
      if (length > end - at - 8)
        return this->Fail("pixel data fragment of " + std::to_string(length) + " bytes at " +
          this->Offset(at) + " runs past the end (" + std::to_string(end - at - 8) +
          " bytes left)");
      if (items == 0 && length % 4 != 0)
        return this->Fail("the basic offset table at " + this->Offset(at) + " has length " +
          std::to_string(length) + ", not a multiple of 4");
      if (topLevel)
        this->PixelFragments.emplace_back(at + 8, length);
      ++items;
      at += 8 + std::size_t(length);
    }
  }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::string Where;
};

/** Whether the element at `at` has a known VR where explicit syntaxes put it. */
bool LooksExplicit(const std::uint8_t* data, std::size_t size, std::size_t at)
{
  return size - at >= 8 && KnownVR(data + at + 4);
}

std::string Inflate(const std::uint8_t* data, std::size_t size, std::vector<std::uint8_t>& out)
{
  z_stream z;
  std::memset(&z, 0, sizeof(z));
  if (inflateInit2(&z, -MAX_WBITS) != Z_OK)
    return "zlib cannot start";
  z.next_in = const_cast<Bytef*>(data);
  z.avail_in = static_cast<uInt>(std::min<std::size_t>(size, 0x7FFFFFFF));
  out.resize(std::max<std::size_t>(4 * size, 4096));
  int rc = Z_OK;
  while (rc == Z_OK)
  {
    if (z.total_out == out.size())
    {
      if (out.size() >= MaxInflated)
      {
        inflateEnd(&z);
        return "the deflated data set inflates to more than 512 MiB";
      }
      out.resize(std::min(out.size() * 2, MaxInflated));
    }
    z.next_out = out.data() + z.total_out;
    z.avail_out = static_cast<uInt>(out.size() - z.total_out);
    rc = inflate(&z, Z_NO_FLUSH);
  }
  out.resize(z.total_out);
  const std::string message = z.msg ? z.msg : "unexpected end of data";
  inflateEnd(&z);
  if (rc != Z_STREAM_END)
    return "the deflated data set cannot be inflated (" + message + ")";
  return "";
}
}

namespace
{
/**
 * An implicit VR file meta group at `at` (no preamble; GE's private-syntax files have one):
 * GDCM reads (0002,xxxx) elements until a tag of another group, and aborts (an assertion in
 * FileMetaInformation's ReadImplicitDataElement) where that run ends the file, or an element's
 * length is undefined or runs past the end. "" when the run ends at an element of another group.
 */
std::string CheckImplicitMetaGroup(const std::uint8_t* data, std::size_t size, std::size_t at)
{
  const auto u16 = [data](std::size_t p)
  { return static_cast<std::uint32_t>(data[p] | data[p + 1] << 8); };
  const auto u32 = [&](std::size_t p) { return u16(p) | u16(p + 2) << 16; };
  while (size - at >= 4 && u16(at) == 0x0002)
  {
    const std::uint32_t tag = u16(at) << 16 | u16(at + 2);
    const std::string where = " at offset " + std::to_string(at);
    if (size - at < 8)
      return "corrupt file meta information: truncated implicit VR element " + TagText(tag) + where;
    const std::uint32_t length = u32(at + 4);
    if (length == Undefined)
      return "corrupt file meta information: implicit VR element " + TagText(tag) + where +
        " has an undefined length";
    if (length > size - at - 8)
      return "corrupt file meta information: implicit VR element " + TagText(tag) + " length " +
        std::to_string(length) + " runs past the end of the file at offset " +
        std::to_string(at + 8);
    at += 8 + length;
  }
  if (size - at < 4)
    return "corrupt file meta information: its implicit VR (0002,xxxx) elements run to the end "
           "of the file (no data set follows)";
  return "";
}
}

std::string lumen::CheckDICOMStructure(const std::uint8_t* data, std::size_t size,
  const DICOMExpectedImage* image, bool* headerSound, DICOMNativePixels* native)
{
  if (native)
    *native = DICOMNativePixels();
  bool ignored = false;
  bool& sound = headerSound ? *headerSound : ignored;
  sound = false;
  std::size_t at = 0;
  const bool preamble = size >= 132 && std::memcmp(data + 128, "DICM", 4) == 0;
  if (preamble)
    at = 132;
  Walker walker(data, size, "");
  // The file meta group: explicit VR little endian whatever the data set's syntax, no sequences.
  std::string syntaxUID;
  bool meta = false;
  std::uint32_t previous = 0;
  while (size - at >= 8 && walker.U16(at, ExplicitLittle) == 0x0002)
  {
    const std::uint32_t tag = walker.Tag(at, ExplicitLittle);
    const std::string where = " at offset " + std::to_string(at);
    if (!KnownVR(data + at + 4))
    {
      if (!preamble && !meta)
      {
        // No explicit meta group: an implicit one, or the data set itself, walked below.
        const std::string problem = CheckImplicitMetaGroup(data, size, at);
        if (!problem.empty())
          return problem;
        break;
      }
      return "corrupt file meta information: element " + TagText(tag) + where + " has no valid VR";
    }
    if (meta && tag <= previous)
      return "corrupt file meta information: element " + TagText(tag) + where +
        " is out of order (after " + TagText(previous) + ")";
    const std::string vr(reinterpret_cast<const char*>(data + at + 4), 2);
    const bool longForm = LongForm(vr);
    if (longForm && size - at < 12)
      return "corrupt file meta information: truncated element " + TagText(tag) + where;
    const std::size_t header = longForm ? 12 : 8;
    const std::uint32_t length =
      longForm ? walker.U32(at + 8, ExplicitLittle) : walker.U16(at + 6, ExplicitLittle);
    if (length == Undefined || vr == "SQ")
      return "corrupt file meta information: element " + TagText(tag) + where + " (VR " + vr +
        ") is a sequence or has an undefined length";
    if (length > size - at - header)
      return "corrupt file meta information: element " + TagText(tag) + " length " +
        std::to_string(length) + " runs past the end of the file at offset " +
        std::to_string(at + header) + " (" + std::to_string(size - at - header) + " bytes left)";
    if (tag == 0x00020010u)
      syntaxUID.assign(reinterpret_cast<const char*>(data + at + header), length);
    if (tag == 0x00020000u && length == 4 &&
      walker.U32(at + header, ExplicitLittle) > size - at - header - length)
      return "truncated file meta information: its group length " +
        std::to_string(walker.U32(at + header, ExplicitLittle)) + " at offset " +
        std::to_string(at + header) + " runs past the end of the file";
    meta = true;
    previous = tag;
    at += header + length;
  }
  while (!syntaxUID.empty() && (syntaxUID.back() == '\0' || syntaxUID.back() == ' '))
    syntaxUID.pop_back();
  if (!preamble && !meta && size < 8)
    return "not a DICOM file (" + std::to_string(size) + " bytes)";
  if (at == size)
    return std::string("no data elements after the ") +
      (meta ? "file meta information" : "DICM preamble") + " (truncated?)";

  if (syntaxUID == "1.2.840.10008.1.2.1.99")
  {
    std::vector<std::uint8_t> inflated;
    const std::string problem = Inflate(data + at, size - at, inflated);
    if (!problem.empty())
      return problem;
    Walker inner(inflated.data(), inflated.size(), " of the inflated data set");
    std::size_t start = 0;
    const bool walked = inner.DataSet(start, inflated.size(), ExplicitLittle, 0, false);
    sound = walked || inner.PixelDataSeen;
    return walked ? "" : inner.Problem;
  }
  Syntax syntax = ExplicitLittle;
  if (syntaxUID == "1.2.840.10008.1.2")
    syntax = ImplicitLittle;
  else if (syntaxUID == "1.2.840.10008.1.2.2")
    syntax.BigEndian = true;
  else if (!LooksExplicit(data, size, at))
    syntax = ImplicitLittle; // no meta group, or one that names the wrong syntax
  std::size_t start = at;
  const bool walked = walker.DataSet(start, size, syntax, 0, false);
  sound = walked || walker.PixelDataSeen;
  if (walked && native && walker.TrailingZeros > 0)
    native->PaddingOffset = static_cast<long long>(size - walker.TrailingZeros);
  if (walked && native && walker.NativePixelOffset >= 0 &&
    (syntaxUID == "1.2.840.10008.1.2" || syntaxUID == "1.2.840.10008.1.2.1"))
  {
    native->Offset = walker.NativePixelOffset;
    native->Length = walker.NativePixelBytes;
  }
  if (walked)
  {
    if (!image)
      return "";
    // Packed 12-bit data: GDCM's RAWCodec asserts unless it is exactly 1.5 bytes a pixel.
    const long long pixels =
      static_cast<long long>(image->Columns) * image->Rows * image->Frames * image->SamplesPerPixel;
    if (image->BitsAllocated == 12 && walker.NativePixelBytes >= 0 &&
      (pixels % 2 != 0 || walker.NativePixelBytes != pixels * 3 / 2))
      return std::to_string(walker.NativePixelBytes) + " bytes of 12-bit packed pixel data for " +
        std::to_string(pixels) + " pixels (" + (pixels % 2 ? "an odd count" : "") +
        (pixels % 2 ? "" : std::to_string(pixels * 3 / 2) + " bytes needed") + ")";
    if (syntaxUID == "1.2.840.10008.1.2.5")
      return CheckRLE(data, walker.PixelFragments, *image);
    const bool jpegFamily =
      syntaxUID.rfind("1.2.840.10008.1.2.4.", 0) == 0 && syntaxUID.size() == 22;
    if (jpegFamily && syntaxUID[20] == '9')
      return CheckJPEG2000(data, walker.PixelFragments, *image);
    if (jpegFamily && (syntaxUID[20] <= '8'))
      return CheckJPEG(data, walker.PixelFragments, *image);
    return "";
  }
  // No preamble, no meta group and no sound first element: these bytes are not DICOM.
  if (!preamble && !meta && walker.TopLevelElements == 0)
    return "not a DICOM file (no DICM prefix, and it does not begin with a data element)";
  return walker.Problem;
}

namespace
{
// Opens a file read-only; its size goes to `size`. -1 with `problem` set when it cannot.
int OpenForReading(const std::string& path, std::size_t& size, std::string& problem)
{
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
  {
    problem = "cannot be opened";
    return -1;
  }
  struct stat st;
  if (::fstat(fd, &st) != 0)
  {
    ::close(fd);
    problem = "cannot be read";
    return -1;
  }
  size = static_cast<std::size_t>(st.st_size);
  return fd;
}
}

std::string lumen::CheckDICOMFileStructure(const std::string& path, const DICOMExpectedImage* image,
  bool* headerSound, DICOMNativePixels* native)
{
  if (native)
    *native = DICOMNativePixels();
  if (headerSound)
    *headerSound = false;
  std::size_t size = 0;
  std::string problem;
  const int fd = OpenForReading(path, size, problem);
  if (fd < 0)
    return problem;
  if (size == 0)
  {
    ::close(fd);
    return "not a DICOM file (empty)";
  }
  void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (map == MAP_FAILED)
    return "cannot be read (mmap failed)";
  problem =
    CheckDICOMStructure(static_cast<const std::uint8_t*>(map), size, image, headerSound, native);
  ::munmap(map, size);
  return problem;
}

std::string lumen::CheckDICOMHeaderStructure(const std::string& path, bool& headerSound)
{
  headerSound = false;
  constexpr std::size_t prefixSize = 64 * 1024;
  thread_local std::vector<std::uint8_t> prefix;
  std::size_t size = 0;
  std::string opening;
  const int fd = OpenForReading(path, size, opening);
  if (fd < 0)
    return opening;
  prefix.resize(std::min(size, prefixSize));
  std::size_t done = 0;
  while (done < prefix.size())
  {
    const ssize_t n =
      ::pread(fd, prefix.data() + done, prefix.size() - done, static_cast<off_t>(done));
    if (n <= 0)
      break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (done == prefix.size() && size > 0)
  {
    bool sound = false;
    const std::string problem = CheckDICOMStructure(prefix.data(), prefix.size(), nullptr, &sound);
    // The whole file was walked, or the walk passed the pixel data element and failed after it
    // (it was cut at 64 KiB, or the file's problem lies there): either way the header is settled.
    // A walk that ended cleanly at the cut settles nothing.
    if (size == prefix.size() || (sound && !problem.empty()))
    {
      headerSound = sound;
      return problem;
    }
  }
  return CheckDICOMFileStructure(path, nullptr, &headerSound);
}
