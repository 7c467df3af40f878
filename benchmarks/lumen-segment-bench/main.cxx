// lumen-segment-bench: segmentation quality against references (Dice and mean symmetric surface
// distance in mm), for the pipelines of docs/segmentation.md. Not a ctest test.
#include "lumenError.h"
#include "lumenSegmentBenchCases.h"
#include "lumenSegmentationMetrics.h"

#include <vtkLogger.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <new>

namespace
{
const char* Usage =
  "usage: lumen-segment-bench --out DIR [--data-dir DIR] [--case "
  "phantom|vesselness|aorta|totalseg]\n"
  "  Runs the vessel segmentation pipelines of docs/segmentation.md and scores each against its\n"
  "  reference: Dice, mean symmetric surface distance and Hausdorff distance in mm.\n"
  "  --out DIR       where archives are extracted and results.md / results.csv are written\n"
  "  --data-dir DIR  the third-party data folder (default: the build's LUMEN_DATA_DIR)\n"
  "  --case NAME     one case only (default: all four)\n";
}

int main(int argc, char* argv[])
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  std::string out, data = LUMEN_DATA_DIR, only;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
    {
      std::cout << Usage;
      return 0;
    }
    if (arg != "--out" && arg != "--data-dir" && arg != "--case")
    {
      std::cerr << "lumen-segment-bench: " << arg << ": unknown option (see --help)\n";
      return 2;
    }
    if (i + 1 >= argc || std::string(argv[i + 1]).empty())
    {
      std::cerr << "lumen-segment-bench: " << arg << ": missing value\n";
      return 2;
    }
    (arg == "--out" ? out : arg == "--data-dir" ? data : only) = argv[++i];
  }
  if (out.empty())
  {
    std::cerr << "lumen-segment-bench: --out is required\n";
    return 2;
  }
  if (!only.empty() && only != "phantom" && only != "vesselness" && only != "aorta" &&
    only != "totalseg")
  {
    std::cerr << "lumen-segment-bench: --case: '" << only
              << "' is not phantom, vesselness, aorta or totalseg\n";
    return 2;
  }
  try
  {
    std::filesystem::create_directories(out);
    std::vector<std::pair<std::string, std::function<lumen::SegmentBenchCase()>>> cases = {
      { "phantom", [] { return lumen::PhantomVesselsCase(); } },
      { "vesselness", [] { return lumen::PhantomVesselnessCase(); } },
      { "aorta", [&] { return lumen::VmtkAortaCase(data, out); } },
      { "totalseg", [&] { return lumen::TotalSegAortaCase(data, out); } },
    };
    std::ofstream md(out + "/results.md");
    std::ofstream csv(out + "/results.csv");
    md << "| case | reference | voxels (ours / reference) | Dice | mean surface distance (mm) | "
          "Hausdorff (mm) | pipeline time (s) |\n|---|---|---|---|---|---|---|\n";
    csv << "case,voxels,reference_voxels,dice,mean_surface_distance_mm,hausdorff_mm,seconds\n";
    std::string details;
    for (const auto& [key, run] : cases)
    {
      if (!only.empty() && key != only)
        continue;
      const lumen::SegmentBenchCase c = run();
      const auto m = lumen::CompareSegmentations(c.Segmentation, c.ReferenceMask, c.Grid);
      char line[512];
      std::snprintf(line, sizeof(line), "| %s | %s | %zu / %zu | %.3f | %.2f | %.1f | %.2f |\n",
        c.Name.c_str(), c.Reference.c_str(), m.Voxels, m.ReferenceVoxels, m.Dice,
        m.MeanSurfaceDistance, m.HausdorffDistance, c.Seconds);
      md << line;
      std::snprintf(line, sizeof(line), "%s,%zu,%zu,%.4f,%.3f,%.2f,%.3f\n", c.Name.c_str(),
        m.Voxels, m.ReferenceVoxels, m.Dice, m.MeanSurfaceDistance, m.HausdorffDistance, c.Seconds);
      csv << line;
      std::printf("%s: dice=%.3f mean_surface_distance_mm=%.2f hausdorff_mm=%.1f voxels=%zu "
                  "reference_voxels=%zu seconds=%.2f\n",
        c.Name.c_str(), m.Dice, m.MeanSurfaceDistance, m.HausdorffDistance, m.Voxels,
        m.ReferenceVoxels, c.Seconds);
      details += "\n- **" + c.Name + "**: " + c.Pipeline + ".\n";
      for (const auto& note : c.Notes)
      {
        details += "  - " + note + "\n";
        std::printf("  %s\n", note.c_str());
      }
      std::fflush(stdout);
    }
    md << details;
    if (!md || !csv)
      throw lumen::Error(out + ": writing the results failed");
    std::cout << "wrote results.md and results.csv in " << out << "\n";
    return 0;
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "lumen-segment-bench: out of memory\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "lumen-segment-bench: " << e.what() << "\n";
  }
  return 1;
}
