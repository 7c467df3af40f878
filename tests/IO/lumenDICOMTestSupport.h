#ifndef lumenDICOMTestSupport_h
#define lumenDICOMTestSupport_h

#include "lumenDICOMSeries.h"
#include "lumenSyntheticDICOM.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;

namespace lumen
{
namespace test
{
/** A fresh, empty folder under the test output directory. */
std::string FreshDirectory(const std::string& name);

/** The only series under a path (fails the test otherwise). */
DICOMSeries OnlySeries(const std::string& path);

/** Voxel (i, j, k) as a double. */
double Voxel(vtkImageData* image, int i, int j, int k);

/**
 * Checks that output slice `k` of `image` equals synthetic slice `slice` of `s` voxel for
 * voxel (rescaled, MONOCHROME1 inverted); returns "" or the first difference.
 */
std::string CompareSlice(vtkImageData* image, int k, const SyntheticSeries& s, int slice);

/** The value the loader must produce for a stored value of slice k. */
double ExpectedValue(const SyntheticSeries& s, int k, std::int64_t stored);

/** True when `text` contains `part` (for warnings). */
bool AnyContains(const std::vector<std::string>& texts, const std::string& part);
}
}

#endif
