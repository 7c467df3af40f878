#include "lumenRayIntegrator.h"

#include "lumenOpacityCorrection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <type_traits>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

bool lumen::IntegrationSetup::NeedsGradient() const
{
  return this->Shade || this->Tables->UsesGradientOpacity() ||
    this->Tables->IsoContour.has_value() || this->Tables->Uses2D() ||
    (this->Labels && this->Labels->AnyGradient);
}

namespace
{
using lumen::BlendMode;

// The specular power when it is a whole number up to 1024 (raised by squaring), else −1.
int WholeSpecularPower(double power)
{
  return (power >= 0.0 && power <= 1024.0 && power == std::floor(power)) ? static_cast<int>(power)
                                                                         : -1;
}

// Labelled: samples are classified through the label field (ClassifyLabelled); a separate
// instantiation, so that the walk without labels stays the code it was.
template <typename Real, bool Labelled = false>
struct RayWalker
{
  const lumen::IntegrationSetup& S;
  const lumen::IndexRay<Real>& R;
  const Real Step;
  const Real InverseStep;
  const Real UnitDistance;
  const bool Gradient;
  Real InverseDirection[3];
  // Per ray and light (directional lights and a fixed view direction along the ray): the
  // direction to the light and the unit half vector of Blinn-Phong, with whether it exists.
  struct RayLight
  {
    Real L[3];
    Real H[3];
    bool HasHalf;
  };
  mutable RayLight Lights[lumen::IntegrationSetup::MaximumLights];
  mutable int LightCount = 0;
  mutable bool LightsReady = false; // PrepareLights has run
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
  int IntegerPower; // the specular power when it is a whole number up to 1024, else −1

  RayWalker(const lumen::IntegrationSetup& setup, const lumen::IndexRay<Real>& ray)
    : S(setup)
    , R(ray)
    , Step(static_cast<Real>(setup.SampleDistance))
    , InverseStep(Real(1) / static_cast<Real>(setup.SampleDistance))
    , UnitDistance(static_cast<Real>(setup.Tables->GetUnitDistance()))
    , Gradient(setup.NeedsGradient())
  {
    for (int a = 0; a < 3; ++a)
    {
      this->InverseDirection[a] =
        ray.Direction[a] != Real(0) ? Real(1) / ray.Direction[a] : Real(0);
      const bool moves = this->InverseDirection[a] != Real(0);
      this->BlockScale[a] =
        moves ? static_cast<Real>(lumen::EmptySpaceMap::BlockSize) * this->InverseDirection[a] : 0;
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
    this->StepsLeaveBlocks = voxelsPerStep >= static_cast<Real>(lumen::EmptySpaceMap::BlockSize);
    constexpr Real stepsPerLeap = 8;
    this->LeapDistance = Real(0.5) *
      (stepsPerLeap * voxelsPerStep / static_cast<Real>(lumen::EmptySpaceMap::BlockSize) + Real(1));
    this->IntegerPower = WholeSpecularPower(setup.SpecularPower);
  }

  // The per-ray lights, made when the ray first shades a sample (most rays through sparse data
  // never do).
  void PrepareLights() const
  {
    this->LightCount = static_cast<int>(
      std::min<size_t>(this->S.Lights.size(), lumen::IntegrationSetup::MaximumLights));
    for (int i = 0; i < this->LightCount; ++i)
    {
      RayLight& light = this->Lights[i];
      Real hl = 0;
      for (int a = 0; a < 3; ++a)
      {
        light.L[a] = static_cast<Real>(this->S.Lights[i].Direction[a]);
        light.H[a] = light.L[a] - this->R.ViewDir[a];
        hl += light.H[a] * light.H[a];
      }
      hl = std::sqrt(hl);
      light.HasHalf = hl > Real(1e-30);
      for (Real& h : light.H)
      {
        h = light.HasHalf ? h / hl : Real(0);
      }
    }
    this->LightsReady = true;
  }

  // x^SpecularPower for x in [0, 1]: by squaring for whole powers, else std::pow.
  Real SpecularPower(Real x) const
  {
    if (this->IntegerPower < 0)
    {
      return std::pow(x, static_cast<Real>(this->S.SpecularPower));
    }
    Real result = 1;
    for (int n = this->IntegerPower; n > 0; n >>= 1)
    {
      if (n & 1)
      {
        result *= x;
      }
      x *= x;
    }
    return result;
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
    const lumen::EmptySpaceMap& map = *this->S.EmptySpace;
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
    lumen::EmptySpaceMap::Region(b, d, lo, hi);
    return this->SkipRegion(lo, hi, k);
  }

  // World gradient and its magnitude from an index-space gradient.
  void ToWorld(const Real gi[3], Real g[3], Real& magnitude) const
  {
    for (int r = 0; r < 3; ++r)
    {
      g[r] = static_cast<Real>(this->S.GradientToWorld[r][0]) * gi[0] +
        static_cast<Real>(this->S.GradientToWorld[r][1]) * gi[1] +
        static_cast<Real>(this->S.GradientToWorld[r][2]) * gi[2];
    }
    magnitude = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if (!std::isfinite(magnitude))
    {
      g[0] = g[1] = g[2] = magnitude = Real(0);
    }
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

  // Blinn-Phong with the normal −∇f/|∇f|, facing the viewer when lighting is two-sided. Where
  // |∇f| vanishes there is no normal: only the ambient term remains, as in VTK's mappers.
  void Shade(Real rgb[3], const Real g[3], Real magnitude) const
  {
    const Real ka = static_cast<Real>(this->S.Ambient);
    Real out[3] = { ka * rgb[0], ka * rgb[1], ka * rgb[2] };
    if (magnitude > Real(1e-30))
    {
      if (!this->LightsReady)
      {
        this->PrepareLights();
      }
      Real n[3] = { -g[0] / magnitude, -g[1] / magnitude, -g[2] / magnitude };
      const Real v[3] = { -this->R.ViewDir[0], -this->R.ViewDir[1], -this->R.ViewDir[2] };
      if (this->S.TwoSidedLighting && n[0] * v[0] + n[1] * v[1] + n[2] * v[2] < Real(0))
      {
        n[0] = -n[0];
        n[1] = -n[1];
        n[2] = -n[2];
      }
      const Real kd = static_cast<Real>(this->S.Diffuse);
      const Real ks = static_cast<Real>(this->S.Specular);
      for (int i = 0; i < this->LightCount; ++i)
      {
        const RayLight& light = this->Lights[i];
        const auto& colours = this->S.Lights[i];
        const Real ndl =
          std::max(Real(0), n[0] * light.L[0] + n[1] * light.L[1] + n[2] * light.L[2]);
        Real spec = 0;
        if (light.HasHalf && ks > Real(0))
        {
          const Real ndh =
            std::max(Real(0), n[0] * light.H[0] + n[1] * light.H[1] + n[2] * light.H[2]);
          spec = ks * this->SpecularPower(std::min(ndh, Real(1)));
        }
        for (int c = 0; c < 3; ++c)
        {
          out[c] += kd * ndl * rgb[c] * static_cast<Real>(colours.Diffuse[c]) +
            spec * static_cast<Real>(colours.Specular[c]);
        }
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = std::clamp(out[c], Real(0), Real(1));
    }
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
    const bool full = std::abs(length - this->Step) <= Real(1e-4) * this->Step;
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

    if (this->S.PreClassification && this->S.Interpolation == lumen::SampleInterpolation::Linear)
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
        alpha = lumen::CorrectOpacity(static_cast<Real>(a2), ratio);
      }
      rgb[0] = c[0];
      rgb[1] = c[1];
      rgb[2] = c[2];
    }
    else
    {
      Real a0;
      if (tables.IsoContour)
      {
        gradient();
        a0 = this->IsoContourOpacity(value, magnitude);
      }
      else
      {
        a0 = tables.Opacity(value);
      }
      if (!(a0 > Real(0)))
      {
        return false;
      }
      alpha = (full && !tables.IsoContour) ? static_cast<Real>(tables.CorrectedOpacity(value))
                                           : lumen::CorrectOpacity(a0, ratio);
      float c[3];
      tables.Color(value, c);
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

  // The label field's classification (lumenLabelField.h): the classes of the eight voxels around
  // p weighted by their trilinear weights (or the nearest voxel's class), each classifying the
  // interpolated value with its own tables. Premultiplied, as Classify.
  bool ClassifyLabelled(const Real p[3], Real length, Real rgb[3], Real& alpha) const
  {
    const lumen::LabelField& field = *this->S.Labels;
    const auto& grid = *this->S.Grid;
    std::uint32_t classes[8];
    Real weights[8];
    int count = 0;
    bool dropped = false;
    if (field.Mode == lumen::LabelField::Lookup::Nearest)
    {
      vtkIdType at = 0;
      for (int a = 0; a < 3; ++a)
      {
        const int n =
          std::clamp(static_cast<int>(std::floor(p[a] + Real(0.5))), 0, grid.Dims[a] - 1);
        at += n * grid.Stride[a];
      }
      const std::uint32_t c = field.ClassAt(at);
      if (c == lumen::LabelField::Hidden)
      {
        return false;
      }
      classes[0] = c;
      weights[0] = Real(1);
      count = 1;
    }
    else
    {
      int base[3];
      Real f[3];
      this->Cell(p, base, f);
      const vtkIdType origin =
        base[0] * grid.Stride[0] + base[1] * grid.Stride[1] + base[2] * grid.Stride[2];
      for (int corner = 0; corner < 8; ++corner)
      {
        const int d[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
        Real w = 1;
        vtkIdType at = origin;
        for (int a = 0; a < 3; ++a)
        {
          w *= d[a] ? f[a] : Real(1) - f[a];
          at += (d[a] && base[a] + 1 < grid.Dims[a]) ? grid.Stride[a] : 0;
        }
        if (w == Real(0))
        {
          continue;
        }
        const std::uint32_t c = field.ClassAt(at);
        if (c == lumen::LabelField::Hidden)
        {
          dropped = true;
          continue;
        }
        int slot = 0;
        while (slot < count && classes[slot] != c)
        {
          ++slot;
        }
        if (slot == count)
        {
          classes[count] = c;
          weights[count++] = 0;
        }
        weights[slot] += w;
      }
      if (count == 0)
      {
        return false;
      }
      // One class over the whole stencil: its classification exactly, not up to the rounding of
      // the weights' sum.
      if (count == 1 && !dropped)
      {
        weights[0] = Real(1);
      }
    }

    const float value = grid.Sample(p, this->S.Interpolation);
    Real g[3] = { 0, 0, 0 };
    Real magnitude = 0;
    bool haveGradient = false;
    Real sum[4] = { 0, 0, 0, 0 };
    for (int i = 0; i < count; ++i)
    {
      const lumen::LabelClass& c = field.Classes[classes[i]];
      const lumen::Classifier& tables = *c.Tables;
      const Real a0 = tables.Opacity(value);
      if (!(a0 > Real(0)))
      {
        continue;
      }
      const Real unit = static_cast<Real>(tables.GetUnitDistance());
      const Real step = this->Step;
      Real a = std::abs(length - step) <= Real(1e-4) * step
        ? static_cast<Real>(tables.CorrectedOpacity(value))
        : lumen::CorrectOpacity(a0, length / unit);
      float colour[3];
      tables.Color(value, colour);
      Real shaded[3] = { colour[0], colour[1], colour[2] };
      if (c.Gradient)
      {
        if (!haveGradient)
        {
          this->WorldGradient(p, value, g, magnitude);
          haveGradient = true;
        }
        a *= static_cast<Real>(tables.GradientFactor(static_cast<float>(magnitude)));
        if (c.Shade)
        {
          this->Shade(shaded, g, magnitude);
        }
      }
      const Real wa = weights[i] * a;
      sum[0] += wa * shaded[0];
      sum[1] += wa * shaded[1];
      sum[2] += wa * shaded[2];
      sum[3] += wa;
    }
    rgb[0] = sum[0];
    rgb[1] = sum[1];
    rgb[2] = sum[2];
    alpha = sum[3];
    return alpha > Real(0);
  }

  // Pre-classification: classify the eight voxels around p, then interpolate their
  // premultiplied colours and opacities trilinearly. Returns the un-premultiplied colour.
  bool PreClassified(const Real p[3], bool full, Real ratio, Real rgb[3], Real& alpha) const
  {
    const auto& grid = *this->S.Grid;
    const auto& tables = *this->S.Tables;
    int base[3];
    Real f[3];
    this->Cell(p, base, f);
    Real sum[4] = { 0, 0, 0, 0 };
    for (int corner = 0; corner < 8; ++corner)
    {
      const int di = corner & 1, dj = (corner >> 1) & 1, dk = (corner >> 2) & 1;
      const Real w =
        (di ? f[0] : Real(1) - f[0]) * (dj ? f[1] : Real(1) - f[1]) * (dk ? f[2] : Real(1) - f[2]);
      if (w == Real(0))
      {
        continue;
      }
      const float v = grid.At(base[0] + di, base[1] + dj, base[2] + dk);
      const Real a = full ? static_cast<Real>(tables.CorrectedOpacity(v))
                          : lumen::CorrectOpacity(static_cast<Real>(tables.Opacity(v)), ratio);
      if (a > Real(0))
      {
        float c[3];
        tables.Color(v, c);
        sum[0] += w * a * c[0];
        sum[1] += w * a * c[1];
        sum[2] += w * a * c[2];
        sum[3] += w * a;
      }
    }
    if (!(sum[3] > Real(0)))
    {
      return false;
    }
    alpha = sum[3];
    rgb[0] = sum[0] / alpha;
    rgb[1] = sum[1] / alpha;
    rgb[2] = sum[2] / alpha;
    return true;
  }

  // Whether the sample at p lies in an empty region, and that region's blocks [lo, hi).
  bool EmptyRegion(const Real p[3], int lo[3], int hi[3]) const
  {
    return this->S.EmptySpace && this->S.EmptySpace->EmptyRegion(p, lo, hi);
  }

  void Composite(Real rgba[4]) const
  {
    const long long n = this->Segments();
    const Real stop = static_cast<Real>(this->S.TerminationOpacity);
    if (this->S.BackToFront)
    {
      for (long long k = n - 1; k >= 0; --k)
      {
        Real s, e, p[3], rgb[3], a;
        this->Segment(k, s, e);
        this->At(Real(0.5) * (s + e), p);
        if (e > s && this->Classify(p, e - s, rgb, a))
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
    this->VisitFrontToBack([&](const Real rgb[3], Real a) { return Over(rgba, rgb, a, stop); });
  }

  // Front-to-back "over": C' += (1 − A')·Cᵢ, A' += (1 − A')·αᵢ; false once A' reaches `stop`.
  static bool Over(Real rgba[4], const Real rgb[3], Real a, Real stop)
  {
    const Real transparency = Real(1) - rgba[3];
    rgba[0] += transparency * rgb[0];
    rgba[1] += transparency * rgb[1];
    rgba[2] += transparency * rgb[2];
    rgba[3] += transparency * a;
    return rgba[3] < stop;
  }

  void Additive(Real rgba[4]) const
  {
    this->VisitFrontToBack(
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

  // Pre-integrated Advance: segment k [s, e] is classified by the table entry of (f(s), f(e)).
  // It is skipped when it lies wholly inside an empty region: every value the field takes there
  // is transparent, and so, by the intermediate values along the ray, is every value between
  // f(s) and f(e). The segments that end inside the region found at s are skipped together.
  template <typename Visit>
  LUMEN_ALWAYS_INLINE bool AdvancePreintegrated(Cursor& c, Visit&& visit) const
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
    if (std::abs(length - this->Step) > Real(1e-4) * this->Step)
    {
      // The first and last segments are shorter than the table's slab: its opacity corrected for
      // the length, its colour kept.
      a = lumen::CorrectOpacity(a, length / this->Step);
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
        lumen::EmptySpaceMap::Region(b, 0, lo, hi);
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

  // Maximum, minimum or average of the values along the ray, classified afterwards.
  void Projection(Real rgba[4]) const
  {
    const long long n = this->Segments();
    const BlendMode mode = this->S.Blend;
    Real best = mode == BlendMode::MinimumIntensity ? std::numeric_limits<Real>::max()
                                                    : std::numeric_limits<Real>::lowest();
    Real sum = 0, weight = 0;
    bool any = false;
    for (long long k = 0; k < n; ++k)
    {
      Real s, e, p[3];
      this->Segment(k, s, e);
      if (!(e > s))
      {
        continue;
      }
      this->At(Real(0.5) * (s + e), p);
      const Real v = this->S.Grid->Sample(p, this->S.Interpolation);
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
    const float value =
      static_cast<float>(mode == BlendMode::AverageIntensity ? sum / weight : best);
    float c[3];
    this->S.Tables->Color(value, c);
    const Real a = this->S.Tables->Opacity(value);
    rgba[0] = a * c[0];
    rgba[1] = a * c[1];
    rgba[2] = a * c[2];
    rgba[3] = a;
  }

  void IsoSurface(Real rgba[4]) const
  {
    const long long n = this->Segments();
    const Real iso = static_cast<Real>(this->S.IsoValue);
    Real previousT = 0, previous = 0;
    bool havePrevious = false;
    for (long long k = 0; k < n;)
    {
      Real s, e, p[3];
      this->Segment(k, s, e);
      const Real t = Real(0.5) * (s + e);
      this->At(t, p);
      int lo[3], hi[3];
      const bool empty = this->EmptyRegion(p, lo, hi);
      const Real v = this->S.Grid->Sample(p, this->S.Interpolation);
      if (havePrevious && (previous - iso) * (v - iso) <= Real(0) && previous != v)
      {
        this->Hit(previousT, previous, t, rgba);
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
        const long long next = this->SkipRegion(lo, hi, k);
        if (next - 1 > k && next - 1 < n)
        {
          this->Segment(next - 1, s, e);
          previousT = Real(0.5) * (s + e);
          this->At(previousT, p);
          previous = this->S.Grid->Sample(p, this->S.Interpolation);
        }
        k = next;
        continue;
      }
      ++k;
    }
  }

  // Bisection between two samples that straddle the iso-value, to 1/100 voxel, then the shaded
  // surface colour of the transfer function at the iso-value.
  void Hit(Real t0, Real v0, Real t1, Real rgba[4]) const
  {
    const Real iso = static_cast<Real>(this->S.IsoValue);
    const Real speed = std::sqrt(this->R.Direction[0] * this->R.Direction[0] +
      this->R.Direction[1] * this->R.Direction[1] + this->R.Direction[2] * this->R.Direction[2]);
    Real p[3];
    for (int i = 0; i < 60 && (t1 - t0) * speed > Real(0.01); ++i)
    {
      const Real tm = Real(0.5) * (t0 + t1);
      this->At(tm, p);
      const Real vm = this->S.Grid->Sample(p, this->S.Interpolation);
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
    this->At(Real(0.5) * (t0 + t1), p);
    const auto& tables = *this->S.Tables;
    float c[3];
    tables.Color(this->S.IsoValue, c);
    Real rgb[3] = { c[0], c[1], c[2] };
    const Real a = tables.Opacity(this->S.IsoValue);
    if (this->S.Shade)
    {
      Real g[3], magnitude;
      this->WorldGradient(p, this->S.Grid->Sample(p, this->S.Interpolation), g, magnitude);
      this->Shade(rgb, g, magnitude);
    }
    rgba[0] = a * rgb[0];
    rgba[1] = a * rgb[1];
    rgba[2] = a * rgb[2];
    rgba[3] = a;
  }
};
}

namespace
{
template <typename Real>
void Finish(Real rgba[4])
{
  for (int c = 0; c < 4; ++c)
  {
    rgba[c] = std::isfinite(rgba[c]) ? std::clamp(rgba[c], Real(0), Real(1)) : Real(0);
  }
}
}

namespace
{
template <typename Real, bool Labelled>
void WalkRay(const lumen::IntegrationSetup& setup, const lumen::IndexRay<Real>& ray, Real rgba[4])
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
      walker.Composite(rgba);
      break;
    case BlendMode::Additive:
      walker.Additive(rgba);
      break;
    case BlendMode::MaximumIntensity:
    case BlendMode::MinimumIntensity:
    case BlendMode::AverageIntensity:
      walker.Projection(rgba);
      break;
    case BlendMode::IsoSurface:
      walker.IsoSurface(rgba);
      break;
  }
  Finish(rgba);
}

// How many rays WalkRays interleaves (measured: 8 is no faster).
constexpr int InterleavedRays = 4;

template <typename Real, bool Labelled>
void WalkRays(const lumen::IntegrationSetup& setup, const lumen::IndexRay<Real>* rays, int count,
  Real (*rgba)[4])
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
    Finish(rgba[i]);
  }
}

}

#if defined(__AVX2__) && defined(__FMA__)
namespace
{
// Front-to-back composite of a bundle of float rays in SIMD lanes (AVX2), one ray per lane and
// eight lanes to a walk: each step moves every lane one segment, with the segment's midpoint and
// length, the empty-space test, the trilinear value, its classification, the gradient's
// transform and magnitude, the gradient opacity, Blinn-Phong shading and the compositing as
// eight-wide vector operations (gathers for the voxels, the block distances and the tables) and
// no branch on the data. A lane whose ray ends takes the bundle's next ray. The walk visits the
// segments RayWalker::Advance visits and classifies them as RayWalker::Classify does, so each
// ray's result is IntegrateRay's up to the rounding of fused multiply-adds (tested). Lane by lane
// remain: the opacity correction of segments shorter than Δs (the first and the last), the
// lattice reads of the gradients, and, through the ray's scalar walker, rays of 2³⁰ segments or
// more and the gradients of scenes without a lattice or with a fractional specular power.
struct LaneWalk
{
  using Walker = RayWalker<float, false>;
  static constexpr int Lanes = 8;

  // Whether the lanes take this setup (IntegrateRays has already picked front-to-back
  // composite): post-classified trilinear sampling of 1D tables without Levoy's contours, on a
  // grid whose x stride is 1, at least two voxels along x and fewer than 2³¹ voxels.
  static bool Applies(const lumen::IntegrationSetup& s)
  {
    const lumen::VolumeGrid& g = *s.Grid;
    const double voxels = static_cast<double>(g.Dims[0]) * g.Dims[1] * g.Dims[2];
    return !s.Labels && !s.PreIntegrated && !s.PreClassification &&
      s.Interpolation == lumen::SampleInterpolation::Linear && !s.Tables->Uses2D() &&
      !s.Tables->IsoContour && g.Stride[0] == 1 && g.Dims[0] >= 2 && voxels < 2147483647.0 &&
      (g.Compact || g.Data) && (!s.EmptySpace || lumen::EmptySpaceMap::BlockSize == 4);
  }

  // The rays of a bundle, handed to the lanes of several walks in turn.
  struct Queue
  {
    const lumen::IndexRay<float>* Rays;
    int Count;
    float (*Out)[4];
    int Next = 0;
  };

  LaneWalk(const lumen::IntegrationSetup& setup, Queue& queue)
    : S(setup)
    , Rays(queue)
    , Gradient(setup.NeedsGradient())
    , StopOpacity(static_cast<float>(setup.TerminationOpacity))
    , Tables(setup.Tables->View())
    , Power(WholeSpecularPower(setup.SpecularPower))
    , VectorGradient(setup.Grid->HasLattice() && (!setup.Shade || this->Power >= 0))
  {
    for (int l = 0; l < Lanes; ++l)
    {
      this->Ray[l] = -1;
      this->Fill(l);
    }
  }

  // Walks the bundle's rays in two sets of lanes, stepped alternately: each step is one chain of
  // dependent operations (segment, block, region exit, next segment), and the processor overlaps
  // the two sets' chains.
  static void Run(const lumen::IntegrationSetup& setup, const lumen::IndexRay<float>* rays,
    int count, float (*rgba)[4])
  {
    Queue queue{ rays, count, rgba };
    LaneWalk first(setup, queue), second(setup, queue);
    bool running = true;
    while (running)
    {
      running = false;
      if (first.AnyLive())
      {
        first.Step();
        running = true;
      }
      if (second.AnyLive())
      {
        second.Step();
        running = true;
      }
    }
  }

private:
  const lumen::IntegrationSetup& S;
  Queue& Rays;
  const bool Gradient;
  const float StopOpacity;
  const lumen::Classifier::TableView Tables;
  const int Power; // WholeSpecularPower
  // Whether the lanes take the gradients (from the lattice), the gradient opacity and the shading
  // of their visible samples too (with a whole specular power, raised by squaring as
  // RayWalker::SpecularPower), or hand those samples to the scalar walker.
  const bool VectorGradient;

  // Per lane: its ray (−1: none), the scalar walker and cursor of that ray, and the walk's
  // state as the vector step reads it.
  int Ray[Lanes];
  alignas(Walker) unsigned char Storage[Lanes][sizeof(Walker)];
  Walker* Walkers[Lanes] = {};
  Walker::Cursor Cursors[Lanes];
  alignas(32) std::int32_t K[Lanes];    // the next segment
  alignas(32) std::int32_t Last[Lanes]; // N − 1, the last segment
  alignas(32) float Middle[Lanes], Stop[Lanes], Enter[Lanes], Exit[Lanes], VisibleExit[Lanes];
  alignas(32) float Jitter[Lanes];
  alignas(32) float Origin[3][Lanes], Direction[3][Lanes], View[3][Lanes];
  alignas(32) float BlockScale[3][Lanes], BlockOffset[3][Lanes];
  alignas(32) std::int32_t Ascending[3][Lanes]; // all ones where the ray ascends the axis
  alignas(32) float Colour[4][Lanes];           // premultiplied RGBA composited so far

  bool AnyLive() const
  {
    for (const int r : this->Ray)
    {
      if (r >= 0)
      {
        return true;
      }
    }
    return false;
  }

  auto Visitor(int l)
  {
    return [this, l](const float rgb[3], float a)
    {
      float rgba[4] = { this->Colour[0][l], this->Colour[1][l], this->Colour[2][l],
        this->Colour[3][l] };
      const bool more = Walker::Over(rgba, rgb, a, this->StopOpacity);
      for (int c = 0; c < 4; ++c)
      {
        this->Colour[c][l] = rgba[c];
      }
      return more;
    };
  }

  // Gives lane l the bundle's next ray that has segments to walk, finishing on the way those
  // that have none and walking those of 2³⁰ segments or more with their scalar walker; none
  // left: the lane is idle.
  void Fill(int l)
  {
    this->Ray[l] = -1;
    while (this->Rays.Next < this->Rays.Count)
    {
      const int r = this->Rays.Next++;
      float* out = this->Rays.Out[r];
      out[0] = out[1] = out[2] = out[3] = 0.f;
      const lumen::IndexRay<float>& ray = this->Rays.Rays[r];
      if (!(ray.Exit > ray.Enter))
      {
        continue;
      }
      if (this->Walkers[l])
      {
        this->Walkers[l]->~Walker();
      }
      this->Walkers[l] = new (this->Storage[l]) Walker(this->S, ray);
      Walker& w = *this->Walkers[l];
      Walker::Cursor& c = this->Cursors[l];
      w.Begin(c);
      for (int ch = 0; ch < 4; ++ch)
      {
        this->Colour[ch][l] = 0.f;
      }
      if (c.N >= (1LL << 30) || c.K >= c.N)
      {
        // Too many segments for the lanes' 32-bit counters: the scalar walk.
        while (w.Advance(c, this->Visitor(l)))
        {
        }
        this->Finish(l, r);
        continue;
      }
      this->Ray[l] = r;
      this->K[l] = static_cast<std::int32_t>(c.K);
      this->Last[l] = static_cast<std::int32_t>(c.N - 1);
      this->Middle[l] = c.Middle;
      this->Stop[l] = c.Stop;
      this->Enter[l] = ray.Enter;
      this->Exit[l] = ray.Exit;
      this->VisibleExit[l] = ray.VisibleExit;
      this->Jitter[l] = ray.Jitter;
      for (int a = 0; a < 3; ++a)
      {
        this->Origin[a][l] = ray.Origin[a];
        this->Direction[a][l] = ray.Direction[a];
        this->View[a][l] = ray.ViewDir[a];
        this->BlockScale[a][l] = w.BlockScale[a];
        this->BlockOffset[a][l] = w.BlockOffset[a];
        this->Ascending[a][l] = w.Ascending[a] ? -1 : 0;
      }
      return;
    }
    // An idle lane samples voxel 0, harmlessly, and its results are not used.
    for (int a = 0; a < 3; ++a)
    {
      this->Origin[a][l] = this->Direction[a][l] = this->View[a][l] = 0.f;
      this->BlockScale[a][l] = this->BlockOffset[a][l] = 0.f;
      this->Ascending[a][l] = 0;
    }
    this->Middle[l] = this->Stop[l] = this->Enter[l] = this->Jitter[l] = 0.f;
    this->Exit[l] = this->VisibleExit[l] = 0.f;
    this->K[l] = 0;
    this->Last[l] = 1;
  }

  // Ray r's result from lane l, finite and clamped (::Finish).
  void Finish(int l, int r)
  {
    float* out = this->Rays.Out[r];
    for (int c = 0; c < 4; ++c)
    {
      out[c] = this->Colour[c][l];
    }
    ::Finish(out);
  }

  // Lane l's ray is done: its result out, the next ray in.
  void Leave(int l)
  {
    this->Finish(l, this->Ray[l]);
    this->Fill(l);
  }

  static __m256 Load(const float* v) { return _mm256_load_ps(v); }
  static __m256i Load(const std::int32_t* v)
  {
    return _mm256_load_si256(reinterpret_cast<const __m256i*>(v));
  }

  // The entries of eight table positions x, clamped to [0, last] (NaN reads as 0): i, j =
  // min(i + 1, last) and the weight f of j.
  static void Entries(__m256 x, int last, __m256i& i, __m256i& j, __m256& f)
  {
    x = _mm256_max_ps(x, _mm256_setzero_ps());
    x = _mm256_min_ps(x, _mm256_set1_ps(static_cast<float>(last)));
    i = _mm256_cvttps_epi32(x);
    j = _mm256_min_epi32(_mm256_add_epi32(i, _mm256_set1_epi32(1)), _mm256_set1_epi32(last));
    f = _mm256_sub_ps(x, _mm256_cvtepi32_ps(i));
  }

  // Classifier::Position of eight values, as entries.
  void Position(__m256 value, __m256i& i, __m256i& j, __m256& f) const
  {
    const lumen::Classifier::TableView& t = this->Tables;
    Entries(_mm256_mul_ps(_mm256_sub_ps(value, _mm256_set1_ps(t.Minimum)), _mm256_set1_ps(t.Scale)),
      t.LastEntry, i, j, f);
  }

  static __m256 Lookup(const float* table, __m256i i, __m256i j, __m256 f, int stride = 1)
  {
    if (stride != 1)
    {
      i = _mm256_mullo_epi32(i, _mm256_set1_epi32(stride));
      j = _mm256_mullo_epi32(j, _mm256_set1_epi32(stride));
    }
    const __m256 a = _mm256_i32gather_ps(table, i, 4);
    const __m256 b = _mm256_i32gather_ps(table, j, 4);
    return _mm256_fmadd_ps(f, _mm256_sub_ps(b, a), a);
  }

  // The trilinear value at eight index positions (VolumeGrid::TrilinearOf, eight at once).
  __m256 Trilinear(const __m256 p[3]) const
  {
    const lumen::VolumeGrid& g = *this->S.Grid;
    __m256i base[3];
    __m256 f[3];
    for (int a = 0; a < 3; ++a)
    {
      __m256 x = _mm256_max_ps(p[a], _mm256_setzero_ps());
      x = _mm256_min_ps(x, _mm256_set1_ps(static_cast<float>(g.Dims[a] - 1)));
      base[a] =
        _mm256_min_epi32(_mm256_cvttps_epi32(x), _mm256_set1_epi32(std::max(g.Dims[a] - 2, 0)));
      f[a] = _mm256_sub_ps(x, _mm256_cvtepi32_ps(base[a]));
    }
    const __m256i at = _mm256_add_epi32(base[0],
      _mm256_add_epi32(
        _mm256_mullo_epi32(base[1], _mm256_set1_epi32(static_cast<int>(g.Stride[1]))),
        _mm256_mullo_epi32(base[2], _mm256_set1_epi32(static_cast<int>(g.Stride[2])))));
    const int dj = g.Dims[1] > 1 ? static_cast<int>(g.Stride[1]) : 0;
    const int dk = g.Dims[2] > 1 ? static_cast<int>(g.Stride[2]) : 0;
    const __m256i corner[4] = { at, _mm256_add_epi32(at, _mm256_set1_epi32(dj)),
      _mm256_add_epi32(at, _mm256_set1_epi32(dk)),
      _mm256_add_epi32(at, _mm256_set1_epi32(dj + dk)) };
    __m256 c[4]; // along x, at (j, k) = (0, 0), (1, 0), (0, 1), (1, 1)
    for (int q = 0; q < 4; ++q)
    {
      __m256 v0, v1;
      if (g.Compact)
      {
        // Both x-neighbours in one 32-bit read (x stride 1; base x is at most Dims[0] − 2).
        const __m256i pair =
          _mm256_i32gather_epi32(reinterpret_cast<const int*>(g.Compact), corner[q], 2);
        v0 = _mm256_cvtepi32_ps(_mm256_and_si256(pair, _mm256_set1_epi32(0xFFFF)));
        v1 = _mm256_cvtepi32_ps(_mm256_srli_epi32(pair, 16));
      }
      else
      {
        v0 = _mm256_i32gather_ps(g.Data, corner[q], 4);
        v1 = _mm256_i32gather_ps(g.Data + 1, corner[q], 4);
      }
      c[q] = _mm256_fmadd_ps(f[0], _mm256_sub_ps(v1, v0), v0);
    }
    const __m256 c0 = _mm256_fmadd_ps(f[1], _mm256_sub_ps(c[1], c[0]), c[0]);
    const __m256 c1 = _mm256_fmadd_ps(f[1], _mm256_sub_ps(c[3], c[2]), c[2]);
    const __m256 v = _mm256_fmadd_ps(f[2], _mm256_sub_ps(c1, c0), c0);
    return g.Compact ? _mm256_add_ps(_mm256_set1_ps(g.CompactOffset), v) : v;
  }

  // The next segment of the lanes whose sample at p lies in an empty block (distance d > 0): the
  // first beyond the block's empty region (RayWalker::SkipRegion). Unlike the scalar walk, which
  // tests the samples near visible blocks one by one, the lanes always leap: a leap costs a lane
  // no more than a step.
  __m256i SkipEmpty(const __m256 p[3], __m256i k, __m256i& empty) const
  {
    const lumen::EmptySpaceMap& map = *this->S.EmptySpace;
    const int* dims = map.GetDimensions();
    const int* blocks = map.GetBlocks();
    __m256i b[3];
    for (int a = 0; a < 3; ++a)
    {
      // EmptySpaceMap::BlockAt: the nearest voxel by truncation, clamped, over the block size.
      __m256i v = _mm256_cvttps_epi32(_mm256_add_ps(p[a], _mm256_set1_ps(0.5f)));
      v = _mm256_max_epi32(v, _mm256_setzero_si256());
      v = _mm256_min_epi32(v, _mm256_set1_epi32(dims[a] - 1));
      b[a] = _mm256_srli_epi32(v, 2);
    }
    const __m256i index = _mm256_add_epi32(
      _mm256_mullo_epi32(
        _mm256_add_epi32(_mm256_mullo_epi32(b[2], _mm256_set1_epi32(blocks[1])), b[1]),
        _mm256_set1_epi32(blocks[0])),
      b[0]);
    const __m256i d = _mm256_and_si256(
      _mm256_i32gather_epi32(reinterpret_cast<const int*>(map.GetDistances()), index, 1),
      _mm256_set1_epi32(0xFF));
    empty = _mm256_cmpgt_epi32(d, _mm256_setzero_si256());
    const __m256i next = _mm256_add_epi32(k, _mm256_set1_epi32(1));
    const __m256 leap = _mm256_castsi256_ps(empty);
    if (_mm256_movemask_ps(leap) == 0)
    {
      return next;
    }
    // RayWalker::SkipRegion over the cube of blocks within d − 1 of b.
    const __m256i reach = _mm256_sub_epi32(d, _mm256_set1_epi32(1));
    __m256 exit = _mm256_set1_ps(std::numeric_limits<float>::max());
    for (int a = 0; a < 3; ++a)
    {
      const __m256i lo = _mm256_sub_epi32(b[a], reach);
      const __m256i hi = _mm256_add_epi32(_mm256_add_epi32(b[a], reach), _mm256_set1_epi32(1));
      const __m256i edge = _mm256_blendv_epi8(lo, hi, Load(this->Ascending[a]));
      exit = _mm256_min_ps(exit,
        _mm256_fmadd_ps(
          _mm256_cvtepi32_ps(edge), Load(this->BlockScale[a]), Load(this->BlockOffset[a])));
    }
    const float inverseStep = static_cast<float>(1.0 / this->S.SampleDistance);
    __m256 target = _mm256_fmadd_ps(
      _mm256_sub_ps(exit, Load(this->Enter)), _mm256_set1_ps(inverseStep), Load(this->Jitter));
    target = _mm256_ceil_ps(_mm256_sub_ps(target, _mm256_set1_ps(0.5f)));
    // Beyond the segments is as good as just past them (and stays inside int32).
    target = _mm256_min_ps(
      target, _mm256_cvtepi32_ps(_mm256_add_epi32(Load(this->Last), _mm256_set1_epi32(1))));
    const __m256i leapTo = _mm256_max_epi32(_mm256_cvttps_epi32(target), next);
    return _mm256_blendv_epi8(next, leapTo, _mm256_castps_si256(leap));
  }

  // The opacity of each visible lane's segment: the table corrected for Δs for segments Δs long
  // (up to rounding), the segment's own correction of a0 for the others, lane by lane.
  __m256 SegmentOpacity(
    __m256i i, __m256i j, __m256 f, __m256 a0, __m256 length, __m256 visible) const
  {
    const float step = static_cast<float>(this->S.SampleDistance);
    __m256 alpha = Lookup(this->Tables.Corrected, i, j, f);
    const __m256 partial = _mm256_cmp_ps(
      _mm256_andnot_ps(_mm256_set1_ps(-0.f), _mm256_sub_ps(length, _mm256_set1_ps(step))),
      _mm256_set1_ps(1e-4f * step), _CMP_GT_OQ);
    if (const int partialLanes = _mm256_movemask_ps(_mm256_and_ps(partial, visible)))
    {
      alignas(32) float corrected[Lanes], base[Lanes], segment[Lanes];
      _mm256_store_ps(corrected, alpha);
      _mm256_store_ps(base, a0);
      _mm256_store_ps(segment, length);
      const float unit = static_cast<float>(this->S.Tables->GetUnitDistance());
      for (int l = 0; l < Lanes; ++l)
      {
        if (partialLanes & (1 << l))
        {
          corrected[l] = lumen::CorrectOpacity(base[l], segment[l] / unit);
        }
      }
      alpha = _mm256_load_ps(corrected);
    }
    return alpha;
  }

  static __m256 Dot(const __m256 a[3], const __m256 b[3])
  {
    return _mm256_fmadd_ps(a[2], b[2], _mm256_fmadd_ps(a[1], b[1], _mm256_mul_ps(a[0], b[0])));
  }

  // RayWalker::WorldGradient (from the lattice, read lane by lane), the gradient-opacity factor
  // on alpha, and RayWalker::Shade on rgb, for the visible lanes.
  void GradientAndShade(const __m256 p[3], int visibleLanes, __m256& alpha, __m256 rgb[3]) const
  {
    alignas(32) float position[3][Lanes], index[3][Lanes] = {};
    for (int a = 0; a < 3; ++a)
    {
      _mm256_store_ps(position[a], p[a]);
    }
    const lumen::VolumeGrid& grid = *this->S.Grid;
    for (int l = 0; l < Lanes; ++l)
    {
      if (visibleLanes & (1 << l))
      {
        const float q[3] = { position[0][l], position[1][l], position[2][l] };
        float gi[3];
        grid.LatticeGradient(q, lumen::SampleInterpolation::Linear, gi);
        for (int a = 0; a < 3; ++a)
        {
          index[a][l] = gi[a];
        }
      }
    }
    const __m256 gi[3] = { Load(index[0]), Load(index[1]), Load(index[2]) };
    __m256 g[3];
    for (int r = 0; r < 3; ++r)
    {
      const double* m = this->S.GradientToWorld[r];
      g[r] = _mm256_fmadd_ps(_mm256_set1_ps(static_cast<float>(m[2])), gi[2],
        _mm256_fmadd_ps(_mm256_set1_ps(static_cast<float>(m[1])), gi[1],
          _mm256_mul_ps(_mm256_set1_ps(static_cast<float>(m[0])), gi[0])));
    }
    __m256 magnitude = _mm256_sqrt_ps(Dot(g, g));
    // A magnitude that is not finite (overflow) reads as no gradient.
    const __m256 finite =
      _mm256_cmp_ps(magnitude, _mm256_set1_ps(std::numeric_limits<float>::infinity()), _CMP_LT_OQ);
    magnitude = _mm256_and_ps(magnitude, finite);
    for (__m256& v : g)
    {
      v = _mm256_and_ps(v, finite);
    }
    const lumen::Classifier::TableView& t = this->Tables;
    if (t.UsesGradientOpacity)
    {
      // Classifier::GradientFactor (the magnitude is finite and not negative).
      __m256i i, j;
      __m256 f;
      Entries(
        _mm256_mul_ps(magnitude, _mm256_set1_ps(t.GradientScale)), t.GradientLastEntry, i, j, f);
      alpha = _mm256_mul_ps(alpha, Lookup(t.Gradient, i, j, f));
    }
    if (this->S.Shade)
    {
      this->Shade(rgb, g, magnitude);
    }
  }

  // RayWalker::Shade in the lanes: Blinn-Phong with the normal −∇f/|∇f| (turned to the viewer
  // when lighting is two-sided); the ambient term alone where |∇f| vanishes.
  void Shade(__m256 rgb[3], const __m256 g[3], __m256 magnitude) const
  {
    const lumen::IntegrationSetup& s = this->S;
    const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.f);
    const __m256 ka = _mm256_set1_ps(static_cast<float>(s.Ambient));
    const __m256 kd = _mm256_set1_ps(static_cast<float>(s.Diffuse));
    const float specular = static_cast<float>(s.Specular);
    const __m256 ks = _mm256_set1_ps(specular);
    __m256 out[3];
    for (int c = 0; c < 3; ++c)
    {
      out[c] = _mm256_mul_ps(ka, rgb[c]);
    }
    const __m256 normal = _mm256_cmp_ps(magnitude, _mm256_set1_ps(1e-30f), _CMP_GT_OQ);
    if (_mm256_movemask_ps(normal))
    {
      const __m256 safe = _mm256_blendv_ps(one, magnitude, normal);
      const __m256 minus = _mm256_set1_ps(-0.f);
      __m256 n[3], view[3], v[3];
      for (int a = 0; a < 3; ++a)
      {
        n[a] = _mm256_div_ps(_mm256_xor_ps(g[a], minus), safe);
        view[a] = Load(this->View[a]);
        v[a] = _mm256_xor_ps(view[a], minus);
      }
      if (s.TwoSidedLighting)
      {
        const __m256 away = _mm256_cmp_ps(Dot(n, v), zero, _CMP_LT_OQ);
        for (__m256& c : n)
        {
          c = _mm256_blendv_ps(c, _mm256_xor_ps(c, minus), away);
        }
      }
      __m256 lit[3] = { out[0], out[1], out[2] };
      const size_t lights = std::min(s.Lights.size(), lumen::IntegrationSetup::MaximumLights);
      for (size_t li = 0; li < lights; ++li)
      {
        const lumen::ShadingLight& light = s.Lights[li];
        __m256 l[3], h[3];
        for (int a = 0; a < 3; ++a)
        {
          l[a] = _mm256_set1_ps(static_cast<float>(light.Direction[a]));
          h[a] = _mm256_sub_ps(l[a], view[a]);
        }
        const __m256 ndl = _mm256_max_ps(zero, Dot(n, l));
        __m256 spec = zero;
        if (specular > 0.f)
        {
          const __m256 hl = _mm256_sqrt_ps(Dot(h, h));
          const __m256 half = _mm256_cmp_ps(hl, _mm256_set1_ps(1e-30f), _CMP_GT_OQ);
          const __m256 safeHl = _mm256_blendv_ps(one, hl, half);
          for (__m256& c : h)
          {
            c = _mm256_and_ps(_mm256_div_ps(c, safeHl), half);
          }
          __m256 x = _mm256_min_ps(_mm256_max_ps(zero, Dot(n, h)), one);
          __m256 raised = one;
          for (int e = this->Power; e > 0; e >>= 1)
          {
            if (e & 1)
            {
              raised = _mm256_mul_ps(raised, x);
            }
            x = _mm256_mul_ps(x, x);
          }
          spec = _mm256_and_ps(_mm256_mul_ps(ks, raised), half);
        }
        for (int c = 0; c < 3; ++c)
        {
          const __m256 diffuse = _mm256_mul_ps(_mm256_mul_ps(_mm256_mul_ps(kd, ndl), rgb[c]),
            _mm256_set1_ps(static_cast<float>(light.Diffuse[c])));
          lit[c] = _mm256_add_ps(lit[c],
            _mm256_fmadd_ps(spec, _mm256_set1_ps(static_cast<float>(light.Specular[c])), diffuse));
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        out[c] = _mm256_blendv_ps(out[c], lit[c], normal);
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = _mm256_min_ps(_mm256_max_ps(out[c], zero), one);
    }
  }

  void Step()
  {
    const __m256i k = Load(this->K);
    const float step = static_cast<float>(this->S.SampleDistance);
    const __m256 stepV = _mm256_set1_ps(step);
    const __m256 kf = _mm256_cvtepi32_ps(k);
    alignas(32) std::int32_t lanes[Lanes];
    for (int l = 0; l < Lanes; ++l)
    {
      lanes[l] = this->Ray[l] >= 0 ? -1 : 0;
    }
    const __m256i live = Load(lanes);
    // RayWalker::Advance's segment: inner ones at Middle + k·Δs, Δs long, and done past Stop;
    // the first and the last through RayWalker::Segment, done when they start past VisibleExit.
    const __m256i boundary = _mm256_or_si256(
      _mm256_cmpeq_epi32(k, _mm256_setzero_si256()), _mm256_cmpeq_epi32(k, Load(this->Last)));
    __m256 t = _mm256_fmadd_ps(kf, stepV, Load(this->Middle));
    __m256 length = stepV;
    __m256 past = _mm256_cmp_ps(t, Load(this->Stop), _CMP_GT_OQ);
    const int boundaryLanes =
      _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_and_si256(live, boundary)));
    if (boundaryLanes)
    {
      const __m256 enter = Load(this->Enter), jitter = Load(this->Jitter);
      const __m256 start =
        _mm256_blendv_ps(_mm256_fmadd_ps(_mm256_sub_ps(kf, jitter), stepV, enter), enter,
          _mm256_castsi256_ps(_mm256_cmpeq_epi32(k, _mm256_setzero_si256())));
      const __m256 end = _mm256_min_ps(
        _mm256_fmadd_ps(
          _mm256_sub_ps(_mm256_cvtepi32_ps(_mm256_add_epi32(k, _mm256_set1_epi32(1))), jitter),
          stepV, enter),
        Load(this->Exit));
      const __m256 b = _mm256_castsi256_ps(boundary);
      t = _mm256_blendv_ps(t, _mm256_mul_ps(_mm256_set1_ps(0.5f), _mm256_add_ps(start, end)), b);
      length = _mm256_blendv_ps(length, _mm256_sub_ps(end, start), b);
      past = _mm256_blendv_ps(past, _mm256_cmp_ps(start, Load(this->VisibleExit), _CMP_GT_OQ), b);
    }
    const __m256i pastLanes = _mm256_and_si256(live, _mm256_castps_si256(past));
    __m256 p[3];
    for (int a = 0; a < 3; ++a)
    {
      p[a] = _mm256_fmadd_ps(t, Load(this->Direction[a]), Load(this->Origin[a]));
    }
    __m256i next = _mm256_add_epi32(k, _mm256_set1_epi32(1));
    __m256i sample = _mm256_andnot_si256(pastLanes, live);
    if (this->S.EmptySpace)
    {
      __m256i empty;
      next = this->SkipEmpty(p, k, empty);
      sample = _mm256_andnot_si256(empty, sample);
    }
    sample = _mm256_and_si256(
      sample, _mm256_castps_si256(_mm256_cmp_ps(length, _mm256_setzero_ps(), _CMP_GT_OQ)));
    __m256i stopped = _mm256_setzero_si256();
    if (_mm256_movemask_ps(_mm256_castsi256_ps(sample)))
    {
      const __m256 value = this->Trilinear(p);
      __m256i i, j;
      __m256 f;
      this->Position(value, i, j, f);
      const __m256 a0 = Lookup(this->Tables.Alpha, i, j, f);
      const __m256 visible = _mm256_and_ps(
        _mm256_castsi256_ps(sample), _mm256_cmp_ps(a0, _mm256_setzero_ps(), _CMP_GT_OQ));
      const int visibleLanes = _mm256_movemask_ps(visible);
      if (visibleLanes && this->Gradient && !this->VectorGradient)
      {
        // Gradients, gradient opacity and shading by the scalar walker, lane by lane.
        alignas(32) float position[3][Lanes], segment[Lanes];
        for (int a = 0; a < 3; ++a)
        {
          _mm256_store_ps(position[a], p[a]);
        }
        _mm256_store_ps(segment, length);
        alignas(32) std::int32_t stop[Lanes] = {};
        for (int l = 0; l < Lanes; ++l)
        {
          if (visibleLanes & (1 << l))
          {
            const float q[3] = { position[0][l], position[1][l], position[2][l] };
            float rgb[3], a;
            if (this->Walkers[l]->Classify(q, segment[l], rgb, a) && !this->Visitor(l)(rgb, a))
            {
              stop[l] = -1;
            }
          }
        }
        stopped = Load(stop);
      }
      else if (visibleLanes)
      {
        // RayWalker::Classify and Over.
        __m256 alpha = this->SegmentOpacity(i, j, f, a0, length, visible);
        __m256 rgb[3];
        for (int c = 0; c < 3; ++c)
        {
          rgb[c] = Lookup(this->Tables.RGB + c, i, j, f, 3);
        }
        if (this->Gradient)
        {
          this->GradientAndShade(p, visibleLanes, alpha, rgb);
        }
        const __m256 transparency = _mm256_sub_ps(_mm256_set1_ps(1.f), Load(this->Colour[3]));
        for (int c = 0; c < 3; ++c)
        {
          const __m256 sum =
            _mm256_fmadd_ps(transparency, _mm256_mul_ps(rgb[c], alpha), Load(this->Colour[c]));
          _mm256_store_ps(this->Colour[c], _mm256_blendv_ps(Load(this->Colour[c]), sum, visible));
        }
        const __m256 opacity = _mm256_blendv_ps(Load(this->Colour[3]),
          _mm256_fmadd_ps(transparency, alpha, Load(this->Colour[3])), visible);
        _mm256_store_ps(this->Colour[3], opacity);
        stopped = _mm256_castps_si256(_mm256_and_ps(
          visible, _mm256_cmp_ps(opacity, _mm256_set1_ps(this->StopOpacity), _CMP_NLT_UQ)));
      }
    }
    _mm256_store_si256(reinterpret_cast<__m256i*>(this->K), next);
    // Lanes whose ray is done: stopped, past its visible part, or past its last segment.
    const __m256i beyond = _mm256_cmpgt_epi32(next, Load(this->Last));
    int leaving = _mm256_movemask_ps(_mm256_castsi256_ps(
      _mm256_and_si256(live, _mm256_or_si256(_mm256_or_si256(stopped, pastLanes), beyond))));
    while (leaving)
    {
      const int l = __builtin_ctz(static_cast<unsigned>(leaving));
      leaving &= leaving - 1;
      this->Leave(l);
    }
  }

public:
  ~LaneWalk()
  {
    for (Walker* w : this->Walkers)
    {
      if (w)
      {
        w->~Walker();
      }
    }
  }
};
}
#endif

template <typename Real>
void lumen::IntegrateRay(const IntegrationSetup& setup, const IndexRay<Real>& ray, Real rgba[4])
{
  if (setup.Labels)
  {
    WalkRay<Real, true>(setup, ray, rgba);
  }
  else
  {
    WalkRay<Real, false>(setup, ray, rgba);
  }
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
#if defined(__AVX2__) && defined(__FMA__)
  if constexpr (std::is_same_v<Real, float>)
  {
    if (LaneWalk::Applies(setup))
    {
      LaneWalk::Run(setup, rays, count, rgba);
      return;
    }
  }
#endif
  for (int first = 0; first < count; first += InterleavedRays)
  {
    const int n = std::min(InterleavedRays, count - first);
    if (setup.Labels)
    {
      WalkRays<Real, true>(setup, rays + first, n, rgba + first);
    }
    else
    {
      WalkRays<Real, false>(setup, rays + first, n, rgba + first);
    }
  }
}

template void lumen::IntegrateRay<float>(const IntegrationSetup&, const IndexRay<float>&, float[4]);
template void lumen::IntegrateRay<double>(
  const IntegrationSetup&, const IndexRay<double>&, double[4]);
template void lumen::IntegrateRays<float>(
  const IntegrationSetup&, const IndexRay<float>*, int, float (*)[4]);
template void lumen::IntegrateRays<double>(
  const IntegrationSetup&, const IndexRay<double>*, int, double (*)[4]);
