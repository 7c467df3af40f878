#include "lumenDICOMGeometry.h"

#include "lumenError.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace
{
using Vec = std::array<double, 3>;

double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec Cross(const Vec& a, const Vec& b)
{
  return { { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] } };
}

bool Normalize(Vec& v)
{
  const double n = std::sqrt(Dot(v, v));
  if (n < 1e-6)
    return false;
  for (double& x : v)
    x /= n;
  return true;
}

std::string Number(double v, int precision = 4)
{
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}

std::string FileName(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string FrameName(const lumen::DICOMFrame& f)
{
  return FileName(f.File) + (f.Frame > 0 ? " frame " + std::to_string(f.Frame + 1) : "");
}
}

namespace
{
// The pixel spacing and the row, column and normal directions of the first frame.
void ReadInPlaneGeometry(const lumen::DICOMFrame& first, lumen::DICOMStackGeometry& g)
{
  if (!first.InvalidPixelSpacing.empty())
  {
    // The geometry policy's rule (docs/geometry-policy.md): a size that is written but is not
    // positive and finite has no faithful repair.
    throw lumen::Error(first.File + ": PixelSpacing '" + first.InvalidPixelSpacing +
      "' is not two positive sizes; a pixel needs a finite, non-zero size");
  }
  g.RowSpacing = first.PixelSpacing[0];
  g.ColumnSpacing = first.PixelSpacing[1];
  if (!first.HasPixelSpacing)
    g.Warnings.push_back("no PixelSpacing: 1 mm pixels assumed");
  if (first.HasOrientation)
  {
    g.Row = { { first.Orientation[0], first.Orientation[1], first.Orientation[2] } };
    g.Column = { { first.Orientation[3], first.Orientation[4], first.Orientation[5] } };
    if (!Normalize(g.Row) || !Normalize(g.Column))
      throw lumen::Error(first.File + ": degenerate ImageOrientationPatient (a zero vector)");
    g.Normal = Cross(g.Row, g.Column);
    if (!Normalize(g.Normal))
      throw lumen::Error(
        first.File + ": degenerate ImageOrientationPatient (parallel row and column)");
    // Re-orthogonalise the column against the row: IOP text carries a few digits only.
    g.Column = Cross(g.Normal, g.Row);
  }
}

// A stack without positions: slices in InstanceNumber (or frame) order, evenly spaced.
void StackWithoutPositions(const lumen::DICOMSeries& series, lumen::DICOMStackGeometry& g)
{
  const auto& frames = series.Frames;
  const lumen::DICOMFrame& first = frames.front();
  std::vector<size_t> order(frames.size());
  std::iota(order.begin(), order.end(), 0);
  g.DefaultSliceSpacing = series.SpacingBetweenSlices > 0 ? series.SpacingBetweenSlices
    : series.SliceThickness > 0                           ? series.SliceThickness
                                                          : 1.0;
  if (frames.size() > 1)
  {
    std::stable_sort(order.begin(), order.end(),
      [&](size_t a, size_t b)
      {
        if (frames[a].File != frames[b].File)
          return frames[a].InstanceNumber < frames[b].InstanceNumber;
        return frames[a].Frame < frames[b].Frame;
      });
    for (size_t i = 1; i < order.size(); ++i)
    {
      const auto& a = frames[order[i - 1]];
      const auto& b = frames[order[i]];
      if (a.File != b.File && a.InstanceNumber == b.InstanceNumber)
      {
        throw lumen::Error(b.File + ": no ImagePositionPatient and the same InstanceNumber " +
          std::to_string(b.InstanceNumber) + " as " + a.File + ": the slice order is unknown");
      }
    }
    g.Warnings.push_back("no ImagePositionPatient: slices kept in " +
      std::string(series.NumberOfFiles > 1 ? "InstanceNumber" : "frame") + " order, " +
      Number(g.DefaultSliceSpacing) + " mm apart (from " +
      (series.SpacingBetweenSlices > 0 ? "SpacingBetweenSlices"
          : series.SliceThickness > 0  ? "SliceThickness"
                                       : "no attribute: assumed") +
      "), origin " + (first.HasPosition ? "from the first frame" : "0"));
  }
  if (first.HasPosition)
    g.FirstPosition = first.Position;
  g.Order = order;
  for (size_t i = 0; i < order.size(); ++i)
  {
    g.NormalPositions.push_back(static_cast<double>(i) * g.DefaultSliceSpacing);
    g.InPlaneOffsets.push_back({ { 0.0, 0.0 } });
    if (i > 0)
      g.Distances.push_back(g.DefaultSliceSpacing);
  }
}

// The frames in order along the normal (`w`: each frame's position on it), the first at each
// position kept and the others counted as duplicates.
void OrderAlongNormal(const std::vector<lumen::DICOMFrame>& frames, const std::vector<double>& w,
  lumen::DICOMStackGeometry& g)
{
  std::vector<size_t> order(frames.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&](size_t a, size_t b)
    {
      if (w[a] != w[b])
        return w[a] < w[b];
      return frames[a].InstanceNumber < frames[b].InstanceNumber;
    });
  // Duplicates: keep the first at each position.
  std::vector<std::string> duplicateNames;
  for (size_t i : order)
  {
    if (!g.Order.empty() && std::abs(w[i] - w[g.Order.back()]) < 1e-3)
    {
      ++g.Duplicates;
      if (duplicateNames.size() < 3)
        duplicateNames.push_back(
          FrameName(frames[i]) + " (same position as " + FrameName(frames[g.Order.back()]) + ")");
      continue;
    }
    g.Order.push_back(i);
  }
  if (g.Duplicates > 0)
  {
    std::string list;
    for (const auto& n : duplicateNames)
      list += (list.empty() ? "" : ", ") + n;
    g.Warnings.push_back(std::to_string(g.Duplicates) +
      " duplicate slice position(s) dropped, the first file at each position kept: " + list +
      (g.Duplicates > 3 ? ", ..." : ""));
  }
}

// Each kept slice's position along the normal and offset within the plane from the first, and
// the distances between neighbours. Returns the largest in-plane offset.
double PlaceSlices(const std::vector<lumen::DICOMFrame>& frames, const std::vector<double>& w,
  lumen::DICOMStackGeometry& g)
{
  const Vec p0 = frames[g.Order.front()].Position;
  g.FirstPosition = p0;
  double maxOffset = 0.0;
  for (size_t i : g.Order)
  {
    const auto& p = frames[i].Position;
    const Vec d{ { p[0] - p0[0], p[1] - p0[1], p[2] - p0[2] } };
    g.NormalPositions.push_back(w[i]);
    g.InPlaneOffsets.push_back({ { Dot(d, g.Row), Dot(d, g.Column) } });
    maxOffset = std::max(
      { maxOffset, std::abs(g.InPlaneOffsets.back()[0]), std::abs(g.InPlaneOffsets.back()[1]) });
  }
  for (size_t i = 1; i < g.NormalPositions.size(); ++i)
    g.Distances.push_back(g.NormalPositions[i] - g.NormalPositions[i - 1]);
  return maxOffset;
}

// Gaps of whole multiples of the median distance (missing slices) and uneven spacing.
void CheckSpacing(const std::vector<lumen::DICOMFrame>& frames, lumen::DICOMStackGeometry& g)
{
  std::vector<double> sorted = g.Distances;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double tolerance = std::max(0.01, 0.01 * median);
  std::string gaps;
  for (size_t i = 0; i < g.Distances.size(); ++i)
  {
    const double d = g.Distances[i];
    if (std::abs(d - median) > tolerance)
      g.Uneven = true;
    const double k = std::round(d / median);
    if (k >= 2 && std::abs(d - k * median) <= 0.1 * median)
    {
      g.MissingSlices += static_cast<int>(k) - 1;
      if (gaps.size() < 200)
        gaps += std::string(gaps.empty() ? "" : "; ") + Number(d) + " mm between " +
          FrameName(frames[g.Order[i]]) + " and " + FrameName(frames[g.Order[i + 1]]);
    }
  }
  if (g.MissingSlices > 0)
  {
    g.Warnings.push_back("about " + std::to_string(g.MissingSlices) +
      " missing slice(s) where the spacing is " + Number(median) + " mm: " + gaps);
  }
  if (g.Uneven)
  {
    g.Warnings.push_back("uneven slice spacing: neighbour distances from " +
      Number(sorted.front()) + " to " + Number(sorted.back()) + " mm along the slice normal");
  }
}

// A shear (gantry tilt): slice positions that move within the slice plane by more than 1% of a
// pixel.
void CheckTilt(const lumen::DICOMSeries& series, double maxOffset, lumen::DICOMStackGeometry& g)
{
  const double pixel = std::min(g.ColumnSpacing, g.RowSpacing);
  if (maxOffset > std::max(1e-3, 0.01 * pixel))
  {
    g.Tilted = true;
    const auto& last = g.InPlaneOffsets.back();
    const double shift = std::sqrt(last[0] * last[0] + last[1] * last[1]);
    const double depth = g.NormalPositions.back() - g.NormalPositions.front();
    g.TiltDegrees = std::atan2(shift, depth) * 180.0 / M_PI;
    g.Warnings.push_back("sheared stack (gantry tilt " + Number(g.TiltDegrees) + " degrees" +
      (series.GantryTilt != 0.0 ? ", GantryDetectorTilt " + Number(series.GantryTilt) : "") +
      "): slice positions move " + Number(maxOffset) + " mm within the slice plane");
  }
}
}

lumen::DICOMStackGeometry lumen::AnalyzeDICOMStack(const DICOMSeries& series)
{
  DICOMStackGeometry g;
  const auto& frames = series.Frames;
  if (frames.empty())
    throw Error("series " + series.SeriesUID + ": no frames");
  ReadInPlaneGeometry(frames.front(), g);
  g.HasPositions =
    std::all_of(frames.begin(), frames.end(), [](const DICOMFrame& f) { return f.HasPosition; });
  if (!g.HasPositions)
  {
    StackWithoutPositions(series, g);
    return g;
  }
  std::vector<double> w(frames.size());
  for (size_t i = 0; i < frames.size(); ++i)
  {
    const auto& p = frames[i].Position;
    w[i] = Dot({ { p[0], p[1], p[2] } }, g.Normal);
  }
  OrderAlongNormal(frames, w, g);
  const double maxOffset = PlaceSlices(frames, w, g);
  if (g.Distances.empty())
    return g;
  CheckSpacing(frames, g);
  CheckTilt(series, maxOffset, g);
  return g;
}

lumen::DICOMGrid lumen::ChooseDICOMGrid(const DICOMStackGeometry& g, int columns, int rows,
  const DICOMLoadOptions& options, std::vector<std::string>& warnings)
{
  DICOMGrid grid;
  const int n = static_cast<int>(g.Order.size());
  const double extent = g.NormalPositions.back() - g.NormalPositions.front();
  Vec third = g.Normal;
  double step = n > 1 ? extent / (n - 1) : (g.HasPositions ? 1.0 : g.DefaultSliceSpacing);
  grid.Dimensions = { { columns, rows, n } };
  const bool resampleUneven = g.Uneven && options.UnevenSpacing == UnevenSpacingPolicy::Resample;
  const bool resampleTilt = g.Tilted && options.ResampleTilt;
  grid.Resample = resampleUneven || resampleTilt;
  if (g.Uneven && !resampleUneven)
  {
    warnings.push_back("uneven spacing kept: slices placed " + Number(step) +
      " mm apart (the mean), so positions are off by up to the spacing differences");
  }
  if (g.Tilted && !resampleTilt)
  {
    // The sheared axis: from the first IPP to the last, per slice.
    const auto& last = g.InPlaneOffsets.back();
    for (int r = 0; r < 3; ++r)
      third[r] = (last[0] * g.Row[r] + last[1] * g.Column[r] + extent * g.Normal[r]);
    const double length = std::sqrt(Dot(third, third));
    for (double& x : third)
      x /= length;
    step = length / (n - 1);
    warnings.push_back("sheared grid kept: the third axis leans " + Number(g.TiltDegrees) +
      " degrees from the slice normal (a non-orthogonal direction matrix)");
  }
  if (resampleUneven)
  {
    const double smallest = *std::min_element(g.Distances.begin(), g.Distances.end());
    // At most 8 times as many slices as the series has, so a near-duplicate cannot explode it.
    const int planes =
      std::min(8 * n, static_cast<int>(std::ceil(extent / std::max(smallest, 1e-6) - 1e-6)) + 1);
    grid.Dimensions[2] = std::max(planes, 2);
    step = extent / (grid.Dimensions[2] - 1);
    warnings.push_back("resampled onto " + std::to_string(grid.Dimensions[2]) + " slices " +
      Number(step) + " mm apart (linear interpolation between the nearest slices)");
  }
  double rowMin = 0.0, columnMin = 0.0;
  if (resampleTilt)
  {
    double rowMax = 0.0, columnMax = 0.0;
    for (const auto& o : g.InPlaneOffsets)
    {
      rowMin = std::min(rowMin, o[0]);
      rowMax = std::max(rowMax, o[0]);
      columnMin = std::min(columnMin, o[1]);
      columnMax = std::max(columnMax, o[1]);
    }
    grid.Dimensions[0] =
      columns + static_cast<int>(std::ceil((rowMax - rowMin) / g.ColumnSpacing - 1e-6));
    grid.Dimensions[1] =
      rows + static_cast<int>(std::ceil((columnMax - columnMin) / g.RowSpacing - 1e-6));
    warnings.push_back("resampled onto an orthogonal grid of " +
      std::to_string(grid.Dimensions[0]) + " x " + std::to_string(grid.Dimensions[1]) +
      " pixels per slice (bilinear within slices; outside the data: the volume's minimum)");
  }
  grid.RowOffset = rowMin;
  grid.ColumnOffset = columnMin;
  grid.NormalStart = g.NormalPositions.front();
  grid.Spacing = { { g.ColumnSpacing, g.RowSpacing, step } };
  for (int r = 0; r < 3; ++r)
  {
    grid.Origin[r] = g.FirstPosition[r] + rowMin * g.Row[r] + columnMin * g.Column[r];
    grid.Direction[3 * r + 0] = g.Row[r];
    grid.Direction[3 * r + 1] = g.Column[r];
    grid.Direction[3 * r + 2] = third[r];
  }
  return grid;
}
