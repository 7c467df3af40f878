#ifndef lumenTableLookup_h
#define lumenTableLookup_h

// The linear lookup of the integration core's 1D tables (lumenClassifier.h), written once over
// the value types of lumenSimd.h: the Classifier's own lookups and the sample kernels
// (lumenSampleKernels.h) of the scalar walk and the SIMD lanes all go through it.
#include "lumenSimd.h"

namespace lumen
{
namespace kernels
{
using simd::IndexOf;
using simd::Splat;

/** A position in a 1D table: the entry I below it, its successor J and J's weight F. */
template <typename V>
struct TableEntry
{
  IndexOf<V> I;
  IndexOf<V> J;
  V F;
};

/** The entries around table position x (clamped to [0, last]; in the lanes NaN reads as 0). */
template <typename V>
LUMEN_ALWAYS_INLINE TableEntry<V> TableEntryOf(V x, int last)
{
  x = simd::ClampPosition(x, Splat<V>(last));
  TableEntry<V> e;
  e.I = simd::Truncate(x);
  e.J = simd::Successor(e.I, last);
  e.F = x - simd::ToFloat(e.I);
  return e;
}

/** The entry of a value in a table that holds value `minimum` + i / `scale` at entry i. */
template <typename V>
LUMEN_ALWAYS_INLINE TableEntry<V> ValueEntry(V value, float minimum, float scale, int last)
{
  return TableEntryOf((value - Splat<V>(minimum)) * Splat<V>(scale), last);
}

/** table (`stride` floats an entry) linearly interpolated at e. */
template <typename V>
LUMEN_ALWAYS_INLINE V TableLookup(const float* table, const TableEntry<V>& e, int stride = 1)
{
  const V a = simd::Gather(table, e.I, stride);
  const V b = simd::Gather(table, e.J, stride);
  return simd::Fma(e.F, b - a, a);
}

/** table at position x · scale (the gradient-opacity table over the gradient magnitude x). */
template <typename V>
LUMEN_ALWAYS_INLINE V ScaledLookup(const float* table, V x, float scale, int last)
{
  return TableLookup(table, TableEntryOf(x * Splat<V>(scale), last));
}
}
}

#endif
