#ifndef lumenSplit_h
#define lumenSplit_h

#include "lumenImagingProgress.h"
#include "lumenNeighbourhood.h"
#include "lumenVoxelGrid.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkImageData;

namespace lumen
{
struct SplitParameters
{
  /** At least two seeds with at least two different labels (1..65535). */
  std::vector<SeedPoint> Seeds;
  /** σ in mm of the Gaussian gradient the watershed floods (> 0). */
  double GradientScale = 1.0;
  Connectivity Neighbours = Connectivity::Faces6;
};

/**
 * Separates touching structures inside a mask by seeds: a seeded (marker-controlled)
 * watershed, Meyer's flooding, on the gradient magnitude of the intensity. All seeds start in
 * a priority queue keyed by the gradient magnitude |∇(G_σ * f)| (mm⁻¹ · intensity) at the
 * voxel; the lowest is taken and its unlabelled neighbours inside the mask take its label and
 * enter the queue (ties in arrival order). So each label spreads through its structure's
 * homogeneous inside first and the fronts meet on the gradient ridge between the structures,
 * wherever the seeds were put: a boundary on the image's edges, not at a distance from seeds
 * (a geodesic or Voronoi split would move with the seeds). Structures that touch with no
 * intensity edge between them split where the fronts meet, halfway in flood order.
 * Mask voxels no seed reaches stay 0; voxels outside the mask are 0.
 * Returns a uint8 label map when every label is below 256, else uint16.
 * Throws lumen::Error for fewer than two labels, a seed outside the image or the mask, a grid
 * mismatch, or a non-positive scale; lumen::Cancelled when asked to stop.
 */
vtkSmartPointer<vtkImageData> SplitBySeeds(vtkImageData* image, vtkImageData* mask,
  const SplitParameters& parameters, int maskLabel = -1, const ImagingProgress& progress = {});
}

#endif
