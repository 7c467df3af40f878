#include "lumenRayCastFrame.h"

#include "lumenVisibleFootprint.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace
{
// A deterministic per-pixel value in [0, 1) for jittering.
double PixelHash(int i, int j)
{
  std::uint64_t x = (static_cast<std::uint64_t>(i) << 32) ^ static_cast<std::uint32_t>(j);
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  x ^= x >> 31;
  return static_cast<double>(x >> 11) * 0x1.0p-53;
}

void Transform(const double m[16], const double in[4], double out[4])
{
  for (int r = 0; r < 4; ++r)
  {
    out[r] = m[4 * r] * in[0] + m[4 * r + 1] * in[1] + m[4 * r + 2] * in[2] + m[4 * r + 3] * in[3];
  }
}

}

namespace
{
// Rays gathered into bundles for lumen::IntegrateRays, each with the pixel it fills.
template <typename Real>
struct RayBundle
{
  explicit RayBundle(const lumen::IntegrationSetup& setup)
    : Setup(setup)
  {
  }

  const lumen::IntegrationSetup& Setup;
  lumen::IndexRay<Real> Rays[lumen::MaximumBundle];
  float* Pixels[lumen::MaximumBundle];
  int Count = 0;

  void Add(const lumen::IndexRay<Real>& ray, float* pixel)
  {
    this->Rays[this->Count] = ray;
    this->Pixels[this->Count] = pixel;
    if (++this->Count == lumen::MaximumBundle)
    {
      this->Flush();
    }
  }
  void Flush()
  {
    Real rgba[lumen::MaximumBundle][4];
    lumen::IntegrateRays(this->Setup, this->Rays, this->Count, rgba);
    for (int r = 0; r < this->Count; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        this->Pixels[r][c] = static_cast<float>(rgba[r][c]);
      }
    }
    this->Count = 0;
  }
};

// The rays of up to SpanRays neighbouring pixels of a row, set up together: every step is a
// loop over the pixels with no branch, in structure-of-arrays form, which the compiler
// vectorizes (the divisions and square roots of the set-up are most of a coarse frame's cost per
// ray when done one ray at a time).
constexpr int SpanRays = 16;
struct SpanSetup
{
  double Near[3][SpanRays];    // world position on the near plane
  double View[3][SpanRays];    // unit world direction
  double Length[SpanRays];     // near to far plane, or to the depth buffer's surface
  double Origin[3][SpanRays];  // index space
  double Dir[3][SpanRays];     // index space, per world unit
  double Inverse[3][SpanRays]; // 1 / Dir (0 where the ray runs parallel to the axis)
  double Enter[SpanRays], Exit[SpanRays];
  double VisibleEnter[SpanRays], VisibleExit[SpanRays];
};

// The slab test of Count rays against an index-space box, narrowing [t0, t1] (t1 < t0: missed).
// An axis a ray runs parallel to either holds it or misses it.
void ClipSpan(const SpanSetup& s, int count, const double box[3][2], double* t0, double* t1)
{
  for (int a = 0; a < 3; ++a)
  {
    const double lo = box[a][0], hi = box[a][1];
    for (int r = 0; r < count; ++r)
    {
      const double o = s.Origin[a][r];
      const double inv = s.Inverse[a][r];
      const double ta = (lo - o) * inv, tb = (hi - o) * inv;
      const bool parallel = inv == 0.0;
      const bool inside = o >= lo && o <= hi;
      const double near = parallel ? (inside ? t0[r] : 1.0) : std::min(ta, tb);
      const double far = parallel ? (inside ? t1[r] : 0.0) : std::max(ta, tb);
      t0[r] = std::max(t0[r], near);
      t1[r] = std::min(t1[r], far);
    }
  }
}

// Adds the rays of pixels [i0, i1) of row j, whose first pixel is `out`, to `bundle` (which
// fills them when it is flushed); pixels outside the covered rectangle, and those whose rays miss
// the box, stay as they are (transparent).
template <typename Real>
void CastSpan(
  const lumen::RayCastFrame& f, int j, int i0, int i1, float* out, RayBundle<Real>& bundle)
{
  if (j < f.J0 || j > f.J1)
  {
    return;
  }
  // Along a row the pixel's homogeneous near and far points are affine in its x: those of
  // pixel 0 plus i times the inverse projection's first column scaled by the pixel width 2/W.
  const double y = 2.0 * (j + 0.5) / f.Height - 1.0;
  const double x0 = 1.0 / f.Width - 1.0, dx = 2.0 / f.Width;
  double near0[4], far0[4], step[4];
  {
    const double ndcNear[4] = { x0, y, -1.0, 1.0 }, ndcFar[4] = { x0, y, 1.0, 1.0 };
    Transform(f.InverseProjection, ndcNear, near0);
    Transform(f.InverseProjection, ndcFar, far0);
    for (int r = 0; r < 4; ++r)
    {
      step[r] = f.InverseProjection[4 * r] * dx;
    }
  }
  const double* m = f.WorldToIndex;
  SpanSetup s;
  const int last = std::min(f.I1, i1 - 1);
  for (int first = std::max(f.I0, i0); first <= last; first += SpanRays)
  {
    const int count = std::min(SpanRays, last - first + 1);
    for (int r = 0; r < count; ++r)
    {
      const double i = first + r;
      const double nw = 1.0 / (near0[3] + i * step[3]);
      const double fw = 1.0 / (far0[3] + i * step[3]);
      double length2 = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        s.Near[a][r] = (near0[a] + i * step[a]) * nw;
        s.View[a][r] = (far0[a] + i * step[a]) * fw - s.Near[a][r];
        length2 += s.View[a][r] * s.View[a][r];
      }
      const double length = std::sqrt(length2);
      // A degenerate ray (zero or non-finite length) gets no direction and misses below.
      const bool valid = length > 0.0 && length < std::numeric_limits<double>::infinity();
      const double inverseLength = valid ? 1.0 / length : 0.0;
      s.Length[r] = valid ? length : -1.0;
      for (int a = 0; a < 3; ++a)
      {
        s.View[a][r] *= inverseLength;
      }
    }
    if (f.Footprint)
    {
      // A ray that meets no visible block is not cast (kept out of the loop above, which the
      // compiler vectorizes).
      for (int r = 0; r < count; ++r)
      {
        if (!f.Footprint->Covers(first + r, j))
        {
          s.Length[r] = -1.0;
        }
      }
    }
    if (f.Depth)
    {
      // Opaque geometry ends the ray at its surface (few pixels; one at a time).
      for (int r = 0; r < count; ++r)
      {
        const int i = first + r;
        const double z = f.Depth[static_cast<size_t>(j) * f.Width + i];
        if (z < 1.0 && s.Length[r] > 0.0)
        {
          double hitH[4];
          const double x = 2.0 * (i + 0.5) / f.Width - 1.0;
          const double ndcHit[4] = { x, y, 2.0 * z - 1.0, 1.0 };
          Transform(f.InverseProjection, ndcHit, hitH);
          double along = 0;
          for (int a = 0; a < 3; ++a)
          {
            along += (hitH[a] / hitH[3] - s.Near[a][r]) * s.View[a][r];
          }
          s.Length[r] = std::min(s.Length[r], along);
        }
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      const double* row = m + 4 * a;
      for (int r = 0; r < count; ++r)
      {
        s.Origin[a][r] =
          row[0] * s.Near[0][r] + row[1] * s.Near[1][r] + row[2] * s.Near[2][r] + row[3];
        const double d = row[0] * s.View[0][r] + row[1] * s.View[1][r] + row[2] * s.View[2][r];
        s.Dir[a][r] = d;
        s.Inverse[a][r] = std::abs(d) < 1e-300 ? 0.0 : 1.0 / d;
      }
    }
    for (int r = 0; r < count; ++r)
    {
      s.Enter[r] = 0.0;
      s.Exit[r] = s.Length[r];
    }
    ClipSpan(s, count, f.Box, s.Enter, s.Exit);
    if (f.HaveVisibleBox && !f.NothingVisible)
    {
      for (int r = 0; r < count; ++r)
      {
        s.VisibleEnter[r] = s.Enter[r];
        s.VisibleExit[r] = s.Exit[r];
      }
      ClipSpan(s, count, f.VisibleBox, s.VisibleEnter, s.VisibleExit);
    }

    for (int r = 0; r < count; ++r)
    {
      if (!(s.Exit[r] > s.Enter[r]))
      {
        continue; // misses the box (or degenerate): stays transparent
      }
      lumen::IndexRay<Real> ray;
      for (int a = 0; a < 3; ++a)
      {
        ray.Origin[a] = static_cast<Real>(s.Origin[a][r]);
        ray.Direction[a] = static_cast<Real>(s.Dir[a][r]);
        ray.ViewDir[a] = static_cast<Real>(s.View[a][r]);
      }
      ray.Enter = static_cast<Real>(s.Enter[r]);
      ray.Exit = static_cast<Real>(s.Exit[r]);
      ray.VisibleEnter = ray.Enter;
      ray.VisibleExit = ray.Exit;
      if (f.NothingVisible)
      {
        ray.VisibleEnter = ray.Exit;
        ray.VisibleExit = ray.Enter - Real(1);
      }
      else if (f.HaveVisibleBox)
      {
        const bool meets = s.VisibleExit[r] > s.VisibleEnter[r];
        ray.VisibleEnter = static_cast<Real>(s.VisibleEnter[r]);
        ray.VisibleExit =
          meets ? static_cast<Real>(s.VisibleExit[r]) : static_cast<Real>(s.VisibleEnter[r] - 1.0);
      }
      ray.Jitter = f.Jitter ? static_cast<Real>(PixelHash(first + r, j)) : Real(0);
      bundle.Add(ray, out + 4 * (first + r));
    }
  }
}

// Casts the rays of pixels [i0, i1) × [j0, j1) into the image `rgba`, in bundles of up to
// lumen::MaximumBundle across the rows.
template <typename Real>
void CastTile(const lumen::RayCastFrame& f, int i0, int i1, int j0, int j1, float* rgba)
{
  RayBundle<Real> bundle(f.Setup);
  for (int j = j0; j < j1; ++j)
  {
    CastSpan<Real>(f, j, i0, i1, rgba + 4 * static_cast<size_t>(j) * f.Width, bundle);
  }
  bundle.Flush();
}

}

void lumen::CoverPixels(const double indexToClip[16], const double box[3][2], RayCastFrame& f)
{
  int first[2], last[2];
  if (!lumen::ProjectedPixels(indexToClip, box, f.Width, f.Height, first, last))
  {
    f.I0 = f.J0 = 0;
    f.I1 = f.Width - 1;
    f.J1 = f.Height - 1;
    return;
  }
  f.I0 = first[0];
  f.I1 = last[0];
  f.J0 = first[1];
  f.J1 = last[1];
}

lumen::ImagePart lumen::CoveredPart(const RayCastFrame& frame)
{
  lumen::ImagePart part;
  part.X = std::max(frame.I0, 0);
  part.Y = std::max(frame.J0, 0);
  part.Width = std::max(std::min(frame.I1, frame.Width - 1) - part.X + 1, 0);
  part.Height = std::max(std::min(frame.J1, frame.Height - 1) - part.Y + 1, 0);
  return part;
}

void lumen::CastRays(const RayCastFrame& frame, float* rgba, unsigned char* bytes)
{
  // Square tiles, not rows: neighbouring rays in both image directions read the same voxels, and
  // a tile's working set stays in the core's cache. Each tile clears its own pixels (rays that
  // cannot meet the box are not cast) and, for the display, converts them while they are hot.
  // Only the covered part is tiled: no pixel outside it is cleared, cast or converted.
  const lumen::ImagePart part = CoveredPart(frame);
  if (part.Empty())
  {
    return;
  }
  constexpr int tile = 16;
  const int tilesX = (part.Width + tile - 1) / tile;
  const int tilesY = (part.Height + tile - 1) / tile;
  vtkSMPTools::For(0, static_cast<vtkIdType>(tilesX) * tilesY, 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        const int i0 = part.X + static_cast<int>(t % tilesX) * tile;
        const int j0 = part.Y + static_cast<int>(t / tilesX) * tile;
        const int i1 = std::min(i0 + tile, part.X + part.Width);
        const int j1 = std::min(j0 + tile, part.Y + part.Height);
        // A tile whose rays cannot meet a visible block is transparent without casting them.
        const bool cast = !frame.Footprint || frame.Footprint->CoversAny(i0, i1, j0, j1);
        for (int j = j0; j < j1; ++j)
        {
          float* row = rgba + 4 * static_cast<size_t>(j) * frame.Width;
          std::fill(row + 4 * i0, row + 4 * i1, 0.f);
        }
        if (cast && frame.Double)
        {
          CastTile<double>(frame, i0, i1, j0, j1, rgba);
        }
        else if (cast)
        {
          CastTile<float>(frame, i0, i1, j0, j1, rgba);
        }
        for (int j = j0; j < j1 && bytes; ++j)
        {
          // Premultiplied RGBA8, rounded to nearest; min and max (the pixels are finite) and an
          // integer conversion, which the compiler vectorizes.
          const float* in = rgba + 4 * (static_cast<size_t>(j) * frame.Width + i0);
          unsigned char* out =
            bytes + 4 * (static_cast<size_t>(j - part.Y) * part.Width + (i0 - part.X));
          for (int c = 0; c < 4 * (i1 - i0); ++c)
          {
            const float v = std::min(std::max(in[c], 0.f), 1.f);
            out[c] = static_cast<unsigned char>(static_cast<int>(v * 255.f + 0.5f));
          }
        }
      }
    });
}
