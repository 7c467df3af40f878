// lumen::PreIntegrationTable against the opacity-correction formula, closed forms of the
// emission–absorption integral, the "over" composition of slabs and a fine Riemann sum of the
// integral, all written here independently of the code under test.
#include "lumenClassifier.h"
#include "lumenError.h"
#include "lumenPreIntegration.h"

#include <gtest/gtest.h>

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{
using Long = long double;

struct ColorPoint
{
  double Value, R, G, B;
};

// A classifier of float data over [lo, hi] from piecewise-linear opacity and colour points.
lumen::Classifier MakeClassifier(const std::vector<std::pair<double, double>>& opacity,
  const std::vector<ColorPoint>& color, double unitDistance, double lo = 0.0, double hi = 1000.0)
{
  vtkNew<vtkPiecewiseFunction> alpha;
  for (const auto& p : opacity)
  {
    alpha->AddPoint(p.first, p.second);
  }
  vtkNew<vtkColorTransferFunction> rgb;
  for (const auto& p : color)
  {
    rgb->AddRGBPoint(p.Value, p.R, p.G, p.B);
  }
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(alpha);
  property->SetColor(rgb);
  property->SetScalarOpacityUnitDistance(unitDistance);
  lumen::Classifier classifier;
  const double range[2] = { lo, hi };
  classifier.Build(property, range, false);
  return classifier;
}

double ValueAt(const lumen::PreIntegrationTable& table, int index)
{
  const auto& r = table.GetRange();
  return r[0] + index * (r[1] - r[0]) / (table.GetResolution() - 1);
}

// 1 − (1 − α)^r in long double (r = d/Δs₀).
double Corrected(double alpha, double ratio)
{
  if (alpha >= 1.0)
  {
    return 1.0;
  }
  return static_cast<double>(1.0L - std::pow(1.0L - static_cast<Long>(alpha), Long(ratio)));
}

// A steep transfer function over [0, 1000]: an opacity step 0 -> 0.95 over 4 values, a colour
// step red -> green over 5 values inside the opaque plateau, a spike of opacity `spike` (1 by
// default: the finite MaximumOpticalDepth) in blue 3 values wide, and a faint tail.
lumen::Classifier SteepClassifier(double spike = 1.0)
{
  return MakeClassifier(
    { { 0, 0 }, { 400, 0 }, { 404, 0.95 }, { 560, 0.95 }, { 565, 0.02 }, { 698, 0.02 },
      { 700, spike }, { 703, spike }, { 705, 0.05 }, { 1000, 0.3 } },
    { { 0, 1, 0, 0 }, { 500, 1, 0, 0 }, { 505, 0, 1, 0 }, { 695, 0, 1, 0 }, { 700, 0, 0, 1 },
      { 703, 0, 0, 1 }, { 710, 1, 1, 1 }, { 1000, 0.2, 0.4, 0.6 } },
    1.0);
}

// The emission–absorption integral over a slab of length d from value sf to sb, by a midpoint
// Riemann sum of `steps` steps, each step's own opacity taken exactly (1 − e^(−τ·dt)).
std::array<double, 4> RiemannSlab(
  const lumen::Classifier& classifier, double sf, double sb, double d, int steps)
{
  const double unit = classifier.GetUnitDistance();
  const double dt = d / steps;
  double transmittance = 1.0;
  std::array<double, 4> out{ { 0, 0, 0, 0 } };
  for (int k = 0; k < steps; ++k)
  {
    const double s = sf + (sb - sf) * (k + 0.5) / steps;
    const double alpha = classifier.Opacity(static_cast<float>(s));
    // α = 1 is the model's finite extinction MaximumOpticalDepth per Δs₀.
    const double tau =
      (alpha >= 1.0 ? lumen::PreIntegrationTable::MaximumOpticalDepth : -std::log(1.0 - alpha)) /
      unit;
    const double a = 1.0 - std::exp(-tau * dt);
    float c[3];
    classifier.Color(static_cast<float>(s), c);
    for (int i = 0; i < 3; ++i)
    {
      out[i] += transmittance * a * c[i];
    }
    transmittance *= 1.0 - a;
  }
  out[3] = 1.0 - transmittance;
  return out;
}

void ExpectError(const std::function<void()>& build, const std::string& word)
{
  try
  {
    build();
    ADD_FAILURE() << "no lumen::Error for a bad " << word;
  }
  catch (const lumen::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
  }
}
}

// 1. The diagonal s_f = s_b is the opacity correction 1 − (1 − α)^(d/Δs₀), colour c·that.
TEST(PreIntegration, DiagonalIsTheOpacityCorrection)
{
  for (double alpha : { 0.0, 1e-7, 0.5, 0.999999, 1.0 })
  {
    const auto classifier =
      MakeClassifier({ { 0, alpha }, { 1000, alpha } }, { { 0, 0.2, 0.5, 0.9 } }, 2.0);
    for (double d : { 0.3, 2.0, 7.5 })
    {
      lumen::PreIntegrationTable table;
      table.Build(classifier, d, 64);
      // The classifier holds α in float (0.999999 becomes 1 − 1.0133e-6).
      const double expected = Corrected(classifier.Opacity(500.f), d / 2.0);
      for (int i : { 0, 17, 63 })
      {
        const float* e = table.Entry(i, i);
        EXPECT_NEAR(e[3], expected, 1e-5) << "alpha " << alpha << " d " << d;
        EXPECT_NEAR(e[0], 0.2 * expected, 1e-5) << "alpha " << alpha << " d " << d;
        EXPECT_NEAR(e[1], 0.5 * expected, 1e-5) << "alpha " << alpha << " d " << d;
        EXPECT_NEAR(e[2], 0.9 * expected, 1e-5) << "alpha " << alpha << " d " << d;
      }
    }
  }
  // A varying transfer function: each diagonal entry from the classification at its own value.
  const auto classifier = SteepClassifier();
  lumen::PreIntegrationTable table;
  table.Build(classifier, 1.5, 256);
  for (int i = 0; i < 256; ++i)
  {
    const float value = static_cast<float>(ValueAt(table, i));
    float c[3];
    classifier.Color(value, c);
    const double expected = Corrected(classifier.Opacity(value), 1.5);
    const float* e = table.Entry(i, i);
    EXPECT_NEAR(e[3], expected, 1e-5) << i;
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(e[k], c[k] * expected, 1e-5) << i;
    }
  }
}

// Relative precision at the extremes: α = 1e-7 and tiny slabs, α near 1 and huge slabs.
TEST(PreIntegration, ExtremesKeepPrecisionAndStayFinite)
{
  const auto faint = MakeClassifier({ { 0, 1e-7 }, { 1000, 1e-7 } }, { { 0, 1, 1, 1 } }, 1.0);
  lumen::PreIntegrationTable table;
  for (double d : { 1e-12, 1e-3, 1.0 })
  {
    table.Build(faint, d, 32);
    // −expm1(d·log1p(−α)) for α = 1e-7: d·α·(1 + α/2) − (dα)²/2 to well below 1e-6 relative.
    const double alpha = static_cast<double>(faint.Opacity(500.f));
    const double expected = d * alpha * (1 + alpha / 2) - 0.5 * d * d * alpha * alpha;
    for (auto fb : { std::pair{ 0, 0 }, std::pair{ 0, 31 }, std::pair{ 20, 3 } })
    {
      const float* e = table.Entry(fb.first, fb.second);
      EXPECT_NEAR(e[3] / expected, 1.0, 1e-5) << "d " << d;
      EXPECT_NEAR(e[0] / expected, 1.0, 1e-5) << "d " << d;
    }
  }
  // The steep function at tiny and huge slabs: every entry finite, 0 ≤ colour ≤ opacity ≤ 1.
  const auto steep = SteepClassifier();
  for (double d : { 1e-30, 1e-9, 1e3, 1e30 })
  {
    table.Build(steep, d, 128);
    const auto& data = table.GetData();
    for (size_t t = 0; t < data.size(); t += 4)
    {
      ASSERT_TRUE(std::isfinite(data[t + 3]) && data[t + 3] >= 0.f && data[t + 3] <= 1.f)
        << "d " << d << " texel " << t / 4 << " opacity " << data[t + 3];
      for (int k = 0; k < 3; ++k)
      {
        ASSERT_TRUE(std::isfinite(data[t + k]) && data[t + k] >= 0.f &&
          data[t + k] <= data[t + 3] * (1.f + 1e-6f))
          << "d " << d << " texel " << t / 4;
      }
    }
    if (d >= 1e3)
    {
      // Above value 405 (index 52) the opacity is at least 0.02 per mm: opaque over ≥ 1000 mm.
      for (int f = 52; f < 128; ++f)
      {
        for (int b = 52; b < 128; ++b)
        {
          ASSERT_EQ(table.Entry(f, b)[3], 1.f) << "d " << d << " " << f << " -> " << b;
        }
      }
    }
  }
  // Nearly equal front and back values (adjacent indices of a fine table) on a monotone ramp:
  // the slab's opacity lies between the diagonal entries of its two ends.
  const auto ramp = MakeClassifier({ { 0, 0.0 }, { 1000, 0.99 } }, { { 0, 1, 1, 1 } }, 1.0);
  table.Build(ramp, 2.0, 512);
  for (int i : { 0, 1, 300, 500, 510 })
  {
    const float lo = table.Entry(i, i)[3], hi = table.Entry(i + 1, i + 1)[3];
    EXPECT_GE(table.Entry(i, i + 1)[3], lo * (1 - 1e-6f)) << i;
    EXPECT_LE(table.Entry(i, i + 1)[3], hi * (1 + 1e-6f)) << i;
    EXPECT_FLOAT_EQ(table.Entry(i, i + 1)[3], table.Entry(i + 1, i)[3]) << i;
  }
  // A NaN in the transfer function reaches the classifier's table but not this one.
  const auto broken = MakeClassifier({ { 0, 0.5 }, { 500, std::nan("") }, { 1000, 0.5 } },
    { { 0, 1, 1, 1 }, { 600, std::nan(""), 0, 0 }, { 1000, 1, 1, 1 } }, 1.0);
  ASSERT_TRUE(std::isnan(broken.Opacity(500.f)));
  table.Build(broken, 2.0, 64);
  for (float x : table.GetData())
  {
    ASSERT_TRUE(std::isfinite(x));
  }
  // NaN values look up transparent; an unbuilt table too.
  float rgba[4];
  table.Lookup(std::numeric_limits<float>::quiet_NaN(), 10.f, rgba);
  EXPECT_EQ(rgba[3], 0.f);
  lumen::PreIntegrationTable empty;
  empty.Lookup(10.f, 10.f, rgba);
  EXPECT_EQ(rgba[3], 0.f);
}

// 2. A constant transfer function: every entry is the same.
TEST(PreIntegration, ConstantTransferFunctionGivesAConstantTable)
{
  const auto classifier =
    MakeClassifier({ { 0, 0.35 }, { 1000, 0.35 } }, { { 0, 0.8, 0.1, 0.4 } }, 1.5);
  lumen::PreIntegrationTable table;
  table.Build(classifier, 2.5, 256);
  const double alpha = Corrected(0.35, 2.5 / 1.5);
  const double c[3] = { 0.8, 0.1, 0.4 };
  const auto& data = table.GetData();
  for (size_t t = 0; t < data.size(); t += 4)
  {
    ASSERT_NEAR(data[t + 3], alpha, 1e-6) << t / 4;
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_NEAR(data[t + k], c[k] * alpha, 1e-6) << t / 4;
    }
  }
}

// 3a. Opacity linear in the value up to α = 1, constant colour: ∫τ in closed form.
TEST(PreIntegration, LinearOpacityRampMatchesClosedForm)
{
  // α(s) = 0.05 + 0.95·s/1000, so w = 1 − α is linear and ∫ −ln w ds = −(ds/dw)[w ln w − w],
  // finite even where w reaches 0 at s = 1000 (index 199).
  const double unit = 2.0, d = 3.0;
  const auto classifier =
    MakeClassifier({ { 0, 0.05 }, { 1000, 1.0 } }, { { 0, 0.3, 0.6, 0.9 } }, unit);
  lumen::PreIntegrationTable table;
  table.Build(classifier, d, 200);
  auto w = [](Long s) { return std::max(1.0L - (0.05L + 0.95L * s / 1000.0L), 0.0L); };
  auto antiderivative = [](Long x) { return x > 0 ? x * std::log(x) - x : 0.0L; }; // ∫ ln x dx
  std::mt19937 random(7);
  std::uniform_int_distribution<int> index(0, 199);
  for (int trial = 0; trial < 400; ++trial)
  {
    int f = index(random), b = index(random);
    if (trial < 3)
    {
      f = trial == 0 ? 0 : 150; // slabs that end where α = 1
      b = 199;
    }
    const Long sf = ValueAt(table, f), sb = ValueAt(table, b);
    Long depth; // ∫₀ᵈ τ dt
    if (f == b)
    {
      depth = w(sf) > 0 ? -std::log(w(sf)) * d / unit : Long(1e30);
    }
    else
    {
      const Long dwds = -0.95L / 1000.0L;
      const Long integral = -(antiderivative(w(sb)) - antiderivative(w(sf))) / dwds; // ∫ −ln w ds
      depth = integral / unit * d / (sb - sf);
    }
    const double alpha = static_cast<double>(1.0L - std::exp(-depth));
    const float* e = table.Entry(f, b);
    EXPECT_NEAR(e[3], alpha, 1e-5) << f << " -> " << b;
    EXPECT_NEAR(e[0], 0.3 * alpha, 1e-5) << f << " -> " << b;
    EXPECT_NEAR(e[2], 0.9 * alpha, 1e-5) << f << " -> " << b;
  }
}

// 3b. Constant opacity, colour linear in the value: ∫₀ᵈ (c_f + g·t) τ e^(−τt) dt in closed form.
TEST(PreIntegration, LinearColourRampMatchesClosedForm)
{
  const double unit = 1.0, d = 5.0, alpha = 0.3;
  const auto classifier = MakeClassifier(
    { { 0, alpha }, { 1000, alpha } }, { { 0, 0.0, 1.0, 0.5 }, { 1000, 1.0, 0.0, 0.5 } }, unit);
  lumen::PreIntegrationTable table;
  table.Build(classifier, d, 256);
  const Long tau = -std::log(1.0L - alpha) / unit, x = tau * d, decay = std::exp(-x);
  std::mt19937 random(11);
  std::uniform_int_distribution<int> index(0, 255);
  for (int trial = 0; trial < 400; ++trial)
  {
    const int f = index(random), b = index(random);
    const float* e = table.Entry(f, b);
    const Long sf = ValueAt(table, f), sb = ValueAt(table, b);
    const Long start[3] = { sf / 1000, 1 - sf / 1000, 0.5L };
    const Long end[3] = { sb / 1000, 1 - sb / 1000, 0.5L };
    for (int k = 0; k < 3; ++k)
    {
      const Long g = (end[k] - start[k]) / d; // colour per mm along the slab
      const Long expected = start[k] * (1 - decay) + g * (1 - (1 + x) * decay) / tau;
      EXPECT_NEAR(e[k], static_cast<double>(expected), 1e-5) << f << " -> " << b << " c" << k;
    }
    EXPECT_NEAR(e[3], static_cast<double>(1 - decay), 1e-6);
  }
}

// 4. The slab of 2d from s0 to s2 is slab s0 -> s1 "over" slab s1 -> s2, each of length d.
TEST(PreIntegration, SlabsComposeOver)
{
  const auto classifier = SteepClassifier();
  const double d = 0.8;
  lumen::PreIntegrationTable single, twice;
  single.Build(classifier, d, 256);
  twice.Build(classifier, 2 * d, 256);
  std::mt19937 random(3);
  std::uniform_int_distribution<int> index(0, 255);
  int tested = 0;
  double worst = 0.0;
  while (tested < 2000)
  {
    const int f = index(random), b = index(random);
    if ((f + b) % 2 != 0)
    {
      continue;
    }
    ++tested;
    const int m = (f + b) / 2;
    const float* near = single.Entry(f, m);
    const float* far = single.Entry(m, b);
    const float* whole = twice.Entry(f, b);
    const double transmit = 1.0 - near[3];
    for (int k = 0; k < 4; ++k)
    {
      const double composed = near[k] + transmit * far[k];
      // Float table entries: a few units in the last place of values ≤ 1.
      EXPECT_NEAR(whole[k], composed, 1e-5) << f << " -> " << b << " channel " << k;
      worst = std::max(worst, std::abs(whole[k] - composed));
    }
  }
  std::cout << "largest composition difference " << worst << "\n";
}

// 5. Random slabs on the steep function against a 10⁵-step Riemann sum of the integral. The sum
// is first-order at the jump of τ where α reaches 1 (10⁵ steps leave 1e-3 there), so the spike
// is α = 0.999 here; the next test crosses α = 1 with 10⁷ steps.
TEST(PreIntegration, MatchesRiemannSumOnASteepFunction)
{
  const auto classifier = SteepClassifier(0.999);
  lumen::PreIntegrationTable table;
  for (double d : { 0.5, 4.0 })
  {
    table.Build(classifier, d, 256);
    std::mt19937 random(5);
    std::uniform_int_distribution<int> index(0, 255);
    double worst = 0.0;
    for (int trial = 0; trial < 60; ++trial)
    {
      int f = index(random), b = index(random);
      if (trial < 8)
      {
        // Pairs across the steps and the spike, both directions.
        const int across[8][2] = { { 100, 110 }, { 110, 100 }, { 101, 104 }, { 128, 130 },
          { 130, 128 }, { 178, 180 }, { 180, 178 }, { 176, 182 } };
        f = across[trial][0];
        b = across[trial][1];
      }
      const auto reference =
        RiemannSlab(classifier, ValueAt(table, f), ValueAt(table, b), d, 100000);
      const float* e = table.Entry(f, b);
      for (int k = 0; k < 4; ++k)
      {
        EXPECT_NEAR(e[k], reference[k], 1e-4)
          << "d " << d << " " << f << " -> " << b << " channel " << k;
        worst = std::max(worst, std::abs(e[k] - reference[k]));
      }
    }
    std::cout << "d " << d << ": largest difference from the Riemann sum " << worst << "\n";
  }
}

// 5b. Slabs across the α = 1 spike (the finite MaximumOpticalDepth) against 10⁷ steps.
TEST(PreIntegration, MatchesRiemannSumAcrossAnOpaqueSpike)
{
  const auto classifier = SteepClassifier();
  lumen::PreIntegrationTable table;
  table.Build(classifier, 0.5, 256);
  double worst = 0.0;
  for (auto fb : { std::pair{ 245, 23 }, std::pair{ 48, 254 }, std::pair{ 178, 180 } })
  {
    const auto reference =
      RiemannSlab(classifier, ValueAt(table, fb.first), ValueAt(table, fb.second), 0.5, 10000000);
    const float* e = table.Entry(fb.first, fb.second);
    for (int k = 0; k < 4; ++k)
    {
      EXPECT_NEAR(e[k], reference[k], 1e-4) << fb.first << " -> " << fb.second << " channel " << k;
      worst = std::max(worst, std::abs(e[k] - reference[k]));
    }
  }
  std::cout << "largest difference from the Riemann sum " << worst << "\n";
}

// The layout: texel (x = front, y = back) at 4·(back·N + front), and the value -> texture
// coordinate mapping; Lookup interpolates bilinearly between texel centres.
TEST(PreIntegration, LayoutAndLookup)
{
  // Opaque red at low values, faint green at high values: seen from the low end, red.
  const auto classifier = MakeClassifier(
    { { 0, 0.9 }, { 1000, 0.01 } }, { { 0, 1, 0, 0 }, { 1000, 0, 1, 0 } }, 1.0, 0.0, 1000.0);
  lumen::PreIntegrationTable table;
  table.Build(classifier, 10.0, 16);
  const int n = table.GetResolution();
  const auto& data = table.GetData();
  const float* lowFront = &data[4 * (15 * n + 0)]; // front index 0, back index 15
  const float* highFront = &data[4 * (0 * n + 15)];
  EXPECT_EQ(lowFront, table.Entry(0, 15));
  EXPECT_GT(lowFront[0], lowFront[1]);   // red in front
  EXPECT_GT(highFront[1], highFront[0]); // green in front
  EXPECT_FLOAT_EQ(table.TextureCoordinate(0.f), 0.5f / 16);
  EXPECT_FLOAT_EQ(table.TextureCoordinate(1000.f), 15.5f / 16);
  EXPECT_FLOAT_EQ(table.TextureCoordinate(2000.f), 15.5f / 16);
  EXPECT_FLOAT_EQ(table.Position(200.f), 3.f);
  float rgba[4];
  table.Lookup(200.f, 600.f, rgba); // indices 3 and 9 exactly
  for (int k = 0; k < 4; ++k)
  {
    EXPECT_FLOAT_EQ(rgba[k], table.Entry(3, 9)[k]);
  }
  const float step = 1000.f / 15;
  table.Lookup(3.5f * step, 9.25f * step, rgba);
  for (int k = 0; k < 4; ++k)
  {
    const float low = 0.5f * (table.Entry(3, 9)[k] + table.Entry(4, 9)[k]);
    const float high = 0.5f * (table.Entry(3, 10)[k] + table.Entry(4, 10)[k]);
    EXPECT_NEAR(rgba[k], 0.75f * low + 0.25f * high, 1e-6);
  }
}

// 6. Bad parameters are errors naming the parameter.
TEST(PreIntegration, BadParametersAreErrors)
{
  const auto classifier = SteepClassifier();
  lumen::PreIntegrationTable table;
  ExpectError([&] { table.Build(classifier, 1.0, 1); }, "resolution");
  ExpectError([&] { table.Build(classifier, 1.0, 100000); }, "resolution");
  ExpectError([&] { table.Build(classifier, 0.0); }, "slab length");
  ExpectError([&] { table.Build(classifier, -1.0); }, "slab length");
  ExpectError(
    [&] { table.Build(classifier, std::numeric_limits<double>::quiet_NaN()); }, "slab length");
  ExpectError(
    [&] { table.Build(classifier, std::numeric_limits<double>::infinity()); }, "slab length");
  EXPECT_FALSE(table.IsBuilt());
  lumen::Classifier unbuilt;
  ExpectError([&] { table.Build(unbuilt, 1.0); }, "classifier");
  lumen::Classifier iso = classifier;
  iso.IsoContour = lumen::IsoContourSettings{};
  ExpectError([&] { table.Build(iso, 1.0); }, "iso-contour");
}
