#ifndef lumenSceneCameras_h
#define lumenSceneCameras_h

// The cameras of the scene library: the named views that the baselines and the benchmark render
// (lumen-render's camera, then an optional turn), and parallel cameras placed exactly for the
// closed-form tests.

#include "lumenCamera.h"

#include <array>
#include <string>
#include <vector>

class vtkCamera;
class vtkImageData;
class vtkRenderer;

namespace lumen
{
namespace scenes
{
/** A named view: lumen-render's camera, then an optional turn about view-up. */
struct View
{
  std::string Name;
  std::string Description;
  CameraSpec Camera;
  /** Degrees of azimuth applied after Camera's elevation (lumen-render applies it before). */
  double AzimuthAfterElevation = 0.0;
};

/** "anterior": elevation −90, zoom 1.3 (rays along y, head up): the baselines' view. */
const View& AnteriorView();

/** anterior, lateral (anterior turned 90° about view-up, rays along x), axial (VTK's default
 * camera, rays along z), each at zoom 1.3: lumen-bench's --views N takes the first N. */
const std::vector<View>& StandardViews();

/**
 * Gives the renderer a new camera and applies the view: lumen::ApplyCamera, then the turn.
 * (ResetCamera keeps the current view direction, so a renderer that showed another view would
 * otherwise turn from there.)
 */
void ApplyView(const View& view, vtkRenderer* renderer);

/**
 * Points `camera` as a parallel projection along `direction` (any length) at `focal`, with the
 * given view-up and half-height `scale` (mm), far enough back that the whole of `volume` lies
 * between the clipping planes.
 */
void LookParallel(vtkCamera* camera, vtkImageData* volume, const std::array<double, 3>& focal,
  const std::array<double, 3>& direction, const std::array<double, 3>& viewUp, double scale);

/** The world position of the centre of pixel (i, j) of a width × height image (parallel). */
std::array<double, 3> ParallelPixelCentre(vtkCamera* camera, int i, int j, int width, int height);
}
}

#endif
