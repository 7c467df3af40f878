#ifndef lumenLabelField_h
#define lumenLabelField_h

#include "lumenClassifier.h"

#include <vtkType.h>

#include <cstdint>
#include <vector>

namespace lumen
{
/**
 * One way of classifying a sample: a segment's transfer function, or the volume's own (class 0).
 * Tables is null for a segment that no voxel of the label map holds (nothing looks it up;
 * lumen::SegmentClasses builds tables only for the segments in use).
 */
struct LabelClass
{
  const Classifier* Tables = nullptr;
  bool Shade = false;
  /** Shading or gradient opacity: the class needs |∇f| and ∇f. */
  bool Gradient = false;
  /** Gradient-opacity modulation alone (the slicer picks its shader by it). */
  bool GradientOpacity = false;
};

/**
 * The label part of the shared integration core: a label per voxel (the volume grid's strides)
 * and, per label id, the class that classifies its voxels. Class 0 is the volume's own transfer
 * function (label 0 and ids without a segment); a hidden segment's id maps to Hidden and
 * contributes nothing, exactly as a segment of zero opacity.
 *
 * A sample at p is classified by (LabelInterpolation::Smooth) the trilinear interpolation of the
 * one-hot indicators of the labels of its eight neighbouring voxels: each class c present there
 * gets the weight w_c, the sum of the trilinear weights of its voxels, and the sample is
 *   α = Σ w_c α_c(f),   α·C = Σ w_c α_c(f) C_c(f),
 * with f the interpolated value, α_c the class's opacity corrected for its own unit distance and
 * modulated by its gradient opacity, and C_c its (optionally shaded) colour. Where the eight
 * voxels share one class this is that class's classification exactly. Nearest uses the class of
 * the nearest voxel alone (the staircase the smooth lookup avoids).
 */
struct LabelField
{
  static constexpr std::uint32_t Hidden = 0xFFFFFFFF;
  enum class Lookup
  {
    Smooth,
    Nearest
  };

  const std::uint16_t* Labels = nullptr;
  /** Class of each label id below its size (65535 segments and the volume's: 32 bits); larger
   * ids are class 0. */
  const std::uint32_t* ClassOf = nullptr;
  std::size_t ClassOfSize = 0;
  const LabelClass* Classes = nullptr;
  int ClassCount = 0;
  Lookup Mode = Lookup::Smooth;
  /** Whether any class needs the gradient. */
  bool AnyGradient = false;

  std::uint32_t ClassAt(vtkIdType voxel) const
  {
    const std::uint16_t label = this->Labels[voxel];
    return label < this->ClassOfSize ? this->ClassOf[label] : std::uint32_t(0);
  }
};
}

#endif
