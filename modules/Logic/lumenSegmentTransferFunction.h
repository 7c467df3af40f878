#ifndef lumenSegmentTransferFunction_h
#define lumenSegmentTransferFunction_h

#include "lumenPreset.h"
#include "lumenSegmentTable.h"

#include <array>

namespace lumen
{
/**
 * The segment panel's view of a segment's opacity function as a ramp: 0 up to Lower, rising
 * linearly to Peak at Upper, Peak beyond (vtkPiecewiseFunction clamps past its end points).
 */
struct OpacityRamp
{
  double Lower = 0.0;
  double Upper = 1.0;
  double Peak = 1.0;
};

/**
 * The ramp that describes `preset`'s opacity points: Peak is their largest alpha; Lower is the
 * value of the last point before the first non-zero alpha (the first point's value when that
 * one is non-zero); Upper the value of the first point that reaches Peak. For a function made
 * by SetOpacityRamp this gives back its ramp exactly.
 */
OpacityRamp OpacityRampOf(const Preset& preset);

/**
 * Replaces the opacity points with the ramp: [[Lower, 0], [Upper, Peak]] (Upper is moved just
 * above Lower when it is not above it; Peak is clamped to [0, 1]).
 */
void SetOpacityRamp(Preset& preset, const OpacityRamp& ramp);

/**
 * Scales every opacity point so that the largest becomes `peak` (clamped to [0, 1]); when all
 * are 0 they become `peak`, so that a transparent segment can be made visible again.
 */
void SetPeakOpacity(Preset& preset, double peak);

/**
 * A new segment's function: `color` for every value, opacity rising from 0 at a fifth of the
 * way up the value range [low, high] to 0.8 at high, shading on.
 */
Preset DefaultSegmentFunction(double low, double high, const std::array<double, 3>& color);

/** The display colour of the n-th segment made without one: hues a golden angle apart. */
std::array<double, 3> DefaultSegmentColor(int n);

/** Replaces the colour points with one colour for every value. */
void SetUniformColor(Preset& preset, const std::array<double, 3>& color);

/** Whether every colour point has the same colour (or there are none). */
bool HasUniformColor(const Preset& preset);

/**
 * What the segment list's colour cell does: sets the display colour (list, MPR overlay) and,
 * while the function's colour is one colour for every value, that colour too. A function whose
 * colour points were edited into a ramp keeps them: the colour cell does not overwrite edits made
 * in the transfer-function editor.
 */
void SetSegmentColor(Segment& segment, const std::array<double, 3>& color);
}

#endif
