#ifndef lumenScalarHistogram_h
#define lumenScalarHistogram_h

#include <cstddef>
#include <cstdint>
#include <vector>

class vtkImageData;

namespace lumen
{
/**
 * Voxel counts of an image's scalars in equal bins over their range (the transfer-function
 * editor's background). Bin i holds the values in [Low + i w, Low + (i + 1) w), w = (High -
 * Low) / bins, the last bin also High itself. NaN and infinite values are not counted and do
 * not widen the range. When every counted value is the same, Low = High and all fall in bin 0.
 * A log scale is the display's choice; the counts are plain.
 */
struct ScalarHistogram
{
  double Low = 0.0;
  double High = 0.0;
  std::vector<std::size_t> Counts;
  std::size_t Total = 0; // the counted voxels (the sum of Counts)
};

/**
 * The histogram of `image`'s single-component scalars in `bins` bins (>= 1). With `labels` (a
 * uint8 or uint16 label map of the image's dimensions), only the voxels whose label is `label`
 * are counted, over the range of the whole image's values (so a segment's histogram shares the
 * volume's axis). Throws lumen::Error for no image, bins < 1, several components, or labels of
 * another size or type.
 */
ScalarHistogram ComputeScalarHistogram(
  vtkImageData* image, int bins, vtkImageData* labels = nullptr, std::uint16_t label = 0);

/**
 * The histogram of the gradient magnitudes |∇f| of `image`'s single-component scalars, in value
 * per mm (the unit of a preset's gradient_opacity values): central differences over the
 * spacing, one-sided on the outer voxels, 0 along an axis one voxel thick (the direction matrix
 * is a rotation and leaves the magnitude alone). Low is 0 and High the `quantile` (in (0, 1])
 * of the finite magnitudes (the smallest magnitude that at least that fraction of them does not
 * exceed), so that a few sharp edges do not squeeze the axis; magnitudes above High are not
 * counted. A magnitude next to a NaN or infinite value is not counted. Throws lumen::Error as
 * ComputeScalarHistogram does, and for a quantile outside (0, 1]. Holds one float a voxel while
 * it runs.
 */
ScalarHistogram ComputeGradientMagnitudeHistogram(vtkImageData* image, int bins, double quantile);
}

#endif
