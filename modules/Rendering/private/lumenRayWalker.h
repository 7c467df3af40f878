#ifndef lumenRayWalker_h
#define lumenRayWalker_h

// Private to the integration core (lumenRayIntegrator.cxx, lumenRayWalk.cxx, lumenLaneWalk.cxx).
#include "lumenRayIntegrator.h"
#include "lumenSampleKernels.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace lumen
{
namespace integrator
{
/** The material of IntegrationSetup as the shading kernel takes it. */
inline kernels::Material MaterialOf(const IntegrationSetup& s)
{
  return { s.Ambient, s.Diffuse, s.Specular, s.SpecularPower,
    kernels::WholeSpecularPower(s.SpecularPower), s.TwoSidedLighting };
}

/**
 * A ray's lights for kernels::BlinnPhong: directional lights and a fixed view direction along
 * the ray give each light one direction and one unit half vector for the whole ray, made when
 * the ray first shades a sample (most rays through sparse data never do).
 */
template <typename Real>
class RayLights
{
public:
  RayLights(const IntegrationSetup& setup, const Real* view)
    : Setup(setup)
    , View(view)
  {
  }

  bool Ready() const { return this->Prepared; }
  void Prepare() const
  {
    this->Number = static_cast<int>(
      std::min<size_t>(this->Setup.Lights.size(), IntegrationSetup::MaximumLights));
    for (int i = 0; i < this->Number; ++i)
    {
      Light& light = this->Lights[i];
      for (int a = 0; a < 3; ++a)
      {
        light.L[a] = static_cast<Real>(this->Setup.Lights[i].Direction[a]);
      }
      light.HasHalf = kernels::HalfVector(light.L, this->View, light.H);
    }
    this->Prepared = true;
  }
  int Count() const { return this->Number; }
  void Direction(int i, Real l[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      l[a] = this->Lights[i].L[a];
    }
  }
  bool Half(int i, Real h[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      h[a] = this->Lights[i].H[a];
    }
    return this->Lights[i].HasHalf;
  }
  const ShadingLight& Colours(int i) const { return this->Setup.Lights[i]; }

private:
  struct Light
  {
    Real L[3];
    Real H[3];
    bool HasHalf;
  };
  const IntegrationSetup& Setup;
  const Real* View;
  mutable Light Lights[IntegrationSetup::MaximumLights];
  mutable int Number = 0;
  mutable bool Prepared = false;
};

/**
 * The scalar walk of one ray (IntegrateRay): the segment lattice, the leaps over empty space,
 * the classification of a sample and its shading. The blend modes (lumenRayWalk.cxx) and the
 * SIMD lanes (lumenLaneWalk.cxx, for what they hand back to the scalar walk) drive it.
 * Labelled: samples are classified through the label field (ClassifyLabelled); a separate
 * instantiation, so that the walk without labels stays the code it was.
 */
template <typename Real, bool Labelled = false>
struct RayWalker
{
  const IntegrationSetup& S;
  const IndexRay<Real>& R;
  const Real Step;
  const Real InverseStep;
  const Real UnitDistance;
  const bool Gradient;
  Real InverseDirection[3];
  const Classifier::TableView Tables;
  const kernels::Material Surface;
  const RayLights<Real> Lights;
  // RegionExit's per-axis line: the t at block boundary b·BlockSize − ½ is
  // b·BlockScale + BlockOffset; for an axis the ray runs parallel to, never (BlockOffset = max).
  Real BlockScale[3];
  Real BlockOffset[3];
  bool Ascending[3];
  // An empty block leads to a leap out of its region (RegionExit, a dependent chain of about
  // fifty cycles) only when its distance exceeds this; nearer to visible blocks, where the region
  // spans few samples, the next samples are tested one by one, a lookup each, which the
  // processor runs ahead of (the positions do not depend on the lookups).
  Real LeapDistance;
  // Whether each step moves at least a block along some axis, so that no two samples share a
  // block and the exit from a visible block is not worth computing.
  bool StepsLeaveBlocks;

  RayWalker(const IntegrationSetup& setup, const IndexRay<Real>& ray)
    : S(setup)
    , R(ray)
    , Step(static_cast<Real>(setup.SampleDistance))
    , InverseStep(Real(1) / static_cast<Real>(setup.SampleDistance))
    , UnitDistance(static_cast<Real>(setup.Tables->GetUnitDistance()))
    , Gradient(setup.NeedsGradient())
    , Tables(setup.Tables->View())
    , Surface(MaterialOf(setup))
    , Lights(setup, ray.ViewDir)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->InverseDirection[a] =
        ray.Direction[a] != Real(0) ? Real(1) / ray.Direction[a] : Real(0);
      const bool moves = this->InverseDirection[a] != Real(0);
      this->BlockScale[a] =
        moves ? static_cast<Real>(EmptySpaceMap::BlockSize) * this->InverseDirection[a] : 0;
      this->BlockOffset[a] = moves ? (Real(-0.5) - ray.Origin[a]) * this->InverseDirection[a]
                                   : std::numeric_limits<Real>::max();
      this->Ascending[a] = ray.Direction[a] > Real(0);
    }
    // Leap when the region, 2d − 1 blocks across, spans more than eight steps of the ray along its
    // fastest axis (voxels per step: Δs times the largest index-space direction component).
    // Measured on the aneurism with 8³ blocks: eight and four are equal at 1 mm, and eight is 20 %
    // faster than always leaping at 6 mm.
    const Real voxelsPerStep = this->Step *
      std::max(
        { std::abs(ray.Direction[0]), std::abs(ray.Direction[1]), std::abs(ray.Direction[2]) });
    this->StepsLeaveBlocks = voxelsPerStep >= static_cast<Real>(EmptySpaceMap::BlockSize);
    constexpr Real stepsPerLeap = 8;
    this->LeapDistance = Real(0.5) *
      (stepsPerLeap * voxelsPerStep / static_cast<Real>(EmptySpaceMap::BlockSize) + Real(1));
  }

  // The segment lattice: boundaries at Enter + (k − jitter)·Δs for k ≥ 1, clipped to the ray.
  long long Segments() const
  {
    const Real length = this->R.Exit - this->R.Enter;
    const Real first = (Real(1) - this->R.Jitter) * this->Step;
    if (!(length > first))
    {
      return length > Real(0) ? 1 : 0;
    }
    return 1 + static_cast<long long>(std::ceil((length - first) / this->Step));
  }

  // A segment at or before the first whose midpoint is not before t (segment k ≥ 1 has its
  // midpoint at Enter + (k + ½ − jitter)·Δs).
  long long FirstSegmentAfter(Real t) const
  {
    // One segment earlier than the formula: the first segment's midpoint is not on it.
    const Real k = std::ceil((t - this->R.Enter) * this->InverseStep + this->R.Jitter - Real(0.5));
    return k > Real(1) ? static_cast<long long>(k) - 1 : 0;
  }

  void Segment(long long k, Real& start, Real& end) const
  {
    start =
      k == 0 ? this->R.Enter : this->R.Enter + (static_cast<Real>(k) - this->R.Jitter) * this->Step;
    end = std::min(
      this->R.Enter + (static_cast<Real>(k + 1) - this->R.Jitter) * this->Step, this->R.Exit);
  }

  void At(Real t, Real p[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      p[a] = this->R.Origin[a] + t * this->R.Direction[a];
    }
  }

  // The t at which the ray leaves the blocks [lo, hi) (block coordinates) that hold the current
  // sample. Blocks hold the samples whose nearest voxel they contain: index positions
  // [b·BlockSize − ½, (b + 1)·BlockSize − ½).
  Real RegionExit(const int lo[3], const int hi[3]) const
  {
    Real exit = std::numeric_limits<Real>::max();
    for (int a = 0; a < 3; ++a)
    {
      const int edge = this->Ascending[a] ? hi[a] : lo[a];
      exit = std::min(exit, static_cast<Real>(edge) * this->BlockScale[a] + this->BlockOffset[a]);
    }
    return exit;
  }

  // The first segment after k whose midpoint lies beyond the empty region [lo, hi).
  long long SkipRegion(const int lo[3], const int hi[3], long long k) const
  {
    const Real next = std::ceil(
      (this->RegionExit(lo, hi) - this->R.Enter) * this->InverseStep + this->R.Jitter - Real(0.5));
    return next > static_cast<Real>(k + 1) ? static_cast<long long>(next) : k + 1;
  }

  // The segment to go on from after segment k, whose midpoint lies in empty block b at distance
  // d > 0 (c.N when the ray is done). A region too small to leap out of profitably (d at most
  // LeapDistance) is passed by testing the following inner samples one at a time, a lookup each
  // with no region exit, until one lies in a visible block (the walk goes on from it), or in an
  // empty block far enough from visible ones to leap from.
  template <typename Cursor>
  long long SkipEmpty(const Cursor& c, long long k, int b[3], int d) const
  {
    const EmptySpaceMap& map = *this->S.EmptySpace;
    while (!(static_cast<Real>(d) > this->LeapDistance) && k + 2 < c.N)
    {
      ++k;
      const Real t = c.Middle + static_cast<Real>(k) * this->Step;
      if (t > c.Stop)
      {
        return c.N;
      }
      Real p[3];
      this->At(t, p);
      d = map.BlockAt(p, b);
      if (d == 0)
      {
        return k;
      }
    }
    int lo[3], hi[3];
    EmptySpaceMap::Region(b, d, lo, hi);
    return this->SkipRegion(lo, hi, k);
  }

  // World gradient and its magnitude from an index-space gradient.
  void ToWorld(const Real gi[3], Real g[3], Real& magnitude) const
  {
    magnitude = kernels::WorldGradient(this->S.GradientToWorld, gi, g);
  }

  // World gradient and its magnitude at p, where the field's value is `value`.
  void WorldGradient(const Real p[3], float value, Real g[3], Real& magnitude) const
  {
    Real gi[3];
    if (this->S.Grid->HasLattice())
    {
      this->S.Grid->LatticeGradient(p, this->S.Interpolation, gi);
    }
    else
    {
      this->S.Grid->IndexGradient(p, this->S.Interpolation, this->S.CentralDifferences, value, gi);
    }
    this->ToWorld(gi, g, magnitude);
  }

  // Blinn-Phong (kernels::BlinnPhong) with the ray's lights.
  LUMEN_ALWAYS_INLINE void Shade(Real rgb[3], const Real g[3], Real magnitude) const
  {
    kernels::BlinnPhong(this->Surface, this->Lights, this->R.ViewDir, rgb, g, magnitude);
  }

  // Levoy's iso-contour opacity (the seed's formula), with |∇f| in value per mm and r in mm.
  Real IsoContourOpacity(float value, Real magnitude) const
  {
    const auto& iso = *this->S.Tables->IsoContour;
    const Real difference = std::abs(static_cast<Real>(iso.Value) - static_cast<Real>(value));
    const Real r = static_cast<Real>(iso.Radius);
    if (magnitude <= Real(0))
    {
      return difference == Real(0) ? static_cast<Real>(iso.Opacity) : Real(0);
    }
    if (difference <= r * magnitude)
    {
      return static_cast<Real>(iso.Opacity) * (Real(1) - difference / (r * magnitude));
    }
    return Real(0);
  }

  // Classified, opacity-corrected and shaded sample of a segment of length `length`:
  // premultiplied colour and opacity. Returns false for a transparent sample.
  bool Classify(const Real p[3], Real length, Real rgb[3], Real& alpha) const
  {
    if constexpr (Labelled)
    {
      return this->ClassifyLabelled(p, length, rgb, alpha);
    }
    const auto& tables = *this->S.Tables;
    // Segments of the lattice are Δs long up to rounding; those use the table corrected for Δs.
    const bool full = !kernels::PartialSegment(length, this->Step);
    const Real ratio = length / this->UnitDistance;
    // The value alone first: most samples in sparse data are transparent and need nothing more
    // (4 bytes per voxel read, not the lattice's 16).
    const float value = this->S.Grid->Sample(p, this->S.Interpolation);
    Real g[3] = { 0, 0, 0 };
    Real magnitude = 0;
    bool haveGradient = false;
    const auto gradient = [&]
    {
      this->WorldGradient(p, value, g, magnitude);
      haveGradient = true;
    };

    if (this->S.PreClassification && this->S.Interpolation == Interpolation::Linear)
    {
      if (!this->PreClassified(p, full, ratio, rgb, alpha))
      {
        return false;
      }
    }
    else if (tables.Uses2D())
    {
      // The 2D table replaces the 1D functions: classify by (value, |∇f|).
      gradient();
      float c[3], a2;
      tables.Classify2D(value, static_cast<float>(magnitude), false, c, a2);
      if (!(a2 > 0.f))
      {
        return false;
      }
      if (full)
      {
        float unused[3];
        tables.Classify2D(value, static_cast<float>(magnitude), true, unused, a2);
        alpha = a2;
      }
      else
      {
        alpha = CorrectOpacity(static_cast<Real>(a2), ratio);
      }
      rgb[0] = c[0];
      rgb[1] = c[1];
      rgb[2] = c[2];
    }
    else if (tables.IsoContour)
    {
      gradient();
      const Real a0 = this->IsoContourOpacity(value, magnitude);
      if (!(a0 > Real(0)))
      {
        return false;
      }
      alpha = CorrectOpacity(a0, ratio);
      float c[3];
      tables.Color(value, c);
      rgb[0] = c[0];
      rgb[1] = c[1];
      rgb[2] = c[2];
    }
    else
    {
      // The 1D tables, through the kernels the SIMD lanes use.
      const kernels::TableSample<float> sample = kernels::SampleOpacity(this->Tables, value);
      const Real a0 = sample.Opacity;
      if (!(a0 > Real(0)))
      {
        return false;
      }
      alpha = kernels::SegmentOpacity<Real>(kernels::SampleCorrectedOpacity(this->Tables, sample),
        a0, length, this->Step, this->UnitDistance, true);
      float c[3];
      kernels::SampleColour(this->Tables, sample, c);
      rgb[0] = c[0];
      rgb[1] = c[1];
      rgb[2] = c[2];
    }
    if (this->Gradient)
    {
      if (!haveGradient)
      {
        gradient();
      }
      alpha *= static_cast<Real>(tables.GradientFactor(static_cast<float>(magnitude)));
      if (this->S.Shade)
      {
        this->Shade(rgb, g, magnitude);
      }
    }
    rgb[0] *= alpha;
    rgb[1] *= alpha;
    rgb[2] *= alpha;
    return alpha > Real(0);
  }

  // The trilinear cell around p: its first voxel and p's fractions in it, clamped to the grid.
  void Cell(const Real p[3], int base[3], Real f[3]) const
  {
    const auto& grid = *this->S.Grid;
    for (int a = 0; a < 3; ++a)
    {
      const Real x = std::clamp(p[a], Real(0), static_cast<Real>(grid.Dims[a] - 1));
      base[a] = std::min(static_cast<int>(x), std::max(grid.Dims[a] - 2, 0));
      f[a] = x - static_cast<Real>(base[a]);
    }
  }

  // Classifications over the eight voxels around p (lumenRayWalkerStencils.h).
  bool ClassifyLabelled(const Real p[3], Real length, Real rgb[3], Real& alpha) const;
  bool PreClassified(const Real p[3], bool full, Real ratio, Real rgb[3], Real& alpha) const;

  // Whether the sample at p lies in an empty region, and that region's blocks [lo, hi).
  bool EmptyRegion(const Real p[3], int lo[3], int hi[3]) const
  {
    return this->S.EmptySpace && this->S.EmptySpace->EmptyRegion(p, lo, hi);
  }

  // Front-to-back "over" (kernels::Over); false once the ray's opacity reaches `stop`.
  static bool Over(Real rgba[4], const Real rgb[3], Real a, Real stop)
  {
    kernels::Over(rgba, rgb, a);
    return rgba[3] < stop;
  }

  // The state of a front-to-back walk: the next segment, the segment count, the end of the
  // visible block the ray is in, and the lattice of inner midpoints.
  struct Cursor
  {
    long long K;
    long long N;
    Real VisibleUntil;
    Real Middle; // midpoint of segment 0 if it were whole; inner midpoints are Middle + k·Δs
    Real Stop;   // a midpoint beyond this lies past VisibleExit
    // Pre-integration: the value (and gradient) at the back of the last segment classified, which
    // is the front of the next one when no region was skipped between them.
    long long BackOf = -1;
    float Back = 0.f;
    bool HaveBackGradient = false;
    Real BackGradient[3] = { 0, 0, 0 };
  };

  void Begin(Cursor& c) const
  {
    c.N = this->Segments();
    c.K = this->FirstSegmentAfter(this->R.VisibleEnter);
    if (this->S.PreIntegrated && c.K > 0)
    {
      --c.K; // a segment whose midpoint lies before the visible box may still end inside it
    }
    c.VisibleUntil = std::numeric_limits<Real>::lowest();
    c.Middle = this->R.Enter + (Real(0.5) - this->R.Jitter) * this->Step;
    c.Stop = this->R.VisibleExit + Real(0.5) * this->Step;
    c.BackOf = -1;
    c.HaveBackGradient = false;
  }

  // The value at t.
  float ValueAt(Real t) const
  {
    Real p[3];
    this->At(t, p);
    return this->S.Grid->Sample(p, this->S.Interpolation);
  }

  // The world gradient at t, where the field's value is `value`.
  void GradientAt(Real t, float value, Real g[3]) const
  {
    Real p[3], magnitude;
    this->At(t, p);
    this->WorldGradient(p, value, g, magnitude);
  }

  // Pre-integrated Advance (lumenRayWalkerPreIntegrated.h).
  template <typename Visit>
  LUMEN_ALWAYS_INLINE bool AdvancePreintegrated(Cursor& c, Visit&& visit) const;

  // One step of the walk over [VisibleEnter, VisibleExit]: skips the empty region the next
  // segment lies in, or classifies that segment and hands a visible sample (premultiplied
  // colour, opacity) to `visit`, which returns false to stop the ray. Returns false once the
  // ray is done.
  template <typename Visit>
  LUMEN_ALWAYS_INLINE bool Advance(Cursor& c, Visit&& visit) const
  {
    if constexpr (!Labelled)
    {
      if (this->S.PreIntegrated)
      {
        return this->AdvancePreintegrated(c, visit);
      }
    }
    const long long k = c.K;
    if (k >= c.N)
    {
      return false;
    }
    // Inner segments are Δs long with their midpoints on a lattice: one multiply-add each; the
    // first and the last (shorter) go through Segment.
    Real t, length, p[3], rgb[3], a;
    if (k > 0 && k + 1 < c.N)
    {
      t = c.Middle + static_cast<Real>(k) * this->Step;
      length = this->Step;
      if (t > c.Stop)
      {
        return false;
      }
    }
    else
    {
      Real s, e;
      this->Segment(k, s, e);
      if (s > this->R.VisibleExit)
      {
        return false;
      }
      t = Real(0.5) * (s + e);
      length = e - s;
    }
    this->At(t, p);
    if (this->S.EmptySpace && t >= c.VisibleUntil)
    {
      // Empty-space test (inside a block found visible it is skipped until the ray leaves it).
      int b[3];
      const int d = this->S.EmptySpace->BlockAt(p, b);
      if (d > 0)
      {
        c.K = this->SkipEmpty(c, k, b, d);
        return c.K < c.N;
      }
      if (!this->StepsLeaveBlocks)
      {
        int lo[3], hi[3];
        EmptySpaceMap::Region(b, 0, lo, hi);
        c.VisibleUntil = this->RegionExit(lo, hi);
      }
    }
    c.K = k + 1;
    if (length > Real(0) && this->Classify(p, length, rgb, a) && !visit(rgb, a))
    {
      return false;
    }
    return c.K < c.N;
  }

  // Walks the segments front to back, skipping empty regions (see Advance).
  template <typename Visit>
  void VisitFrontToBack(Visit&& visit) const
  {
    Cursor c;
    this->Begin(c);
    while (this->Advance(c, visit))
    {
    }
  }
};

/** A ray's result, finite and clamped to [0, 1]. */
template <typename Real>
void FinishRay(Real rgba[4])
{
  for (int c = 0; c < 4; ++c)
  {
    rgba[c] = std::isfinite(rgba[c]) ? std::clamp(rgba[c], Real(0), Real(1)) : Real(0);
  }
}
}
}

#include "lumenRayWalkerPreIntegrated.h"
#include "lumenRayWalkerStencils.h"

#endif
