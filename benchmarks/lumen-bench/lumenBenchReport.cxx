#include "lumenBenchReport.h"

#include "lumenError.h"
#include "lumenScatterPlot.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace
{
std::string Fixed(double value, int digits)
{
  if (std::isinf(value))
  {
    return value > 0 ? "inf" : "-inf";
  }
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

std::string General(double value)
{
  if (std::isinf(value))
  {
    return value > 0 ? "inf" : "-inf";
  }
  char text[64];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

std::ofstream Open(const std::string& path)
{
  std::ofstream out(path);
  if (!out)
  {
    throw lumen::Error(path + ": cannot write");
  }
  return out;
}

void Close(std::ofstream& out, const std::string& path)
{
  out.close();
  if (!out)
  {
    throw lumen::Error(path + ": cannot write");
  }
}

// The items' names, comma-separated.
template <typename T, typename Name>
std::string Join(const std::vector<T>& items, Name name)
{
  std::string text;
  for (const auto& item : items)
  {
    text += (text.empty() ? "" : ", ") + name(item);
  }
  return text.empty() ? "none" : text;
}

// The text with paths below the run's data and output directories written as DATA/... and
// OUT/..., so that the page names files the same way on every machine. A directory counts only
// where a path starts (at the start of the text or after a character that is not part of a
// path), and the longer one first, should one lie inside the other.
std::string Shorten(const std::string& text, const lumen::BenchRun& run)
{
  std::vector<std::pair<std::string, std::string>> prefixes;
  for (const auto& [directory, name] :
    { std::make_pair(run.DataDirectory, "DATA/"), std::make_pair(run.OutputDirectory, "OUT/") })
  {
    if (!directory.empty())
    {
      prefixes.emplace_back(directory + "/", name);
    }
  }
  std::sort(prefixes.begin(), prefixes.end(),
    [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  const auto inPath = [](char c)
  {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '/' || c == '.' || c == '_' ||
      c == '-';
  };
  std::string shortened;
  for (size_t at = 0; at < text.size();)
  {
    bool replaced = false;
    if (at == 0 || !inPath(text[at - 1]))
    {
      for (const auto& [prefix, name] : prefixes)
      {
        if (text.compare(at, prefix.size(), prefix) == 0)
        {
          shortened += name;
          at += prefix.size();
          replaced = true;
          break;
        }
      }
    }
    if (!replaced)
    {
      shortened += text[at++];
    }
  }
  return shortened;
}

// A mapper and setting of one scene, averaged over its views: times, RMSE, PSNR and SSIM are
// means, the maximum error is the maximum.
struct Summary
{
  std::string Mapper, Setting, Series;
  double SampleDistance = 0.0;
  double MedianMilliseconds = 0.0;
  double RMSE = 0.0, MaxAbsError = 0.0, PSNR = 0.0, SSIM = 0.0;
  double SlicesDrawn = 0.0;
  int Views = 0;
};

std::vector<Summary> Summarise(const std::vector<lumen::BenchRow>& rows, const std::string& scene)
{
  std::vector<Summary> summaries;
  for (const auto& row : rows)
  {
    if (row.Scene != scene)
    {
      continue;
    }
    auto it = std::find_if(summaries.begin(), summaries.end(),
      [&](const Summary& s) { return s.Mapper == row.Mapper && s.Setting == row.Setting; });
    if (it == summaries.end())
    {
      summaries.push_back(Summary{ row.Mapper, row.Setting, row.Series, row.SampleDistance });
      it = summaries.end() - 1;
    }
    it->MedianMilliseconds += row.MedianMilliseconds;
    it->RMSE += row.Error.RMSE;
    it->MaxAbsError = std::max(it->MaxAbsError, row.Error.MaxAbsError);
    it->PSNR += row.Error.PSNR;
    it->SSIM += row.Error.SSIM;
    it->SlicesDrawn += row.SlicesDrawn;
    ++it->Views;
  }
  for (auto& s : summaries)
  {
    s.MedianMilliseconds /= s.Views;
    s.RMSE /= s.Views;
    s.PSNR /= s.Views;
    s.SSIM /= s.Views;
    s.SlicesDrawn /= s.Views;
  }
  return summaries;
}

// A vtk-fixed setting and the fastest lumen-raycast setting whose mean RMSE is not larger (null
// when none is): the speed-up the project's goal (2x at equal or lower error) is about.
struct SpeedUp
{
  const Summary* Fixed = nullptr;
  const Summary* Best = nullptr;
  double Ratio = 0.0; // Fixed's time over Best's; 0 without Best
};

std::vector<SpeedUp> SpeedUps(const std::vector<Summary>& summaries)
{
  std::vector<const Summary*> lumen;
  for (const auto& s : summaries)
  {
    if (s.Mapper == "lumen-raycast")
    {
      lumen.push_back(&s);
    }
  }
  std::vector<SpeedUp> speedUps;
  if (lumen.empty())
  {
    return speedUps;
  }
  for (const auto& f : summaries)
  {
    if (f.Mapper != "vtk-fixed")
    {
      continue;
    }
    SpeedUp speedUp;
    speedUp.Fixed = &f;
    for (const Summary* l : lumen)
    {
      if (l->RMSE <= f.RMSE &&
        (!speedUp.Best || l->MedianMilliseconds < speedUp.Best->MedianMilliseconds))
      {
        speedUp.Best = l;
      }
    }
    if (speedUp.Best)
    {
      speedUp.Ratio = f.MedianMilliseconds / speedUp.Best->MedianMilliseconds;
    }
    speedUps.push_back(speedUp);
  }
  return speedUps;
}

void WriteSpeedUp(std::ostream& md, const std::vector<Summary>& summaries)
{
  const auto speedUps = SpeedUps(summaries);
  if (speedUps.empty())
  {
    return;
  }
  md << "lumen-raycast against vtk-fixed at equal or lower error (mean RMSE over views):\n\n";
  bool allTwice = true;
  for (const auto& s : speedUps)
  {
    md << "- vtk-fixed " << s.Fixed->Setting << " (RMSE " << Fixed(s.Fixed->RMSE, 4) << ", "
       << Fixed(s.Fixed->MedianMilliseconds, 1) << " ms): ";
    if (!s.Best)
    {
      md << "no lumen-raycast setting reaches this error\n";
      allTwice = false;
      continue;
    }
    md << "fastest lumen-raycast with RMSE ≤ it is " << s.Best->Setting << " (RMSE "
       << Fixed(s.Best->RMSE, 4) << ", " << Fixed(s.Best->MedianMilliseconds, 1)
       << " ms): speed-up **" << Fixed(s.Ratio, 2) << "×**\n";
    allTwice = allTwice && s.Ratio >= 2.0;
  }
  md << "\nlumen-raycast ≥ 2× faster than vtk-fixed at equal or lower error on this scene: **"
     << (allTwice ? "yes" : "no") << "**\n\n";
}

// The run's 2x-target cells: per scene and vtk-fixed setting the speed-up and the lumen-raycast
// setting that gives it, the lowest cell, and whether every cell reaches 2x.
void WriteSpeedUpCells(
  std::ostream& md, const lumen::BenchRun& run, const std::vector<lumen::BenchRow>& rows)
{
  std::vector<std::string> settings; // vtk-fixed's, in the order they ran
  std::vector<std::pair<std::string, std::vector<Summary>>> scenes;
  for (const auto& scene : run.Scenes)
  {
    if (scene.Skipped)
    {
      continue;
    }
    auto summaries = Summarise(rows, scene.Name);
    bool cells = false;
    for (const auto& s : SpeedUps(summaries))
    {
      cells = true;
      if (std::find(settings.begin(), settings.end(), s.Fixed->Setting) == settings.end())
      {
        settings.push_back(s.Fixed->Setting);
      }
    }
    if (cells)
    {
      scenes.emplace_back(scene.Name, std::move(summaries));
    }
  }
  md << "## lumen-raycast against vtk-fixed at equal or lower error\n\n";
  if (scenes.empty())
  {
    md << "Not measured: the run has no scene with both lumen-raycast and vtk-fixed.\n\n";
    return;
  }
  md << "Each cell: vtk-fixed's median time at that setting over the time of the fastest "
        "lumen-raycast setting (in parentheses) whose mean RMSE over the views is not higher; "
        "\"none\": no lumen-raycast setting reaches vtk-fixed's error.\n\n"
     << "| scene |";
  for (const auto& setting : settings)
  {
    md << " vtk-fixed " << setting << " |";
  }
  md << "\n|---|";
  for (size_t i = 0; i < settings.size(); ++i)
  {
    md << "---:|";
  }
  md << "\n";
  // The lowest cell: its ratio, scene, vtk-fixed setting and lumen-raycast setting.
  double lowest = std::numeric_limits<double>::infinity();
  std::string lowestCell;
  bool allTwice = true;
  for (const auto& scene : scenes)
  {
    const auto speedUps = SpeedUps(scene.second);
    md << "| " << scene.first << " |";
    for (const auto& setting : settings)
    {
      const auto it = std::find_if(speedUps.begin(), speedUps.end(),
        [&](const SpeedUp& s) { return s.Fixed->Setting == setting; });
      if (it == speedUps.end())
      {
        md << " |";
      }
      else if (!it->Best)
      {
        md << " none |";
        allTwice = false;
      }
      else
      {
        md << " " << Fixed(it->Ratio, 2) << "× (" << it->Best->Setting << ") |";
        allTwice = allTwice && it->Ratio >= 2.0;
        if (it->Ratio < lowest)
        {
          lowest = it->Ratio;
          lowestCell =
            scene.first + ", vtk-fixed " + setting + " against lumen-raycast " + it->Best->Setting;
        }
      }
    }
    md << "\n";
  }
  md << "\n";
  if (!lowestCell.empty())
  {
    md << "Lowest cell: " << Fixed(lowest, 2) << "× (" << lowestCell << "). ";
  }
  md << "Every cell at 2× or more: **" << (allTwice ? "yes" : "no") << "**\n\n";
}
}

void lumen::WriteResultsCSV(const std::string& path, const std::vector<BenchRow>& rows)
{
  std::ofstream out = Open(path);
  out << "scene,view,mapper,setting,sample_distance_mm,median_ms,rmse,max_abs,psnr_db,ssim,"
         "slices_drawn\n";
  for (const auto& r : rows)
  {
    out << r.Scene << ',' << r.View << ',' << r.Mapper << ',' << r.Setting << ','
        << (r.SampleDistance > 0.0 ? General(r.SampleDistance) : "") << ','
        << Fixed(r.MedianMilliseconds, 3) << ',' << General(r.Error.RMSE) << ','
        << General(r.Error.MaxAbsError) << ',' << Fixed(r.Error.PSNR, 3) << ','
        << Fixed(r.Error.SSIM, 6) << ',' << (r.SlicesDrawn > 0 ? std::to_string(r.SlicesDrawn) : "")
        << '\n';
  }
  Close(out, path);
}

void lumen::WriteReferenceCSV(const std::string& path, const std::vector<ReferenceRow>& references)
{
  std::ofstream out = Open(path);
  out << "scene,view,sample_distance_mm,render_ms,check_sample_distance_mm,check_render_ms,"
         "change_rmse,change_max_abs,change_psnr_db,change_ssim\n";
  for (const auto& r : references)
  {
    out << r.Scene << ',' << r.View << ',' << General(r.SampleDistance) << ','
        << Fixed(r.Milliseconds, 1) << ',' << General(r.CheckSampleDistance) << ','
        << Fixed(r.CheckMilliseconds, 1) << ',' << General(r.Change.RMSE) << ','
        << General(r.Change.MaxAbsError) << ',' << Fixed(r.Change.PSNR, 3) << ','
        << Fixed(r.Change.SSIM, 6) << '\n';
  }
  Close(out, path);
}

void lumen::WriteResultsMarkdown(const std::string& path, const BenchRun& run,
  const std::vector<BenchRow>& rows, const std::vector<ReferenceRow>& references,
  const std::vector<LabelRow>& labels, const std::vector<NotApplicableRow>& notApplicable,
  const std::vector<InteractionRow>& interaction)
{
  std::ofstream md = Open(path);
  md << "# lumen-bench results\n\n"
     << "Written by lumen-bench from one run: regenerate it, do not edit it. What is measured and "
        "how to read the tables: docs/benchmark.md in Lumen's source tree.\n\n"
     << "## Run\n\n"
     << "- command: `" << run.CommandLine << "`\n"
     << "- date: " << run.Date << " (start); the whole run took " << Fixed(run.Seconds / 60.0, 1)
     << " min\n"
     << "- Lumen " << run.Machine.Lumen << ", " << run.Machine.BuildType << " build, "
     << run.Machine.Compiler << ", rendering core compiled with " << run.Machine.RenderingArch
     << "; VTK " << run.Machine.VTK << "\n"
     << "- CPU: " << run.Machine.CPU << ", " << run.Machine.Cores << " logical CPUs; memory "
     << run.Machine.Memory << "\n"
     << "- OS: " << run.Machine.OS << "\n"
     << "- OpenGL renderer (vtk-gpu and the texture slicers; lumen-raycast and vtk-fixed render "
        "on the CPU): "
     << run.Machine.OpenGL << "\n"
     << "- load average (1, 5, 15 min) at the start: " << run.LoadAtStart
     << "; at the end: " << run.LoadAtEnd << "\n"
     << "- paths: DATA is --data-dir (" << run.DataDirectory << "), OUT is --out ("
     << run.OutputDirectory << ")\n"
     << "- scenes: " << Join(run.Scenes, [](const SceneInfo& s) { return s.Name; })
     << "; mappers: " << Join(run.Mappers, [](const std::string& m) { return m; }) << "\n"
     << "- timing: image " << run.Size[0] << "×" << run.Size[1] << ", median of " << run.Frames
     << " timed renders after one warm-up per view and setting in each of " << run.Rounds
     << " rounds over the scene's mappers and settings (every other round in reverse order)\n"
     << "- error: against lumen-raycast in double precision at spacing/16 without early ray "
        "termination, over 8-bit RGB in [0, 1]\n\n";
  WriteSpeedUpCells(md, run, rows);
  std::string directory = vtksys::SystemTools::GetFilenamePath(path);
  if (directory.empty())
  {
    directory = ".";
  }
  for (const auto& scene : run.Scenes)
  {
    md << "## " << scene.Name << "\n\n";
    if (scene.Skipped)
    {
      md << "Skipped: " << Shorten(scene.Note, run) << "\n\n";
      continue;
    }
    const std::string plot = "pareto-" + scene.Name + ".png";
    if (vtksys::SystemTools::FileExists(directory + "/" + plot, true))
    {
      md << "Error against time: [" << plot << "](" << plot << ")\n\n";
    }
    md << Shorten(scene.Source, run) << ", " << scene.Grid << ", preset " << scene.Preset << ".";
    if (!scene.Note.empty())
    {
      md << " Note: " << Shorten(scene.Note, run) << ".";
    }
    const auto summaries = Summarise(rows, scene.Name);
    const bool slicers = std::any_of(
      summaries.begin(), summaries.end(), [](const Summary& s) { return s.SlicesDrawn > 0.0; });
    md << "\n\nMean over views (max_abs: the maximum over views"
       << (slicers ? "; slices drawn: the slicer's planes that cut the volume, mean over views"
                   : "")
       << "):\n\n"
       << "| mapper | setting | sample distance (mm) | median ms | RMSE | max abs | PSNR dB | "
          "SSIM |"
       << (slicers ? " slices drawn |" : "") << "\n"
       << "|---|---|---:|---:|---:|---:|---:|---:|" << (slicers ? "---:|" : "") << "\n";
    for (const auto& s : summaries)
    {
      md << "| " << s.Mapper << " | " << s.Setting << " | "
         << (s.SampleDistance > 0.0 ? General(s.SampleDistance) : "—") << " | "
         << Fixed(s.MedianMilliseconds, 1) << " | " << Fixed(s.RMSE, 4) << " | "
         << Fixed(s.MaxAbsError, 3) << " | " << Fixed(s.PSNR, 2) << " | " << Fixed(s.SSIM, 4)
         << " |";
      if (slicers)
      {
        md << " " << (s.SlicesDrawn > 0.0 ? Fixed(s.SlicesDrawn, 0) : "") << " |";
      }
      md << "\n";
    }
    for (const auto& n : notApplicable)
    {
      if (n.Scene == scene.Name)
      {
        md << "| " << n.Mapper << " | " << n.Setting << " | — | n/a (" << n.Why << ") | | | | |"
           << (slicers ? " |" : "") << "\n";
      }
    }
    md << "\n";
    WriteSpeedUp(md, summaries);

    md << "Reference convergence (spacing/16 against spacing/32):\n\n";
    for (const auto& r : references)
    {
      if (r.Scene == scene.Name)
      {
        md << "- " << r.View << ": step " << General(r.SampleDistance) << " mm ("
           << Fixed(r.Milliseconds / 1000.0, 1) << " s) against " << General(r.CheckSampleDistance)
           << " mm (" << Fixed(r.CheckMilliseconds / 1000.0, 1) << " s): RMSE "
           << General(r.Change.RMSE) << ", max abs " << General(r.Change.MaxAbsError) << ", PSNR "
           << Fixed(r.Change.PSNR, 2) << " dB, SSIM " << Fixed(r.Change.SSIM, 5) << "\n";
      }
    }
    md << "\nPer view:\n\n"
       << "| view | mapper | setting | median ms | RMSE | max abs | PSNR dB | SSIM |\n"
       << "|---|---|---|---:|---:|---:|---:|---:|\n";
    for (const auto& r : rows)
    {
      if (r.Scene == scene.Name)
      {
        md << "| " << r.View << " | " << r.Mapper << " | " << r.Setting << " | "
           << Fixed(r.MedianMilliseconds, 1) << " | " << Fixed(r.Error.RMSE, 4) << " | "
           << Fixed(r.Error.MaxAbsError, 3) << " | " << Fixed(r.Error.PSNR, 2) << " | "
           << Fixed(r.Error.SSIM, 4) << " |\n";
      }
    }
    md << "\n";
    bool header = false;
    for (const auto& l : labels)
    {
      if (l.Scene != scene.Name)
      {
        continue;
      }
      if (!header)
      {
        md << "Labels (Lumen's mappers, the ground-truth label map; \"same\": every label with "
              "the preset's function, the same image):\n\n"
           << "| view | mapper | setting | without labels ms | labels, same image ms | "
              "max abs change | labels, "
           << l.SegmentsTable << " ms |\n"
           << "|---|---|---|---:|---:|---:|---:|\n";
        header = true;
      }
      md << "| " << l.View << " | " << l.Mapper << " | " << l.Setting << " | "
         << Fixed(l.WithoutMilliseconds, 1) << " | " << Fixed(l.SameMilliseconds, 1) << " | "
         << Fixed(l.SameMaxAbsChange, 3) << " | " << Fixed(l.SegmentsMilliseconds, 1) << " |\n";
    }
    if (header)
    {
      md << "\n";
    }
    header = false;
    for (const auto& r : interaction)
    {
      if (r.Scene != scene.Name)
      {
        continue;
      }
      if (!header)
      {
        md << "Interaction (spacing/2 with the main window's settings; interactive: the window's "
              "DesiredUpdateRate 15 as while the camera moves, still: 0.0001 after it stops):\n\n"
           << "| view | mapper | interactive ms | interactive frames/s | interactive RMSE | "
              "still ms | still RMSE |\n"
           << "|---|---|---:|---:|---:|---:|---:|\n";
        header = true;
      }
      md << "| " << r.View << " | " << r.Mapper << " | " << Fixed(r.InteractiveMilliseconds, 1)
         << " | "
         << Fixed(r.InteractiveMilliseconds > 0.0 ? 1000.0 / r.InteractiveMilliseconds : 0.0, 1)
         << " | " << Fixed(r.Interactive.RMSE, 4) << " | " << Fixed(r.StillMilliseconds, 1) << " | "
         << Fixed(r.Still.RMSE, 4) << " |\n";
    }
    if (header)
    {
      md << "\n";
    }
  }
  Close(md, path);
}

void lumen::WritePareto(const std::string& path, const BenchRun& run, const std::string& scene,
  const std::vector<BenchRow>& rows, const std::vector<ReferenceRow>& references)
{
  // Colours of a common qualitative palette (matplotlib's tab10), one per series in --mappers
  // order (a slicer's +preint and no-opacity-correction rows are series of their own).
  const std::array<std::array<unsigned char, 3>, 10> palette = { { { { 214, 39, 40 } },
    { { 31, 119, 180 } }, { { 44, 160, 44 } }, { { 255, 127, 14 } }, { { 148, 103, 189 } },
    { { 140, 86, 75 } }, { { 227, 119, 194 } }, { { 127, 127, 127 } }, { { 188, 189, 34 } },
    { { 23, 190, 207 } } } };
  ScatterPlot plot;
  plot.Title = scene + ": error against frame time (" + std::to_string(run.Size[0]) + "x" +
    std::to_string(run.Size[1]) + ", " + std::to_string(run.Machine.Cores) + " cores, " +
    run.Machine.OpenGL.substr(0, run.Machine.OpenGL.find(' ')) + ")";
  plot.XLabel = "median frame time (ms, log)";
  plot.YLabel = "RMSE against the reference (log)";
  plot.LogX = plot.LogY = true;
  const auto summaries = Summarise(rows, scene);
  // The series of the whole run, so that a series has the same colour in every scene's plot.
  std::vector<std::string> series;
  for (const auto& mapper : run.Mappers)
  {
    for (const auto& r : rows)
    {
      if (r.Mapper == mapper && std::find(series.begin(), series.end(), r.Series) == series.end())
      {
        series.push_back(r.Series);
      }
    }
  }
  bool slices = false, planes = false;
  for (size_t m = 0; m < series.size(); ++m)
  {
    PlotSeries mean;
    mean.Name = series[m];
    mean.Color = palette[m % palette.size()];
    for (const auto& s : summaries)
    {
      if (s.Series != series[m])
      {
        continue;
      }
      mean.Points.push_back({ { s.MedianMilliseconds, s.RMSE } });
      const size_t cut = s.Setting.find_first_of("/*");
      std::string label = s.Setting;
      if (s.Setting.rfind("slices=", 0) == 0)
      {
        label = s.Setting.substr(7, s.Setting.find('+') - 7); // the count
        slices = true;
      }
      else if (s.Setting.rfind("voxel-planes", 0) == 0)
      {
        label = "planes";
        planes = true;
      }
      else if (cut != std::string::npos)
      {
        label = std::string(s.Setting[cut] == '/' ? "s/" : "s*") + s.Setting.substr(cut + 1);
      }
      mean.Labels.push_back(label);
    }
    PlotSeries views;
    views.Name = series[m] + " views";
    views.Color = mean.Color;
    views.Connect = false;
    views.Filled = false;
    views.Radius = 3;
    views.InLegend = false;
    for (const auto& r : rows)
    {
      if (r.Scene == scene && r.Series == series[m])
      {
        views.Points.push_back({ { r.MedianMilliseconds, r.Error.RMSE } });
      }
    }
    if (!mean.Points.empty())
    {
      plot.Series.push_back(views);
      plot.Series.push_back(mean);
    }
  }
  double floor = 0.0;
  for (const auto& r : references)
  {
    if (r.Scene == scene)
    {
      floor = std::max(floor, r.Change.RMSE);
    }
  }
  if (floor > 0.0)
  {
    plot.Guides.push_back({ floor, "reference change, spacing/16 vs /32 (max over views)" });
  }
  plot.Notes = { "filled: mean over views", "hollow: one view",
    "s/N: step = smallest spacing / N" };
  if (slices)
  {
    plot.Notes.push_back("N (slicer): N view-aligned slices");
  }
  if (planes)
  {
    plot.Notes.push_back("planes: one slice per voxel plane");
  }
  WriteScatterPlot(plot, path);
}
