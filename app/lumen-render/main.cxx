// lumen-render: renders one scene to a PNG without a window (ARCHITECTURE.md, command line).
#include "lumenBatchRender.h"
#include "lumenBuiltinRenderingMethods.h"
#include "lumenError.h"
#include "lumenHeadlessDisplay.h"
#include "lumenPresetLibrary.h"
#include "lumenRenderArguments.h"

#include <vtkImageData.h>
#include <vtkLogger.h>

#include <iostream>
#include <new>

int main(int argc, char* argv[])
{
  // VTK's own messages reach the user as lumen::Error lines (VTKMessageCapture), not as loguru
  // output on stderr.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  lumen::RenderArguments arguments;
  try
  {
    arguments = lumen::ParseRenderArguments(std::vector<std::string>(argv + 1, argv + argc));
  }
  catch (const lumen::Error& e)
  {
    std::cerr << "lumen-render: " << e.what() << "\n";
    return 2;
  }
  const lumen::RenderSettings& settings = arguments.Settings;
  const lumen::RenderingMethodRegistry& registry = lumen::BuiltinRenderingMethods();
  try
  {
    if (arguments.Help)
    {
      std::cout << lumen::RenderUsage();
      return 0;
    }
    if (arguments.ListMappers || arguments.ListPresets)
    {
      if (arguments.ListMappers)
      {
        for (const auto& name : registry.Names())
        {
          std::cout << name << "\t" << registry.Get(name).Description << "\n";
        }
      }
      if (arguments.ListPresets)
      {
        for (const auto& name : lumen::PresetLibrary().Names())
        {
          std::cout << name << "\n";
        }
      }
      return 0;
    }
    // Check everything that does not need the volume before loading it.
    const lumen::Preset preset = lumen::PresetLibrary().Load(settings.PresetName);
    lumen::RenderingMethodRegistry::Validate(
      registry.Get(settings.Mapper), lumen::EffectivePreset(preset, settings), settings);

    // The segments are read first: a bad table is reported before the volume is loaded.
    if (!settings.Segments.empty())
    {
      lumen::ReadSegmentTableFile(lumen::SegmentTablePath(settings.Segments));
    }
    std::vector<std::string> warnings;
    const auto volume = lumen::LoadSceneVolume(settings, &warnings);
    const lumen::SceneLabels labels = lumen::LoadSceneLabels(settings, volume);
    warnings.insert(warnings.end(), labels.Warnings.begin(), labels.Warnings.end());
    lumen::HeadlessDisplay display;
    const lumen::BatchResult result =
      lumen::RenderScene(volume, preset, settings, registry, &labels);
    if (!settings.Output.empty())
    {
      lumen::WritePNG(result.Image, settings.Output);
      std::cout << "wrote " << settings.Output << "\n";
    }
    if (settings.Frames > 0)
    {
      std::cout << "median_frame_ms=" << result.MedianFrameMilliseconds << "\n";
    }
    // The loader's warnings, once the render succeeded (an error stays one line).
    for (const std::string& warning : warnings)
    {
      std::cerr << "lumen-render: warning: " << warning << "\n";
    }
    return 0;
  }
  catch (const lumen::Error& e)
  {
    std::cerr << "lumen-render: " << e.what() << "\n";
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "lumen-render: out of memory\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "lumen-render: " << e.what() << "\n";
  }
  return 1;
}
