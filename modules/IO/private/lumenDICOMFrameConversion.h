#ifndef lumenDICOMFrameConversion_h
#define lumenDICOMFrameConversion_h

// Private to the IO module: one frame's samples to output values in one pass (BitsStored and
// HighBit masking, sign extension, MONOCHROME1 inversion, RescaleSlope/Intercept).

#include "lumenDICOMPixelDecoder.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace lumen
{
/** How the samples of one series become stored values (see StoredValue). */
struct DICOMStoredForm
{
  int Shift = 0;         // HighBit + 1 - BitsStored
  int Bits = 16;         // BitsStored
  bool Signed = false;   // PixelRepresentation 1
  bool Invert = false;   // MONOCHROME1: s -> Flip - s
  std::int64_t Flip = 0; // smallest + largest stored value
  bool Plain = false;    // each sample is its stored value: no mask, no inversion
};

inline DICOMStoredForm MakeDICOMStoredForm(const DICOMPixelFormat& f, int bytesPerSample)
{
  DICOMStoredForm form;
  form.Shift = f.HighBit + 1 - f.BitsStored;
  form.Bits = f.BitsStored;
  form.Signed = f.Signed;
  form.Invert = f.Photometric == "MONOCHROME1";
  std::int64_t low, high;
  StoredRange(f, low, high);
  form.Flip = low + high;
  form.Plain = !form.Invert && form.Shift == 0 && form.Bits == 8 * bytesPerSample;
  return form;
}

/**
 * What the stored values s of one frame become: Out(Slope * s + Intercept), computed in double
 * (as the DICOM standard states it), or, with IntegerOffset (slope 1, an integral intercept, and
 * every stored value plus the intercept within int32: the same values exactly), by integer
 * addition.
 */
struct DICOMRescale
{
  double Slope = 1.0;
  double Intercept = 0.0;
  bool IntegerOffset = false;
};

namespace detail
{
template <typename Out, bool IntegerOffset, typename Stored>
inline Out FromStored(Stored s, Stored offset, double slope, double intercept)
{
  if (IntegerOffset)
    return static_cast<Out>(s + offset);
  double v = slope * static_cast<double>(s) + intercept;
  if (std::is_integral<Out>::value)
  {
    // Clamped so that the conversion is defined. A frame whose values do not fit Out is
    // converted again into a wider type (lumenDICOMSeriesLoader.cxx): no clamped value is kept.
    v =
      std::min<double>(std::max<double>(v, static_cast<double>(std::numeric_limits<Out>::lowest())),
        static_cast<double>(std::numeric_limits<Out>::max()));
  }
  return static_cast<Out>(v);
}

// Samples that are their stored values; Sample is signed for a signed format.
template <typename Sample, typename Out, bool IntegerOffset>
void ConvertPlain(const char* src, Out* dst, std::size_t n, const DICOMRescale& r,
  std::int64_t& low, std::int64_t& high)
{
  using Stored = typename std::conditional<sizeof(Sample) == 4, std::int64_t, std::int32_t>::type;
  const Stored offset = IntegerOffset ? static_cast<Stored>(r.Intercept) : 0;
  Stored lo = std::numeric_limits<Stored>::max();
  Stored hi = std::numeric_limits<Stored>::lowest();
  for (std::size_t p = 0; p < n; ++p)
  {
    Sample sample;
    std::memcpy(&sample, src + p * sizeof(Sample), sizeof(Sample));
    const Stored s = static_cast<Stored>(sample);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
    dst[p] = FromStored<Out, IntegerOffset>(s, offset, r.Slope, r.Intercept);
  }
  low = lo;
  high = hi;
}

// BitsStored bits ending at HighBit, sign-extended, MONOCHROME1 inverted.
template <typename Raw, typename Out, bool IntegerOffset>
void ConvertMasked(const char* src, Out* dst, std::size_t n, const DICOMStoredForm& form,
  const DICOMRescale& r, std::int64_t& low, std::int64_t& high)
{
  // 8- and 16-bit samples fit int32 arithmetic, which vectorizes; 32-bit ones need int64.
  using Stored = typename std::conditional<sizeof(Raw) == 4, std::int64_t, std::int32_t>::type;
  using Unsigned = typename std::make_unsigned<Stored>::type;
  const Stored offset = IntegerOffset ? static_cast<Stored>(r.Intercept) : 0;
  const int up = 8 * static_cast<int>(sizeof(Stored)) - form.Bits; // sign bit to the top
  const Unsigned mask = static_cast<Unsigned>((std::uint64_t(1) << form.Bits) - 1);
  const Stored flip = form.Invert ? static_cast<Stored>(form.Flip) : 0;
  const Stored sign = form.Invert ? -1 : 1;
  const bool isSigned = form.Signed;
  const int shift = form.Shift;
  Stored lo = std::numeric_limits<Stored>::max();
  Stored hi = std::numeric_limits<Stored>::lowest();
  for (std::size_t p = 0; p < n; ++p)
  {
    Raw raw;
    std::memcpy(&raw, src + p * sizeof(Raw), sizeof(Raw));
    const Unsigned bits = (static_cast<Unsigned>(raw) >> shift) & mask;
    const Stored value = isSigned ? static_cast<Stored>(static_cast<Unsigned>(bits << up)) >> up
                                  : static_cast<Stored>(bits);
    const Stored s = flip + sign * value;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
    dst[p] = FromStored<Out, IntegerOffset>(s, offset, r.Slope, r.Intercept);
  }
  low = lo;
  high = hi;
}

template <typename Raw, typename Out, bool IntegerOffset>
void ConvertFrame(const char* src, Out* dst, std::size_t n, const DICOMStoredForm& form,
  const DICOMRescale& r, std::int64_t& low, std::int64_t& high)
{
  using SignedRaw = typename std::make_signed<Raw>::type;
  if (form.Plain && form.Signed)
    ConvertPlain<SignedRaw, Out, IntegerOffset>(src, dst, n, r, low, high);
  else if (form.Plain)
    ConvertPlain<Raw, Out, IntegerOffset>(src, dst, n, r, low, high);
  else
    ConvertMasked<Raw, Out, IntegerOffset>(src, dst, n, form, r, low, high);
}
}

/**
 * Converts `n` samples of type Raw (std::uint8_t, std::uint16_t or std::uint32_t: the decoded
 * sample width, host byte order) to Out in one pass: each sample's stored value
 * (lumen::StoredValue, MONOCHROME1 inverted within the stored range) is rescaled and written to
 * `dst`. `low` and `high` receive the smallest and largest stored value, from which the caller
 * tells whether Out held every rescaled value. `src` and `dst` may be the same memory when Out
 * is as wide as Raw.
 */
template <typename Raw, typename Out>
void ConvertDICOMFrame(const char* src, Out* dst, std::size_t n, const DICOMStoredForm& form,
  const DICOMRescale& rescale, std::int64_t& low, std::int64_t& high)
{
  if (rescale.IntegerOffset)
    detail::ConvertFrame<Raw, Out, true>(src, dst, n, form, rescale, low, high);
  else
    detail::ConvertFrame<Raw, Out, false>(src, dst, n, form, rescale, low, high);
}
}

#endif
