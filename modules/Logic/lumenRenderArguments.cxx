#include "lumenRenderArguments.h"

#include "lumenError.h"
#include "lumenOptionParsing.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace
{
bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}

std::string lumen::RenderUsage()
{
  return R"(Usage: lumen-render [options]
Renders one volume scene to a PNG without a window (a private Xvfb is started when DISPLAY is unset).

Scene
  --input PATH            DICOM folder, DICOMDIR or file, or a volume file (.vti, .mha/.mhd,
                          .nrrd/.nhdr, .nii/.nii.gz)
  --series UID|INDEX      which DICOM series, when the input holds several (see lumen-info)
  --phantom               the embedded CT-angiography phantom (the default without --input)
  --labels PATH           a label map on the image grid (.nrrd/.nhdr, .mha/.mhd, .nii/.nii.gz,
                          .vti; uint8 or uint16 labels)
  --segments FILE.json|NAME  per-segment transfer functions (docs/label-maps.md), a file
                          or a shipped table (phantom-vessels, phantom-bone); with the
                          phantom and no --labels, its ground-truth labels are used
  --resample-labels       resample --labels onto the image grid by nearest label when the
                          grids differ (otherwise a different grid is an error)
  --out FILE.png          where the image goes (required unless --frames is given)
  --size WxH              image size, 16..8192 each; default 512x512
  --mapper NAME           rendering method; default lumen-raycast (see --list-mappers)
  --preset NAME|FILE.json transfer function and shading; default ct-angio (see --list-presets)
Overrides of the preset
  --blend MODE            composite, mip, minip, average, additive, isosurface
  --iso VALUE             iso-value for --blend isosurface
  --sample-distance MM    step along the ray in mm; default half the smallest voxel spacing
  --interpolation MODE    nearest, linear, cubic
  --classification MODE   pre or post
  --shade | --no-shade    shading on or off
  --gradient MODE         central or forward
Lumen extensions (refused by mappers that lack them)
  --image-sample-distance N  one ray per NxN pixels, upsampled (1..16)
  --jitter                deterministic per-pixel offset of the ray start, against wood grain
  --early-termination A   front-to-back compositing stops at opacity A (0.5..1)
  --back-to-front         composite back to front instead of front to back (to verify)
  --slices N              texture slicing (3D): N slices across the volume's depth
                          (1..16384), instead of --sample-distance
  --pre-integration       pre-integrated classification of each segment (lumen-raycast) or
                          slab (texture slicing) by the values at its two ends
  --no-opacity-correction texture slicing: no opacity correction for the slab length (shows
                          the textbook's brightness artifacts)
Camera (applied to VTK's default camera after ResetCamera)
  --azimuth DEG --elevation DEG --zoom F
  --parallel              parallel projection
  --background R,G,B      background colour, components in [0,1]; default 0,0,0
Timing
  --frames N              renders N frames, each turned by 360/N degrees of azimuth, and prints
                          median_frame_ms=<value> as its last line
Information
  --list-mappers          prints the rendering methods and exits
  --list-presets          prints the shipped presets and exits
  --help                  prints this text and exits

A mapper that lacks a requested feature is an error, not a silent fallback.
Exit status: 0 on success, 2 for a bad command line, 1 for any other failure.
)";
}

namespace
{
// The values of the options, read in turn; also what the checks of combinations need to know.
struct ArgumentCursor
{
  const std::vector<std::string>& Args;
  size_t Index = 0;
  bool Phantom = false;
  bool Input = false;

  // The value after `option`, which must not look like an option itself.
  const std::string& Value(const std::string& option)
  {
    if (this->Index + 1 >= this->Args.size() || this->Args[this->Index + 1].rfind("--", 0) == 0)
    {
      throw lumen::Error(option + ": missing value");
    }
    return this->Args[++this->Index];
  }
};

// A mode of one of lumen::FromString's enumerations; `expected` lists the names in the error.
template <class Mode>
Mode ParseMode(const std::string& option, const std::string& text, const char* expected)
{
  Mode mode;
  if (!lumen::FromString(text, mode))
  {
    throw lumen::Error(option + ": unknown mode '" + text + "' (expected " + expected + ")");
  }
  return mode;
}

// A path that must not be empty.
std::string ParsePath(const std::string& option, const std::string& text)
{
  if (text.empty())
  {
    throw lumen::Error(option + ": empty path");
  }
  return text;
}

// --background R,G,B, each in [0,1].
void ParseBackground(const std::string& text, std::array<double, 3>& background)
{
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ','))
  {
    parts.push_back(part);
  }
  if (parts.size() != 3)
  {
    throw lumen::Error("--background: '" + text + "' is not R,G,B");
  }
  for (int c = 0; c < 3; ++c)
  {
    background[c] = lumen::ParseNumber("--background", parts[c], 0.0, 1.0);
  }
}

// The options of the Information section; false when `option` is not one of them.
bool ParseInformationOption(const std::string& option, lumen::RenderArguments& parsed)
{
  if (option == "--help" || option == "-h")
  {
    parsed.Help = true;
  }
  else if (option == "--list-mappers")
  {
    parsed.ListMappers = true;
  }
  else if (option == "--list-presets")
  {
    parsed.ListPresets = true;
  }
  else
  {
    return false;
  }
  return true;
}

// The options of the Scene section; false when `option` is not one of them.
bool ParseSceneOption(const std::string& option, ArgumentCursor& cursor, lumen::RenderSettings& s)
{
  if (option == "--input")
  {
    s.Input = ParsePath("--input", cursor.Value(option));
    cursor.Input = true;
  }
  else if (option == "--series")
  {
    s.Series = cursor.Value(option);
  }
  else if (option == "--phantom")
  {
    cursor.Phantom = true;
  }
  else if (option == "--labels")
  {
    s.Labels = ParsePath("--labels", cursor.Value(option));
  }
  else if (option == "--segments")
  {
    s.Segments = ParsePath("--segments", cursor.Value(option));
  }
  else if (option == "--resample-labels")
  {
    s.ResampleLabels = true;
  }
  else if (option == "--out")
  {
    s.Output = cursor.Value(option);
    if (!EndsWith(s.Output, ".png") && !EndsWith(s.Output, ".PNG"))
    {
      throw lumen::Error("--out: '" + s.Output + "' must end in .png");
    }
  }
  else if (option == "--size")
  {
    s.Size = lumen::ParseSize("--size", cursor.Value(option), 16, 8192);
  }
  else if (option == "--mapper")
  {
    s.Mapper = cursor.Value(option);
  }
  else if (option == "--preset")
  {
    s.PresetName = cursor.Value(option);
  }
  else
  {
    return false;
  }
  return true;
}

// The options of the section "Overrides of the preset"; false when `option` is not one of them.
bool ParseOverrideOption(
  const std::string& option, ArgumentCursor& cursor, lumen::RenderSettings& s)
{
  if (option == "--blend")
  {
    s.Blend = ParseMode<lumen::BlendMode>(
      option, cursor.Value(option), "composite, mip, minip, average, additive or isosurface");
  }
  else if (option == "--iso")
  {
    s.IsoValue = lumen::ParseNumber("--iso", cursor.Value(option));
  }
  else if (option == "--sample-distance")
  {
    s.SampleDistance =
      lumen::ParseNumber("--sample-distance", cursor.Value(option), 0.0, 1e6, true);
  }
  else if (option == "--interpolation")
  {
    s.InterpolationMode =
      ParseMode<lumen::Interpolation>(option, cursor.Value(option), "nearest, linear or cubic");
  }
  else if (option == "--classification")
  {
    s.ClassificationMode =
      ParseMode<lumen::Classification>(option, cursor.Value(option), "pre or post");
  }
  else if (option == "--shade")
  {
    s.Shade = true;
  }
  else if (option == "--no-shade")
  {
    s.Shade = false;
  }
  else if (option == "--gradient")
  {
    s.Gradient = ParseMode<lumen::GradientMode>(option, cursor.Value(option), "central or forward");
  }
  else
  {
    return false;
  }
  return true;
}

// The options of the Camera section; false when `option` is not one of them.
bool ParseCameraOption(const std::string& option, ArgumentCursor& cursor, lumen::RenderSettings& s)
{
  if (option == "--azimuth")
  {
    s.Camera.Azimuth = lumen::ParseNumber("--azimuth", cursor.Value(option), -36000.0, 36000.0);
  }
  else if (option == "--elevation")
  {
    s.Camera.Elevation = lumen::ParseNumber("--elevation", cursor.Value(option), -36000.0, 36000.0);
  }
  else if (option == "--zoom")
  {
    s.Camera.Zoom = lumen::ParseNumber("--zoom", cursor.Value(option), 0.0, 1e4, true);
  }
  else if (option == "--parallel")
  {
    s.Camera.Parallel = true;
  }
  else if (option == "--background")
  {
    ParseBackground(cursor.Value(option), s.Background);
  }
  else
  {
    return false;
  }
  return true;
}

// The options of the sections "Lumen extensions" and Timing; false when `option` is not one of
// them.
bool ParseExtensionOption(
  const std::string& option, ArgumentCursor& cursor, lumen::RenderSettings& s)
{
  if (option == "--image-sample-distance")
  {
    s.ImageSampleDistance =
      lumen::ParseInteger("--image-sample-distance", cursor.Value(option), 1, 16);
  }
  else if (option == "--jitter")
  {
    s.Jitter = true;
  }
  else if (option == "--early-termination")
  {
    s.EarlyTermination = lumen::ParseNumber("--early-termination", cursor.Value(option), 0.5, 1.0);
  }
  else if (option == "--back-to-front")
  {
    s.BackToFront = true;
  }
  else if (option == "--slices")
  {
    s.Slices = lumen::ParseInteger("--slices", cursor.Value(option), 1, 16384);
  }
  else if (option == "--pre-integration")
  {
    s.PreIntegration = true;
  }
  else if (option == "--no-opacity-correction")
  {
    s.OpacityCorrection = false;
  }
  else if (option == "--frames")
  {
    s.Frames = lumen::ParseInteger("--frames", cursor.Value(option), 1, 100000);
  }
  else
  {
    return false;
  }
  return true;
}

// The options that need or exclude others, once all are read.
void CheckCombinations(const lumen::RenderArguments& parsed, const ArgumentCursor& cursor)
{
  const lumen::RenderSettings& s = parsed.Settings;
  if (cursor.Phantom && cursor.Input)
  {
    throw lumen::Error("--phantom and --input exclude each other");
  }
  if (!s.Labels.empty() && s.Segments.empty())
  {
    throw lumen::Error("--labels: needs --segments FILE.json (the segments' transfer functions)");
  }
  if (!s.Segments.empty() && s.Labels.empty() && cursor.Input)
  {
    throw lumen::Error("--segments: needs --labels PATH for --input (only the phantom comes with "
                       "its own labels)");
  }
  if (s.ResampleLabels && s.Labels.empty())
  {
    throw lumen::Error("--resample-labels: needs --labels PATH");
  }
  if (!s.Series.empty() && !cursor.Input)
  {
    throw lumen::Error("--series: needs --input (a DICOM folder or file)");
  }
  if (!parsed.Help && !parsed.ListMappers && !parsed.ListPresets && s.Output.empty() &&
    s.Frames == 0)
  {
    throw lumen::Error("--out FILE.png is required (or --frames N to time without an image)");
  }
}
}

lumen::RenderArguments lumen::ParseRenderArguments(const std::vector<std::string>& args)
{
  RenderArguments parsed;
  RenderSettings& s = parsed.Settings;
  ArgumentCursor cursor{ args };
  for (; cursor.Index < args.size(); ++cursor.Index)
  {
    const std::string& option = args[cursor.Index];
    if (!ParseInformationOption(option, parsed) && !ParseSceneOption(option, cursor, s) &&
      !ParseOverrideOption(option, cursor, s) && !ParseCameraOption(option, cursor, s) &&
      !ParseExtensionOption(option, cursor, s))
    {
      throw lumen::Error("unknown option '" + option + "' (see --help)");
    }
  }
  CheckCombinations(parsed, cursor);
  return parsed;
}
