#ifndef lumenSampleKernels_h
#define lumenSampleKernels_h

// The per-sample steps of the integration core, each written once over the value type V of
// lumenSimd.h: float or double for the scalar walk (RayWalker, and the Classifier's lookups),
// Float8 for the SIMD lanes (LaneWalk). The walks decide which samples to visit and with which
// segment lengths; these kernels turn a sample into its contribution:
//   - SampleOpacity, SampleColour, GradientOpacity: the 1D tables' classification of a sample
//     (lookups through lumenTableLookup.h, which the Classifier's own lookups use too);
//   - SegmentOpacity: the table corrected for Δs, or the segment's own correction of shorter
//     segments (lumenOpacityCorrection.h);
//   - WorldGradient: the index-space gradient to world space, and its magnitude;
//   - HalfVector and BlinnPhong: the shading;
//   - Over: the front-to-back compositing step.
// The slicer's GLSL (shaders/lumenSliceClassify.glsl) is the only other copy of these steps;
// tests/Rendering/TestSliceAgreement.cxx keeps the two equal.
#include "lumenClassifier.h"
#include "lumenOpacityCorrection.h"
#include "lumenSimd.h"
#include "lumenTableLookup.h"

#include <limits>

namespace lumen
{
namespace kernels
{
using simd::IndexOf;
using simd::MaskOf;
using simd::Splat;

/** A sample's value placed in the 1D tables, and its opacity per unit distance there. */
template <typename V>
struct TableSample
{
  TableEntry<V> Entry;
  V Opacity;
};

/** The uncorrected opacity of `value` (most samples of sparse data stop here: transparent). */
template <typename V>
LUMEN_ALWAYS_INLINE TableSample<V> SampleOpacity(const Classifier::TableView& t, V value)
{
  TableSample<V> s;
  s.Entry = ValueEntry(value, t.Minimum, t.Scale, t.LastEntry);
  s.Opacity = TableLookup(t.Alpha, s.Entry);
  return s;
}

/** The opacity of a sample corrected for Δs (Classifier::CorrectFor). */
template <typename V>
LUMEN_ALWAYS_INLINE V SampleCorrectedOpacity(
  const Classifier::TableView& t, const TableSample<V>& s)
{
  return TableLookup(t.Corrected, s.Entry);
}

/** The colour of a sample (RGB interleaved in the table). */
template <typename V>
LUMEN_ALWAYS_INLINE void SampleColour(
  const Classifier::TableView& t, const TableSample<V>& s, V rgb[3])
{
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = TableLookup(t.RGB + c, s.Entry, 3);
  }
}

/** The gradient-opacity factor at a gradient magnitude (t.UsesGradientOpacity). */
template <typename V>
LUMEN_ALWAYS_INLINE V GradientOpacity(const Classifier::TableView& t, V magnitude)
{
  return ScaledLookup(t.Gradient, magnitude, t.GradientScale, t.GradientLastEntry);
}

/** Whether a segment is not Δs = step long (up to rounding): the first and the last. */
template <typename V>
LUMEN_ALWAYS_INLINE MaskOf<V> PartialSegment(V length, V step)
{
  return simd::Abs(length - step) > Splat<V>(1e-4) * step;
}

/**
 * A segment's opacity: `corrected` (the table corrected for Δs = step) for segments Δs long up
 * to rounding, the correction of `opacity` (per unit distance `unit`) for the segment's own
 * length for the others (the first and the last), only where `considered` holds.
 */
template <typename V>
LUMEN_ALWAYS_INLINE V SegmentOpacity(
  V corrected, V opacity, V length, V step, V unit, MaskOf<V> considered)
{
  const MaskOf<V> partial = PartialSegment(length, step) & considered;
  if (!simd::Any(partial))
  {
    return corrected;
  }
  if constexpr (simd::IsScalar<V>)
  {
    return CorrectOpacity(opacity, length / unit);
  }
#if LUMEN_HAVE_LANES
  else
  {
    // log1p and expm1 lane by lane: once or twice a ray.
    alignas(32) float out[8], a[8], l[8];
    corrected.Store(out);
    opacity.Store(a);
    length.Store(l);
    alignas(32) float u[8];
    unit.Store(u);
    const int lanes = simd::Bits(partial);
    for (int i = 0; i < 8; ++i)
    {
      if (lanes & (1 << i))
      {
        out[i] = CorrectOpacity(a[i], l[i] / u[i]);
      }
    }
    return V::Load(out);
  }
#endif
}

/** a · b over three components. */
template <typename V>
LUMEN_ALWAYS_INLINE V Dot(const V a[3], const V b[3])
{
  return simd::Fma(a[2], b[2], simd::Fma(a[1], b[1], a[0] * b[0]));
}

/**
 * The world gradient g = GradientToWorld · gi and its magnitude; a magnitude that is not finite
 * (overflow) reads as no gradient, g = 0 and magnitude 0.
 */
template <typename V>
LUMEN_ALWAYS_INLINE V WorldGradient(const double (&toWorld)[3][3], const V gi[3], V g[3])
{
  for (int r = 0; r < 3; ++r)
  {
    const double* m = toWorld[r];
    g[r] =
      simd::Fma(Splat<V>(m[2]), gi[2], simd::Fma(Splat<V>(m[1]), gi[1], Splat<V>(m[0]) * gi[0]));
  }
  V magnitude = simd::Sqrt(Dot(g, g));
  const MaskOf<V> finite = simd::IsFinite(magnitude);
  if (!simd::All(finite))
  {
    for (int a = 0; a < 3; ++a)
    {
      g[a] = simd::And(finite, g[a]);
    }
    magnitude = simd::And(finite, magnitude);
  }
  return magnitude;
}

/**
 * Blinn-Phong's unit half vector h between the direction to a light and the direction `view`
 * from the eye; where the two cancel there is none (h = 0, the mask false).
 */
template <typename V>
LUMEN_ALWAYS_INLINE MaskOf<V> HalfVector(const V light[3], const V view[3], V h[3])
{
  for (int a = 0; a < 3; ++a)
  {
    h[a] = light[a] - view[a];
  }
  // Summed in this order (the first square fused with 0, which is exact) as it always was.
  const V length =
    simd::Sqrt(simd::Fma(h[2], h[2], simd::Fma(h[1], h[1], simd::Fma(h[0], h[0], Splat<V>(0)))));
  const auto half = length > Splat<V>(1e-30);
  const V safe = simd::Select(half, length, Splat<V>(1));
  for (int a = 0; a < 3; ++a)
  {
    h[a] = simd::And(half, h[a] / safe);
  }
  return half;
}

/** x^power for x in [0, 1] and a whole power, by squaring. */
template <typename V>
LUMEN_ALWAYS_INLINE V WholePower(V x, int power)
{
  V result = Splat<V>(1);
  for (int n = power; n > 0; n >>= 1)
  {
    if (n & 1)
    {
      result = result * x;
    }
    x = x * x;
  }
  return result;
}

/** The specular power when it is a whole number up to 1024 (raised by squaring), else −1. */
LUMEN_ALWAYS_INLINE int WholeSpecularPower(double power)
{
  return (power >= 0.0 && power <= 1024.0 && power == std::floor(power)) ? static_cast<int>(power)
                                                                         : -1;
}

/** The material and lighting model of the shading, the same for every sample of a frame. */
struct Material
{
  double Ambient;
  double Diffuse;
  double Specular;
  double SpecularPower;
  int WholePower; // WholeSpecularPower(SpecularPower); the lanes take only whole powers
  bool TwoSided;
};

/**
 * Blinn-Phong on colour rgb with the normal −g/|g| (|g| = magnitude), turned to the viewer when
 * lighting is two-sided; where |g| vanishes there is no normal and only the ambient term remains,
 * as in VTK's mappers. `lights` is made ready (Ready, Prepare) when a sample first has a normal
 * and gives, for each of its Count() lights i, the direction to it (Direction(i, l)), its unit
 * half vector with whether it exists (Half(i, h)) and its colours (Colours(i)).
 * The result is clamped to [0, 1].
 */
template <typename V, typename Lights>
LUMEN_ALWAYS_INLINE void BlinnPhong(
  const Material& m, const Lights& lights, const V view[3], V rgb[3], const V g[3], V magnitude)
{
  using Real = std::conditional_t<simd::IsScalar<V>, V, float>;
  const V zero = Splat<V>(0), one = Splat<V>(1);
  const V ka = Splat<V>(m.Ambient);
  V out[3];
  for (int c = 0; c < 3; ++c)
  {
    out[c] = ka * rgb[c];
  }
  const auto normal = magnitude > Splat<V>(1e-30);
  if (simd::Any(normal))
  {
    if (!lights.Ready())
    {
      lights.Prepare();
    }
    const V safe = simd::Select(normal, magnitude, one);
    V n[3], v[3];
    for (int a = 0; a < 3; ++a)
    {
      n[a] = -g[a] / safe;
      v[a] = -view[a];
    }
    if (m.TwoSided)
    {
      const auto away = Dot(n, v) < zero;
      for (V& c : n)
      {
        c = simd::Select(away, -c, c);
      }
    }
    const V kd = Splat<V>(m.Diffuse);
    const V ks = Splat<V>(m.Specular);
    V lit[3] = { out[0], out[1], out[2] };
    const int count = lights.Count();
    for (int i = 0; i < count; ++i)
    {
      V l[3];
      lights.Direction(i, l);
      const V ndl = simd::Max(zero, Dot(n, l));
      V spec = zero;
      if (static_cast<Real>(m.Specular) > Real(0))
      {
        V h[3];
        const auto half = lights.Half(i, h);
        V x = simd::Min(simd::Max(zero, Dot(n, h)), one);
        V raised;
        if constexpr (simd::IsScalar<V>)
        {
          raised = m.WholePower < 0 ? std::pow(x, static_cast<V>(m.SpecularPower))
                                    : WholePower(x, m.WholePower);
        }
        else
        {
          raised = WholePower(x, m.WholePower);
        }
        spec = simd::And(half, ks * raised);
      }
      const auto& colours = lights.Colours(i);
      for (int c = 0; c < 3; ++c)
      {
        const V diffuse = kd * ndl * rgb[c] * Splat<V>(colours.Diffuse[c]);
        lit[c] = lit[c] + simd::Fma(spec, Splat<V>(colours.Specular[c]), diffuse);
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      out[c] = simd::Select(normal, lit[c], out[c]);
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = simd::Min(simd::Max(out[c], zero), one);
  }
}

/**
 * The front-to-back "over" step with a premultiplied sample (rgb, alpha):
 * C' = C' + (1 − A')·C, A' = A' + (1 − A')·α.
 */
template <typename V>
LUMEN_ALWAYS_INLINE void Over(V rgba[4], const V rgb[3], V alpha)
{
  const V transparency = Splat<V>(1) - rgba[3];
  for (int c = 0; c < 3; ++c)
  {
    rgba[c] = simd::Fma(transparency, rgb[c], rgba[c]);
  }
  rgba[3] = simd::Fma(transparency, alpha, rgba[3]);
}
}
}

#endif
