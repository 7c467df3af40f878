#include "lumenPreIntegration.h"

#include "lumenClassifier.h"
#include "lumenError.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
constexpr double TransmittanceStop = 1e-20; // compositing stops below this transmittance

double Clamp01(double x)
{
  return x > 0.0 ? (x < 1.0 ? x : 1.0) : 0.0; // NaN -> 0
}

// w ln w − w with w = 1 − α, ln w from log1p(−α); 0 at w = 0.
double IntegralOfLog(double alpha)
{
  if (alpha >= 1.0)
  {
    return 0.0;
  }
  const double w = 1.0 - alpha;
  return w * std::log1p(-alpha) - w;
}

// Mean of −ln(1 − α) over an interval across which α goes linearly from a0 to a1 (both in
// [0, 1]), capped at the optical depth of α = 1.
double MeanOpticalDepth(double a0, double a1)
{
  const double cap = lumen::PreIntegrationTable::MaximumOpticalDepth;
  const double w0 = 1.0 - a0, w1 = 1.0 - a1;
  const double m = 0.5 * (w0 + w1);
  if (!(m > 0.0))
  {
    return cap; // α = 1 across the whole interval
  }
  const double r = 0.5 * (w1 - w0) / m;
  double mean;
  if (std::abs(r) < 1e-3)
  {
    // −(1/2h)∫ ln(m + x) dx over [−h, h] = −ln m + r²/6 + r⁴/20 + O(r⁶).
    const double r2 = r * r;
    mean = -std::log1p(-0.5 * (a0 + a1)) + r2 * (1.0 / 6.0 + r2 / 20.0);
  }
  else
  {
    mean = -(IntegralOfLog(a1) - IntegralOfLog(a0)) / (w1 - w0);
  }
  return std::min(std::max(mean, 0.0), cap);
}

// ∫₀^δ c(u) e^(−u) du for c linear in u, minus its mid-colour part c̄·(1 − e^(−δ)), per unit
// of (c_exit − c_entry): (1 − (1 + δ)e^(−δ))/δ − (1 − e^(−δ))/2; a = 1 − e^(−δ).
double ColourSlope(double delta, double a)
{
  if (delta < 1e-2)
  {
    // −δ²/12 + δ³/24 − δ⁴/80 + δ⁵/360 − O(δ⁶/2016)
    return delta * delta *
      (-1.0 / 12.0 + delta * (1.0 / 24.0 + delta * (-1.0 / 80.0 + delta / 360.0)));
  }
  return (a - delta * (1.0 - a)) / delta - 0.5 * a;
}

std::string Number(double value)
{
  std::ostringstream s;
  s << value;
  return s.str();
}

// Throws lumen::Error naming the first argument of Build that the table cannot be built from.
void CheckBuildArguments(const lumen::Classifier& classifier, double slabLength, int resolution)
{
  using Table = lumen::PreIntegrationTable;
  if (resolution < Table::MinimumResolution || resolution > Table::MaximumResolution)
  {
    throw lumen::Error("pre-integration: resolution " + std::to_string(resolution) +
      " is outside [" + std::to_string(Table::MinimumResolution) + ", " +
      std::to_string(Table::MaximumResolution) + "]");
  }
  if (!std::isfinite(slabLength) || !(slabLength > 0.0))
  {
    throw lumen::Error(
      "pre-integration: slab length " + Number(slabLength) + " mm is not finite and positive");
  }
  if (!classifier.IsBuilt())
  {
    throw lumen::Error("pre-integration: the classifier has not been built");
  }
  if (classifier.Uses2D() || classifier.IsoContour)
  {
    throw lumen::Error("pre-integration: the classifier uses a 2D transfer function or "
                       "iso-contour opacity; the table needs a 1D transfer function");
  }
  const std::array<double, 2> range = classifier.GetRange();
  if (!std::isfinite(range[0]) || !std::isfinite(range[1]) || range[1] < range[0])
  {
    throw lumen::Error("pre-integration: the classifier's range [" + Number(range[0]) + ", " +
      Number(range[1]) + "] is not a finite interval");
  }
  const double unit = classifier.GetUnitDistance();
  if (!std::isfinite(unit) || !(unit > 0.0))
  {
    throw lumen::Error(
      "pre-integration: the classifier's unit distance " + Number(unit) + " is not positive");
  }
}

// The quadrature's value axis: (N − 1)·P intervals across the classifier's range.
struct ValueAxis
{
  ValueAxis(const std::array<double, 2>& range, int resolution)
    : Range(range)
    , N(resolution)
    , Per(lumen::PreIntegrationTable::QuadraturePerCell(resolution))
    , Intervals(static_cast<long long>(resolution - 1) * Per)
    , Span(range[1] - range[0])
  {
  }

  // The value at quadrature point g of [0, Intervals].
  double At(long long g) const
  {
    return this->Range[0] +
      this->Span * (static_cast<double>(g) / static_cast<double>(this->Intervals));
  }

  std::array<double, 2> Range;
  int N;               // table resolution
  int Per;             // quadrature intervals per table cell
  long long Intervals; // quadrature intervals in all
  double Span;         // range[1] − range[0]
};

// Step 1, quadrature: colour and opacity at each of the axis's points (rgb, 3 per point) and each
// interval's mean optical depth per Δs₀ (tau, 1 per interval).
void SampleValueAxis(const lumen::Classifier& classifier, const ValueAxis& axis,
  std::vector<double>& rgb, std::vector<double>& tau)
{
  const std::array<double, 2>& range = axis.Range;
  const long long intervals = axis.Intervals;
  const double span = axis.Span;
  // Table positions of the classifier's entries (0 for an empty range: no splits).
  const double nodeScale = span > 0.0 ? (classifier.GetTableSize() - 1) / span : 0.0;
  rgb.assign(3 * static_cast<size_t>(intervals + 1), 0.0);
  tau.assign(static_cast<size_t>(intervals), 0.0);
  std::vector<double> alpha(static_cast<size_t>(intervals + 1));
  vtkSMPTools::For(0, intervals + 1, 1024,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType g = begin; g < end; ++g)
      {
        const float value = static_cast<float>(axis.At(g));
        float c[3];
        classifier.Color(value, c);
        for (int k = 0; k < 3; ++k)
        {
          rgb[3 * g + k] = Clamp01(c[k]);
        }
        alpha[g] = Clamp01(classifier.Opacity(value));
      }
    });
  vtkSMPTools::For(0, intervals, 1024,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType g = begin; g < end; ++g)
      {
        // Split at the classifier's table entries inside the interval: α is linear between
        // them, so each piece's mean optical depth is exact.
        const double x0 = (axis.At(g) - range[0]) * nodeScale;
        const double x1 = (axis.At(g + 1) - range[0]) * nodeScale;
        double from = x0, a0 = alpha[g], sum = 0.0;
        for (double node = std::floor(x0) + 1.0; node < x1 - 1e-9; node += 1.0)
        {
          if (node - from < 1e-9)
          {
            continue;
          }
          const double a1 = Clamp01(classifier.OpacityEntry(static_cast<int>(node)));
          sum += (node - from) * ((a0 > 0.0 || a1 > 0.0) ? MeanOpticalDepth(a0, a1) : 0.0);
          from = node;
          a0 = a1;
        }
        const double a1 = alpha[g + 1];
        sum += (x1 - from) * ((a0 > 0.0 || a1 > 0.0) ? MeanOpticalDepth(a0, a1) : 0.0);
        tau[g] =
          x1 > x0 ? sum / (x1 - x0) : ((a0 > 0.0 || a1 > 0.0) ? MeanOpticalDepth(a0, a1) : 0.0);
      }
    });
}

// Step 2a, sub-cells: table cell i is cut into S_i runs of its P intervals, S_i such that no
// channel's colour varies by more than ε within a run that has extinction (S_i = 1 without), ε
// starting at ColourStep and doubled until the sub-cells fit MaximumSubCells. Returns first:
// the sub-cells of table cell i are [first[i], first[i + 1]).
std::vector<int> CutSubCells(
  const ValueAxis& axis, const std::vector<double>& rgb, const std::vector<double>& tau)
{
  using Table = lumen::PreIntegrationTable;
  const int n = axis.N;
  const int per = axis.Per;
  std::vector<double> variation(n - 1, 0.0);
  for (int i = 0; i < n - 1; ++i)
  {
    double total[3] = { 0.0, 0.0, 0.0 };
    bool absorbs = false;
    for (long long g = static_cast<long long>(i) * per; g < static_cast<long long>(i + 1) * per;
         ++g)
    {
      absorbs = absorbs || tau[g] > 0.0;
      for (int k = 0; k < 3; ++k)
      {
        total[k] += std::abs(rgb[3 * g + 3 + k] - rgb[3 * g + k]);
      }
    }
    variation[i] = absorbs ? std::max({ total[0], total[1], total[2] }) : 0.0;
  }
  std::vector<int> first(n);
  const int most = std::min(per, Table::MaximumSubCellsPerCell);
  for (double step = Table::ColourStep;; step *= 2.0)
  {
    first[0] = 0;
    for (int i = 0; i < n - 1; ++i)
    {
      const double wanted = std::ceil(variation[i] / step);
      first[i + 1] = first[i] + static_cast<int>(std::clamp(wanted, 1.0, double(most)));
    }
    if (first[n - 1] <= Table::MaximumSubCells)
    {
      break;
    }
  }
  return first;
}

// Per sub-cell j, as functions of φ ∈ [0, 1], the fraction of the sub-cell's optical depth
// reached (which maps it onto [0, 1] whatever the slab's length): its optical depth per Δs₀ for
// a slab that crosses one table cell over Δs₀, the colour's mean ∫c dφ and the slope of its
// linear fit, 12∫c·(φ − ½) dφ.
struct SubCells
{
  std::vector<int> First; // the sub-cells of table cell i: [First[i], First[i + 1])
  std::vector<double> Depth;
  std::vector<double> MeanColour;  // 3 per sub-cell
  std::vector<double> SlopeColour; // 3 per sub-cell

  int Count() const { return this->First.back(); }
};

// Step 2b: each sub-cell's optical depth and colour moments from the quadrature.
void IntegrateSubCells(const ValueAxis& axis, const std::vector<double>& rgb,
  const std::vector<double>& tau, SubCells& sub)
{
  const int n = axis.N;
  const int per = axis.Per;
  const std::vector<int>& first = sub.First;
  const int cells = sub.Count();
  std::vector<double>& depth = sub.Depth;
  std::vector<double>& meanColour = sub.MeanColour;
  std::vector<double>& slopeColour = sub.SlopeColour;
  depth.assign(cells, 0.0);
  meanColour.assign(3 * static_cast<size_t>(cells), 0.0);
  slopeColour.assign(3 * static_cast<size_t>(cells), 0.0);
  vtkSMPTools::For(0, n - 1, 4,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const int count = first[i + 1] - first[i];
        for (int r = 0; r < count; ++r)
        {
          const int j = first[i] + r;
          const long long lo = i * per + static_cast<long long>(r) * per / count;
          const long long hi = i * per + static_cast<long long>(r + 1) * per / count;
          double sum = 0.0;
          for (long long g = lo; g < hi; ++g)
          {
            sum += tau[g];
          }
          depth[j] = sum / per;
          double mean[3] = { 0.0, 0.0, 0.0 }, moment[3] = { 0.0, 0.0, 0.0 };
          if (sum > 0.0)
          {
            // Across each interval τ is taken constant, so c is linear in φ there.
            double phi = 0.0;
            for (long long g = lo; g < hi; ++g)
            {
              const double width = tau[g] / sum;
              const double centre = phi + 0.5 * width - 0.5;
              for (int k = 0; k < 3; ++k)
              {
                const double c0 = rgb[3 * g + k], c1 = rgb[3 * g + 3 + k];
                mean[k] += width * 0.5 * (c0 + c1);
                moment[k] += width * (0.5 * (c0 + c1) * centre + (c1 - c0) * width / 12.0);
              }
              phi += width;
            }
          }
          for (int k = 0; k < 3; ++k)
          {
            // Without extinction the colour has no weight.
            meanColour[3 * j + k] = std::min(std::max(mean[k], 0.0), 1.0);
            slopeColour[3 * j + k] = 12.0 * moment[k];
          }
        }
      }
    });
}

// Step 3a, the diagonal: d·τ(s) at the table value itself, i.e. exactly the opacity correction.
void FillDiagonal(const lumen::Classifier& classifier, const ValueAxis& axis,
  const std::vector<double>& rgb, double slabLength, double unit, std::vector<float>& data)
{
  const int n = axis.N;
  const int per = axis.Per;
  for (int i = 0; i < n; ++i)
  {
    const size_t g = static_cast<size_t>(i) * per;
    const double alpha = Clamp01(classifier.Opacity(static_cast<float>(axis.At(g))));
    const double opticalDepth =
      alpha >= 1.0 ? lumen::PreIntegrationTable::MaximumOpticalDepth : -std::log1p(-alpha);
    const double opacity = -std::expm1(-(slabLength / unit) * opticalDepth);
    float* e = &data[4 * (static_cast<size_t>(i) * n + i)];
    for (int k = 0; k < 3; ++k)
    {
      e[k] = static_cast<float>(rgb[3 * g + k] * opacity);
    }
    e[3] = static_cast<float>(opacity);
  }
}

// Step 3b, off the diagonal, per distance |b − f|: the slab crosses each table cell over
// d/|b − f|, so each sub-cell's opacity and colour terms are computed once for all entries of
// that distance; each entry then composites its sub-cells front to back.
void FillOffDiagonal(
  const SubCells& sub, int n, double slabLength, double unit, std::vector<float>& data)
{
  const std::vector<int>& first = sub.First;
  const int cells = sub.Count();
  const std::vector<double>& depth = sub.Depth;
  const std::vector<double>& meanColour = sub.MeanColour;
  const std::vector<double>& slopeColour = sub.SlopeColour;
  vtkSMPTools::For(1, n, 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<double> transmit(cells), forward(3 * static_cast<size_t>(cells)),
        backward(3 * static_cast<size_t>(cells));
      for (vtkIdType distance = begin; distance < end; ++distance)
      {
        const double ratio = slabLength / (static_cast<double>(distance) * unit);
        for (int j = 0; j < cells; ++j)
        {
          const double delta = ratio * depth[j];
          const double a = -std::expm1(-delta);
          const double slope = delta > 0.0 ? ColourSlope(delta, a) : 0.0;
          transmit[j] = 1.0 - a;
          for (int k = 0; k < 3; ++k)
          {
            const double mean = a * meanColour[3 * j + k];
            const double change = slope * slopeColour[3 * j + k];
            forward[3 * j + k] = mean + change;
            backward[3 * j + k] = mean - change;
          }
        }
        // Below the stop the opacity 1 − e^(−ℓ·Στ̄) ≈ 1 − t is 1 in double.
        auto store = [&](int front, int back, double t, double opticalDepth, const double c[3])
        {
          const double opacity = t < TransmittanceStop ? 1.0 : -std::expm1(-ratio * opticalDepth);
          float* e = &data[4 * (static_cast<size_t>(back) * n + front)];
          for (int k = 0; k < 3; ++k)
          {
            e[k] = static_cast<float>(std::min(std::max(c[k], 0.0), opacity));
          }
          e[3] = static_cast<float>(opacity);
        };
        for (int f = 0; f + distance < n; ++f)
        {
          const int b = f + static_cast<int>(distance);
          const int lo = first[f], hi = first[b];
          // Front f, back b: the sub-cells in increasing order.
          double t = 1.0, od = 0.0, c[3] = { 0.0, 0.0, 0.0 };
          for (int j = lo; j < hi && t >= TransmittanceStop; ++j)
          {
            const double* w = &forward[3 * j];
            c[0] += t * w[0];
            c[1] += t * w[1];
            c[2] += t * w[2];
            t *= transmit[j];
            od += depth[j];
          }
          store(f, b, t, od, c);
          // Front b, back f: the same sub-cells in decreasing order.
          t = 1.0;
          od = 0.0;
          c[0] = c[1] = c[2] = 0.0;
          for (int j = hi - 1; j >= lo && t >= TransmittanceStop; --j)
          {
            const double* w = &backward[3 * j];
            c[0] += t * w[0];
            c[1] += t * w[1];
            c[2] += t * w[2];
            t *= transmit[j];
            od += depth[j];
          }
          store(b, f, t, od, c);
        }
      }
    });
}
}

int lumen::PreIntegrationTable::QuadraturePerCell(int resolution)
{
  const int cells = std::max(resolution - 1, 1);
  return std::max(MinimumQuadraturePerCell, (MinimumQuadrature + cells - 1) / cells);
}

void lumen::PreIntegrationTable::Build(
  const Classifier& classifier, double slabLength, int resolution)
{
  CheckBuildArguments(classifier, slabLength, resolution);
  const std::array<double, 2> range = classifier.GetRange();
  const double unit = classifier.GetUnitDistance();
  const int n = resolution;
  const ValueAxis axis(range, n);

  std::vector<double> rgb, tau;
  SampleValueAxis(classifier, axis, rgb, tau);
  SubCells sub;
  sub.First = CutSubCells(axis, rgb, tau);
  IntegrateSubCells(axis, rgb, tau, sub);
  std::vector<float> data(4 * static_cast<size_t>(n) * n);
  FillDiagonal(classifier, axis, rgb, slabLength, unit, data);
  FillOffDiagonal(sub, n, slabLength, unit, data);

  const double span = axis.Span;
  this->Data = std::move(data);
  this->Resolution = n;
  this->Range = range;
  this->Minimum = static_cast<float>(range[0]);
  this->Scale = span > 0.0 ? static_cast<float>((n - 1) / span) : 0.f;
  this->LastIndex = static_cast<float>(n - 1);
}

void lumen::PreIntegrationTable::Lookup(float front, float back, float rgba[4]) const
{
  if (this->Resolution < 2 || std::isnan(front) || std::isnan(back))
  {
    rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.f;
    return;
  }
  const float x = this->Position(front), y = this->Position(back);
  const int i = std::min(static_cast<int>(x), this->Resolution - 2);
  const int j = std::min(static_cast<int>(y), this->Resolution - 2);
  const float fx = x - static_cast<float>(i), fy = y - static_cast<float>(j);
  const float* e00 = this->Entry(i, j);
  const float* e10 = this->Entry(i + 1, j);
  const float* e01 = this->Entry(i, j + 1);
  const float* e11 = this->Entry(i + 1, j + 1);
  for (int k = 0; k < 4; ++k)
  {
    const float low = e00[k] + fx * (e10[k] - e00[k]);
    const float high = e01[k] + fx * (e11[k] - e01[k]);
    rgba[k] = low + fy * (high - low);
  }
}
