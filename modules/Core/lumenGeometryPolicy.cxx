#include "lumenGeometryPolicy.h"

#include "lumenError.h"

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>

#include <cmath>
#include <cstdio>

namespace
{
std::string Number(double v)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g", v);
  return text;
}

// The geometry under check: spacing s, direction columns d[c] (d[c][r] is element (r, c)), origin.
struct Geometry
{
  double Spacing[3];
  double Column[3][3];
  double Origin[3];
};

// Non-finite values and zero spacings: nothing to repair them from.
void RefuseNonFinite(const Geometry& g, const std::string& source)
{
  for (int a = 0; a < 3; ++a)
  {
    const std::string axis = lumen::AxisName(a);
    if (!std::isfinite(g.Spacing[a]) || g.Spacing[a] == 0.0)
    {
      throw lumen::Error(source + ": spacing along " + axis + " is " + Number(g.Spacing[a]) +
        " mm; a voxel needs a finite, non-zero size");
    }
    for (int r = 0; r < 3; ++r)
    {
      if (!std::isfinite(g.Column[a][r]))
      {
        throw lumen::Error(source + ": direction column " + axis + " holds " +
          Number(g.Column[a][r]) + "; the direction matrix must be finite");
      }
    }
    if (!std::isfinite(g.Origin[a]) || std::abs(g.Origin[a]) > lumen::GeometryLimits::MaximumOrigin)
    {
      throw lumen::Error(source + ": origin along " + axis + " is " + Number(g.Origin[a]) +
        " mm; it must be finite and within ±" + Number(lumen::GeometryLimits::MaximumOrigin) +
        " mm");
    }
  }
}

// Negative spacings and non-unit columns: exact equivalents, with a warning each.
void Repair(Geometry& g, const std::string& source, std::vector<std::string>& warnings)
{
  for (int a = 0; a < 3; ++a)
  {
    const std::string axis = lumen::AxisName(a);
    if (g.Spacing[a] < 0.0)
    {
      warnings.push_back(source + ": spacing along " + axis + " is " + Number(g.Spacing[a]) +
        " mm; taken as " + Number(-g.Spacing[a]) + " mm with direction column " + axis +
        " negated (the same voxel positions)");
      g.Spacing[a] = -g.Spacing[a];
      for (double& e : g.Column[a])
      {
        e = -e;
      }
    }
    double* d = g.Column[a];
    const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(length > 0.0) || !std::isfinite(length))
    {
      throw lumen::Error(source + ": direction column " + axis +
        " has no usable length; the voxel axes must span 3D");
    }
    if (std::abs(length - 1.0) > lumen::GeometryLimits::ColumnLengthTolerance)
    {
      warnings.push_back(source + ": direction column " + axis + " has length " + Number(length) +
        "; normalised, with spacing along " + axis + " taken as " + Number(g.Spacing[a] * length) +
        " mm (the same voxel positions)");
      g.Spacing[a] *= length;
      for (double& e : g.Column[a])
      {
        e /= length;
      }
    }
  }
}

// Nearly parallel axes and absurd sizes: no faithful repair.
void RefuseDegenerate(const Geometry& g, const std::string& source)
{
  double unit[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double* d = g.Column[c];
      unit[3 * r + c] = d[r] / std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }
  }
  const double det = vtkMatrix3x3::Determinant(unit);
  if (!(std::abs(det) >= lumen::GeometryLimits::MinimumDeterminant))
  {
    throw lumen::Error(source + ": the direction matrix is singular (determinant " + Number(det) +
      " with unit columns); the voxel axes must span 3D");
  }
  for (int a = 0; a < 3; ++a)
  {
    const double s = g.Spacing[a];
    if (s < lumen::GeometryLimits::MinimumSpacing || s > lumen::GeometryLimits::MaximumSpacing)
    {
      throw lumen::Error(source + ": spacing along " + lumen::AxisName(a) + " is " + Number(s) +
        " mm; Lumen takes spacings from " + Number(lumen::GeometryLimits::MinimumSpacing) + " to " +
        Number(lumen::GeometryLimits::MaximumSpacing) + " mm");
    }
  }
}
}

const char* lumen::AxisName(int axis)
{
  return axis == 0 ? "x" : axis == 1 ? "y" : "z";
}

std::vector<std::string> lumen::ApplyGeometryPolicy(vtkImageData* image, const std::string& source)
{
  std::vector<std::string> warnings;
  if (!image)
  {
    return warnings;
  }
  Geometry g;
  image->GetSpacing(g.Spacing);
  image->GetOrigin(g.Origin);
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      g.Column[c][r] = direction->GetElement(r, c);
    }
  }
  RefuseNonFinite(g, source);
  Repair(g, source, warnings);
  RefuseDegenerate(g, source);
  if (!warnings.empty())
  {
    vtkNew<vtkMatrix3x3> repaired;
    for (int c = 0; c < 3; ++c)
    {
      for (int r = 0; r < 3; ++r)
      {
        repaired->SetElement(r, c, g.Column[c][r]);
      }
    }
    image->SetSpacing(g.Spacing);
    image->SetDirectionMatrix(repaired);
  }
  return warnings;
}
