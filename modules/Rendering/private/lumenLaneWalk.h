#ifndef lumenLaneWalk_h
#define lumenLaneWalk_h

// Private to the integration core: the SIMD lanes behind lumen::IntegrateRays.
#include "lumenRayIntegrator.h"

namespace lumen
{
namespace integrator
{
/**
 * Front-to-back composite of `count` float rays in SIMD lanes, eight rays to a walk and two walks
 * stepped alternately, a lane refilled from the bundle when its ray ends, when the build has AVX2
 * and FMA and the setup suits the lanes: post-classified trilinear sampling of 1D tables without
 * labels, pre-integration or Levoy's contours. Each ray's result is WalkRay's up to the rounding
 * of fused multiply-adds: both walks classify, shade and composite with the kernels of
 * lumenSampleKernels.h. Returns false, having done nothing, where the lanes do not apply.
 */
bool WalkLanes(
  const IntegrationSetup& setup, const IndexRay<float>* rays, int count, float (*rgba)[4]);
}
}

#endif
