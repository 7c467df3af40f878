// Gaussian derivative kernels and the separable filter: exact on polynomials in mm, with
// anisotropic spacing.
#include "lumenError.h"
#include "lumenGaussianDerivatives.h"

#include <gtest/gtest.h>

#include <cmath>

TEST(GaussianDerivatives, KernelsAreExactOnPolynomials)
{
  for (double sigma : { 0.6, 1.0, 2.7 })
  {
    const auto g = lumen::GaussianKernel(sigma, 0);
    const auto d1 = lumen::GaussianKernel(sigma, 1);
    const auto d2 = lumen::GaussianKernel(sigma, 2);
    const int r = static_cast<int>(g.size() / 2);
    EXPECT_EQ(r, std::max(1, static_cast<int>(std::ceil(4 * sigma))));
    double sum0 = 0, sum1 = 0, moment1 = 0, sum2 = 0, moment2 = 0;
    for (int t = -r; t <= r; ++t)
    {
      sum0 += g[t + r];
      sum1 += d1[t + r];
      moment1 += t * d1[t + r];
      sum2 += d2[t + r];
      moment2 += 0.5 * t * t * d2[t + r];
      EXPECT_NEAR(g[t + r], g[r - t], 1e-15);    // even
      EXPECT_NEAR(d1[t + r], -d1[r - t], 1e-15); // odd
    }
    EXPECT_NEAR(sum0, 1, 1e-12);
    EXPECT_NEAR(sum1, 0, 1e-12);
    EXPECT_NEAR(moment1, 1, 1e-12);
    EXPECT_NEAR(sum2, 0, 1e-12);
    EXPECT_NEAR(moment2, 1, 1e-12);
  }
  EXPECT_THROW(lumen::GaussianKernel(0, 0), lumen::Error);
  EXPECT_THROW(lumen::GaussianKernel(1, 3), lumen::Error);
  EXPECT_THROW(lumen::GaussianKernel(5000, 0), lumen::Error);
}

TEST(GaussianDerivatives, FilterHonoursSpacing)
{
  // f = 1.5 x² + 3 y - 2 z + 0.5 x z in mm, with x = 0.5 i, y = 0.8 j, z = 1.2 k.
  lumen::VoxelGrid grid;
  grid.Dimensions = { { 40, 30, 20 } };
  grid.Spacing = { { 0.5, 0.8, 1.2 } };
  std::vector<float> f(grid.Count());
  for (int k = 0; k < 20; ++k)
    for (int j = 0; j < 30; ++j)
      for (int i = 0; i < 40; ++i)
      {
        const double x = 0.5 * i - 10, y = 0.8 * j - 12, z = 1.2 * k - 12;
        f[grid.Index(i, j, k)] = static_cast<float>(1.5 * x * x + 3 * y - 2 * z + 0.5 * x * z);
      }
  const lumen::GaussianDerivativeFilter filter(f, grid, 1.0, 2, lumen::ProgressStage({}, "test"));
  std::vector<float> slice(40 * 30);
  const std::size_t centre = 15 * 40 + 20; // (20, 15) in slice 10: x = y = z = 0
  auto at = [&](int ox, int oy, int oz)
  {
    filter.Slice(10, ox, oy, oz, slice.data());
    return static_cast<double>(slice[centre]);
  };
  EXPECT_NEAR(at(2, 0, 0), 3.0, 1e-3);  // ∂²/∂x²
  EXPECT_NEAR(at(0, 1, 0), 3.0, 1e-3);  // ∂/∂y
  EXPECT_NEAR(at(0, 0, 1), -2.0, 1e-3); // ∂/∂z
  EXPECT_NEAR(at(1, 0, 1), 0.5, 1e-3);  // ∂²/∂x∂z
  EXPECT_NEAR(at(0, 2, 0), 0.0, 1e-3);
  EXPECT_NEAR(at(1, 1, 0), 0.0, 1e-3);
  // Smoothing adds σ² × 1.5 to the value (G * x² = x² + σ²).
  EXPECT_NEAR(at(0, 0, 0), 1.5, 1e-2);
}
