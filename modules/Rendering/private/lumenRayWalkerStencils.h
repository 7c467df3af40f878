#ifndef lumenRayWalkerStencils_h
#define lumenRayWalkerStencils_h

// RayWalker's classifications over the eight voxels around a sample: the label field's classes
// (ClassifyLabelled) and pre-classification (PreClassified). Included by lumenRayWalker.h.
#include "lumenRayWalker.h"

namespace lumen
{
namespace integrator
{
// The label field's classification (lumenLabelField.h): the classes of the eight voxels around
// p weighted by their trilinear weights (or the nearest voxel's class), each classifying the
// interpolated value with its own tables. Premultiplied, as Classify.
template <typename Real, bool Labelled>
bool RayWalker<Real, Labelled>::ClassifyLabelled(
  const Real p[3], Real length, Real rgb[3], Real& alpha) const
{
  const LabelField& field = *this->S.Labels;
  const auto& grid = *this->S.Grid;
  std::uint32_t classes[8];
  Real weights[8];
  int count = 0;
  bool dropped = false;
  if (field.Mode == LabelField::Lookup::Nearest)
  {
    vtkIdType at = 0;
    for (int a = 0; a < 3; ++a)
    {
      const int n = std::clamp(static_cast<int>(std::floor(p[a] + Real(0.5))), 0, grid.Dims[a] - 1);
      at += n * grid.Stride[a];
    }
    const std::uint32_t c = field.ClassAt(at);
    if (c == LabelField::Hidden)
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
      if (c == LabelField::Hidden)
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
    const LabelClass& c = field.Classes[classes[i]];
    const Classifier& tables = *c.Tables;
    const Real a0 = tables.Opacity(value);
    if (!(a0 > Real(0)))
    {
      continue;
    }
    const Real unit = static_cast<Real>(tables.GetUnitDistance());
    const Real step = this->Step;
    Real a = !kernels::PartialSegment(length, step)
      ? static_cast<Real>(tables.CorrectedOpacity(value))
      : CorrectOpacity(a0, length / unit);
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
template <typename Real, bool Labelled>
bool RayWalker<Real, Labelled>::PreClassified(
  const Real p[3], bool full, Real ratio, Real rgb[3], Real& alpha) const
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
                        : CorrectOpacity(static_cast<Real>(tables.Opacity(v)), ratio);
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
}
}

#endif
