#include "lumenDICOMTags.h"

#include <gdcmSequenceOfItems.h>
#include <gdcmTrace.h>

#include <cstdlib>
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
