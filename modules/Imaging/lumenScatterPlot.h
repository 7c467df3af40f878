#ifndef lumenScatterPlot_h
#define lumenScatterPlot_h

#include <array>
#include <string>
#include <vector>

namespace lumen
{
/** One series of a scatter plot: a legend entry and its points in data units. */
struct PlotSeries
{
  std::string Name;
  std::array<unsigned char, 3> Color{ { 0, 0, 0 } }; // RGB
  std::vector<std::array<double, 2>> Points;         // (x, y)
  /** Optional text beside each point (same order as Points; missing entries draw none). */
  std::vector<std::string> Labels;
  /** Joins the points in order with a line (a mapper's settings from coarse to fine). */
  bool Connect = true;
  /** Filled circles of this radius in pixels; hollow ones when Filled is false. */
  int Radius = 5;
  bool Filled = true;
  /** Hidden from the legend (secondary points of a series drawn twice). */
  bool InLegend = true;
};

/** A horizontal dashed line across the plot at Y, e.g. a noise floor. */
struct PlotGuide
{
  double Y = 0.0;
  std::string Label;
};

/** A scatter plot with optional logarithmic axes, as the benchmark's Pareto charts need. */
struct ScatterPlot
{
  std::string Title;
  std::string XLabel;
  std::string YLabel;
  bool LogX = false;
  bool LogY = false;
  int Width = 960;
  int Height = 640;
  std::vector<PlotSeries> Series;
  std::vector<PlotGuide> Guides;
  /** Lines of text under the legend (what markers and labels mean). */
  std::vector<std::string> Notes;
};

/**
 * Draws the plot (axes, grid, ticks, series, guides, legend and notes at the right, as wide as
 * their text needs) and writes it as a PNG.
 * Points that a logarithmic axis cannot show (zero or negative) and non-finite points are left
 * out. Throws lumen::Error naming the file when it cannot be written.
 */
void WriteScatterPlot(const ScatterPlot& plot, const std::string& path);
}

#endif
