#ifndef lumenGeometryPolicy_h
#define lumenGeometryPolicy_h

#include <string>
#include <vector>

class vtkImageData;

namespace lumen
{
/**
 * The bounds of the geometry policy (docs/geometry-policy.md). Spacings outside
 * [MinimumSpacing, MaximumSpacing] mm are no scanner's (from an electron microscope's nanometre to
 * a kilometre) and only come from corrupt or hostile headers; past them the derived quantities
 * (sample distance, samples per ray, gradients per mm, opacity per mm) underflow or overflow.
 */
struct GeometryLimits
{
  static constexpr double MinimumSpacing = 1e-6; // mm
  static constexpr double MaximumSpacing = 1e6;  // mm
  /** Origins beyond ±1e9 mm (1000 km) are refused: no patient lies there. */
  static constexpr double MaximumOrigin = 1e9;
  /** A direction column whose length is off 1 by more than this is normalised (a repair). */
  static constexpr double ColumnLengthTolerance = 1e-3;
  /** The determinant of the unit-length direction columns below which the grid is singular. */
  static constexpr double MinimumDeterminant = 1e-3;
};

/**
 * Lumen's one geometry policy, applied to every volume and label map a reader or the DICOM
 * loader returns (lumen::LoadVolume, lumen::LoadVolumeFile). It refuses what cannot be repaired
 * faithfully, throwing lumen::Error("SOURCE: <what>; <why>") in one line:
 * - a spacing that is zero, NaN or infinite, or whose magnitude lies outside
 *   [GeometryLimits::MinimumSpacing, MaximumSpacing] mm;
 * - a direction matrix with a non-finite element, a zero column, or unit columns whose
 *   determinant is below GeometryLimits::MinimumDeterminant (nearly flat voxels);
 * - an origin element that is not finite or beyond ±GeometryLimits::MaximumOrigin mm.
 * It repairs what has an exact equivalent, changing the image in place and returning one warning
 * per repair ("SOURCE: spacing along y is -0.5 mm; taken as 0.5 mm with direction column y
 * negated (the same voxel positions)"):
 * - a negative spacing: the positive spacing with that direction column negated;
 * - a direction column whose length differs from 1 by more than ColumnLengthTolerance: the
 *   column normalised and its length moved into the spacing.
 * Both keep every voxel's physical position (origin + D · diag(spacing) · index). Nothing is
 * changed when the policy refuses. A null image or one without points is left to the caller.
 */
std::vector<std::string> ApplyGeometryPolicy(vtkImageData* image, const std::string& source);

/** "x", "y" or "z": the name of a voxel axis in the policy's messages. */
const char* AxisName(int axis);
}

#endif
