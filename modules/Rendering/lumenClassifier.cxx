#include "lumenClassifier.h"

#include "lumenOpacityCorrection.h"

#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace
{
// function->GetValue(x) for nondecreasing x, value for value, in O(nodes + values): GetValue
// scans the nodes from the first for every value (O(nodes × entries), seconds for a 65536-point
// function over 16-bit data), while its value at x depends only on the nodes around x and the
// function's clamping and log scale; each value is taken from a function of those nodes alone.
class IncreasingValues
{
public:
  explicit IncreasingValues(vtkPiecewiseFunction* function)
    : Function(function)
  {
    this->Nodes.resize(static_cast<size_t>(function->GetSize()));
    for (size_t i = 0; i < this->Nodes.size(); ++i)
    {
      function->GetNodeValue(static_cast<int>(i), this->Nodes[i].data());
    }
    this->Window->SetClamping(function->GetClamping());
    this->Window->SetUseLogScale(function->GetUseLogScale());
  }

  double operator()(double x)
  {
    const size_t n = this->Nodes.size();
    if (n == 0)
    {
      return this->Function->GetValue(x);
    }
    // The first node GetValue's scan stops at, and the nodes its value at x reads: that node and
    // the one before (inside), or the first or last node alone (outside).
    while (this->Next < n && x > this->Nodes[this->Next][0])
    {
      ++this->Next;
    }
    const size_t first = this->Next == 0 ? 0 : this->Next - 1;
    const size_t last = this->Next == 0 || this->Next == n ? first : this->Next;
    if (first != this->First || last != this->Last)
    {
      this->Window->RemoveAllPoints();
      for (size_t i = first; i <= last; ++i)
      {
        const auto& node = this->Nodes[i];
        this->Window->AddPoint(node[0], node[1], node[2], node[3]);
      }
      this->First = first;
      this->Last = last;
    }
    return this->Window->GetValue(x);
  }

private:
  vtkPiecewiseFunction* Function;
  std::vector<std::array<double, 4>> Nodes;
  vtkNew<vtkPiecewiseFunction> Window;
  size_t Next = 0;
  size_t First = ~size_t(0), Last = ~size_t(0);
};
}

void lumen::Classifier::Build(vtkVolumeProperty* property, const double range[2], bool integerData)
{
  this->Range = { { range[0], range[1] } };
  const double span = range[1] - range[0];
  int size = integerData ? static_cast<int>(std::min(span + 1.0, 65536.0)) : 16384;
  size = std::max(size, 2);
  if (!(span > 0.0))
  {
    size = 2;
  }
  this->RGB.assign(3 * static_cast<size_t>(size), 0.f);
  this->Alpha.assign(size, 0.f);
  this->Minimum = static_cast<float>(range[0]);
  this->Scale = span > 0.0 ? static_cast<float>((size - 1) / span) : 0.f;
  this->LastEntry = size - 1;
  this->LastIndex = static_cast<float>(size - 1);

  vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
  const bool gray = property->GetColorChannels() == 1;
  vtkColorTransferFunction* color = gray ? nullptr : property->GetRGBTransferFunction();
  vtkPiecewiseFunction* grayFunction = gray ? property->GetGrayTransferFunction() : nullptr;
  IncreasingValues opacityAt(opacity);
  for (int i = 0; i < size; ++i)
  {
    const double value = range[0] + (span > 0.0 ? span * i / (size - 1) : 0.0);
    double rgb[3];
    if (gray)
    {
      rgb[0] = rgb[1] = rgb[2] = grayFunction->GetValue(value);
    }
    else
    {
      color->GetColor(value, rgb);
    }
    for (int c = 0; c < 3; ++c)
    {
      this->RGB[3 * i + c] = static_cast<float>(std::clamp(rgb[c], 0.0, 1.0));
    }
    this->Alpha[i] = static_cast<float>(std::clamp(opacityAt(value), 0.0, 1.0));
  }
  this->VisiblePrefix.assign(size, 0);
  int count = 0;
  for (int i = 0; i < size; ++i)
  {
    count += this->Alpha[i] > 0.f;
    this->VisiblePrefix[i] = count;
  }

  this->UseGradientOpacity = !property->GetDisableGradientOpacity();
  if (this->UseGradientOpacity)
  {
    vtkPiecewiseFunction* gradient = property->GetGradientOpacity();
    double gradientRange[2];
    gradient->GetRange(gradientRange);
    // Beyond its last point a piecewise function stays constant; cover the points generously.
    const double top = std::max(gradientRange[1], 1e-6) * 2.0;
    const int n = 4096;
    this->Gradient.resize(n);
    IncreasingValues gradientAt(gradient);
    for (int i = 0; i < n; ++i)
    {
      this->Gradient[i] = static_cast<float>(std::clamp(gradientAt(top * i / (n - 1)), 0.0, 1.0));
    }
    this->GradientScale = static_cast<float>((n - 1) / top);
    this->GradientLastEntry = n - 1;
  }
  this->UnitDistance = property->GetScalarOpacityUnitDistance();
  this->Ratio = -1.0;
  this->Corrected = this->Alpha;

  vtkImageData* table = property->GetTransferFunction2D();
  this->Has2D = property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D && table &&
    table->GetNumberOfScalarComponents() == 4 && table->GetDimensions()[0] >= 2 &&
    table->GetDimensions()[1] >= 2;
  if (this->Has2D)
  {
    this->Size2D[0] = table->GetDimensions()[0];
    this->Size2D[1] = table->GetDimensions()[1];
    for (int a = 0; a < 2; ++a)
    {
      this->Origin2D[a] = static_cast<float>(table->GetOrigin()[a]);
      this->InverseSpacing2D[a] = static_cast<float>(1.0 / table->GetSpacing()[a]);
    }
    const size_t n = static_cast<size_t>(this->Size2D[0]) * this->Size2D[1];
    this->RGB2D.resize(3 * n);
    this->Alpha2D.resize(n);
    this->ColumnMax2D.assign(this->Size2D[0], 0.f);
    for (size_t t = 0; t < n; ++t)
    {
      for (int c = 0; c < 3; ++c)
      {
        this->RGB2D[3 * t + c] =
          std::clamp(table->GetPointData()->GetScalars()->GetComponent(t, c), 0.0, 1.0);
      }
      this->Alpha2D[t] = static_cast<float>(
        std::clamp(table->GetPointData()->GetScalars()->GetComponent(t, 3), 0.0, 1.0));
      float& column = this->ColumnMax2D[t % this->Size2D[0]];
      column = std::max(column, this->Alpha2D[t]);
    }
    this->Corrected2D = this->Alpha2D;
  }
}

void lumen::Classifier::CorrectFor(double ratio)
{
  if (ratio == this->Ratio)
  {
    return;
  }
  this->Ratio = ratio;
  for (size_t i = 0; i < this->Alpha2D.size(); ++i)
  {
    this->Corrected2D[i] =
      static_cast<float>(CorrectOpacity(static_cast<double>(this->Alpha2D[i]), ratio));
  }
  this->Corrected.resize(this->Alpha.size());
  for (size_t i = 0; i < this->Alpha.size(); ++i)
  {
    this->Corrected[i] =
      static_cast<float>(CorrectOpacity(static_cast<double>(this->Alpha[i]), ratio));
  }
}

bool lumen::Classifier::AnyVisible(float lo, float hi) const
{
  if (this->IsoContour)
  {
    return true; // Levoy's opacity depends on the gradient, not on the value alone
  }
  if (this->Has2D)
  {
    // Any texel of the value columns that [lo, hi] touches, whatever the gradient.
    const float x0 = (lo - this->Origin2D[0]) * this->InverseSpacing2D[0];
    const float x1 = (hi - this->Origin2D[0]) * this->InverseSpacing2D[0];
    const int a = std::max(static_cast<int>(std::floor(x0)), 0);
    const int b = std::min(static_cast<int>(std::ceil(x1)), this->Size2D[0] - 1);
    for (int i = a; i <= b; ++i)
    {
      if (this->ColumnMax2D[i] > 0.f)
      {
        return true;
      }
    }
    return false;
  }
  // Interpolated lookups at lo or hi touch the entries around them.
  const int a = std::max(static_cast<int>(std::floor(this->Position(lo))) - 1, 0);
  const int b = std::min(static_cast<int>(std::ceil(this->Position(hi))) + 1, this->LastEntry);
  return this->VisiblePrefix[b] - (a > 0 ? this->VisiblePrefix[a - 1] : 0) > 0;
}
