#ifndef lumenRayWalk_h
#define lumenRayWalk_h

// Private to the integration core: the scalar walks behind lumen::IntegrateRay(s).
#include "lumenRayIntegrator.h"

namespace lumen
{
namespace integrator
{
/** IntegrateRay: one ray by RayWalker, in every blend mode, with or without labels. */
template <typename Real>
void WalkRay(const IntegrationSetup& setup, const IndexRay<Real>& ray, Real rgba[4]);

/** How many rays WalkRays interleaves (measured: 8 is no faster). */
constexpr int InterleavedRays = 4;

/**
 * Front-to-back composite of `count` rays, InterleavedRays at a time walked step by step: each
 * step is a chain of dependent operations (position, block, region exit, next segment), and the
 * processor overlaps the chains of independent rays. Each ray's result is WalkRay's.
 */
template <typename Real>
void WalkRays(
  const IntegrationSetup& setup, const IndexRay<Real>* rays, int count, Real (*rgba)[4]);

extern template void WalkRay<float>(const IntegrationSetup&, const IndexRay<float>&, float[4]);
extern template void WalkRay<double>(const IntegrationSetup&, const IndexRay<double>&, double[4]);
extern template void WalkRays<float>(
  const IntegrationSetup&, const IndexRay<float>*, int, float (*)[4]);
extern template void WalkRays<double>(
  const IntegrationSetup&, const IndexRay<double>*, int, double (*)[4]);
}
}

#endif
