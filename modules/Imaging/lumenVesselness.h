#ifndef lumenVesselness_h
#define lumenVesselness_h

#include "lumenImagingProgress.h"

#include <vtkSmartPointer.h>

#include <array>
#include <vector>

class vtkImageData;

namespace lumen
{
/**
 * Frangi, Niessen, Vincken and Viergever (MICCAI 1998), "Multiscale vessel enhancement
 * filtering", for bright tubes on a dark background (contrast-filled vessels in CT angiography).
 */
struct VesselnessParameters
{
  /** Scales σ in mm (each > 0, at most 64 of them). */
  std::vector<double> Scales{ { 1.0, 2.0, 3.0 } };
  /** Sensitivity to R_A = |λ2| / |λ3| (plate against line); Frangi's 0.5. */
  double Alpha = 0.5;
  /** Sensitivity to R_B = |λ1| / sqrt(|λ2 λ3|) (blob against line); Frangi's 0.5. */
  double Beta = 0.5;
  /**
   * Sensitivity to the structureness S = sqrt(λ1² + λ2² + λ3²), in intensity units (the
   * Hessian is σ²-normalised). 0 (the default) picks Frangi's suggestion, half the largest S
   * over the volume and all scales, which costs a second pass.
   */
  double C = 0.0;
};

struct VesselnessResult
{
  /** float in [0, 1): the maximum over the scales of the vesselness. */
  vtkSmartPointer<vtkImageData> Response;
  /** float: the σ in mm of that maximum (0 where the response is 0 at every scale). */
  vtkSmartPointer<vtkImageData> Scale;
  /** The C used (the given one, or the automatic one). */
  double C = 0.0;
};

/**
 * Multiscale vesselness. At each scale σ the Hessian comes from Gaussian derivatives
 * (GaussianDerivativeFilter: σ in mm, anisotropic spacing honoured) multiplied by σ²; its
 * eigenvalues, ordered |λ1| <= |λ2| <= |λ3|, give
 *   V = 0 when λ2 > 0 or λ3 > 0, else
 *   V = (1 - exp(-R_A² / 2α²)) exp(-R_B² / 2β²) (1 - exp(-S² / 2c²)),
 * and the result is the maximum over scales with the scale where it occurs. For a solid
 * cylinder of radius r the σ²-normalised response at its axis peaks at σ = r / sqrt(2) (the
 * Laplacian of the Gaussian-smoothed disc, (r²/σ²) exp(-r²/2σ²), is largest there), so the
 * radius a scale stands for is sqrt(2) σ.
 * Any scalar type. Throws lumen::Error for no scale, a non-positive scale or parameter, a scale
 * below a tenth of the smallest voxel spacing or above the volume's largest extent (absurd for
 * the volume), and lumen::Cancelled when the progress callback asks to stop.
 */
VesselnessResult Vesselness(vtkImageData* image, const VesselnessParameters& parameters = {},
  const ImagingProgress& progress = {});

/**
 * The eigenvalues of the symmetric matrix [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]], closed
 * form (Smith 1961, trigonometric), ordered by increasing magnitude.
 */
std::array<double, 3> SymmetricEigenvaluesByMagnitude(
  double xx, double yy, double zz, double xy, double xz, double yz);

/** Frangi's V for eigenvalues ordered by magnitude (bright tubes; see Vesselness()). */
double FrangiVesselness(const std::array<double, 3>& lambda, double alpha, double beta, double c);
}

#endif
