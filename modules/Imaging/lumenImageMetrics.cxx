#include "lumenImageMetrics.h"

#include "lumenError.h"

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkType.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace
{
// The RGB channels of a 2D image as doubles in [0, 1], one cv::Mat per channel.
std::array<cv::Mat, 3> RGBChannels(vtkImageData* image, const char* which)
{
  if (!image || !image->GetPointData()->GetScalars())
  {
    throw lumen::Error(std::string("image comparison: the ") + which + " image has no scalars");
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[2] != 1)
  {
    throw lumen::Error(std::string("image comparison: the ") + which + " image is not 2D");
  }
  const int components = image->GetNumberOfScalarComponents();
  const int type = image->GetScalarType();
  if ((components != 3 && components != 4) || (type != VTK_UNSIGNED_CHAR && type != VTK_FLOAT))
  {
    throw lumen::Error(std::string("image comparison: the ") + which +
      " image must be unsigned char or float with 3 or 4 components, not " +
      image->GetScalarTypeAsString() + " with " + std::to_string(components));
  }
  std::array<cv::Mat, 3> channels;
  std::array<double*, 3> out;
  for (int c = 0; c < 3; ++c)
  {
    channels[c].create(dims[1], dims[0], CV_64F); // freshly allocated, hence continuous
    out[c] = channels[c].ptr<double>();
  }
  const size_t pixels = static_cast<size_t>(dims[0]) * dims[1];
  const void* scalars = image->GetScalarPointer();
  for (size_t i = 0; i < pixels; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const size_t at = i * components + c;
      const double v = type == VTK_UNSIGNED_CHAR
        ? static_cast<const unsigned char*>(scalars)[at] / 255.0
        : std::clamp(static_cast<double>(static_cast<const float*>(scalars)[at]), 0.0, 1.0);
      out[c][i] = v;
    }
  }
  return channels;
}

// Mean SSIM of one channel: OpenCV's tutorial implementation ("Similarity check (PSNR and
// SSIM)"), with the constants scaled to a dynamic range of 1.
double MeanSSIM(const cv::Mat& x, const cv::Mat& y)
{
  const double c1 = 0.01 * 0.01;
  const double c2 = 0.03 * 0.03;
  const cv::Size window(11, 11);
  const double sigma = 1.5;
  cv::Mat muX, muY, xx, yy, xy;
  cv::GaussianBlur(x, muX, window, sigma);
  cv::GaussianBlur(y, muY, window, sigma);
  cv::GaussianBlur(x.mul(x), xx, window, sigma);
  cv::GaussianBlur(y.mul(y), yy, window, sigma);
  cv::GaussianBlur(x.mul(y), xy, window, sigma);
  const cv::Mat muXX = muX.mul(muX);
  const cv::Mat muYY = muY.mul(muY);
  const cv::Mat muXY = muX.mul(muY);
  const cv::Mat sigmaXX = xx - muXX;
  const cv::Mat sigmaYY = yy - muYY;
  const cv::Mat sigmaXY = xy - muXY;
  const cv::Mat numerator = (2 * muXY + c1).mul(2 * sigmaXY + c2);
  const cv::Mat denominator = (muXX + muYY + c1).mul(sigmaXX + sigmaYY + c2);
  cv::Mat map;
  cv::divide(numerator, denominator, map);
  return cv::mean(map)[0];
}
}

lumen::ImageMetrics lumen::CompareImages(vtkImageData* test, vtkImageData* reference)
{
  const auto a = RGBChannels(test, "test");
  const auto b = RGBChannels(reference, "reference");
  if (a[0].size() != b[0].size())
  {
    throw lumen::Error("image comparison: the images differ in size (" + std::to_string(a[0].cols) +
      "x" + std::to_string(a[0].rows) + " against " + std::to_string(b[0].cols) + "x" +
      std::to_string(b[0].rows) + ")");
  }
  ImageMetrics m;
  double squares = 0.0;
  double ssim = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    const cv::Mat difference = cv::abs(a[c] - b[c]);
    double maxDifference = 0.0;
    cv::minMaxLoc(difference, nullptr, &maxDifference);
    m.MaxAbsError = std::max(m.MaxAbsError, maxDifference);
    squares += difference.dot(difference);
    ssim += MeanSSIM(a[c], b[c]);
  }
  const double mse = squares / (3.0 * static_cast<double>(a[0].total()));
  m.RMSE = std::sqrt(mse);
  m.PSNR = mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
  m.SSIM = ssim / 3.0;
  return m;
}
