// Front-to-back composite in SIMD lanes (AVX2 and FMA builds); see lumenLaneWalk.h.
#include "lumenLaneWalk.h"

#include "lumenRayWalker.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <new>

#if LUMEN_HAVE_LANES
namespace lumen
{
namespace integrator
{
namespace
{
using simd::Float8;

// Front-to-back composite of a bundle of float rays in SIMD lanes (AVX2), one ray per lane and
// eight lanes to a walk: each step moves every lane one segment, with the segment's midpoint and
// length, the empty-space test, the trilinear value, its classification, the gradient's
// transform and magnitude, the gradient opacity, Blinn-Phong shading and the compositing as
// eight-wide vector operations (gathers for the voxels, the block distances and the tables) and
// no branch on the data. A lane whose ray ends takes the bundle's next ray. The walk visits the
// segments RayWalker::Advance visits and classifies, shades and composites them with the kernels
// RayWalker::Classify uses (lumenSampleKernels.h), in Float8, so each ray's result is
// IntegrateRay's up to the rounding of fused multiply-adds (tested). Lane by lane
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
  static bool Applies(const IntegrationSetup& s)
  {
    const VolumeGrid& g = *s.Grid;
    const double voxels = static_cast<double>(g.Dims[0]) * g.Dims[1] * g.Dims[2];
    return !s.Labels && !s.PreIntegrated && !s.PreClassification &&
      s.Interpolation == Interpolation::Linear && !s.Tables->Uses2D() && !s.Tables->IsoContour &&
      g.Stride[0] == 1 && g.Dims[0] >= 2 && voxels < 2147483647.0 && (g.Compact || g.Data) &&
      (!s.EmptySpace || EmptySpaceMap::BlockSize == 4);
  }

  // The rays of a bundle, handed to the lanes of several walks in turn.
  struct Queue
  {
    const IndexRay<float>* Rays;
    int Count;
    float (*Out)[4];
    int Next = 0;
  };

  LaneWalk(const IntegrationSetup& setup, Queue& queue)
    : S(setup)
    , Rays(queue)
    , Gradient(setup.NeedsGradient())
    , StopOpacity(static_cast<float>(setup.TerminationOpacity))
    , Tables(setup.Tables->View())
    , Surface(MaterialOf(setup))
    , VectorGradient(setup.Grid->HasLattice() && (!setup.Shade || this->Surface.WholePower >= 0))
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
  static void Run(
    const IntegrationSetup& setup, const IndexRay<float>* rays, int count, float (*rgba)[4])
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
  const IntegrationSetup& S;
  Queue& Rays;
  const bool Gradient;
  const float StopOpacity;
  const Classifier::TableView Tables;
  const kernels::Material Surface;
  // Whether the lanes take the gradients (from the lattice), the gradient opacity and the shading
  // of their visible samples too (with a whole specular power, which kernels::BlinnPhong raises
  // by squaring in the lanes), or hand those samples to the scalar walker.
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
      const IndexRay<float>& ray = this->Rays.Rays[r];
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

  // Ray r's result from lane l, finite and clamped (FinishRay).
  void Finish(int l, int r)
  {
    float* out = this->Rays.Out[r];
    for (int c = 0; c < 4; ++c)
    {
      out[c] = this->Colour[c][l];
    }
    FinishRay(out);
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

  // The trilinear value at eight index positions (VolumeGrid::TrilinearOf, eight at once).
  __m256 Trilinear(const __m256 p[3]) const
  {
    const VolumeGrid& g = *this->S.Grid;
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
    const EmptySpaceMap& map = *this->S.EmptySpace;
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

  // The lights of kernels::BlinnPhong in the lanes: the half vector of each light and lane's
  // view direction, made per sample (the lanes' rays change).
  struct LaneLights
  {
    const IntegrationSetup& S;
    const Float8* View;
    bool Ready() const { return true; }
    void Prepare() const {}
    int Count() const
    {
      return static_cast<int>(std::min(this->S.Lights.size(), IntegrationSetup::MaximumLights));
    }
    void Direction(int i, Float8 l[3]) const
    {
      for (int a = 0; a < 3; ++a)
      {
        l[a] = simd::Splat<Float8>(this->S.Lights[i].Direction[a]);
      }
    }
    simd::Mask8 Half(int i, Float8 h[3]) const
    {
      Float8 l[3];
      this->Direction(i, l);
      return kernels::HalfVector(l, this->View, h);
    }
    const ShadingLight& Colours(int i) const { return this->S.Lights[i]; }
  };

  // RayWalker::WorldGradient (from the lattice, read lane by lane), the gradient-opacity factor
  // on alpha, and the shading of rgb, for the visible lanes: the kernels of RayWalker::Classify.
  void GradientAndShade(const Float8 p[3], int visibleLanes, Float8& alpha, Float8 rgb[3]) const
  {
    alignas(32) float position[3][Lanes], index[3][Lanes] = {};
    for (int a = 0; a < 3; ++a)
    {
      p[a].Store(position[a]);
    }
    const VolumeGrid& grid = *this->S.Grid;
    for (int l = 0; l < Lanes; ++l)
    {
      if (visibleLanes & (1 << l))
      {
        const float q[3] = { position[0][l], position[1][l], position[2][l] };
        float gi[3];
        grid.LatticeGradient(q, Interpolation::Linear, gi);
        for (int a = 0; a < 3; ++a)
        {
          index[a][l] = gi[a];
        }
      }
    }
    const Float8 gi[3] = { Float8::Load(index[0]), Float8::Load(index[1]), Float8::Load(index[2]) };
    Float8 g[3];
    const Float8 magnitude = kernels::WorldGradient(this->S.GradientToWorld, gi, g);
    if (this->Tables.UsesGradientOpacity)
    {
      alpha = alpha * kernels::GradientOpacity(this->Tables, magnitude);
    }
    if (this->S.Shade)
    {
      Float8 view[3];
      for (int a = 0; a < 3; ++a)
      {
        view[a] = Float8::Load(this->View[a]);
      }
      kernels::BlinnPhong(this->Surface, LaneLights{ this->S, view }, view, rgb, g, magnitude);
    }
  }

  // RayWalker::Advance's segment k of each lane: inner ones at Middle + k·Δs, Δs long, and done
  // past Stop; the first and the last through RayWalker::Segment, done when they start past
  // VisibleExit. Gives the midpoint t and the length, returns the lanes past their visible part.
  __m256i Segments(__m256i k, __m256i live, __m256& t, __m256& length) const
  {
    const float step = static_cast<float>(this->S.SampleDistance);
    const __m256 stepV = _mm256_set1_ps(step);
    const __m256 kf = _mm256_cvtepi32_ps(k);
    const __m256i boundary = _mm256_or_si256(
      _mm256_cmpeq_epi32(k, _mm256_setzero_si256()), _mm256_cmpeq_epi32(k, Load(this->Last)));
    t = _mm256_fmadd_ps(kf, stepV, Load(this->Middle));
    length = stepV;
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
    return _mm256_and_si256(live, _mm256_castps_si256(past));
  }

  // The visible lanes' samples classified, shaded and composited by the ray's scalar walker
  // (gradients without a lattice, or a fractional specular power); returns the lanes stopped.
  __m256i ClassifyByWalkers(const __m256 p[3], __m256 length, int visibleLanes)
  {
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
    return Load(stop);
  }

  // RayWalker::Classify and Over in the lanes, for the visible lanes of the sample; returns the
  // lanes whose ray reached the termination opacity.
  __m256i ClassifyAndComposite(const __m256 p[3], __m256 length,
    const kernels::TableSample<Float8>& sample, simd::Mask8 visible)
  {
    Float8 alpha = kernels::SegmentOpacity(kernels::SampleCorrectedOpacity(this->Tables, sample),
      sample.Opacity, Float8(length), simd::Splat<Float8>(this->S.SampleDistance),
      simd::Splat<Float8>(this->S.Tables->GetUnitDistance()), visible);
    Float8 rgb[3];
    kernels::SampleColour(this->Tables, sample, rgb);
    if (this->Gradient)
    {
      const Float8 q[3] = { Float8(p[0]), Float8(p[1]), Float8(p[2]) };
      this->GradientAndShade(q, simd::Bits(visible), alpha, rgb);
    }
    Float8 before[4], after[4], premultiplied[3];
    for (int c = 0; c < 4; ++c)
    {
      before[c] = after[c] = Float8::Load(this->Colour[c]);
    }
    for (int c = 0; c < 3; ++c)
    {
      premultiplied[c] = rgb[c] * alpha;
    }
    kernels::Over(after, premultiplied, alpha);
    for (int c = 0; c < 4; ++c)
    {
      simd::Select(visible, after[c], before[c]).Store(this->Colour[c]);
    }
    const __m256 opacity = Load(this->Colour[3]);
    return _mm256_castps_si256(_mm256_and_ps(
      visible.M, _mm256_cmp_ps(opacity, _mm256_set1_ps(this->StopOpacity), _CMP_NLT_UQ)));
  }

  void Step()
  {
    const __m256i k = Load(this->K);
    alignas(32) std::int32_t lanes[Lanes];
    for (int l = 0; l < Lanes; ++l)
    {
      lanes[l] = this->Ray[l] >= 0 ? -1 : 0;
    }
    const __m256i live = Load(lanes);
    __m256 t, length;
    const __m256i pastLanes = this->Segments(k, live, t, length);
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
      const kernels::TableSample<Float8> classified =
        kernels::SampleOpacity(this->Tables, Float8(this->Trilinear(p)));
      const simd::Mask8 visible =
        simd::Mask8{ _mm256_castsi256_ps(sample) } & (classified.Opacity > simd::Splat<Float8>(0));
      const int visibleLanes = simd::Bits(visible);
      if (visibleLanes && this->Gradient && !this->VectorGradient)
      {
        stopped = this->ClassifyByWalkers(p, length, visibleLanes);
      }
      else if (visibleLanes)
      {
        stopped = this->ClassifyAndComposite(p, length, classified, visible);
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

bool WalkLanes(
  const IntegrationSetup& setup, const IndexRay<float>* rays, int count, float (*rgba)[4])
{
  if (!LaneWalk::Applies(setup))
  {
    return false;
  }
  LaneWalk::Run(setup, rays, count, rgba);
  return true;
}
}
}
#else
bool lumen::integrator::WalkLanes(
  const IntegrationSetup&, const IndexRay<float>*, int, float (*)[4])
{
  return false;
}
#endif
