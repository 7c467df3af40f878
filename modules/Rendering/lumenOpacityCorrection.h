#ifndef lumenOpacityCorrection_h
#define lumenOpacityCorrection_h

#include <cmath>

namespace lumen
{
/**
 * Opacity of a segment of length Δs from the opacity α given per unit distance Δs₀:
 * α' = 1 − (1 − α)^(Δs/Δs₀), with `ratio` = Δs/Δs₀.
 *
 * Computed as −expm1(ratio · log1p(−α)), which keeps full relative precision for α near 0 (where
 * α' ≈ ratio · α) and for tiny ratios, and saturates cleanly to 1 for α near 1 or huge ratios.
 * α ≤ 0 gives 0, α ≥ 1 gives 1, and a NaN α gives 0, so no NaN leaves this function.
 */
template <typename Real>
inline Real CorrectOpacity(Real alpha, Real ratio)
{
  if (!(alpha > Real(0)))
  {
    return Real(0);
  }
  if (alpha >= Real(1))
  {
    return Real(1);
  }
  const Real corrected = -std::expm1(ratio * std::log1p(-alpha));
  return corrected < Real(1) ? corrected : Real(1);
}
}

#endif
