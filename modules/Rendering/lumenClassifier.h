#ifndef lumenClassifier_h
#define lumenClassifier_h

#include "lumenPreset.h"
#include "lumenTableLookup.h"

#include <algorithm>

#include <array>
#include <optional>
#include <vector>

class vtkVolumeProperty;

namespace lumen
{
/**
 * The classification of the shared integration core: a vtkVolumeProperty's transfer functions
 * sampled into tables over the data's scalar range, looked up with linear interpolation.
 *
 * - Colour (RGB) and scalar opacity per unit distance, one entry per integer value for integer
 *   data (at most 65536 entries), 16384 entries for float data.
 * - The scalar opacity corrected for a sample distance (CorrectFor): α' = 1 − (1 − α)^(Δs/Δs₀),
 *   computed stably once per table entry, not per sample.
 * - Gradient-magnitude opacity over [0, MaximumGradient] when the property enables it.
 * - Levoy's iso-contour opacity, evaluated per sample when enabled (it needs |∇f|).
 * - A prefix count of non-transparent entries, so "is any value in [lo, hi] visible?" costs two
 *   lookups (empty-space skipping).
 * The tables are rebuilt only when the property, the range or the ratio change (see Build).
 */
class Classifier
{
public:
  /** Samples the property's transfer functions over [range[0], range[1]]. */
  void Build(vtkVolumeProperty* property, const double range[2], bool integerData);
  /** Corrects the scalar opacity table for Δs/Δs₀ = ratio (no-op when unchanged). */
  void CorrectFor(double ratio);

  /** Table position of a value, clamped to the table. */
  inline float Position(float value) const
  {
    return simd::ClampPosition((value - this->Minimum) * this->Scale, this->LastIndex);
  }

  /** Colour at a value (linear in the table). */
  inline void Color(float value, float rgb[3]) const
  {
    const kernels::TableEntry<float> e = this->Entry(value);
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = kernels::TableLookup(this->RGB.data() + c, e, 3);
    }
  }

  /** Opacity per unit distance at a value, uncorrected. */
  inline float Opacity(float value) const
  {
    return kernels::TableLookup(this->Alpha.data(), this->Entry(value));
  }
  /** Opacity for the current sample distance (see CorrectFor). */
  inline float CorrectedOpacity(float value) const
  {
    return kernels::TableLookup(this->Corrected.data(), this->Entry(value));
  }

  /** Gradient-opacity factor at a gradient magnitude (1 when disabled). */
  inline float GradientFactor(float magnitude) const
  {
    if (!this->UseGradientOpacity || this->Has2D)
    {
      return 1.f;
    }
    return kernels::ScaledLookup(
      this->Gradient.data(), magnitude, this->GradientScale, this->GradientLastEntry);
  }

  /** True when some value in [lo, hi] has non-zero opacity. */
  bool AnyVisible(float lo, float hi) const;

  /** Whether the property's TF_2D table over (value, |∇f|) classifies instead of the 1D functions.
   */
  bool Uses2D() const { return this->Has2D; }

  /**
   * Colour and opacity per unit distance from the 2D table at (value, gradient magnitude),
   * bilinear; outside the table, transparent. `corrected` picks the table corrected for Δs.
   */
  inline void Classify2D(
    float value, float magnitude, bool corrected, float rgb[3], float& alpha) const
  {
    const float x = (value - this->Origin2D[0]) * this->InverseSpacing2D[0];
    const float y = magnitude * this->InverseSpacing2D[1];
    if (!(x >= 0.f) || !(y >= 0.f) || x > static_cast<float>(this->Size2D[0] - 1) ||
      y > static_cast<float>(this->Size2D[1] - 1))
    {
      alpha = 0.f;
      return;
    }
    const int i = std::min(static_cast<int>(x), this->Size2D[0] - 2);
    const int j = std::min(static_cast<int>(y), this->Size2D[1] - 2);
    const float fx = x - static_cast<float>(i), fy = y - static_cast<float>(j);
    const float w[4] = { (1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy };
    const int index[4] = { j * this->Size2D[0] + i, j * this->Size2D[0] + i + 1,
      (j + 1) * this->Size2D[0] + i, (j + 1) * this->Size2D[0] + i + 1 };
    const std::vector<float>& a = corrected ? this->Corrected2D : this->Alpha2D;
    alpha = 0.f;
    rgb[0] = rgb[1] = rgb[2] = 0.f;
    float weight = 0.f;
    for (int c = 0; c < 4; ++c)
    {
      alpha += w[c] * a[index[c]];
      // Colour weighted by opacity, so transparent texels do not darken the edges.
      const float wa = w[c] * this->Alpha2D[index[c]];
      rgb[0] += wa * this->RGB2D[3 * index[c]];
      rgb[1] += wa * this->RGB2D[3 * index[c] + 1];
      rgb[2] += wa * this->RGB2D[3 * index[c] + 2];
      weight += wa;
    }
    if (weight > 0.f)
    {
      rgb[0] /= weight;
      rgb[1] /= weight;
      rgb[2] /= weight;
    }
  }

  /**
   * The 1D tables as raw arrays, for the sample kernels (lumenSampleKernels.h) of the scalar
   * walk and the SIMD lanes, which look them up as the methods above do (lumenTableLookup.h):
   * entry i holds the value Minimum + i / Scale, and a value's position is clamped to
   * [0, LastEntry]. RGB is interleaved, three floats per entry.
   */
  struct TableView
  {
    const float* Alpha;
    const float* Corrected;
    const float* RGB;
    float Minimum;
    float Scale;
    int LastEntry;
    /** The gradient-opacity factor over magnitude · GradientScale in [0, GradientLastEntry]. */
    bool UsesGradientOpacity;
    const float* Gradient;
    float GradientScale;
    int GradientLastEntry;
  };
  TableView View() const
  {
    return { this->Alpha.data(), this->Corrected.data(), this->RGB.data(), this->Minimum,
      this->Scale, this->LastEntry, this->UsesGradientOpacity(), this->Gradient.data(),
      this->GradientScale, this->GradientLastEntry };
  }
  /** True once Build has run (the tables exist). */
  bool IsBuilt() const { return !this->Alpha.empty(); }
  /** Entries of the 1D tables: the nodes of their linear interpolation, evenly over the range. */
  int GetTableSize() const { return static_cast<int>(this->Alpha.size()); }
  /** The uncorrected opacity of table entry `entry` (in [0, GetTableSize())). */
  float OpacityEntry(int entry) const { return this->Alpha[entry]; }
  bool UsesGradientOpacity() const { return this->UseGradientOpacity && !this->Has2D; }
  /** Entries of the gradient-opacity table; entry i holds magnitude i / GetGradientScale(). */
  int GetGradientEntries() const { return this->GradientLastEntry + 1; }
  float GetGradientScale() const { return this->GradientScale; }
  double GetUnitDistance() const { return this->UnitDistance; }
  const std::array<double, 2>& GetRange() const { return this->Range; }

  /** Levoy's iso-contour opacity (lumenPreset.h), replacing the scalar opacity when set. */
  std::optional<IsoContourSettings> IsoContour;

private:
  inline kernels::TableEntry<float> Entry(float value) const
  {
    return kernels::ValueEntry(value, this->Minimum, this->Scale, this->LastEntry);
  }

  std::vector<float> RGB;
  std::vector<float> Alpha;
  std::vector<float> Corrected;
  std::vector<int> VisiblePrefix; // entries with alpha > 0 among [0, i]
  std::vector<float> Gradient;
  float Minimum = 0.f;
  float Scale = 0.f;
  float LastIndex = 0.f;
  int LastEntry = 0;
  bool UseGradientOpacity = false;
  float GradientScale = 0.f;
  int GradientLastEntry = 0;
  double UnitDistance = 1.0;
  double Ratio = -1.0;
  std::array<double, 2> Range{ { 0.0, 0.0 } };

  bool Has2D = false;
  int Size2D[2] = { 0, 0 };
  float Origin2D[2] = { 0.f, 0.f };
  float InverseSpacing2D[2] = { 0.f, 0.f };
  std::vector<float> RGB2D;
  std::vector<float> Alpha2D;
  std::vector<float> Corrected2D;
  std::vector<float> ColumnMax2D; // the most opaque texel of each value column
};
}

#endif
