#include "lumenDICOMTags.h"

#include <gdcmSequenceOfItems.h>
#include <gdcmTrace.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <sstream>

lumen::DICOMTagReader::DICOMTagReader(const gdcm::File& file)
{
  this->Filter.SetFile(file);
}

std::string lumen::DICOMTagReader::String(const gdcm::DataSet& ds, const gdcm::Tag& tag) const
{
  if (!ds.FindDataElement(tag))
    return "";
  const gdcm::DataElement& de = ds.GetDataElement(tag);
  if (de.IsEmpty() || de.GetSequenceOfFragments())
    return "";
  std::string s = this->Filter.ToString(de);
  const auto first = s.find_first_not_of(std::string(" \0", 2));
  if (first == std::string::npos)
    return "";
  const auto last = s.find_last_not_of(std::string(" \0", 2));
  return s.substr(first, last - first + 1);
}

double lumen::DICOMTagReader::Double(const gdcm::DataSet& ds, const gdcm::Tag& tag) const
{
  const auto v = DICOMNumbers(this->String(ds, tag));
  return v.empty() ? 0.0 : v.front();
}

int lumen::DICOMTagReader::Int(const gdcm::DataSet& ds, const gdcm::Tag& tag) const
{
  const double v = this->Double(ds, tag);
  return v > -2147483648.0 && v < 2147483647.0 ? static_cast<int>(v) : 0;
}

bool lumen::DICOMTagReader::FirstItem(
  const gdcm::DataSet& ds, const gdcm::Tag& sequence, gdcm::DataSet& item)
{
  if (!ds.FindDataElement(sequence))
    return false;
  gdcm::SmartPointer<gdcm::SequenceOfItems> sq = ds.GetDataElement(sequence).GetValueAsSQ();
  if (!sq || sq->GetNumberOfItems() < 1)
    return false;
  item = sq->GetItem(1).GetNestedDataSet();
  return true;
}

std::vector<double> lumen::DICOMNumbers(const std::string& text)
{
  std::vector<double> values;
  std::istringstream is(text);
  std::string part;
  while (std::getline(is, part, '\\'))
  {
    const char* begin = part.c_str();
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin)
      break;
    values.push_back(v);
  }
  return values;
}

std::string lumen::CheckFileMetaInformation(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  char preamble[132];
  if (!in.read(preamble, 132) || std::memcmp(preamble + 128, "DICM", 4) != 0)
    return "";
  in.seekg(0, std::ios::end);
  const long long size = static_cast<long long>(in.tellg());
  long long at = 132;
  static const char* const vrs[] = { "AE", "AS", "AT", "CS", "DA", "DS", "DT", "FD", "FL", "IS",
    "LO", "LT", "OB", "OD", "OF", "OL", "OV", "OW", "PN", "SH", "SL", "SQ", "SS", "ST", "SV", "TM",
    "UC", "UI", "UL", "UN", "UR", "US", "UT", "UV" };
  static const std::string longForm = "OB OD OF OL OV OW SQ UC UN UR UT UV";
  while (at + 8 <= size)
  {
    unsigned char e[8];
    in.seekg(at);
    if (!in.read(reinterpret_cast<char*>(e), 8))
      return "unreadable file meta information";
    const unsigned group = e[0] | (e[1] << 8);
    if (group != 0x0002)
      return "";
    const std::string vr(reinterpret_cast<const char*>(e + 4), 2);
    if (std::find(std::begin(vrs), std::end(vrs), vr) == std::end(vrs))
      return "corrupt file meta information (an element with VR '" + vr + "')";
    long long length = e[6] | (e[7] << 8);
    long long header = 8;
    if (longForm.find(vr) != std::string::npos)
    {
      unsigned char l[4];
      if (!in.read(reinterpret_cast<char*>(l), 4))
        return "truncated file meta information";
      length = static_cast<long long>(l[0] | (l[1] << 8) | (l[2] << 16)) |
        (static_cast<long long>(l[3]) << 24);
      header = 12;
    }
    if (length == 0xFFFFFFFFLL || at + header + length > size)
      return "corrupt file meta information (an element longer than the file)";
    at += header + length;
  }
  return at < size ? "truncated file meta information" : "";
}

void lumen::InitializeDICOMLibrary()
{
  static std::once_flag once;
  std::call_once(once,
    []()
    {
      gdcm::Trace::SetDebug(false);
      gdcm::Trace::SetWarning(false);
      gdcm::Trace::SetError(false);
    });
}
