#ifndef lumenDICOMTags_h
#define lumenDICOMTags_h

// Private to the IO module: reading attribute values from GDCM data sets.

#include <gdcmDataSet.h>
#include <gdcmFile.h>
#include <gdcmStringFilter.h>
#include <gdcmTag.h>

#include <string>
#include <vector>

namespace lumen
{
/** Attribute values as text, whatever the VR and byte order (through gdcm::StringFilter). */
class DICOMTagReader
{
public:
  explicit DICOMTagReader(const gdcm::File& file);

  /** The value with surrounding spaces and NULs removed; "" when absent or empty. */
  std::string String(const gdcm::DataSet& ds, const gdcm::Tag& tag) const;
  /** The first value as a number; 0 when absent or not a number. */
  double Double(const gdcm::DataSet& ds, const gdcm::Tag& tag) const;
  int Int(const gdcm::DataSet& ds, const gdcm::Tag& tag) const;

  /**
   * The first item of a sequence, copied (GDCM may parse an undefined sequence into a temporary
   * that a pointer would outlive); false when there is none.
   */
  static bool FirstItem(const gdcm::DataSet& ds, const gdcm::Tag& sequence, gdcm::DataSet& item);

private:
  gdcm::StringFilter Filter;
};

/** The numbers of a multi-valued DS/IS text such as "1\0\0"; stops at the first non-number. */
std::vector<double> DICOMNumbers(const std::string& text);

/** Silences GDCM's own messages on stderr (Lumen reports errors itself); safe to call often. */
void InitializeDICOMLibrary();
}

#endif
