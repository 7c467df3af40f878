// lumen-convert PATH OUT.(mha|vti) [--series UID|INDEX]: writes the volume Lumen loads from PATH,
// voxel for voxel, with spacing, origin and direction (ARCHITECTURE.md, command line).
#include "lumenError.h"
#include "lumenVolumeFileWriter.h"
#include "lumenVolumeLoader.h"

#include <vtkImageData.h>
#include <vtkLogger.h>

#include <iostream>
#include <new>

namespace
{
const char* Usage =
  "usage: lumen-convert PATH OUT.(mha|vti) [--series UID|INDEX]\n"
  "  PATH      a DICOM folder, DICOMDIR or file, or a volume file (.vti, .mha, .mhd, .nrrd,\n"
  "            .nhdr, .nii, .nii.gz)\n"
  "  OUT       MetaImage (.mha, with TransformMatrix) or VTK XML image data (.vti, with\n"
  "            Direction)\n"
  "  --series  the series to convert (SeriesInstanceUID or 0-based index, as lumen-info lists\n"
  "            them) when PATH holds several\n"
  "Warnings about the volume (tilt, uneven spacing, ...) are printed on stderr.\n";

struct Arguments
{
  std::string Path;
  std::string Output;
  std::string Series;
  bool Help = false;
};

bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Arguments Parse(int argc, char* argv[])
{
  Arguments a;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
      a.Help = true;
    else if (arg == "--series")
    {
      if (i + 1 >= argc || std::string(argv[i + 1]).empty())
        throw lumen::Error("--series: missing value");
      a.Series = argv[++i];
    }
    else if (arg.rfind("--", 0) == 0)
      throw lumen::Error(arg + ": unknown option (see --help)");
    else if (a.Path.empty())
      a.Path = arg;
    else if (a.Output.empty())
      a.Output = arg;
    else
      throw lumen::Error(arg + ": unexpected argument (PATH and OUT only)");
  }
  if (a.Help)
    return a;
  if (a.Output.empty())
    throw lumen::Error(
      "missing " + std::string(a.Path.empty() ? "PATH and OUT" : "OUT") + " (see --help)");
  if (!EndsWith(a.Output, ".mha") && !EndsWith(a.Output, ".vti"))
    throw lumen::Error(a.Output + ": the output must end in .mha or .vti");
  return a;
}
}

int main(int argc, char* argv[])
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  Arguments arguments;
  try
  {
    arguments = Parse(argc, argv);
  }
  catch (const lumen::Error& e)
  {
    std::cerr << "lumen-convert: " << e.what() << "\n";
    return 2;
  }
  if (arguments.Help)
  {
    std::cout << Usage;
    return 0;
  }
  try
  {
    const lumen::LoadedVolume volume = lumen::LoadVolume(arguments.Path, arguments.Series);
    lumen::WriteVolumeFile(volume.Image, arguments.Output);
    for (const auto& w : volume.Warnings)
      std::cerr << "lumen-convert: warning: " << w << "\n";
    std::cout << "wrote " << arguments.Output << "\n";
    return 0;
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "lumen-convert: out of memory\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "lumen-convert: " << e.what() << "\n";
  }
  return 1;
}
