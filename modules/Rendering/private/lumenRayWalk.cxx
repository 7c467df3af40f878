// The scalar walk (RayWalker) of every blend mode, one ray at a time or, front-to-back
// composite, several rays interleaved.
#include "lumenRayWalk.h"

#include "lumenRayWalker.h"

#include <algorithm>
#include <limits>
#include <new>

namespace lumen
{
namespace integrator
{
namespace
{
// Composite, front to back (skipping empty space; see RayWalker::Advance) or back to front.
template <typename Walker, typename Real>
void Composite(const Walker& w, Real rgba[4])
{
  const long long n = w.Segments();
  const Real stop = static_cast<Real>(w.S.TerminationOpacity);
  if (w.S.BackToFront)
  {
    for (long long k = n - 1; k >= 0; --k)
    {
      Real s, e, p[3], rgb[3], a;
      w.Segment(k, s, e);
      w.At(Real(0.5) * (s + e), p);
      if (e > s && w.Classify(p, e - s, rgb, a))
      {
        for (int c = 0; c < 3; ++c)
        {
          rgba[c] = rgb[c] + (Real(1) - a) * rgba[c];
        }
        rgba[3] = a + (Real(1) - a) * rgba[3];
      }
    }
    return;
  }
  w.VisitFrontToBack([&](const Real rgb[3], Real a) { return Walker::Over(rgba, rgb, a, stop); });
}

// The emission of every sample added up.
template <typename Walker, typename Real>
void Additive(const Walker& w, Real rgba[4])
{
  w.VisitFrontToBack(
    [&](const Real rgb[3], Real a)
    {
      for (int c = 0; c < 3; ++c)
      {
        rgba[c] += rgb[c];
      }
      rgba[3] += a;
      return true;
    });
  for (int c = 0; c < 4; ++c)
  {
    rgba[c] = std::min(rgba[c], Real(1));
  }
}
// Maximum, minimum or average of the values along the ray, classified afterwards.
template <typename Walker, typename Real>
void Projection(const Walker& w, Real rgba[4])
{
  const long long n = w.Segments();
  const BlendMode mode = w.S.Blend;
  Real best = mode == BlendMode::MinimumIntensity ? std::numeric_limits<Real>::max()
                                                  : std::numeric_limits<Real>::lowest();
  Real sum = 0, weight = 0;
  bool any = false;
  for (long long k = 0; k < n; ++k)
  {
    Real s, e, p[3];
    w.Segment(k, s, e);
    if (!(e > s))
    {
      continue;
    }
    w.At(Real(0.5) * (s + e), p);
    const Real v = w.S.Grid->Sample(p, w.S.Interpolation);
    any = true;
    if (mode == BlendMode::MaximumIntensity)
    {
      best = std::max(best, v);
    }
    else if (mode == BlendMode::MinimumIntensity)
    {
      best = std::min(best, v);
    }
    else
    {
      sum += v * (e - s);
      weight += e - s;
    }
  }
  if (!any)
  {
    return;
  }
  const float value = static_cast<float>(mode == BlendMode::AverageIntensity ? sum / weight : best);
  float c[3];
  w.S.Tables->Color(value, c);
  const Real a = w.S.Tables->Opacity(value);
  rgba[0] = a * c[0];
  rgba[1] = a * c[1];
  rgba[2] = a * c[2];
  rgba[3] = a;
}

// Bisection between two samples that straddle the iso-value, to 1/100 voxel, then the shaded
// surface colour of the transfer function at the iso-value.
template <typename Walker, typename Real>
void Hit(const Walker& w, Real t0, Real v0, Real t1, Real rgba[4])
{
  const Real iso = static_cast<Real>(w.S.IsoValue);
  const Real speed = std::sqrt(w.R.Direction[0] * w.R.Direction[0] +
    w.R.Direction[1] * w.R.Direction[1] + w.R.Direction[2] * w.R.Direction[2]);
  Real p[3];
  for (int i = 0; i < 60 && (t1 - t0) * speed > Real(0.01); ++i)
  {
    const Real tm = Real(0.5) * (t0 + t1);
    w.At(tm, p);
    const Real vm = w.S.Grid->Sample(p, w.S.Interpolation);
    if ((v0 - iso) * (vm - iso) <= Real(0))
    {
      t1 = tm;
    }
    else
    {
      t0 = tm;
      v0 = vm;
    }
  }
  w.At(Real(0.5) * (t0 + t1), p);
  const auto& tables = *w.S.Tables;
  float c[3];
  tables.Color(w.S.IsoValue, c);
  Real rgb[3] = { c[0], c[1], c[2] };
  const Real a = tables.Opacity(w.S.IsoValue);
  if (w.S.Shade)
  {
    Real g[3], magnitude;
    w.WorldGradient(p, w.S.Grid->Sample(p, w.S.Interpolation), g, magnitude);
    w.Shade(rgb, g, magnitude);
  }
  rgba[0] = a * rgb[0];
  rgba[1] = a * rgb[1];
  rgba[2] = a * rgb[2];
  rgba[3] = a;
}

// The first crossing of the iso-value, shaded as a surface (Hit).
template <typename Walker, typename Real>
void IsoSurface(const Walker& w, Real rgba[4])
{
  const long long n = w.Segments();
  const Real iso = static_cast<Real>(w.S.IsoValue);
  Real previousT = 0, previous = 0;
  bool havePrevious = false;
  for (long long k = 0; k < n;)
  {
    Real s, e, p[3];
    w.Segment(k, s, e);
    const Real t = Real(0.5) * (s + e);
    w.At(t, p);
    int lo[3], hi[3];
    const bool empty = w.EmptyRegion(p, lo, hi);
    const Real v = w.S.Grid->Sample(p, w.S.Interpolation);
    if (havePrevious && (previous - iso) * (v - iso) <= Real(0) && previous != v)
    {
      Hit(w, previousT, previous, t, rgba);
      return;
    }
    previousT = t;
    previous = v;
    havePrevious = true;
    if (empty)
    {
      // An empty block's samples all lie on one side of the iso-value: no crossing between
      // its first (just tested against the sample before it) and its last, which is the
      // previous sample of the one after the block, as without skipping.
      const long long next = w.SkipRegion(lo, hi, k);
      if (next - 1 > k && next - 1 < n)
      {
        w.Segment(next - 1, s, e);
        previousT = Real(0.5) * (s + e);
        w.At(previousT, p);
        previous = w.S.Grid->Sample(p, w.S.Interpolation);
      }
      k = next;
      continue;
    }
    ++k;
  }
}

template <typename Real, bool Labelled>
void WalkOne(const IntegrationSetup& setup, const IndexRay<Real>& ray, Real rgba[4])
{
  rgba[0] = rgba[1] = rgba[2] = rgba[3] = Real(0);
  if (!(ray.Exit > ray.Enter) || !(setup.SampleDistance > 0.0))
  {
    return;
  }
  const RayWalker<Real, Labelled> walker(setup, ray);
  switch (setup.Blend)
  {
    case BlendMode::Composite:
      Composite(walker, rgba);
      break;
    case BlendMode::Additive:
      Additive(walker, rgba);
      break;
    case BlendMode::MaximumIntensity:
    case BlendMode::MinimumIntensity:
    case BlendMode::AverageIntensity:
      Projection(walker, rgba);
      break;
    case BlendMode::IsoSurface:
      IsoSurface(walker, rgba);
      break;
  }
  FinishRay(rgba);
}

template <typename Real, bool Labelled>
void WalkInterleaved(
  const IntegrationSetup& setup, const IndexRay<Real>* rays, int count, Real (*rgba)[4])
{
  using Walker = RayWalker<Real, Labelled>;
  // Front-to-back composite, the rays' walks interleaved step by step: each step is a chain of
  // dependent operations (position, block, region exit, next segment), and the processor
  // overlaps the chains of independent rays. Each ray's result is that of IntegrateRay.
  alignas(Walker) unsigned char storage[InterleavedRays][sizeof(Walker)];
  Walker* walkers[InterleavedRays];
  typename Walker::Cursor cursors[InterleavedRays];
  bool active[InterleavedRays];
  const Real stop = static_cast<Real>(setup.TerminationOpacity);
  int running = 0;
  for (int i = 0; i < count; ++i)
  {
    rgba[i][0] = rgba[i][1] = rgba[i][2] = rgba[i][3] = Real(0);
    walkers[i] = nullptr;
    active[i] = rays[i].Exit > rays[i].Enter;
    if (active[i])
    {
      walkers[i] = new (storage[i]) Walker(setup, rays[i]);
      walkers[i]->Begin(cursors[i]);
      ++running;
    }
  }
  while (running > 0)
  {
    for (int i = 0; i < count; ++i)
    {
      if (active[i])
      {
        Real* out = rgba[i];
        if (!walkers[i]->Advance(cursors[i],
              [out, stop](const Real rgb[3], Real a) { return Walker::Over(out, rgb, a, stop); }))
        {
          active[i] = false;
          --running;
        }
      }
    }
  }
  for (int i = 0; i < count; ++i)
  {
    if (walkers[i])
    {
      walkers[i]->~Walker();
    }
    FinishRay(rgba[i]);
  }
}
}

template <typename Real>
void WalkRay(const IntegrationSetup& setup, const IndexRay<Real>& ray, Real rgba[4])
{
  if (setup.Labels)
  {
    WalkOne<Real, true>(setup, ray, rgba);
  }
  else
  {
    WalkOne<Real, false>(setup, ray, rgba);
  }
}

template <typename Real>
void WalkRays(const IntegrationSetup& setup, const IndexRay<Real>* rays, int count, Real (*rgba)[4])
{
  for (int first = 0; first < count; first += InterleavedRays)
  {
    const int n = std::min(InterleavedRays, count - first);
    if (setup.Labels)
    {
      WalkInterleaved<Real, true>(setup, rays + first, n, rgba + first);
    }
    else
    {
      WalkInterleaved<Real, false>(setup, rays + first, n, rgba + first);
    }
  }
}

template void WalkRay<float>(const IntegrationSetup&, const IndexRay<float>&, float[4]);
template void WalkRay<double>(const IntegrationSetup&, const IndexRay<double>&, double[4]);
template void WalkRays<float>(const IntegrationSetup&, const IndexRay<float>*, int, float (*)[4]);
template void WalkRays<double>(
  const IntegrationSetup&, const IndexRay<double>*, int, double (*)[4]);
}
}
