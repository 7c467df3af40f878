#ifndef lumenRayCastFrame_h
#define lumenRayCastFrame_h

#include "lumenImageQuad.h"
#include "lumenRayIntegrator.h"

namespace lumen
{
class VisibleFootprint;

/**
 * Everything one frame of lumenRayCastMapper needs, prepared once (lumenRayCastMapper's
 * PrepareFrame) and read by all threads that cast its rays.
 */
struct RayCastFrame
{
  IntegrationSetup Setup;
  double InverseProjection[16];
  double WorldToIndex[16];
  double Box[3][2];
  int Width = 0, Height = 0;
  bool Jitter = false;
  bool Double = false;
  const float* Depth = nullptr; // per image pixel, window depth in [0, 1]; nullptr: none
  bool HaveVisibleBox = false;  // rays visit only [VisibleBox] (empty-space skipping on)
  bool NothingVisible = false;
  double VisibleBox[3][2];
  // The pixels whose rays can meet the box the rays visit, inclusive: [I0, I1] × [J0, J1].
  int I0 = 0, I1 = -1, J0 = 0, J1 = -1;
  // Within them, where rays can meet visible blocks; nullptr: everywhere.
  const VisibleFootprint* Footprint = nullptr;
};

/**
 * Sets the frame's covered rectangle [I0, I1] × [J0, J1]: the pixels whose rays can meet the
 * index-space `box` (lumen::ProjectedPixels), every pixel when a corner lies at or behind the
 * eye plane.
 */
void CoverPixels(const double indexToClip[16], const double box[3][2], RayCastFrame& frame);

/**
 * The pixels whose rays are cast: the covered rectangle within the image (empty when no ray can
 * meet what the rays visit). Outside it the image is transparent.
 */
ImagePart CoveredPart(const RayCastFrame& frame);

/**
 * Casts the rays of the frame's covered pixels (CoveredPart) into premultiplied float RGBA
 * `rgba`, the whole image with rows bottom to top, and, unless `bytes` is nullptr, into RGBA8
 * `bytes`, which holds the covered part alone. Pixels outside the part are not touched. Square
 * tiles of 16 pixels run in parallel (vtkSMPTools); each tile's rays go to lumen::IntegrateRays
 * in bundles.
 */
void CastRays(const RayCastFrame& frame, float* rgba, unsigned char* bytes);
}

#endif
