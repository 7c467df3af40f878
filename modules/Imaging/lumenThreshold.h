#ifndef lumenThreshold_h
#define lumenThreshold_h

#include "lumenImagingProgress.h"

#include <vtkSmartPointer.h>

class vtkImageData;

namespace lumen
{
/**
 * A uint8 label map on the image's grid: `label` where lower <= value <= upper (closed range,
 * compared in double after reading the voxel of any scalar type), 0 elsewhere.
 * Throws lumen::Error when lower > upper, a bound is not finite (infinite bounds are allowed:
 * -inf or +inf leaves that side open), or label is not in [1, 255].
 */
vtkSmartPointer<vtkImageData> Threshold(vtkImageData* image, double lower, double upper,
  int label = 1, const ImagingProgress& progress = {});

/**
 * A window given by its centre and width as a threshold: [centre - width / 2, centre + width /
 * 2], clipped to the range [rangeLow, rangeHigh] (pass the data range, or ±infinity for none).
 * Throws lumen::Error for a negative or non-finite width, or a window that misses the range.
 */
vtkSmartPointer<vtkImageData> WindowThreshold(vtkImageData* image, double centre, double width,
  double rangeLow, double rangeHigh, int label = 1, const ImagingProgress& progress = {});
}

#endif
