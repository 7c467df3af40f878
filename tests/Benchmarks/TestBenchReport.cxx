// lumen-bench's report writer on a small synthetic run (lumenBenchTestRun): the results page
// states the run, machine and build, the 2x-target cells are computed from the means over views,
// paths are written as DATA/ and OUT/, the plots are linked only when they lie beside the page,
// and results.csv keeps its columns.
#include "lumenBenchReport.h"
#include "lumenBenchTestRun.h"
#include "lumenError.h"
#include "lumenTestSupport.h"

#include <gtest/gtest.h>

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <fstream>
#include <limits>

namespace
{
// A fresh folder for one test under the test output directory.
std::string Folder(const std::string& name)
{
  const std::string folder = lumen::test::OutputDirectory() + "/BenchReport-" + name;
  vtksys::SystemTools::RemoveADirectory(folder);
  vtksys::SystemTools::MakeDirectory(folder);
  return folder;
}

size_t Count(const std::string& text, const std::string& what)
{
  size_t count = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
  {
    ++count;
  }
  return count;
}

std::string WritePage(const lumen::test::BenchTestRun& t, const std::string& folder)
{
  const std::string path = folder + "/results.md";
  lumen::WriteResultsMarkdown(path, t.Run, t.Rows, t.References);
  return lumen::test::ReadText(path);
}
}

TEST(BenchReport, PageStatesTheCommandMachineAndBuild)
{
  const std::string page = WritePage(lumen::test::MakeBenchTestRun(), Folder("machine"));
  EXPECT_NE(page.find("- command: `build/bin/lumen-bench --out /x/out --scenes box,ball,gone`"),
    std::string::npos)
    << page;
  EXPECT_NE(page.find("- date: 2026-01-02 03:04 UTC (start); the whole run took 1.5 min"),
    std::string::npos);
  EXPECT_NE(page.find("- Lumen 0.1.0 (git abc1234), Release build, GNU 12.2.0, rendering core "
                      "compiled with -march=x86-64-v3; VTK 9.1.0"),
    std::string::npos);
  EXPECT_NE(page.find("- CPU: Test CPU 9000, 4 logical CPUs; memory 15.5 GiB"), std::string::npos);
  EXPECT_NE(page.find("- OS: Test OS 1, Linux 6.1.0 x86_64"), std::string::npos);
  EXPECT_NE(page.find("test renderer"), std::string::npos);
  EXPECT_NE(
    page.find("at the start: 0.10 0.20 0.30; at the end: 1.10 1.20 1.30"), std::string::npos);
  EXPECT_NE(
    page.find("- scenes: box, ball, gone; mappers: lumen-raycast, vtk-fixed"), std::string::npos);
  EXPECT_NE(page.find("image 64×48, median of 3 timed renders"), std::string::npos);
  EXPECT_NE(page.find("in each of 2 rounds"), std::string::npos);
}

TEST(BenchReport, SpeedUpCellsUseTheMeansOverViews)
{
  const std::string page = WritePage(lumen::test::MakeBenchTestRun(), Folder("cells"));
  // box: vtk-fixed spacing*4 (15 ms, RMSE 0.03) against lumen-raycast spacing*4 (mean 5 ms,
  // mean RMSE 0.02); nothing of lumen-raycast reaches vtk-fixed spacing/1's 0.003. ball: equal
  // error counts, 15 / 10 ms; it has no spacing/1 cell.
  EXPECT_NE(page.find("| scene | vtk-fixed spacing*4 | vtk-fixed spacing/1 |\n|---|---:|---:|\n"
                      "| box | 3.00× (spacing*4) | none |\n| ball | 1.50× (spacing*4) | |\n"),
    std::string::npos)
    << page;
  EXPECT_NE(page.find("Lowest cell: 1.50× (ball, vtk-fixed spacing*4 against lumen-raycast "
                      "spacing*4). Every cell at 2× or more: **no**"),
    std::string::npos);
  // The per-scene lines agree with the table.
  EXPECT_NE(page.find("vtk-fixed spacing*4 (RMSE 0.0300, 15.0 ms): fastest lumen-raycast with "
                      "RMSE ≤ it is spacing*4 (RMSE 0.0200, 5.0 ms): speed-up **3.00×**"),
    std::string::npos);
  EXPECT_NE(page.find("vtk-fixed spacing/1 (RMSE 0.0030, 30.0 ms): no lumen-raycast setting "
                      "reaches this error"),
    std::string::npos);
  // The summary comes before the scenes.
  EXPECT_LT(page.find("## lumen-raycast against vtk-fixed"), page.find("## box"));
}

TEST(BenchReport, EveryCellAtTwiceOrMoreSaysYes)
{
  auto t = lumen::test::MakeBenchTestRun();
  // Keep box's spacing*4 cell (3.00x) only.
  t.Rows.erase(
    std::remove_if(t.Rows.begin(), t.Rows.end(),
      [](const lumen::BenchRow& r)
      { return r.Scene == "ball" || (r.Mapper == "vtk-fixed" && r.Setting != "spacing*4"); }),
    t.Rows.end());
  const std::string page = WritePage(t, Folder("yes"));
  EXPECT_NE(page.find("| box | 3.00× (spacing*4) |\n"), std::string::npos) << page;
  EXPECT_NE(page.find("Lowest cell: 3.00× (box, vtk-fixed spacing*4 against lumen-raycast "
                      "spacing*4). Every cell at 2× or more: **yes**"),
    std::string::npos);
}

TEST(BenchReport, WithoutVTKFixedThereAreNoCells)
{
  auto t = lumen::test::MakeBenchTestRun();
  t.Rows.erase(std::remove_if(t.Rows.begin(), t.Rows.end(),
                 [](const lumen::BenchRow& r) { return r.Mapper == "vtk-fixed"; }),
    t.Rows.end());
  const std::string page = WritePage(t, Folder("nocells"));
  EXPECT_NE(page.find("Not measured: the run has no scene with both lumen-raycast and vtk-fixed."),
    std::string::npos)
    << page;
  EXPECT_EQ(page.find("Every cell"), std::string::npos);
}

TEST(BenchReport, PathsBelowDataAndOutReadDATAandOUT)
{
  const std::string page = WritePage(lumen::test::MakeBenchTestRun(), Folder("paths"));
  EXPECT_NE(page.find("DATA/box.vti, 8×8×8 voxels"), std::string::npos) << page;
  EXPECT_NE(page.find("OUT/data/ball.mha, 4×4×4 voxels"), std::string::npos);
  EXPECT_NE(page.find("Skipped: DATA/gone.vti not found"), std::string::npos);
  // Each directory is named once, where the page says what DATA and OUT are.
  EXPECT_NE(
    page.find("- paths: DATA is --data-dir (/data), OUT is --out (/x/out)"), std::string::npos);
  EXPECT_EQ(Count(page, "/data/"), Count(page, "OUT/data/")); // ball's OUT/data/ball.mha
  EXPECT_EQ(page.find("/x/out/"), std::string::npos);
}

TEST(BenchReport, ADirectoryCountsOnlyWhereAPathStarts)
{
  auto t = lumen::test::MakeBenchTestRun();
  // --out inside --data-dir, and a path that merely contains "/data/".
  t.Run.OutputDirectory = "/data/out";
  t.Run.Scenes[0].Source = "/data/out/data/box.mha";
  t.Run.Scenes[1].Source = "/elsewhere/data/ball.mha";
  const std::string page = WritePage(t, Folder("prefix"));
  EXPECT_NE(page.find("OUT/data/box.mha, 8×8×8"), std::string::npos) << page;
  EXPECT_NE(page.find("/elsewhere/data/ball.mha, 4×4×4"), std::string::npos);
}

TEST(BenchReport, PlotsAreLinkedWhenBesideThePage)
{
  const auto t = lumen::test::MakeBenchTestRun();
  const std::string folder = Folder("plots");
  std::string page = WritePage(t, folder);
  EXPECT_EQ(page.find("pareto-"), std::string::npos) << page;
  std::ofstream(folder + "/pareto-box.png") << "not a real plot";
  page = WritePage(t, folder);
  EXPECT_NE(page.find("## box\n\nError against time: [pareto-box.png](pareto-box.png)\n"),
    std::string::npos)
    << page;
  EXPECT_EQ(page.find("pareto-ball.png"), std::string::npos);
}

TEST(BenchReport, UnwritablePageIsAnError)
{
  const auto t = lumen::test::MakeBenchTestRun();
  EXPECT_THROW(lumen::WriteResultsMarkdown(
                 lumen::test::OutputDirectory() + "/no-such-folder/results.md", t.Run, t.Rows, {}),
    lumen::Error);
}

TEST(BenchReport, CSVKeepsItsColumns)
{
  const auto t = lumen::test::MakeBenchTestRun();
  const std::string path = Folder("csv") + "/results.csv";
  auto rows = t.Rows;
  rows[0].SlicesDrawn = 7;
  rows[1].SampleDistance = 0.0;
  rows[1].Error.PSNR = std::numeric_limits<double>::infinity();
  lumen::WriteResultsCSV(path, { rows[0], rows[1] });
  EXPECT_EQ(lumen::test::ReadText(path),
    "scene,view,mapper,setting,sample_distance_mm,median_ms,rmse,max_abs,psnr_db,ssim,"
    "slices_drawn\n"
    "box,anterior,lumen-raycast,spacing*4,4,4.000,0.01,0.02,30.000,0.990000,7\n"
    "box,lateral,lumen-raycast,spacing*4,,6.000,0.03,0.06,inf,0.990000,\n");
}
