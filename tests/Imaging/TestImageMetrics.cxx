// Image metrics against cases with known answers: identity, constant offsets, partial
// differences, noise of growing strength, and the inputs CompareImages must refuse.
#include "lumenError.h"
#include "lumenImageMetrics.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace
{
const int Width = 64;
const int Height = 48;

vtkSmartPointer<vtkImageData> MakeImage(int type, int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(Width, Height, 1);
  image->AllocateScalars(type, components);
  return image;
}

// A smooth RGB pattern in [10, 210], so that offsets of up to 45 neither clip nor wrap.
vtkSmartPointer<vtkImageData> Pattern(int components = 3)
{
  auto image = MakeImage(VTK_UNSIGNED_CHAR, components);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      unsigned char* px = p + components * (y * Width + x);
      px[0] = static_cast<unsigned char>(10 + (200 * x) / (Width - 1));
      px[1] = static_cast<unsigned char>(10 + (200 * y) / (Height - 1));
      px[2] = static_cast<unsigned char>(110 + 100 * std::sin(0.3 * x) * std::cos(0.2 * y));
      if (components == 4)
      {
        px[3] = 255;
      }
    }
  }
  return image;
}

vtkSmartPointer<vtkImageData> Copy(vtkImageData* image)
{
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->DeepCopy(image);
  return copy;
}

unsigned char* Bytes(vtkImageData* image)
{
  return static_cast<unsigned char*>(image->GetScalarPointer());
}

// The pattern plus Gaussian noise of the given standard deviation (8-bit units), clamped.
vtkSmartPointer<vtkImageData> Noisy(vtkImageData* image, double sigma, unsigned seed)
{
  auto noisy = Copy(image);
  std::mt19937 generator(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  unsigned char* p = Bytes(noisy);
  for (vtkIdType i = 0; i < 3 * Width * Height; ++i)
  {
    p[i] = static_cast<unsigned char>(std::clamp(std::lround(p[i] + noise(generator)), 0L, 255L));
  }
  return noisy;
}
}

TEST(ImageMetrics, IdenticalImagesHaveNoError)
{
  const auto image = Pattern();
  const lumen::ImageMetrics m = lumen::CompareImages(image, Copy(image));
  EXPECT_EQ(m.RMSE, 0.0);
  EXPECT_EQ(m.MaxAbsError, 0.0);
  EXPECT_TRUE(std::isinf(m.PSNR) && m.PSNR > 0) << m.PSNR;
  EXPECT_NEAR(m.SSIM, 1.0, 1e-12);
}

TEST(ImageMetrics, ConstantOffsetGivesItsSizeAsRMSEAndMaximum)
{
  const auto reference = Pattern();
  auto shifted = Copy(reference);
  unsigned char* p = Bytes(shifted);
  for (vtkIdType i = 0; i < 3 * Width * Height; ++i)
  {
    p[i] = static_cast<unsigned char>(p[i] + 20);
  }
  const lumen::ImageMetrics m = lumen::CompareImages(shifted, reference);
  // Every channel of every pixel is off by 20/255: RMSE and the maximum are both that.
  EXPECT_NEAR(m.RMSE, 20.0 / 255.0, 1e-12);
  EXPECT_NEAR(m.MaxAbsError, 20.0 / 255.0, 1e-12);
  // By hand: 20 log10(255 / 20) = 20 log10(12.75) = 20 * 1.105510 = 22.1102 dB.
  EXPECT_NEAR(m.PSNR, 22.1102, 1e-3);
  // Structure is intact, only the luminance term drops.
  EXPECT_LT(m.SSIM, 1.0);
  EXPECT_GT(m.SSIM, 0.9);
}

TEST(ImageMetrics, PSNRMatchesAHandComputation)
{
  // One pixel in four differs by 51 (= 0.2) in its red channel only:
  // MSE = 0.2^2 * (1/4) / 3 = 1/300, RMSE = 0.057735, PSNR = 10 log10(300) = 24.7712 dB.
  const auto reference = Pattern();
  auto changed = Copy(reference);
  unsigned char* p = Bytes(changed);
  for (vtkIdType i = 0; i < Width * Height; i += 4)
  {
    p[3 * i] = static_cast<unsigned char>(p[3 * i] + 51);
  }
  const lumen::ImageMetrics m = lumen::CompareImages(changed, reference);
  EXPECT_NEAR(m.RMSE, 0.057735, 1e-6);
  EXPECT_NEAR(m.MaxAbsError, 0.2, 1e-12);
  EXPECT_NEAR(m.PSNR, 24.7712, 1e-3);
}

TEST(ImageMetrics, SSIMFallsAsNoiseGrows)
{
  const auto reference = Pattern();
  double previous = 1.0;
  for (double sigma : { 2.0, 8.0, 24.0, 64.0 })
  {
    const lumen::ImageMetrics m = lumen::CompareImages(Noisy(reference, sigma, 7), reference);
    EXPECT_LT(m.SSIM, previous) << "sigma " << sigma;
    EXPECT_GT(m.SSIM, 0.0) << "sigma " << sigma;
    previous = m.SSIM;
  }
  EXPECT_LT(previous, 0.5);
}

TEST(ImageMetrics, IsSymmetric)
{
  const auto a = Pattern();
  const auto b = Noisy(a, 10.0, 3);
  const lumen::ImageMetrics ab = lumen::CompareImages(a, b);
  const lumen::ImageMetrics ba = lumen::CompareImages(b, a);
  EXPECT_DOUBLE_EQ(ab.RMSE, ba.RMSE);
  EXPECT_DOUBLE_EQ(ab.MaxAbsError, ba.MaxAbsError);
  EXPECT_NEAR(ab.SSIM, ba.SSIM, 1e-12);
}

TEST(ImageMetrics, IgnoresAlpha)
{
  const auto opaque = Pattern(4);
  auto translucent = Copy(opaque);
  unsigned char* p = Bytes(translucent);
  for (vtkIdType i = 0; i < Width * Height; ++i)
  {
    p[4 * i + 3] = 17;
  }
  const lumen::ImageMetrics m = lumen::CompareImages(translucent, opaque);
  EXPECT_EQ(m.RMSE, 0.0);
  EXPECT_EQ(m.MaxAbsError, 0.0);
}

TEST(ImageMetrics, ComparesFloatRGBAWithBytes)
{
  // The float image holds the bytes' values / 255 plus 0.25/255, and one value beyond 1, which
  // is clamped before comparing.
  const auto bytes = Pattern();
  auto floats = MakeImage(VTK_FLOAT, 4);
  auto* f = static_cast<float*>(floats->GetScalarPointer());
  const unsigned char* b = Bytes(bytes);
  for (vtkIdType i = 0; i < Width * Height; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      f[4 * i + c] = static_cast<float>((b[3 * i + c] + 0.25) / 255.0);
    }
    f[4 * i + 3] = 1.f;
  }
  const lumen::ImageMetrics close = lumen::CompareImages(floats, bytes);
  EXPECT_NEAR(close.RMSE, 0.25 / 255.0, 1e-6);
  EXPECT_NEAR(close.MaxAbsError, 0.25 / 255.0, 1e-6);
  EXPECT_GT(close.SSIM, 0.999);

  f[0] = 5.f; // clamped to 1
  const lumen::ImageMetrics clamped = lumen::CompareImages(floats, bytes);
  EXPECT_NEAR(clamped.MaxAbsError, 1.0 - b[0] / 255.0, 1e-6);
}

TEST(ImageMetrics, RefusesMismatchedOrUnsupportedImages)
{
  const auto image = Pattern();
  auto other = vtkSmartPointer<vtkImageData>::New();
  other->SetDimensions(Width + 1, Height, 1);
  other->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  EXPECT_THROW(lumen::CompareImages(image, other), lumen::Error);
  EXPECT_THROW(lumen::CompareImages(image, MakeImage(VTK_SHORT, 3)), lumen::Error);
  EXPECT_THROW(lumen::CompareImages(image, MakeImage(VTK_UNSIGNED_CHAR, 1)), lumen::Error);
  EXPECT_THROW(lumen::CompareImages(image, nullptr), lumen::Error);
  auto volume = vtkSmartPointer<vtkImageData>::New();
  volume->SetDimensions(Width, Height, 2);
  volume->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  EXPECT_THROW(lumen::CompareImages(volume, volume), lumen::Error);
}
