#ifndef lumenPreIntegration_h
#define lumenPreIntegration_h

#include <array>
#include <cstddef>
#include <vector>

namespace lumen
{
class Classifier;

/**
 * Pre-integrated classification (Engel, Kraus and Ertl 2001): the colour and opacity of a slab
 * of length d through which the scalar varies linearly from a front value s_f to a back value
 * s_b, tabulated over (s_f, s_b) from a built Classifier's 1D tables.
 *
 * Model (emission–absorption, as the ray caster): extinction τ(s) = −ln(1 − α(s))/Δs₀ from the
 * uncorrected scalar opacity α per unit distance Δs₀ (Classifier::GetUnitDistance); α = 0 gives
 * 0, α = 1 the large but finite MaximumOpticalDepth/Δs₀ (so 1 − e^(−1000·d/Δs₀): opaque in
 * float for d ≥ 0.02·Δs₀), a NaN α counts as 0 and a NaN colour as black. For the slab
 *   opacity = 1 − exp(−∫₀ᵈ τ(s(t)) dt),
 *   colour  = ∫₀ᵈ c(s(t)) τ(s(t)) exp(−∫₀ᵗ τ) dt   (premultiplied, i.e. associated colour).
 * With s(t) linear, ∫₀ᵈ τ dt = d/(s_b − s_f)·∫ τ ds; the diagonal s_f = s_b is its limit d·τ(s_f),
 * so its opacity is exactly the opacity correction 1 − (1 − α)^(d/Δs₀) and its colour c·that.
 *
 * Algorithm. (1) Quadrature: the value axis is cut into (N − 1)·P intervals, P =
 * QuadraturePerCell(N) (at least 64 per table cell and 65536 in all); each interval is split at
 * the classifier's own table entries, between which α is linear, and each piece's ∫ −ln(1 − α)
 * is taken in closed form (∫ ln w dw = w ln w − w), so the optical depth is exact for the
 * classifier's opacity, including where α reaches 1 at a point (finite) or stays 1 (the cap).
 * (2) Sub-cells: each table cell is cut into S_i runs of its intervals, as many as keep every
 * colour channel's variation within a run below ColourStep (1/128; S_i = 1 where nothing
 * absorbs, at most MaximumSubCellsPerCell, the step doubled until all fit MaximumSubCells).
 * Per sub-cell, once: its optical depth and, as functions of φ ∈ [0, 1], the fraction of that
 * depth reached, the colour's mean ∫c dφ and linear-fit slope 12∫c·(φ − ½) dφ. (3) Slabs: a
 * slab between table indices f ≠ b crosses each table cell over d/|b − f|, so per distance
 * |b − f| each sub-cell's optical depth δ, opacity 1 − e^(−δ) (expm1) and colour term are
 * computed once; each entry then composites its sub-cells front to back ("over", in double).
 * The colour term, mean·(1 − e^(−δ)) + slope·((1 − (1 + δ)e^(−δ))/δ − (1 − e^(−δ))/2), is
 * ∫₀¹ c(φ) δ e^(−δφ) dφ exactly for c linear in φ. So: the opacity is exact (to rounding); the
 * colour is exact where it is linear in φ within each sub-cell (for instance constant, or linear
 * under constant extinction) and otherwise off by a second-order term bounded by the colour
 * variation within a sub-cell (≤ ColourStep unless a cap applies). Measured (TestPreIntegration, N
 * = 256): against 10⁵-step Riemann sums on a steep transfer function (opacity 0 → 0.95 over 4
 * values and red → green over 5 of a 1000-value range, a 0.999 spike 3 values wide) at most 1.2e-5
 * in any channel; across an α = 1 spike against 10⁷ steps at most 2.3e-5 (the sum's own error
 * there); closed forms (linear α up to 1, linear colour at constant α) within 1e-5 (float storage).
 * Compositing stops once the transmittance is below 1e-20 (an absolute error ≤ 1e-20).
 *
 * Cost: about K·N²/3 multiply-adds for K sub-cells (K = 709 for the steep function above at
 * N = 256), N·K exponentials and (N − 1)·P classifier lookups, in parallel over |b − f|
 * (vtkSMPTools). Measured with a local timer on the 2-core development machine (Release,
 * x86-64-v3, TBB, other builds running), that steep function: N = 256 in 17 to 30 ms, N = 512
 * in 67 to 112 ms, N = 1024 in 0.44 to 0.81 s. Memory: 16·N² bytes for the table, about
 * 40·(N − 1)·P bytes while building.
 *
 * Texture layout (what the GLSL side uploads and samples). GetData() is N·N texels of 4 floats
 * (R, G, B premultiplied, A), row-major with the front index fastest: the texel of front index f
 * and back index b is at float offset 4·(b·N + f), i.e. texel (x = front, y = back). Upload it
 * as glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, N, N, 0, GL_RGBA, GL_FLOAT, data) with
 * GL_LINEAR filtering and GL_CLAMP_TO_EDGE; texel (x, y) then lies at the texture coordinate
 * ((x + ½)/N, (y + ½)/N). Index i holds the value range[0] + i·(range[1] − range[0])/(N − 1), so
 * a value s maps to the continuous index p(s) = clamp((s − range[0])·(N − 1)/(range[1] −
 * range[0]), 0, N − 1) (Classifier::Position scaled to N − 1; 0 for an empty range) and to the
 * texture coordinate (p(s) + ½)/N (TextureCoordinate). Sample at
 * vec2(TextureCoordinate(s_front), TextureCoordinate(s_back)), where front is the sample nearer
 * the eye. The table holds one slab length d: rebuild it when d changes (off the diagonal an
 * entry is not a function of the diagonal's opacity correction alone).
 *
 * Limits: resolution N in [MinimumResolution, MaximumResolution] and d finite and > 0, else a
 * lumen::Error naming the parameter; the classifier must be built, its range and unit distance
 * finite, and it must classify through its 1D tables (no 2D transfer function, no Levoy
 * iso-contour opacity), else a lumen::Error. Gradient opacity is not part of the table (it
 * depends on the gradient, not on the value pair); a mapper that offers both must apply it
 * itself or refuse the combination.
 */
class PreIntegrationTable
{
public:
  static constexpr int DefaultResolution = 256;
  static constexpr int MinimumResolution = 2;
  static constexpr int MaximumResolution = 1024;
  /** Quadrature intervals across the range, at least, and per table cell, at least. */
  static constexpr int MinimumQuadrature = 65536;
  static constexpr int MinimumQuadraturePerCell = 64;
  /** The largest colour change (per channel) within one absorbing sub-cell, at first. */
  static constexpr double ColourStep = 1.0 / 128.0;
  /** Sub-cells per table cell, and in all, at most. */
  static constexpr int MaximumSubCellsPerCell = 128;
  static constexpr int MaximumSubCells = 8192;
  /** Optical depth per unit distance Δs₀ given to α = 1 (e^(−1000) is 0 in double). */
  static constexpr double MaximumOpticalDepth = 1000.0;

  /**
   * Builds the N×N table (N = resolution) for slabs of `slabLength` mm from the classifier's
   * uncorrected colour and opacity over its range. Throws lumen::Error naming the parameter for
   * a resolution outside [MinimumResolution, MaximumResolution], a slab length that is not finite
   * and positive, or a classifier that is not built, has a range or unit distance that is not
   * finite, or classifies through a 2D transfer function or Levoy's iso-contour opacity. On an
   * error the table is left as it was.
   */
  void Build(const Classifier& classifier, double slabLength, int resolution = DefaultResolution);

  /** Quadrature intervals per table cell: P = max(64, ceil(65536 / (N − 1))). */
  static int QuadraturePerCell(int resolution);

  bool IsBuilt() const { return this->Resolution > 0; }
  /** N, 0 before the first Build. */
  int GetResolution() const { return this->Resolution; }
  /** The classifier's range the table spans. */
  const std::array<double, 2>& GetRange() const { return this->Range; }
  /** N·N RGBA floats, texel (x = front, y = back) at 4·(back·N + front); see the class doc. */
  const std::vector<float>& GetData() const { return this->Data; }

  /** The RGBA entry of front index `front` and back index `back` (both in [0, N − 1]). */
  const float* Entry(int front, int back) const
  {
    return &this->Data[4 * (static_cast<std::size_t>(back) * this->Resolution + front)];
  }

  /** Continuous table index of a value, clamped to [0, N − 1]; NaN gives 0. */
  inline float Position(float value) const
  {
    const float x = (value - this->Minimum) * this->Scale;
    if (!(x > 0.f))
    {
      return 0.f;
    }
    return x > this->LastIndex ? this->LastIndex : x;
  }

  /** Texture coordinate of a value for a texture of N texels with GL_LINEAR: (p + ½)/N. */
  inline float TextureCoordinate(float value) const
  {
    return (this->Position(value) + 0.5f) / static_cast<float>(this->Resolution);
  }

  /**
   * Premultiplied RGBA of the slab from `front` to `back` (values), bilinear in the table as the
   * GPU samples it. A NaN value, or a table not built, gives transparent black.
   */
  void Lookup(float front, float back, float rgba[4]) const;

private:
  std::vector<float> Data;
  int Resolution = 0;
  std::array<double, 2> Range{ { 0.0, 0.0 } };
  float Minimum = 0.f;
  float Scale = 0.f;
  float LastIndex = 0.f;
};
}

#endif
