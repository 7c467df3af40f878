// lumen-bench: the speed/accuracy benchmark of the rendering methods (ARCHITECTURE.md, "The
// benchmark"). See --help (lumenBenchOptions.cxx) for what it measures and writes.
#include "lumenBenchOptions.h"
#include "lumenBenchReport.h"
#include "lumenBenchSuite.h"
#include "lumenError.h"
#include "lumenHeadlessDisplay.h"

#include <vtkLogger.h>
#include <vtksys/SystemTools.hxx>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <new>

int main(int argc, char* argv[])
{
  // VTK's own messages reach the user as lumen::Error lines, not as loguru output on stderr.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  lumen::BenchOptions options;
  try
  {
    options = lumen::ParseBenchOptions(std::vector<std::string>(argv + 1, argv + argc));
  }
  catch (const lumen::Error& e)
  {
    std::cerr << "lumen-bench: " << e.what() << "\n";
    return 2;
  }
  if (options.Help)
  {
    std::cout << lumen::BenchUsage();
    return 0;
  }
  try
  {
    if (!vtksys::SystemTools::MakeDirectory(options.OutputDirectory) ||
      !vtksys::SystemTools::FileIsDirectory(options.OutputDirectory))
    {
      throw lumen::Error("--out: cannot create the directory " + options.OutputDirectory);
    }
    if (!options.MarkdownFile.empty())
    {
      const std::string folder = vtksys::SystemTools::GetFilenamePath(
        vtksys::SystemTools::CollapseFullPath(options.MarkdownFile));
      if (!vtksys::SystemTools::FileIsDirectory(folder))
      {
        throw lumen::Error("--markdown: the folder " + folder + " does not exist");
      }
    }
    const auto start = std::chrono::steady_clock::now();
    lumen::HeadlessDisplay display;
    lumen::BenchSuite suite(options);
    suite.Run.CommandLine = lumen::BenchCommandLine(std::vector<std::string>(argv, argv + argc));
    suite.Run.Date = lumen::CurrentDateUTC();
    suite.Run.DataDirectory = options.DataDirectory;
    suite.Run.OutputDirectory = vtksys::SystemTools::CollapseFullPath(options.OutputDirectory);
    suite.Run.Size = options.Size;
    suite.Run.Frames = options.Frames;
    suite.Run.Rounds = options.Rounds;
    suite.Run.Mappers = options.Mappers;
    suite.Run.LoadAtStart = lumen::LoadAverage();
    for (const auto& scene : options.Scenes)
    {
      suite.RunScene(scene);
      suite.Run.Seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      suite.Run.LoadAtEnd = lumen::LoadAverage();
      if (suite.Run.Machine.VTK.empty())
      {
        suite.Run.Machine = lumen::DescribeMachine("unknown"); // no scene rendered yet
      }
      // Written after every scene, so that an interrupted run keeps what it measured.
      suite.WriteOutputs();
    }
    char minutes[32];
    std::snprintf(minutes, sizeof(minutes), "%.1f", suite.Run.Seconds / 60.0);
    std::cout << "wrote results.csv, reference.csv, results.md and pareto-*.png in "
              << options.OutputDirectory
              << (options.MarkdownFile.empty() ? "" : ", and " + options.MarkdownFile) << " ("
              << minutes << " min)" << std::endl;
    return suite.Failed ? 1 : 0;
  }
  catch (const lumen::Error& e)
  {
    std::cerr << "lumen-bench: " << e.what() << "\n";
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "lumen-bench: out of memory\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "lumen-bench: " << e.what() << "\n";
  }
  return 1;
}
