// lumen::CorrectOpacity, α' = 1 − (1 − α)^r, against references computed independently in long
// double (std::pow where the cancellation in 1 − (·) leaves enough digits, series elsewhere).
#include "lumenOpacityCorrection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
using Long = long double;
constexpr double Eps = std::numeric_limits<double>::epsilon();
const Long LongEps = std::numeric_limits<Long>::epsilon();

// 1 − (1 − α)^r with 1 − α exact (α has 53 bits, long double at least as many).
Long PowReference(double alpha, double ratio)
{
  return Long(1) - std::pow(Long(1) - Long(alpha), Long(ratio));
}

// −expm1(r·ln(1 − α)) with ln(1 − α) from its series: for α ≤ 1e-6 five terms leave < 1e-30.
Long SeriesReference(double alpha, double ratio)
{
  const Long a = alpha;
  const Long log = -(a + a * a / 2 + a * a * a / 3 + a * a * a * a / 4 + a * a * a * a * a / 5);
  return -std::expm1(Long(ratio) * log);
}
}

TEST(OpacityCorrection, MatchesLongDoublePow)
{
  for (double alpha : { 1e-3, 0.01, 0.1, 0.3, 0.5, 0.75, 0.9, 0.99, 0.999 })
  {
    for (double ratio : { 0.01, 0.1, 0.25, 0.5, 1.0, 1.7, 2.0, 3.3, 10.0, 100.0 })
    {
      const Long reference = PowReference(alpha, ratio);
      const double got = lumen::CorrectOpacity(alpha, ratio);
      // The reference loses ~LongEps absolutely to the cancellation in 1 − pow.
      const double tolerance =
        8 * Eps * static_cast<double>(reference) + 8 * static_cast<double>(LongEps);
      EXPECT_NEAR(got, static_cast<double>(reference), tolerance)
        << "alpha " << alpha << " ratio " << ratio;
    }
  }
}

TEST(OpacityCorrection, UnitRatioIsIdentityAndZeroRatioIsTransparent)
{
  for (double alpha : { 1e-12, 1e-6, 0.2, 0.5, 0.8, 1.0 - 1e-9 })
  {
    EXPECT_NEAR(lumen::CorrectOpacity(alpha, 1.0), alpha, 4 * Eps * alpha) << alpha;
    EXPECT_EQ(lumen::CorrectOpacity(alpha, 0.0), 0.0) << alpha;
  }
}

TEST(OpacityCorrection, NearlyTransparentKeepsRelativePrecision)
{
  // α = 1e-12: 1 − (1 − α)^r in plain arithmetic would keep only ~4 significant digits.
  const double alpha = 1e-12;
  for (double ratio : { 1e-9, 1e-3, 0.5, 1.0, 2.0, 1e3, 1e9 })
  {
    const Long reference = SeriesReference(alpha, ratio);
    const double got = lumen::CorrectOpacity(alpha, ratio);
    EXPECT_NEAR(got / static_cast<double>(reference), 1.0, 1e-14) << "ratio " << ratio;
  }
  // Leading terms, independently: r·α for small r·α; 1 − e^(−r·α) for r = 1e9.
  EXPECT_NEAR(lumen::CorrectOpacity(alpha, 0.5) / 5e-13, 1.0, 1e-12);
  EXPECT_NEAR(lumen::CorrectOpacity(alpha, 1e9), -std::expm1(-1e-3), 1e-15);
}

TEST(OpacityCorrection, NearlyOpaqueSaturatesCleanly)
{
  const double alpha = 1.0 - 1e-12; // 1 − alpha is exact in double
  for (double ratio : { 1e-9, 1e-3, 0.5, 1.0, 2.0, 1e3, 1e9 })
  {
    const double got = lumen::CorrectOpacity(alpha, ratio);
    EXPECT_LE(got, 1.0) << ratio;
    EXPECT_GE(got, 0.0) << ratio;
    EXPECT_NEAR(got, static_cast<double>(PowReference(alpha, ratio)), 4 * Eps) << ratio;
  }
  EXPECT_NEAR(lumen::CorrectOpacity(alpha, 0.5), 1.0 - std::sqrt(1.0 - alpha), 4 * Eps);
  EXPECT_EQ(lumen::CorrectOpacity(alpha, 2.0), 1.0); // 1 − 1e-24 rounds to 1
  EXPECT_EQ(lumen::CorrectOpacity(alpha, 1e9), 1.0);
}

TEST(OpacityCorrection, ExtremeRatios)
{
  for (double alpha : { 0.01, 0.5, 0.99 })
  {
    // r = 1e-9: α' = −x − x²/2 − x³/6 with x = r·ln(1 − α), to far below double precision.
    const Long x = Long(1e-9) * std::log(Long(1) - Long(alpha));
    const Long small = -(x + x * x / 2 + x * x * x / 6);
    EXPECT_NEAR(lumen::CorrectOpacity(alpha, 1e-9) / static_cast<double>(small), 1.0, 1e-14)
      << alpha;
    // r = 1e9: (1 − α)^1e9 underflows; the result is exactly opaque, never above.
    EXPECT_EQ(lumen::CorrectOpacity(alpha, 1e9), 1.0) << alpha;
  }
}

TEST(OpacityCorrection, OutOfRangeAndNaNInputs)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double ratio : { 1e-9, 0.5, 1.0, 1e9 })
  {
    EXPECT_EQ(lumen::CorrectOpacity(nan, ratio), 0.0);
    EXPECT_EQ(lumen::CorrectOpacity(0.0, ratio), 0.0);
    EXPECT_EQ(lumen::CorrectOpacity(-0.0, ratio), 0.0);
    EXPECT_EQ(lumen::CorrectOpacity(-0.5, ratio), 0.0);
    EXPECT_EQ(lumen::CorrectOpacity(-inf, ratio), 0.0);
    EXPECT_EQ(lumen::CorrectOpacity(1.0, ratio), 1.0);
    EXPECT_EQ(lumen::CorrectOpacity(1.5, ratio), 1.0);
    EXPECT_EQ(lumen::CorrectOpacity(inf, ratio), 1.0);
    EXPECT_EQ(
      lumen::CorrectOpacity(std::numeric_limits<float>::quiet_NaN(), static_cast<float>(ratio)),
      0.f);
  }
  // A non-finite ratio must not let a NaN out either.
  for (double ratio : { nan, inf })
  {
    const double got = lumen::CorrectOpacity(0.5, ratio);
    EXPECT_FALSE(std::isnan(got)) << ratio;
    EXPECT_GE(got, 0.0);
    EXPECT_LE(got, 1.0);
  }
  EXPECT_EQ(lumen::CorrectOpacity(0.5, inf), 1.0);
}

TEST(OpacityCorrection, SegmentsCompose)
{
  // Transparencies of consecutive segments multiply, and correcting twice multiplies the ratios.
  for (double alpha : { 1e-6, 0.05, 0.5, 0.95 })
  {
    for (double r1 : { 0.3, 1.0, 2.5 })
    {
      for (double r2 : { 0.01, 0.7, 4.0 })
      {
        const double a1 = lumen::CorrectOpacity(alpha, r1);
        const double a2 = lumen::CorrectOpacity(alpha, r2);
        const double a12 = lumen::CorrectOpacity(alpha, r1 + r2);
        EXPECT_NEAR((1.0 - a1) * (1.0 - a2), 1.0 - a12, 8 * Eps);
        EXPECT_NEAR(lumen::CorrectOpacity(a1, r2), lumen::CorrectOpacity(alpha, r1 * r2),
          64 * Eps * lumen::CorrectOpacity(alpha, r1 * r2) + 8 * Eps);
      }
    }
  }
}

TEST(OpacityCorrection, FloatAgreesWithLongDouble)
{
  for (float alpha : { 1e-12f, 1e-6f, 0.01f, 0.5f, 0.99f, 1.f - 1e-6f })
  {
    for (float ratio : { 1e-9f, 0.1f, 0.5f, 1.f, 3.f, 1e3f, 1e9f })
    {
      const float got = lumen::CorrectOpacity(alpha, ratio);
      ASSERT_TRUE(std::isfinite(got));
      EXPECT_GE(got, 0.f);
      EXPECT_LE(got, 1.f);
      const Long reference = alpha < 1e-5f
        ? SeriesReference(static_cast<double>(alpha), static_cast<double>(ratio))
        : -std::expm1(Long(ratio) * std::log1p(-Long(alpha)));
      const double tolerance =
        2e-6 * static_cast<double>(reference) + std::numeric_limits<float>::min();
      EXPECT_NEAR(static_cast<double>(got), static_cast<double>(reference), tolerance)
        << "alpha " << alpha << " ratio " << ratio;
    }
  }
}
