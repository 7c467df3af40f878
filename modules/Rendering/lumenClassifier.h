#ifndef lumenClassifier_h
#define lumenClassifier_h

#include <array>
#include <vector>

class vtkVolumeProperty;

namespace lumen
{
/** Levoy's iso-value contour opacity (the seed's formula): α_v at f_v, falling off over r·|∇f|. */
struct IsoContourOpacity
{
  bool Enabled = false;
  double Value = 0.0;   // f_v
  double Opacity = 1.0; // α_v
  double Radius = 1.0;  // r, in voxels of value change per unit gradient
};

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
    float x = (value - this->Minimum) * this->Scale;
    x = x < 0.f ? 0.f : x;
    return x > this->LastIndex ? this->LastIndex : x;
  }

  /** Colour at a value (linear in the table). */
  inline void Color(float value, float rgb[3]) const
  {
    const float x = this->Position(value);
    const int i = static_cast<int>(x);
    const int j = i < this->LastEntry ? i + 1 : i;
    const float f = x - static_cast<float>(i);
    const float* a = &this->RGB[3 * i];
    const float* b = &this->RGB[3 * j];
    rgb[0] = a[0] + f * (b[0] - a[0]);
    rgb[1] = a[1] + f * (b[1] - a[1]);
    rgb[2] = a[2] + f * (b[2] - a[2]);
  }

  /** Opacity per unit distance at a value, uncorrected. */
  inline float Opacity(float value) const { return this->Lookup(this->Alpha, value); }
  /** Opacity for the current sample distance (see CorrectFor). */
  inline float CorrectedOpacity(float value) const { return this->Lookup(this->Corrected, value); }

  /** Gradient-opacity factor at a gradient magnitude (1 when disabled). */
  inline float GradientFactor(float magnitude) const
  {
    if (!this->UseGradientOpacity)
    {
      return 1.f;
    }
    float x = magnitude * this->GradientScale;
    x = x > this->GradientLastIndex ? this->GradientLastIndex : (x < 0.f ? 0.f : x);
    const int i = static_cast<int>(x);
    const int j = i < this->GradientLastEntry ? i + 1 : i;
    const float f = x - static_cast<float>(i);
    return this->Gradient[i] + f * (this->Gradient[j] - this->Gradient[i]);
  }

  /** True when some value in [lo, hi] has non-zero opacity. */
  bool AnyVisible(float lo, float hi) const;

  bool UsesGradientOpacity() const { return this->UseGradientOpacity; }
  double GetUnitDistance() const { return this->UnitDistance; }
  const std::array<double, 2>& GetRange() const { return this->Range; }

  IsoContourOpacity IsoContour;

private:
  inline float Lookup(const std::vector<float>& table, float value) const
  {
    const float x = this->Position(value);
    const int i = static_cast<int>(x);
    const int j = i < this->LastEntry ? i + 1 : i;
    const float f = x - static_cast<float>(i);
    return table[i] + f * (table[j] - table[i]);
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
  float GradientLastIndex = 0.f;
  int GradientLastEntry = 0;
  double UnitDistance = 1.0;
  double Ratio = -1.0;
  std::array<double, 2> Range{ { 0.0, 0.0 } };
};
}

#endif
