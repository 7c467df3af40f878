#include "lumenBenchReport.h"

#include "lumenError.h"
#include "lumenScatterPlot.h"

#include <vtkVersion.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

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

// For each vtk-fixed setting, the fastest lumen-raycast setting whose mean RMSE is not larger:
// the speed-up the project's goal (2x at equal or lower error) is about.
void WriteSpeedUp(std::ostream& md, const std::vector<Summary>& summaries)
{
  std::vector<const Summary*> lumen, fixed;
  for (const auto& s : summaries)
  {
    if (s.Mapper == "lumen-raycast")
    {
      lumen.push_back(&s);
    }
    else if (s.Mapper == "vtk-fixed")
    {
      fixed.push_back(&s);
    }
  }
  if (lumen.empty() || fixed.empty())
  {
    return;
  }
  md << "lumen-raycast against vtk-fixed at equal or lower error (mean RMSE over views):\n\n";
  bool allTwice = true;
  for (const Summary* f : fixed)
  {
    const Summary* best = nullptr;
    for (const Summary* l : lumen)
    {
      if (l->RMSE <= f->RMSE && (!best || l->MedianMilliseconds < best->MedianMilliseconds))
      {
        best = l;
      }
    }
    md << "- vtk-fixed " << f->Setting << " (RMSE " << Fixed(f->RMSE, 4) << ", "
       << Fixed(f->MedianMilliseconds, 1) << " ms): ";
    if (!best)
    {
      md << "no lumen-raycast setting reaches this error\n";
      allTwice = false;
      continue;
    }
    const double speedUp = f->MedianMilliseconds / best->MedianMilliseconds;
    md << "fastest lumen-raycast with RMSE ≤ it is " << best->Setting << " (RMSE "
       << Fixed(best->RMSE, 4) << ", " << Fixed(best->MedianMilliseconds, 1) << " ms): speed-up **"
       << Fixed(speedUp, 2) << "×**\n";
    allTwice = allTwice && speedUp >= 2.0;
  }
  md << "\nlumen-raycast ≥ 2× faster than vtk-fixed at equal or lower error on this scene: **"
     << (allTwice ? "yes" : "no") << "**\n\n";
}
}

lumen::MachineInfo lumen::DescribeMachine(const std::string& openGLRenderer)
{
  MachineInfo m;
  m.Cores = std::thread::hardware_concurrency();
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
  {
    if (line.rfind("model name", 0) == 0)
    {
      const auto colon = line.find(':');
      m.CPU =
        colon == std::string::npos ? line : line.substr(line.find_first_not_of(" ", colon + 1));
      break;
    }
  }
  if (m.CPU.empty())
  {
    m.CPU = "unknown";
  }
  m.OpenGL = openGLRenderer;
  m.VTK = vtkVersion::GetVTKVersion();
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M %Z", std::localtime(&now));
  m.Date = date;
  return m;
}

std::string lumen::LoadAverage()
{
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(in >> one >> five >> fifteen))
  {
    return "unknown";
  }
  return one + " " + five + " " + fifteen;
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
     << "- command: `" << run.CommandLine << "`\n"
     << "- date: " << run.Machine.Date << "\n"
     << "- machine: " << run.Machine.Cores << " cores (nproc), " << run.Machine.CPU
     << "; OpenGL renderer: " << run.Machine.OpenGL << "; VTK " << run.Machine.VTK << "\n"
     << "- image " << run.Size[0] << "×" << run.Size[1] << ", median of " << run.Frames
     << " timed renders after one warm-up in each of " << run.Rounds
     << " rounds over the scene's mappers and settings (every other round in reverse order);"
        " error against lumen-raycast in double precision at"
        " spacing/16 without early ray termination, over 8-bit RGB in [0, 1]\n"
     << "- load average (1, 5, 15 min) at the start: " << run.LoadAtStart
     << "; at the end: " << run.LoadAtEnd << "\n"
     << "- whole run: " << Fixed(run.Seconds / 60.0, 1) << " min\n\n";
  for (const auto& scene : run.Scenes)
  {
    md << "## " << scene.Name << "\n\n";
    if (scene.Skipped)
    {
      md << "Skipped: " << scene.Note << "\n\n";
      continue;
    }
    md << scene.Source << ", " << scene.Grid << ", preset " << scene.Preset << ".";
    if (!scene.Note.empty())
    {
      md << " Note: " << scene.Note << ".";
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
