#include "lumenRayIntegrator.h"

#include "lumenLaneWalk.h"
#include "lumenRayWalk.h"

#include <algorithm>
#include <type_traits>

// The integration core's entry points. The walks live in lumenRayWalk.cxx (the scalar walk,
// RayWalker in lumenRayWalker.h) and lumenLaneWalk.cxx (the SIMD lanes); the per-sample steps
// both use in lumenSampleKernels.h.

bool lumen::IntegrationSetup::NeedsGradient() const
{
  return this->Shade || this->Tables->UsesGradientOpacity() ||
    this->Tables->IsoContour.has_value() || this->Tables->Uses2D() ||
    (this->Labels && this->Labels->AnyGradient);
}

template <typename Real>
void lumen::IntegrateRay(const IntegrationSetup& setup, const IndexRay<Real>& ray, Real rgba[4])
{
  integrator::WalkRay(setup, ray, rgba);
}

template <typename Real>
void lumen::IntegrateRays(
  const IntegrationSetup& setup, const IndexRay<Real>* rays, int count, Real (*rgba)[4])
{
  count = std::clamp(count, 0, MaximumBundle);
  if (setup.Blend != BlendMode::Composite || setup.BackToFront || !(setup.SampleDistance > 0.0))
  {
    for (int i = 0; i < count; ++i)
    {
      IntegrateRay(setup, rays[i], rgba[i]);
    }
    return;
  }
  if constexpr (std::is_same_v<Real, float>)
  {
    if (integrator::WalkLanes(setup, rays, count, rgba))
    {
      return;
    }
  }
  integrator::WalkRays(setup, rays, count, rgba);
}

template void lumen::IntegrateRay<float>(const IntegrationSetup&, const IndexRay<float>&, float[4]);
template void lumen::IntegrateRay<double>(
  const IntegrationSetup&, const IndexRay<double>&, double[4]);
template void lumen::IntegrateRays<float>(
  const IntegrationSetup&, const IndexRay<float>*, int, float (*)[4]);
template void lumen::IntegrateRays<double>(
  const IntegrationSetup&, const IndexRay<double>*, int, double (*)[4]);