#ifndef lumenBallError_h
#define lumenBallError_h

// The measurement of the label tests' smooth-boundary scene (lumen::scenes::MakeBallLabelScene),
// shared by the ray caster's (TestRayCastLabels.cxx) and the slicer's (TestSliceLabels.cxx).

#include <functional>

namespace lumen
{
namespace test
{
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
}
}

#endif
