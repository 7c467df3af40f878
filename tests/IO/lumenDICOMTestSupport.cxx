#include "lumenDICOMTestSupport.h"

#include "lumenDICOMScanner.h"
#include "lumenTestSupport.h"

#include <gtest/gtest.h>
#include <vtkImageData.h>

#include <filesystem>
#include <sstream>

std::string lumen::test::FreshDirectory(const std::string& name)
{
  // One folder per test: ctest runs the tests of one executable in parallel processes.
  const std::string dir = OutputDirectory() + "/dicom/" + CurrentTestName() + "/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

lumen::DICOMSeries lumen::test::OnlySeries(const std::string& path)
{
  const DICOMScanResult scan = ScanDICOM(path);
  EXPECT_EQ(scan.Series.size(), 1u) << path;
  if (scan.Series.empty())
    throw std::runtime_error(path + ": no series");
  return scan.Series.front();
}

double lumen::test::Voxel(vtkImageData* image, int i, int j, int k)
{
  return image->GetScalarComponentAsDouble(i, j, k, 0);
}

double lumen::test::ExpectedValue(const SyntheticSeries& s, int k, std::int64_t stored)
{
  if (s.Photometric == "MONOCHROME1")
  {
    const std::int64_t low = s.Signed ? -(std::int64_t(1) << (s.BitsStored - 1)) : 0;
    const std::int64_t high = s.Signed ? (std::int64_t(1) << (s.BitsStored - 1)) - 1
                                       : (std::int64_t(1) << s.BitsStored) - 1;
    stored = low + high - stored;
  }
  const double slope = static_cast<size_t>(k) < s.Slopes.size() ? s.Slopes[k] : 1.0;
  const double intercept = static_cast<size_t>(k) < s.Intercepts.size() ? s.Intercepts[k] : 0.0;
  return slope * static_cast<double>(stored) + intercept;
}

std::string lumen::test::CompareSlice(
  vtkImageData* image, int k, const SyntheticSeries& s, int slice)
{
  for (int j = 0; j < s.Rows; ++j)
    for (int i = 0; i < s.Columns; ++i)
    {
      const double expected = ExpectedValue(s, slice, SyntheticValue(s, slice, i, j));
      const double got = Voxel(image, i, j, k);
      if (static_cast<float>(got) != static_cast<float>(expected))
      {
        std::ostringstream os;
        os << "voxel (" << i << ", " << j << ", " << k << ") = " << got << ", expected " << expected
           << " (slice " << slice << ")";
        return os.str();
      }
    }
  return "";
}

bool lumen::test::AnyContains(const std::vector<std::string>& texts, const std::string& part)
{
  for (const auto& t : texts)
    if (t.find(part) != std::string::npos)
      return true;
  return false;
}
