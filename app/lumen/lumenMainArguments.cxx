#include "lumenMainArguments.h"

#include "lumenBuiltinRenderingMethods.h"
#include "lumenError.h"

namespace
{
std::string MapperNames()
{
  std::string names;
  for (const std::string& name : lumen::BuiltinRenderingMethods().Names())
  {
    names += (names.empty() ? "" : ", ") + name;
  }
  return names;
}

std::string CheckedMapper(const std::string& name)
{
  if (name.empty())
  {
    throw lumen::Error("--mapper needs a rendering-method name (" + MapperNames() + ")");
  }
  lumen::BuiltinRenderingMethods().Get(name); // throws, listing the known names
  return name;
}
}

std::string lumen::MainUsage()
{
  return R"(usage: lumen [--mapper NAME] [--labels PATH [--resample-labels]]
             [--segments FILE.json|NAME] [--screenshot FILE.png] [PATH]

Shows a volume in a 3D view and in linked axial, coronal and sagittal views. PATH is a .vti,
.mha/.mhd, .nrrd/.nhdr or .nii/.nii.gz file, a DICOM file, or a folder holding one DICOM series
(with several, File > Open DICOM lists them); without it, the embedded CT-angiography phantom.
The 3D view's rendering method and its settings are chosen in View > 3D rendering settings.

  --mapper NAME          render the 3D view with this method instead of lumen-raycast, as if
                         chosen in the settings panel; NAME is one of
                         )" +
    MapperNames() + R"(
  --labels PATH          a label map on the volume's grid (NRRD, MHA, NIfTI, VTI) to edit in the
                         Segments dock; labels the table lacks get segments of their own
  --resample-labels      take --labels on another grid by nearest label (else an error)
  --segments FILE|NAME   a segment table (JSON, or a shipped name such as phantom-vessels);
                         with the phantom and no --labels, its ground-truth labels
  --screenshot FILE.png  after the first render of all views, save the whole window as PNG
                         and exit
  -h, --help             show this help and exit

Qt takes its settings from the environment (QT_QPA_PLATFORM, QT_SCALE_FACTOR, ...), not from
options. Exit status: 0 on success, 1 when PATH cannot be loaded, the mapper cannot render the
default preset, the labels or segments cannot be read, or FILE.png cannot be written, 2 on a bad
command line (an unknown NAME included).
)";
}

lumen::MainArguments lumen::ParseMainArguments(const std::vector<std::string>& arguments)
{
  const std::string screenshotEquals = "--screenshot=";
  const std::string mapperEquals = "--mapper=";
  MainArguments parsed;
  bool optionsEnded = false;
  bool havePath = false;
  for (size_t i = 0; i < arguments.size(); ++i)
  {
    const std::string& argument = arguments[i];
    const bool isOption = !optionsEnded && argument.size() > 1 && argument[0] == '-';
    if (!isOption)
    {
      if (havePath)
      {
        throw lumen::Error("unexpected argument '" + argument + "': only one PATH is accepted");
      }
      parsed.Path = argument;
      havePath = true;
    }
    else if (argument == "--")
    {
      optionsEnded = true;
    }
    else if (argument == "-h" || argument == "--help")
    {
      parsed.Help = true;
    }
    else if (argument == "--screenshot")
    {
      if (i + 1 >= arguments.size() || arguments[i + 1].empty())
      {
        throw lumen::Error("--screenshot needs a file name");
      }
      parsed.Screenshot = arguments[++i];
    }
    else if (argument == "--resample-labels")
    {
      parsed.ResampleLabels = true;
    }
    else if (argument == "--labels" || argument == "--segments")
    {
      if (i + 1 >= arguments.size() || arguments[i + 1].empty())
      {
        throw lumen::Error(argument + " needs a file name");
      }
      (argument == "--labels" ? parsed.Labels : parsed.Segments) = arguments[++i];
    }
    else if (argument == "--mapper")
    {
      parsed.Mapper = CheckedMapper(i + 1 < arguments.size() ? arguments[++i] : std::string());
    }
    else if (argument.rfind(mapperEquals, 0) == 0)
    {
      parsed.Mapper = CheckedMapper(argument.substr(mapperEquals.size()));
    }
    else if (argument.rfind(screenshotEquals, 0) == 0)
    {
      parsed.Screenshot = argument.substr(screenshotEquals.size());
      if (parsed.Screenshot.empty())
      {
        throw lumen::Error("--screenshot needs a file name");
      }
    }
    else
    {
      throw lumen::Error("unknown option '" + argument + "' (see lumen --help)");
    }
  }
  if (parsed.ResampleLabels && parsed.Labels.empty())
  {
    throw lumen::Error("--resample-labels needs --labels");
  }
  if (havePath && parsed.Path.empty())
  {
    throw lumen::Error("PATH is empty");
  }
  return parsed;
}
