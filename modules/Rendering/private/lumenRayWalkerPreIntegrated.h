#ifndef lumenRayWalkerPreIntegrated_h
#define lumenRayWalkerPreIntegrated_h

// RayWalker's step of a pre-integrated walk (IntegrationSetup::PreIntegrated). Included by
// lumenRayWalker.h.
#include "lumenRayWalker.h"

namespace lumen
{
namespace integrator
{
// Pre-integrated Advance: segment k [s, e] is classified by the table entry of (f(s), f(e)).
// It is skipped when it lies wholly inside an empty region: every value the field takes there
// is transparent, and so, by the intermediate values along the ray, is every value between
// f(s) and f(e). The segments that end inside the region found at s are skipped together.
template <typename Real, bool Labelled>
template <typename Visit>
LUMEN_ALWAYS_INLINE bool RayWalker<Real, Labelled>::AdvancePreintegrated(
  Cursor& c, Visit&& visit) const
{
  const long long k = c.K;
  if (k >= c.N)
  {
    return false;
  }
  Real s, e;
  this->Segment(k, s, e);
  if (s > this->R.VisibleExit)
  {
    return false;
  }
  c.K = k + 1;
  if (this->S.EmptySpace && s >= c.VisibleUntil)
  {
    Real p[3];
    this->At(s, p);
    int lo[3], hi[3];
    if (this->S.EmptySpace->EmptyRegion(p, lo, hi))
    {
      const Real exit = this->RegionExit(lo, hi);
      if (e <= exit)
      {
        // The first segment whose back lies beyond the region: e_k' = Enter + (k' + 1 −
        // jitter)·Δs.
        const Real next =
          std::ceil((exit - this->R.Enter) * this->InverseStep + this->R.Jitter - Real(1));
        c.K = next > static_cast<Real>(k + 1) ? static_cast<long long>(next) : k + 1;
        return c.K < c.N;
      }
    }
    else
    {
      c.VisibleUntil = this->RegionExit(lo, hi);
    }
  }
  const Real length = e - s;
  if (!(length > Real(0)))
  {
    return c.K < c.N;
  }
  // Values first: most segments of sparse data are transparent and need no gradient.
  const bool shared = c.BackOf == k - 1 && k > 0;
  const float front = shared ? c.Back : this->ValueAt(s);
  const bool frontGradient = shared && c.HaveBackGradient;
  const float back = this->ValueAt(e);
  c.BackOf = k;
  c.Back = back;
  c.HaveBackGradient = false;
  float slab[4];
  this->S.PreIntegrated->Lookup(front, back, slab);
  Real a = slab[3];
  if (!(a > Real(0)))
  {
    return c.K < c.N;
  }
  Real gf[3] = { 0, 0, 0 }, gb[3] = { 0, 0, 0 };
  if (this->S.Shade)
  {
    if (frontGradient)
    {
      for (int i = 0; i < 3; ++i)
      {
        gf[i] = c.BackGradient[i];
      }
    }
    else
    {
      this->GradientAt(s, front, gf);
    }
    this->GradientAt(e, back, gb);
    for (int i = 0; i < 3; ++i)
    {
      c.BackGradient[i] = gb[i];
    }
    c.HaveBackGradient = true;
  }
  Real rgb[3] = { slab[0] / a, slab[1] / a, slab[2] / a };
  if (kernels::PartialSegment(length, this->Step))
  {
    // The first and last segments are shorter than the table's slab: its opacity corrected for
    // the length, its colour kept.
    a = CorrectOpacity(a, length / this->Step);
  }
  if (this->S.Shade)
  {
    // Shaded with the mean of the gradients at its two ends (the surface may lie anywhere in
    // the segment; the slicer does the same).
    Real g[3];
    for (int i = 0; i < 3; ++i)
    {
      g[i] = Real(0.5) * (gf[i] + gb[i]);
    }
    const Real magnitude = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    this->Shade(rgb, g, std::isfinite(magnitude) ? magnitude : Real(0));
  }
  for (Real& v : rgb)
  {
    v *= a;
  }
  if (!visit(rgb, a))
  {
    return false;
  }
  return c.K < c.N;
}
}
}

#endif
