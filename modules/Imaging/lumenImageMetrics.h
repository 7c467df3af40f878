#ifndef lumenImageMetrics_h
#define lumenImageMetrics_h

class vtkImageData;

namespace lumen
{
/** How far a rendered image is from a reference, over the RGB channels in [0, 1]. */
struct ImageMetrics
{
  /** Root of the mean squared difference over every pixel and RGB channel. */
  double RMSE = 0.0;
  /** Largest absolute difference of any pixel in any RGB channel. */
  double MaxAbsError = 0.0;
  /**
   * Peak signal-to-noise ratio in dB for a peak of 1: 10 log10(1 / MSE) = -20 log10(RMSE).
   * Identical images (MSE = 0) give +infinity rather than an arbitrary cap, so that "no
   * difference" cannot be mistaken for a small one; callers print it as "inf".
   */
  double PSNR = 0.0;
  /**
   * Mean structural similarity (Wang, Bovik, Sheikh, Simoncelli 2004) computed with OpenCV as in
   * its "Similarity check (PSNR and SSIM)" tutorial: an 11×11 Gaussian window with σ = 1.5
   * (cv::GaussianBlur, borders reflected), K1 = 0.01, K2 = 0.03 and a dynamic range of 1, averaged
   * over the whole image of each channel and then over R, G and B. 1 for identical images.
   */
  double SSIM = 1.0;
};

/**
 * Compares a test image with a reference of the same size.
 *
 * Both are 2D vtkImageData with point scalars of 3 (RGB) or 4 (RGBA) components, either
 * unsigned char (read as value / 255) or float (read as is, clamped to [0, 1]); the two may
 * differ in type. Only R, G and B are compared: alpha is ignored, so a premultiplied float RGBA
 * image compares as its colour over black. Throws lumen::Error on a missing image, different
 * dimensions, a 3D image, or another scalar type or component count.
 */
ImageMetrics CompareImages(vtkImageData* test, vtkImageData* reference);
}

#endif
