#ifndef lumenSimd_h
#define lumenSimd_h

// The value types the integration core's per-sample kernels (lumenSampleKernels.h) are written
// over, and the few operations they use:
//   - a scalar walk's float or double: a mask is a bool, and each operation is the plain C++
//     expression the scalar walk was written with (Fma(a, b, c) is a·b + c, which the compiler
//     fuses where the instruction set has FMA, as it always fused the scalar walk's sums);
//   - Float8 (AVX2 and FMA builds only): eight SIMD lanes of float, one ray per lane, with an
//     eight-lane Mask8 and the table indices Int8. Fma is the fused instruction.
// A kernel written once over V runs the same sequence of operations in both, so a fix to a
// kernel reaches the scalar walk and the lanes together.
#include "lumenAlwaysInline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#define LUMEN_HAVE_LANES 1
#else
#define LUMEN_HAVE_LANES 0
#endif

namespace lumen
{
namespace simd
{
// ---- scalar: float and double ----------------------------------------------------------------
template <typename T>
constexpr bool IsScalar = std::is_floating_point_v<T>;

template <typename T>
using EnableScalar = std::enable_if_t<IsScalar<T>, int>;

/** The mask and index types of a value type: bool and int for the scalars. */
template <typename V, typename = void>
struct Types
{
  using Mask = bool;
  using Index = int;
};

template <typename V>
using MaskOf = typename Types<V>::Mask;
template <typename V>
using IndexOf = typename Types<V>::Index;

/** The value `x` in every lane (for a scalar, x converted to its precision). */
template <typename V, EnableScalar<V> = 0>
LUMEN_ALWAYS_INLINE V Splat(double x)
{
  return static_cast<V>(x);
}

template <typename T, EnableScalar<T> = 0>
LUMEN_ALWAYS_INLINE T Fma(T a, T b, T c)
{
  return a * b + c;
}

template <typename T, EnableScalar<T> = 0>
LUMEN_ALWAYS_INLINE T Min(T a, T b)
{
  return std::min(a, b);
}

template <typename T, EnableScalar<T> = 0>
LUMEN_ALWAYS_INLINE T Max(T a, T b)
{
  return std::max(a, b);
}

template <typename T, EnableScalar<T> = 0>
LUMEN_ALWAYS_INLINE T Sqrt(T a)
{
  return std::sqrt(a);
}

template <typename T, EnableScalar<T> = 0>
LUMEN_ALWAYS_INLINE T Abs(T a)
{
  return std::abs(a);
}

template <typename T, EnableScalar<T> = 0>
LUMEN_ALWAYS_INLINE bool IsFinite(T a)
{
  return std::isfinite(a);
}

/** a where the mask holds, else b. */
template <typename T, EnableScalar<T> = 0>
LUMEN_ALWAYS_INLINE T Select(bool mask, T a, T b)
{
  return mask ? a : b;
}

/** a where the mask holds, else 0. */
template <typename T, EnableScalar<T> = 0>
LUMEN_ALWAYS_INLINE T And(bool mask, T a)
{
  return mask ? a : T(0);
}

LUMEN_ALWAYS_INLINE bool Any(bool mask)
{
  return mask;
}

LUMEN_ALWAYS_INLINE bool All(bool mask)
{
  return mask;
}

/** x clamped to the table positions [0, last] (last a whole number). */
template <typename T, EnableScalar<T> = 0>
LUMEN_ALWAYS_INLINE T ClampPosition(T x, T last)
{
  x = x < T(0) ? T(0) : x;
  return x > last ? last : x;
}

/** The entry below a table position and its successor, at most `last`. */
LUMEN_ALWAYS_INLINE int Truncate(float x)
{
  return static_cast<int>(x);
}

LUMEN_ALWAYS_INLINE int Successor(int i, int last)
{
  return i < last ? i + 1 : i;
}

LUMEN_ALWAYS_INLINE float ToFloat(int i)
{
  return static_cast<float>(i);
}

/** table[stride · i]. */
LUMEN_ALWAYS_INLINE float Gather(const float* table, int i, int stride)
{
  return table[stride * i];
}

#if LUMEN_HAVE_LANES
// ---- eight lanes of float (AVX2, FMA) ---------------------------------------------------------
struct Mask8
{
  __m256 M;
};

struct Int8
{
  __m256i I;
};

struct Float8
{
  __m256 V;
  Float8() = default;
  explicit Float8(__m256 v)
    : V(v)
  {
  }
  static Float8 Load(const float* p) { return Float8(_mm256_load_ps(p)); }
  void Store(float* p) const { _mm256_store_ps(p, this->V); }
};

template <>
struct Types<Float8>
{
  using Mask = Mask8;
  using Index = Int8;
};

template <typename V, std::enable_if_t<std::is_same_v<V, Float8>, int> = 0>
LUMEN_ALWAYS_INLINE Float8 Splat(double x)
{
  return Float8(_mm256_set1_ps(static_cast<float>(x)));
}

LUMEN_ALWAYS_INLINE Float8 operator+(Float8 a, Float8 b)
{
  return Float8(_mm256_add_ps(a.V, b.V));
}
LUMEN_ALWAYS_INLINE Float8 operator-(Float8 a, Float8 b)
{
  return Float8(_mm256_sub_ps(a.V, b.V));
}
LUMEN_ALWAYS_INLINE Float8 operator*(Float8 a, Float8 b)
{
  return Float8(_mm256_mul_ps(a.V, b.V));
}
LUMEN_ALWAYS_INLINE Float8 operator/(Float8 a, Float8 b)
{
  return Float8(_mm256_div_ps(a.V, b.V));
}
/** −a, by its sign bit. */
LUMEN_ALWAYS_INLINE Float8 operator-(Float8 a)
{
  return Float8(_mm256_xor_ps(a.V, _mm256_set1_ps(-0.f)));
}
LUMEN_ALWAYS_INLINE Mask8 operator>(Float8 a, Float8 b)
{
  return { _mm256_cmp_ps(a.V, b.V, _CMP_GT_OQ) };
}
LUMEN_ALWAYS_INLINE Mask8 operator<(Float8 a, Float8 b)
{
  return { _mm256_cmp_ps(a.V, b.V, _CMP_LT_OQ) };
}
LUMEN_ALWAYS_INLINE Mask8 operator&(Mask8 a, Mask8 b)
{
  return { _mm256_and_ps(a.M, b.M) };
}
LUMEN_ALWAYS_INLINE Float8 Fma(Float8 a, Float8 b, Float8 c)
{
  return Float8(_mm256_fmadd_ps(a.V, b.V, c.V));
}
LUMEN_ALWAYS_INLINE Float8 Min(Float8 a, Float8 b)
{
  return Float8(_mm256_min_ps(a.V, b.V));
}
LUMEN_ALWAYS_INLINE Float8 Max(Float8 a, Float8 b)
{
  return Float8(_mm256_max_ps(a.V, b.V));
}
LUMEN_ALWAYS_INLINE Float8 Sqrt(Float8 a)
{
  return Float8(_mm256_sqrt_ps(a.V));
}
LUMEN_ALWAYS_INLINE Float8 Abs(Float8 a)
{
  return Float8(_mm256_andnot_ps(_mm256_set1_ps(-0.f), a.V));
}
/** Lanes neither infinite nor NaN (a not negative, as a square root). */
LUMEN_ALWAYS_INLINE Mask8 IsFinite(Float8 a)
{
  return { _mm256_cmp_ps(a.V, _mm256_set1_ps(std::numeric_limits<float>::infinity()), _CMP_LT_OQ) };
}
LUMEN_ALWAYS_INLINE Float8 Select(Mask8 mask, Float8 a, Float8 b)
{
  return Float8(_mm256_blendv_ps(b.V, a.V, mask.M));
}
LUMEN_ALWAYS_INLINE Float8 And(Mask8 mask, Float8 a)
{
  return Float8(_mm256_and_ps(a.V, mask.M));
}
LUMEN_ALWAYS_INLINE bool Any(Mask8 mask)
{
  return _mm256_movemask_ps(mask.M) != 0;
}
LUMEN_ALWAYS_INLINE bool All(Mask8 mask)
{
  return _mm256_movemask_ps(mask.M) == 0xFF;
}
/** The lanes of a mask as bits, lane 0 lowest. */
LUMEN_ALWAYS_INLINE int Bits(Mask8 mask)
{
  return _mm256_movemask_ps(mask.M);
}
/** Clamped to [0, last]; NaN reads as 0 (max and min take their second operand for NaN). */
LUMEN_ALWAYS_INLINE Float8 ClampPosition(Float8 x, Float8 last)
{
  return Min(Max(x, Float8(_mm256_setzero_ps())), last);
}
LUMEN_ALWAYS_INLINE Int8 Truncate(Float8 x)
{
  return { _mm256_cvttps_epi32(x.V) };
}
LUMEN_ALWAYS_INLINE Int8 Successor(Int8 i, int last)
{
  return { _mm256_min_epi32(_mm256_add_epi32(i.I, _mm256_set1_epi32(1)), _mm256_set1_epi32(last)) };
}
LUMEN_ALWAYS_INLINE Float8 ToFloat(Int8 i)
{
  return Float8(_mm256_cvtepi32_ps(i.I));
}
LUMEN_ALWAYS_INLINE Float8 Gather(const float* table, Int8 i, int stride)
{
  const __m256i at = stride == 1 ? i.I : _mm256_mullo_epi32(i.I, _mm256_set1_epi32(stride));
  return Float8(_mm256_i32gather_ps(table, at, 4));
}
#endif
}
}

#endif
