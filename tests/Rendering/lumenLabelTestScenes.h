#ifndef lumenLabelTestScenes_h
#define lumenLabelTestScenes_h

// The synthetic scenes of the label rendering tests, shared by the ray caster's
// (TestRayCastLabels.cxx) and the slicer's (TestSliceLabels.cxx): a smoothly varying volume, two
// touching ball labels, simple transfer functions and segments.

#include "lumenRayCastTestScene.h"
#include "lumenSegmentTable.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <functional>

namespace lumen
{
namespace test
{
/** Voxels per axis of the label scenes (unit spacing, origin 0). */
constexpr int LabelSceneSize = 32;

/** Values that vary smoothly (a ramp with a bump), so gradients, shading and interpolation
 * matter: int16, 100 + 4i + 2j + k + 30 sin(0.4 i) cos(0.3 k). */
vtkSmartPointer<vtkImageData> LabelRampVolume();

/** Distance from voxel (i, j, k) to c, in voxels. */
double VoxelDistance(double i, double j, double k, const Vec3& c);

/**
 * Two touching balls: label `first` around (11, 16, 15), `second` around (20, 15.5, 16.5), each
 * voxel with the label of the nearer centre when within 7 voxels of it, else 0; `type` uint8 or
 * uint16.
 */
vtkSmartPointer<vtkImageData> TwoBalls(int first, int second, int type = VTK_UNSIGNED_CHAR);

/** Colour from blue at 100 to orange at 250, opacity 0 at 100 rising to `peak` at 250. */
Preset LabelRampPreset(double peak, bool shade);

/** LabelRampPreset's colours with zero opacity everywhere. */
Preset TransparentPreset();

/**
 * A rendered ball of constant opacity α per mm against the analytic one, viewed along an axis
 * with the ball centred in a width × height image at `pixelsPerVoxel` (unit spacing): the RMS
 * error of each pixel's opacity (`opacity(i, j)`) against 1 − (1 − α)^chord, over the pixels
 * whose rays pass within `band` voxels of the silhouette (Edge) and over the whole disk (Disk).
 */
struct BallError
{
  double Edge = 0.0;
  double Disk = 0.0;
};
BallError MeasureBall(int width, int height, const std::function<double(int, int)>& opacity,
  double pixelsPerVoxel, double radius, double alpha, double band);

/** A segment named after its id with that function and visibility. */
Segment MakeSegment(std::uint16_t id, const Preset& transferFunction, bool visible = true);
}
}

#endif
