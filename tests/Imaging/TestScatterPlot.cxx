// The Pareto chart writer: a PNG of the requested size, log axes with unplottable points left
// out, and a clear error for a file that cannot be written.
#include "lumenError.h"
#include "lumenScatterPlot.h"
#include "lumenTestSupport.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtksys/SystemTools.hxx>

TEST(ScatterPlot, WritesAPNGWithLogAxes)
{
  lumen::ScatterPlot plot;
  plot.Title = "test";
  plot.XLabel = "median frame time (ms, log)";
  plot.YLabel = "RMSE (log)";
  plot.LogX = plot.LogY = true;
  plot.Width = 800;
  plot.Height = 500;
  lumen::PlotSeries a;
  a.Name = "a";
  a.Color = { { 200, 30, 30 } };
  a.Points = { { { 10.0, 0.1 } }, { { 30.0, 0.02 } }, { { 100.0, 0.005 } }, { { 50.0, 0.0 } } };
  a.Labels = { "s/1", "s/2", "s/4" };
  lumen::PlotSeries b;
  b.Name = "b";
  b.Color = { { 30, 30, 200 } };
  b.Points = { { { 1000.0, 0.03 } } };
  plot.Series = { a, b };
  plot.Guides = { { 0.001, "floor" } };

  const std::string path = lumen::test::OutputDirectory() + "/TestScatterPlot.png";
  vtksys::SystemTools::RemoveFile(path);
  lumen::WriteScatterPlot(plot, path);
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 800);
  EXPECT_EQ(dims[1], 500);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfScalarComponents(), 3);
}

TEST(ScatterPlot, ReportsAnUnwritableFile)
{
  lumen::ScatterPlot plot;
  plot.Series.push_back(lumen::PlotSeries{});
  plot.Series[0].Points = { { { 1.0, 1.0 } } };
  EXPECT_THROW(lumen::WriteScatterPlot(plot, "/nonexistent-dir/plot.png"), lumen::Error);
}
