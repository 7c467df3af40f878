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

lumen::RenderArguments lumen::ParseRenderArguments(const std::vector<std::string>& args)
{
  RenderArguments parsed;
  RenderSettings& s = parsed.Settings;
  bool phantom = false;
  bool input = false;
  for (size_t i = 0; i < args.size(); ++i)
  {
    const std::string& option = args[i];
    auto value = [&]() -> const std::string&
    {
      if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0)
      {
        throw lumen::Error(option + ": missing value");
      }
      return args[++i];
    };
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
    else if (option == "--input")
    {
      s.Input = value();
      if (s.Input.empty())
      {
        throw lumen::Error("--input: empty path");
      }
      input = true;
    }
    else if (option == "--series")
    {
      s.Series = value();
    }
    else if (option == "--phantom")
    {
      phantom = true;
    }
    else if (option == "--labels")
    {
      s.Labels = value();
      if (s.Labels.empty())
      {
        throw lumen::Error("--labels: empty path");
      }
    }
    else if (option == "--segments")
    {
      s.Segments = value();
      if (s.Segments.empty())
      {
        throw lumen::Error("--segments: empty path");
      }
    }
    else if (option == "--resample-labels")
    {
      s.ResampleLabels = true;
    }
    else if (option == "--out")
    {
      s.Output = value();
      if (!EndsWith(s.Output, ".png") && !EndsWith(s.Output, ".PNG"))
      {
        throw lumen::Error("--out: '" + s.Output + "' must end in .png");
      }
    }
    else if (option == "--size")
    {
      s.Size = ParseSize("--size", value(), 16, 8192);
    }
    else if (option == "--mapper")
    {
      s.Mapper = value();
    }
    else if (option == "--preset")
    {
      s.PresetName = value();
    }
    else if (option == "--blend")
    {
      const std::string& text = value();
      BlendMode mode;
      if (!FromString(text, mode))
      {
        throw lumen::Error("--blend: unknown mode '" + text +
          "' (expected composite, mip, minip, average, additive or isosurface)");
      }
      s.Blend = mode;
    }
    else if (option == "--iso")
    {
      s.IsoValue = ParseNumber("--iso", value());
    }
    else if (option == "--sample-distance")
    {
      s.SampleDistance = ParseNumber("--sample-distance", value(), 0.0, 1e6, true);
    }
    else if (option == "--interpolation")
    {
      const std::string& text = value();
      Interpolation mode;
      if (!FromString(text, mode))
      {
        throw lumen::Error(
          "--interpolation: unknown mode '" + text + "' (expected nearest, linear or cubic)");
      }
      s.InterpolationMode = mode;
    }
    else if (option == "--classification")
    {
      const std::string& text = value();
      Classification mode;
      if (!FromString(text, mode))
      {
        throw lumen::Error("--classification: unknown mode '" + text + "' (expected pre or post)");
      }
      s.ClassificationMode = mode;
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
      const std::string& text = value();
      GradientMode mode;
      if (!FromString(text, mode))
      {
        throw lumen::Error("--gradient: unknown mode '" + text + "' (expected central or forward)");
      }
      s.Gradient = mode;
    }
    else if (option == "--azimuth")
    {
      s.Camera.Azimuth = ParseNumber("--azimuth", value(), -36000.0, 36000.0);
    }
    else if (option == "--elevation")
    {
      s.Camera.Elevation = ParseNumber("--elevation", value(), -36000.0, 36000.0);
    }
    else if (option == "--zoom")
    {
      s.Camera.Zoom = ParseNumber("--zoom", value(), 0.0, 1e4, true);
    }
    else if (option == "--parallel")
    {
      s.Camera.Parallel = true;
    }
    else if (option == "--background")
    {
      const std::string& text = value();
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
        s.Background[c] = ParseNumber("--background", parts[c], 0.0, 1.0);
      }
    }
    else if (option == "--image-sample-distance")
    {
      s.ImageSampleDistance = ParseInteger("--image-sample-distance", value(), 1, 16);
    }
    else if (option == "--jitter")
    {
      s.Jitter = true;
    }
    else if (option == "--early-termination")
    {
      s.EarlyTermination = ParseNumber("--early-termination", value(), 0.5, 1.0);
    }
    else if (option == "--back-to-front")
    {
      s.BackToFront = true;
    }
    else if (option == "--slices")
    {
      s.Slices = ParseInteger("--slices", value(), 1, 16384);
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
      s.Frames = ParseInteger("--frames", value(), 1, 100000);
    }
    else
    {
      throw lumen::Error("unknown option '" + option + "' (see --help)");
    }
  }
  if (phantom && input)
  {
    throw lumen::Error("--phantom and --input exclude each other");
  }
  if (!s.Labels.empty() && s.Segments.empty())
  {
    throw lumen::Error("--labels: needs --segments FILE.json (the segments' transfer functions)");
  }
  if (!s.Segments.empty() && s.Labels.empty() && input)
  {
    throw lumen::Error("--segments: needs --labels PATH for --input (only the phantom comes with "
                       "its own labels)");
  }
  if (s.ResampleLabels && s.Labels.empty())
  {
    throw lumen::Error("--resample-labels: needs --labels PATH");
  }
  if (!s.Series.empty() && !input)
  {
    throw lumen::Error("--series: needs --input (a DICOM folder or file)");
  }
  if (!parsed.Help && !parsed.ListMappers && !parsed.ListPresets && s.Output.empty() &&
    s.Frames == 0)
  {
    throw lumen::Error("--out FILE.png is required (or --frames N to time without an image)");
  }
  return parsed;
}
