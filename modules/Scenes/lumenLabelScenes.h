#ifndef lumenLabelScenes_h
#define lumenLabelScenes_h

// The synthetic label scenes, rendered by the ray caster's tests (TestRayCastLabels.cxx) and the
// slicer's (TestSliceLabels.cxx): a smoothly varying volume, two touching ball labels, one ball
// label, simple transfer functions and segments.

#include "lumenPreset.h"
#include "lumenSceneVolumes.h"
#include "lumenSegmentTable.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <vector>

namespace lumen
{
namespace scenes
{
/** Voxels per axis of the label scenes (unit spacing, origin 0). */
constexpr int LabelSceneSize = 32;

/** Values that vary smoothly (a ramp with a bump), so gradients, shading and interpolation
 * matter: int16, 100 + 4i + 2j + k + 30 sin(0.4 i) cos(0.3 k). */
vtkSmartPointer<vtkImageData> LabelRampVolume();

/**
 * Two touching balls: label `first` around (11, 16, 15), `second` around (20, 15.5, 16.5), each
 * voxel with the label of the nearer centre when within 7 voxels of it, else 0; `type` uint8 or
 * uint16.
 */
vtkSmartPointer<vtkImageData> TwoBalls(int first, int second, int type = VTK_UNSIGNED_CHAR);

/**
 * The smooth-boundary scene: a ball label (uint8 label 1 on the voxels whose centres lie within
 * Radius voxels of Centre, else 0) over a constant int16 volume of 200, and the opacity Alpha per
 * mm that its segment gets; the analytic ball's opacity along an axis is 1 − (1 − Alpha)^chord.
 */
struct BallLabelScene
{
  Vec3 Centre{ { 15.3, 16.1, 15.7 } };
  double Radius = 9.37;
  double Alpha = 0.05;
  vtkSmartPointer<vtkImageData> Volume;
  vtkSmartPointer<vtkImageData> Labels;
};
BallLabelScene MakeBallLabelScene();

/** Colour from blue at 100 to orange at 250, opacity 0 at 100 rising to `peak` at 250. */
Preset LabelRampPreset(double peak, bool shade);

/** LabelRampPreset's colours with zero opacity everywhere. */
Preset TransparentPreset();

/** A segment named after its id with that function and visibility. */
Segment MakeSegment(std::uint16_t id, const Preset& transferFunction, bool visible = true);

/**
 * A table of every id 1..65535: the segments of `kept` for their ids, a visible
 * LabelRampPreset(0.9, shaded) segment for every other (the largest table a 16-bit map can have).
 */
SegmentTable EveryIdTable(const std::vector<Segment>& kept);
}
}

#endif
