#ifndef lumenTransferFunctionEditing_h
#define lumenTransferFunctionEditing_h

#include "lumenPreset.h"

#include <array>
#include <cstddef>
#include <optional>

namespace lumen
{
/**
 * Point edits of a preset's 1D transfer function, the model behind the transfer-function
 * editor (lumenTransferFunctionEditor), with no Qt.
 *
 * Every edit keeps the function valid for ParsePreset and ApplyPreset: point values increase
 * strictly, alphas and colour components lie in [0, 1], gradient-opacity values are >= 0, and
 * the colour and opacity lists keep at least MinimumPoints points (ParsePreset needs a
 * non-empty list). The gradient-opacity list may become empty: no gradient modulation.
 * A non-finite value, alpha or colour component is an error (lumen::Error), changing nothing,
 * as is an index past the end of its list.
 */
enum class TransferFunctionCurve
{
  Opacity,         // Preset::Opacity over the scalar value
  GradientOpacity, // Preset::GradientOpacity over the gradient magnitude
  Color            // Preset::Color over the scalar value
};

namespace TransferFunctionEditing
{
/** The fewest points the colour and opacity lists keep (the gradient-opacity list: 0). */
constexpr std::size_t MinimumPoints = 1;

/** The smallest gap kept between neighbours, so that values stay strictly increasing. */
double MinimumGap(double a, double b);

/** How many points the curve has. */
std::size_t PointCount(const Preset& preset, TransferFunctionCurve curve);
/** The fewest points the curve keeps (MinimumPoints, 0 for gradient opacity). */
std::size_t MinimumPointCount(TransferFunctionCurve curve);

/**
 * Adds an (opacity or gradient-opacity) point, keeping the list sorted; a point at exactly
 * that value is replaced. Alpha is clamped to [0, 1], a gradient value to >= 0. Returns the
 * point's index. `curve` must not be Color.
 */
std::size_t AddOpacityPoint(
  Preset& preset, TransferFunctionCurve curve, double value, double alpha);

/** Adds a colour point (components clamped to [0, 1]) as AddOpacityPoint does. */
std::size_t AddColorPoint(Preset& preset, double value, const std::array<double, 3>& rgb);

/** Adds a colour point with the colour the function has there now (ColorAt). */
std::size_t AddColorPoint(Preset& preset, double value);

/**
 * Moves an (opacity or gradient-opacity) point: the value is clamped between its neighbours'
 * (MinimumGap inside them, so the order never changes), the alpha to [0, 1].
 */
void MoveOpacityPoint(
  Preset& preset, TransferFunctionCurve curve, std::size_t index, double value, double alpha);

/** Moves a colour point along the value axis, clamped between its neighbours. */
void MoveColorPoint(Preset& preset, std::size_t index, double value);

/** Sets a colour point's colour (components clamped to [0, 1]). */
void SetPointColor(Preset& preset, std::size_t index, const std::array<double, 3>& rgb);

/**
 * Removes a point of any curve. Returns false, changing nothing, when the curve holds only its
 * MinimumPointCount; an index past the end is an error.
 */
bool RemovePoint(Preset& preset, TransferFunctionCurve curve, std::size_t index);

/**
 * The (opacity or gradient-opacity) point nearest (value, alpha), distances measured in units
 * of the tolerances (an ellipse: (dv / valueTolerance)^2 + (da / alphaTolerance)^2 <= 1);
 * nullopt when none lies within. Tolerances must be > 0.
 */
std::optional<std::size_t> PickOpacityPoint(const Preset& preset, TransferFunctionCurve curve,
  double value, double alpha, double valueTolerance, double alphaTolerance);

/** The colour point nearest `value` within `tolerance`, or nullopt. */
std::optional<std::size_t> PickColorPoint(const Preset& preset, double value, double tolerance);

/**
 * The colour at `value` as vtkColorTransferFunction gives it from the points (linear in RGB,
 * the end colours beyond the ends); white for no points.
 */
std::array<double, 3> ColorAt(const Preset& preset, double value);

/**
 * An opacity list at `value` as vtkPiecewiseFunction gives it (linear, the end alphas beyond
 * the ends); 1 for no points (no modulation).
 */
double OpacityAt(const std::vector<OpacityPoint>& points, double value);
}
}

#endif
