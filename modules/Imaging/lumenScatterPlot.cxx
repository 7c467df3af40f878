#include "lumenScatterPlot.h"

#include "lumenError.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace
{
const cv::Scalar Black(0, 0, 0);
const cv::Scalar Grid(225, 225, 225);
const cv::Scalar Guide(120, 120, 120);
const int Font = cv::FONT_HERSHEY_SIMPLEX;
const double FontScale = 0.45;

cv::Scalar BGR(const std::array<unsigned char, 3>& rgb)
{
  return cv::Scalar(rgb[2], rgb[1], rgb[0]);
}

std::string Format(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

// One axis: data value to the transformed coordinate (log10 for a log axis) and on to pixels.
struct Axis
{
  bool Log = false;
  double Low = 0.0, High = 1.0; // transformed
  int PixelLow = 0, PixelHigh = 1;

  bool Shows(double v) const { return std::isfinite(v) && (!this->Log || v > 0.0); }
  double Transform(double v) const { return this->Log ? std::log10(v) : v; }
  int Pixel(double v) const
  {
    const double t = (this->Transform(v) - this->Low) / (this->High - this->Low);
    return static_cast<int>(std::lround(this->PixelLow + t * (this->PixelHigh - this->PixelLow)));
  }

  // Spans the transformed values with a margin; a single value gets a range around it.
  void Fit(const std::vector<double>& values)
  {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (double v : values)
    {
      lo = std::min(lo, this->Transform(v));
      hi = std::max(hi, this->Transform(v));
    }
    if (!std::isfinite(lo))
    {
      lo = 0.0;
      hi = 1.0;
    }
    if (hi - lo < 1e-12)
    {
      const double half = this->Log ? 0.5 : std::max(0.5, std::abs(lo) * 0.1);
      lo -= half;
      hi += half;
    }
    const double pad = 0.06 * (hi - lo);
    this->Low = lo - pad;
    this->High = hi + pad;
  }

  // Tick values in data units: decades (and 2, 5 between them when few decades are shown) for a
  // log axis, 1-2-5 steps for a linear one.
  std::vector<double> Ticks() const
  {
    std::vector<double> ticks;
    if (this->Log)
    {
      const int first = static_cast<int>(std::floor(this->Low));
      const int last = static_cast<int>(std::ceil(this->High));
      const bool fine = last - first <= 3;
      for (int e = first; e <= last; ++e)
      {
        for (double m : { 1.0, 2.0, 5.0 })
        {
          const double v = m * std::pow(10.0, e);
          const double t = std::log10(v);
          if ((m == 1.0 || fine) && t >= this->Low && t <= this->High)
          {
            ticks.push_back(v);
          }
        }
      }
      return ticks;
    }
    const double raw = (this->High - this->Low) / 6.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (double m : { 1.0, 2.0, 5.0, 10.0 })
    {
      step = m * magnitude;
      if (step >= raw)
      {
        break;
      }
    }
    for (double v = std::ceil(this->Low / step) * step; v <= this->High; v += step)
    {
      ticks.push_back(std::abs(v) < 1e-9 * step ? 0.0 : v);
    }
    return ticks;
  }
};

void DashedLine(cv::Mat& image, cv::Point a, cv::Point b, const cv::Scalar& color)
{
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const int dash = 8;
  for (double s = 0.0; s < length; s += 2 * dash)
  {
    const double e = std::min(length, s + dash);
    const cv::Point p(a.x + static_cast<int>((b.x - a.x) * s / length),
      a.y + static_cast<int>((b.y - a.y) * s / length));
    const cv::Point q(a.x + static_cast<int>((b.x - a.x) * e / length),
      a.y + static_cast<int>((b.y - a.y) * e / length));
    cv::line(image, p, q, color, 1, cv::LINE_AA);
  }
}

// Text turned 90 degrees counter-clockwise with its centre at `centre` (cv::putText only draws
// horizontally).
void VerticalText(cv::Mat& image, const std::string& text, cv::Point centre)
{
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, Font, FontScale, 1, &baseline);
  cv::Mat strip(size.height + baseline + 4, size.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(strip, text, cv::Point(2, size.height + 2), Font, FontScale, Black, 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect where(
    centre.x - turned.cols / 2, centre.y - turned.rows / 2, turned.cols, turned.rows);
  if ((where & cv::Rect(0, 0, image.cols, image.rows)) == where)
  {
    turned.copyTo(image(where));
  }
}

// Margins around the plot area (pixels); the right one holds the legend.
struct Margins
{
  int Left = 90, Right = 60, Top = 50, Bottom = 70;
};

// The legend column is as wide as its longest entry.
int LegendWidth(const lumen::ScatterPlot& plot)
{
  int legendWidth = 0;
  for (const auto& series : plot.Series)
  {
    if (series.InLegend)
    {
      legendWidth =
        std::max(legendWidth, cv::getTextSize(series.Name, Font, FontScale, 1, nullptr).width);
    }
  }
  for (const auto& note : plot.Notes)
  {
    legendWidth =
      std::max(legendWidth, cv::getTextSize(note, Font, FontScale * 0.9, 1, nullptr).width);
  }
  return legendWidth;
}

// Places the axes inside the margins and fits them to the points and guides they show.
void FitAxes(const lumen::ScatterPlot& plot, const Margins& margins, Axis& x, Axis& y)
{
  x.Log = plot.LogX;
  y.Log = plot.LogY;
  x.PixelLow = margins.Left;
  x.PixelHigh = plot.Width - margins.Right;
  y.PixelLow = plot.Height - margins.Bottom; // rows grow downwards
  y.PixelHigh = margins.Top;

  std::vector<double> xs, ys;
  for (const auto& series : plot.Series)
  {
    for (const auto& p : series.Points)
    {
      if (x.Shows(p[0]) && y.Shows(p[1]))
      {
        xs.push_back(p[0]);
        ys.push_back(p[1]);
      }
    }
  }
  for (const auto& guide : plot.Guides)
  {
    if (y.Shows(guide.Y))
    {
      ys.push_back(guide.Y);
    }
  }
  x.Fit(xs);
  y.Fit(ys);
}

// Grid lines with their tick labels, and the frame of the plot area.
void DrawGrid(cv::Mat& image, const Axis& x, const Axis& y)
{
  for (double v : x.Ticks())
  {
    const int px = x.Pixel(v);
    cv::line(image, cv::Point(px, y.PixelHigh), cv::Point(px, y.PixelLow), Grid, 1);
    const std::string text = Format(v);
    const cv::Size size = cv::getTextSize(text, Font, FontScale, 1, nullptr);
    cv::putText(image, text, cv::Point(px - size.width / 2, y.PixelLow + 20), Font, FontScale,
      Black, 1, cv::LINE_AA);
  }
  for (double v : y.Ticks())
  {
    const int py = y.Pixel(v);
    cv::line(image, cv::Point(x.PixelLow, py), cv::Point(x.PixelHigh, py), Grid, 1);
    const std::string text = Format(v);
    const cv::Size size = cv::getTextSize(text, Font, FontScale, 1, nullptr);
    cv::putText(image, text, cv::Point(x.PixelLow - size.width - 6, py + size.height / 2), Font,
      FontScale, Black, 1, cv::LINE_AA);
  }
  cv::rectangle(
    image, cv::Point(x.PixelLow, y.PixelHigh), cv::Point(x.PixelHigh, y.PixelLow), Black, 1);
}

// The horizontal guides that the y axis shows, dashed, with their labels.
void DrawGuides(cv::Mat& image, const lumen::ScatterPlot& plot, const Axis& x, const Axis& y)
{
  for (const auto& guide : plot.Guides)
  {
    if (!y.Shows(guide.Y))
    {
      continue;
    }
    const int py = y.Pixel(guide.Y);
    DashedLine(image, cv::Point(x.PixelLow, py), cv::Point(x.PixelHigh, py), Guide);
    cv::putText(image, guide.Label, cv::Point(x.PixelLow + 6, py - 5), Font, FontScale * 0.9, Guide,
      1, cv::LINE_AA);
  }
}

// One series: its connecting line first, so the markers and their labels sit on top.
void DrawSeries(cv::Mat& image, const lumen::PlotSeries& series, const Axis& x, const Axis& y)
{
  const cv::Scalar color = BGR(series.Color);
  std::vector<cv::Point> shown;
  std::vector<size_t> index;
  for (size_t i = 0; i < series.Points.size(); ++i)
  {
    const auto& p = series.Points[i];
    if (x.Shows(p[0]) && y.Shows(p[1]))
    {
      shown.emplace_back(x.Pixel(p[0]), y.Pixel(p[1]));
      index.push_back(i);
    }
  }
  if (series.Connect && shown.size() > 1)
  {
    cv::polylines(image, shown, false, color, 2, cv::LINE_AA);
  }
  for (size_t k = 0; k < shown.size(); ++k)
  {
    cv::circle(image, shown[k], series.Radius, color, series.Filled ? cv::FILLED : 1, cv::LINE_AA);
    if (index[k] < series.Labels.size() && !series.Labels[index[k]].empty())
    {
      cv::putText(image, series.Labels[index[k]], shown[k] + cv::Point(8, -6), Font,
        FontScale * 0.85, color, 1, cv::LINE_AA);
    }
  }
}

// The title above the plot area and the two axis labels.
void DrawTitles(cv::Mat& image, const lumen::ScatterPlot& plot, const Margins& margins,
  const Axis& x, const Axis& y)
{
  cv::putText(
    image, plot.Title, cv::Point(margins.Left, margins.Top - 18), Font, 0.6, Black, 1, cv::LINE_AA);
  const cv::Size xLabel = cv::getTextSize(plot.XLabel, Font, FontScale, 1, nullptr);
  cv::putText(image, plot.XLabel,
    cv::Point((x.PixelLow + x.PixelHigh - xLabel.width) / 2, plot.Height - 22), Font, FontScale,
    Black, 1, cv::LINE_AA);
  VerticalText(image, plot.YLabel, cv::Point(22, (y.PixelLow + y.PixelHigh) / 2));
}

// The legend beside the plot area: one entry per series in it, then the notes.
void DrawLegend(
  cv::Mat& image, const lumen::ScatterPlot& plot, const Margins& margins, const Axis& x)
{
  int legendY = margins.Top + 10;
  for (const auto& series : plot.Series)
  {
    if (!series.InLegend)
    {
      continue;
    }
    const cv::Point marker(x.PixelHigh + 24, legendY);
    cv::line(image, marker - cv::Point(12, 0), marker + cv::Point(12, 0), BGR(series.Color), 2,
      cv::LINE_AA);
    cv::circle(image, marker, 5, BGR(series.Color), cv::FILLED, cv::LINE_AA);
    cv::putText(
      image, series.Name, marker + cv::Point(20, 5), Font, FontScale, Black, 1, cv::LINE_AA);
    legendY += 24;
  }
  for (const auto& note : plot.Notes)
  {
    cv::putText(image, note, cv::Point(x.PixelHigh + 12, legendY + 5), Font, FontScale * 0.9, Guide,
      1, cv::LINE_AA);
    legendY += 20;
  }
}

// Writes the image as PNG, an OpenCV failure or exception becoming a lumen::Error.
void WritePng(const cv::Mat& image, const std::string& path)
{
  bool written = false;
  try
  {
    written = cv::imwrite(path, image);
  }
  catch (const cv::Exception& e)
  {
    throw lumen::Error(path + ": cannot write the plot (" + e.err + ")");
  }
  if (!written)
  {
    throw lumen::Error(path + ": cannot write the plot");
  }
}
}

void lumen::WriteScatterPlot(const ScatterPlot& plot, const std::string& path)
{
  Margins margins;
  margins.Right = std::max(60, LegendWidth(plot) + 64);
  if (plot.Width < margins.Left + margins.Right + 100 ||
    plot.Height < margins.Top + margins.Bottom + 100)
  {
    throw lumen::Error(path + ": the plot is too small to draw");
  }
  cv::Mat image(plot.Height, plot.Width, CV_8UC3, cv::Scalar(255, 255, 255));
  Axis x, y;
  FitAxes(plot, margins, x, y);
  DrawGrid(image, x, y);
  DrawGuides(image, plot, x, y);
  for (const auto& series : plot.Series)
  {
    DrawSeries(image, series, x, y);
  }
  DrawTitles(image, plot, margins, x, y);
  DrawLegend(image, plot, margins, x);
  WritePng(image, path);
}
