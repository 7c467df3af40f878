#include "lumenBenchSuite.h"

#include "lumenBatchRender.h"
#include "lumenBenchRunner.h"
#include "lumenBuiltinRenderingMethods.h"
#include "lumenError.h"
#include "lumenImageMetrics.h"
#include "lumenPresetLibrary.h"
#include "lumenScenePhantoms.h"
#include "lumenSegmentTable.h"
#include "lumenVolumeMapperBase.h"
#include "lumenVolumeScene.h"

#include <vtkImageData.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

namespace
{
std::string Number(double value, const char* format = "%.4g")
{
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

std::string Grid(vtkImageData* volume)
{
  int d[3];
  volume->GetDimensions(d);
  const double* s = volume->GetSpacing();
  return std::to_string(d[0]) + "×" + std::to_string(d[1]) + "×" + std::to_string(d[2]) +
    " voxels of " + Number(s[0]) + "×" + Number(s[1]) + "×" + Number(s[2]) + " mm, " +
    volume->GetScalarTypeAsString();
}

lumen::RenderSettings Settings(
  const std::string& mapper, const std::array<int, 2>& size, double sampleDistance)
{
  lumen::RenderSettings settings;
  settings.Mapper = mapper;
  settings.Size = size;
  settings.SampleDistance = sampleDistance;
  return settings;
}

// A benchmark setting as lumen-render would pass it: a sample distance, a slice count or
// neither, pre-integration and opacity correction.
lumen::RenderSettings Settings(const std::string& mapper, const std::array<int, 2>& size,
  const lumen::BenchSetting& setting, double smallestSpacing)
{
  lumen::RenderSettings settings;
  settings.Mapper = mapper;
  settings.Size = size;
  if (setting.Divisor > 0.0)
  {
    settings.SampleDistance = smallestSpacing / setting.Divisor;
  }
  if (setting.Slices > 0)
  {
    settings.Slices = setting.Slices;
  }
  settings.PreIntegration = setting.PreIntegration;
  settings.OpacityCorrection = setting.OpacityCorrection;
  return settings;
}

// The reference: lumen-raycast through the registry like every method, accumulating in double
// without early ray termination.
lumen::RenderSettings ReferenceSettings(const std::array<int, 2>& size, double step)
{
  lumen::RenderSettings settings = Settings("lumen-raycast", size, step);
  settings.DoublePrecision = true;
  settings.EarlyTermination = 1.0;
  return settings;
}
}

lumen::BenchSuite::BenchSuite(const BenchOptions& options)
  : Options(options)
  , Registry(BuiltinRenderingMethods())
{
  const auto& views = scenes::StandardViews();
  this->Views.assign(views.begin(), views.begin() + options.Views);
}

std::vector<lumen::BenchSetting> lumen::BenchSuite::SettingsFor(const std::string& mapper) const
{
  const RenderingCapabilities& c = this->Registry.Get(mapper).Capabilities;
  if (c.Slices)
  {
    return SliceCountSettings(this->Options.Slices, c.PreIntegration);
  }
  if (!c.SampleDistance)
  {
    return VoxelPlaneSettings(c.PreIntegration, c.OpacityCorrectionSwitch);
  }
  return mapper == "lumen-raycast" ? LumenRaycastBenchSettings() : BenchSettings();
}

void lumen::BenchSuite::RunScene(const std::string& name)
{
  std::cout << "== " << name << std::endl;
  SceneInfo info;
  info.Name = name;
  BenchScene scene;
  try
  {
    scene =
      LoadBenchScene(name, this->Options.DataDirectory, this->Options.OutputDirectory + "/data");
  }
  catch (const lumen::Error& e)
  {
    std::cerr << "lumen-bench: " << name << ": " << e.what() << std::endl;
    scene.Note = e.what();
    this->Failed = true;
  }
  info.Preset = scene.PresetName;
  info.Source = scene.Source;
  info.Note = scene.Note;
  if (!scene.Volume)
  {
    std::cout << "[" << name << "] skipped: " << scene.Note << std::endl;
    info.Skipped = true;
    this->Run.Scenes.push_back(info);
    return;
  }
  info.Grid = Grid(scene.Volume);
  this->Run.Scenes.push_back(info);
  std::cout << "[" << name << "] " << info.Grid << ", preset " << scene.PresetName
            << (scene.Note.empty() ? "" : "; " + scene.Note) << std::endl;
  try
  {
    const Preset preset = PresetLibrary().Load(scene.PresetName);
    this->RenderReferences(scene, preset);
    const bool gradientOpacity = !preset.GradientOpacity.empty();
    std::vector<Timing> timings;
    for (const auto& mapper : this->Options.Mappers)
    {
      for (const auto& setting : this->SettingsFor(mapper))
      {
        if (setting.PreIntegration && gradientOpacity)
        {
          // Validate refuses it; the variant scene below measures it.
          this->NotApplicable.push_back({ name, mapper, setting.Label,
            "preset " + preset.Name + " has gradient opacity; see " + name +
              "-no-gradient-opacity" });
          continue;
        }
        timings.push_back({ mapper, setting, {} });
      }
    }
    this->RenderRounds(scene, preset, timings);
    for (const auto& mapper : this->Options.Mappers)
    {
      if (mapper == "lumen-raycast" || mapper == "vtk-fixed" || mapper == "vtk-gpu")
      {
        this->RenderInteraction(scene, preset, mapper);
      }
    }
    if (name == "phantom")
    {
      for (const auto& mapper : this->Options.Mappers)
      {
        if (mapper.rfind("lumen-", 0) == 0)
        {
          this->RenderLabels(scene, preset, mapper);
        }
      }
    }
    if (gradientOpacity)
    {
      this->RunWithoutGradientOpacity(scene, preset);
    }
  }
  catch (const lumen::Error& e)
  {
    std::cerr << "lumen-bench: " << name << ": " << e.what() << std::endl;
    this->Failed = true;
  }
}

void lumen::BenchSuite::RunWithoutGradientOpacity(const BenchScene& scene, const Preset& preset)
{
  std::vector<std::string> slicers;
  for (const auto& mapper : this->Options.Mappers)
  {
    if (this->Registry.Get(mapper).Capabilities.PreIntegration)
    {
      slicers.push_back(mapper);
    }
  }
  if (slicers.empty())
  {
    return;
  }
  BenchScene variant = scene;
  variant.Name = scene.Name + "-no-gradient-opacity";
  Preset plain = preset;
  plain.GradientOpacity.clear();
  plain.Name = preset.Name + " without gradient_opacity";
  SceneInfo info;
  info.Name = variant.Name;
  info.Preset = plain.Name;
  info.Source = scene.Source;
  info.Grid = Grid(scene.Volume);
  info.Note = std::string(scene.Note.empty() ? "" : scene.Note + ". ") + "The scene " + scene.Name +
    " with its preset's gradient_opacity removed, for the "
    "pre-integration comparison (pre-integration refuses gradient opacity); its own reference";
  this->Run.Scenes.push_back(info);
  std::cout << "== " << variant.Name << " (preset " << plain.Name << ")" << std::endl;
  this->RenderReferences(variant, plain);
  // The ray caster is the yardstick on this transfer function too; the VTK mappers are not
  // repeated.
  std::vector<std::string> mappers;
  for (const auto& mapper : this->Options.Mappers)
  {
    if (mapper == "lumen-raycast" ||
      std::find(slicers.begin(), slicers.end(), mapper) != slicers.end())
    {
      mappers.push_back(mapper);
    }
  }
  std::vector<Timing> timings;
  for (const auto& mapper : mappers)
  {
    for (const auto& setting : this->SettingsFor(mapper))
    {
      timings.push_back({ mapper, setting, {} });
    }
  }
  this->RenderRounds(variant, plain, timings);
}

void lumen::BenchSuite::RenderRounds(
  const BenchScene& scene, const Preset& preset, std::vector<Timing>& timings)
{
  for (int round = 0; round < this->Options.Rounds; ++round)
  {
    if (this->Options.Rounds > 1)
    {
      std::cout << "[" << scene.Name << "] timing round " << round + 1 << " of "
                << this->Options.Rounds << (round % 2 ? " (reverse order)" : "") << std::endl;
    }
    const size_t n = timings.size();
    for (size_t i = 0; i < n; ++i)
    {
      // Odd rounds run the list backwards: a linear drift of the machine's speed then adds the
      // same to every setting's pooled frames.
      this->RenderMapper(scene, preset, timings[round % 2 ? n - 1 - i : i], round);
    }
  }
}

std::string lumen::BenchSuite::ImagePath(
  const std::string& scene, const std::string& view, const std::string& what) const
{
  return this->Options.OutputDirectory + "/" + scene + "-" + view + "-" + what + ".png";
}

void lumen::BenchSuite::RenderReferences(const BenchScene& scene, const Preset& preset)
{
  const double step = SmallestSpacing(scene.Volume) / ReferenceDivisor;
  VolumeScene reference(this->Registry);
  reference.SetImage(scene.Volume);
  reference.Apply(preset, ReferenceSettings(this->Options.Size, step));
  BenchWindow window(reference, this->Options.Size);
  this->ReferenceImages.clear();
  std::vector<ReferenceRow> rows;
  for (const auto& view : this->Views)
  {
    const BenchFrame frame = window.RenderOnce(view);
    if (this->Run.Machine.OpenGL.empty() || this->Run.Machine.OpenGL == "unknown")
    {
      this->Run.Machine = DescribeMachine(window.OpenGLRenderer());
    }
    this->ReferenceImages[view.Name] = frame.Image;
    WritePNG(frame.Image, this->ImagePath(scene.Name, view.Name, "reference"));
    ReferenceRow row;
    row.Scene = scene.Name;
    row.View = view.Name;
    row.SampleDistance = step;
    row.Milliseconds = frame.MedianMilliseconds;
    rows.push_back(row);
    std::cout << "[" << scene.Name << "/" << view.Name << "] reference spacing/16 (" << Number(step)
              << " mm): " << Number(frame.MedianMilliseconds, "%.0f") << " ms" << std::endl;
  }
  // Halving the step once more shows how far the reference itself is from converged.
  reference.Apply(preset, ReferenceSettings(this->Options.Size, step / 2));
  for (size_t v = 0; v < this->Views.size(); ++v)
  {
    const BenchView& view = this->Views[v];
    ReferenceRow& row = rows[v];
    const BenchFrame frame = window.RenderOnce(view);
    row.CheckSampleDistance = step / 2;
    row.CheckMilliseconds = frame.MedianMilliseconds;
    row.Change = CompareImages(frame.Image, this->ReferenceImages[view.Name]);
    std::cout << "[" << scene.Name << "/" << view.Name << "] reference check spacing/32 ("
              << Number(step / 2) << " mm): " << Number(frame.MedianMilliseconds, "%.0f")
              << " ms, change RMSE " << Number(row.Change.RMSE) << ", max "
              << Number(row.Change.MaxAbsError) << std::endl;
    this->References.push_back(row);
  }
}

void lumen::BenchSuite::RenderLabels(
  const BenchScene& scene, const Preset& preset, const std::string& mapper)
{
  const std::string tablePath = SegmentTablePath("phantom-vessels");
  try
  {
    const Phantom& phantom = scenes::SharedPhantom();
    SegmentTable same;
    for (std::uint16_t id = LabelSoftTissue; id <= LabelAneurysm; ++id)
    {
      Segment s;
      s.Id = id;
      s.TransferFunction = preset;
      same.Segments.push_back(s);
    }
    const SegmentTable segments = ReadSegmentTableFile(tablePath);
    // Half the smallest spacing; the 2D slicer's slices are the voxel planes.
    const bool planes = mapper == "lumen-slice2d";
    const double step = planes ? 0.0 : SmallestSpacing(scene.Volume) / 2.0;
    // Three scenes, each in its own window, rendered in turn per view: a load change on the
    // machine touches all three alike.
    VolumeScene plain(this->Registry), withSame(this->Registry), withSegments(this->Registry);
    VolumeScene* scenes[3] = { &plain, &withSame, &withSegments };
    const SegmentTable* tables[3] = { nullptr, &same, &segments };
    std::unique_ptr<BenchWindow> windows[3];
    for (int i = 0; i < 3; ++i)
    {
      scenes[i]->SetImage(scene.Volume);
      if (tables[i])
      {
        scenes[i]->SetLabels(phantom.Labels, *tables[i]);
      }
      RenderSettings settings = Settings(mapper, this->Options.Size, step);
      if (planes)
      {
        settings.SampleDistance.reset();
      }
      scenes[i]->Apply(preset, settings);
      windows[i] = std::make_unique<BenchWindow>(*scenes[i], this->Options.Size);
    }
    for (const auto& view : this->Views)
    {
      BenchFrame frames[3];
      for (int i = 0; i < 3; ++i)
      {
        frames[i] = windows[i]->RenderTimed(view, this->Options.Frames);
      }
      LabelRow row;
      row.Scene = scene.Name;
      row.View = view.Name;
      row.Mapper = mapper;
      row.Setting = planes ? "voxel-planes" : "spacing/2";
      row.SampleDistance = step;
      row.WithoutMilliseconds = frames[0].MedianMilliseconds;
      row.SameMilliseconds = frames[1].MedianMilliseconds;
      row.SegmentsMilliseconds = frames[2].MedianMilliseconds;
      row.SegmentsTable = vtksys::SystemTools::GetFilenameName(tablePath);
      row.SameMaxAbsChange = CompareImages(frames[1].Image, frames[0].Image).MaxAbsError;
      this->Labels.push_back(row);
      WritePNG(frames[2].Image, this->ImagePath(scene.Name, view.Name, mapper + "-labels"));
      std::cout << "[" << scene.Name << "/" << view.Name << "] " << mapper << " " << row.Setting
                << " labels: " << Number(row.WithoutMilliseconds, "%.1f") << " ms without, "
                << Number(row.SameMilliseconds, "%.1f") << " ms same image (max change "
                << Number(row.SameMaxAbsChange) << "), " << Number(row.SegmentsMilliseconds, "%.1f")
                << " ms " << row.SegmentsTable << std::endl;
    }
  }
  catch (const lumen::Error& e)
  {
    std::cerr << "lumen-bench: " << scene.Name << " " << mapper << " labels: " << e.what()
              << std::endl;
    this->Failed = true;
  }
}

void lumen::BenchSuite::RenderInteraction(
  const BenchScene& scene, const Preset& preset, const std::string& mapper)
{
  try
  {
    VolumeScene volume(this->Registry);
    volume.SetImage(scene.Volume);
    RenderSettings settings =
      Settings(mapper, this->Options.Size, SmallestSpacing(scene.Volume) / 2.0);
    settings.Interactive = true;
    volume.Apply(preset, settings);
    BenchWindow window(volume, this->Options.Size);
    for (const auto& view : this->Views)
    {
      // The interactive pass first: VTK's adaptive mappers time the frames before it.
      window.SetDesiredUpdateRate(15.0);
      const BenchFrame moving = window.RenderTimed(view, this->Options.Frames);
      window.SetDesiredUpdateRate(0.0001);
      const BenchFrame still = window.RenderTimed(view, this->Options.Frames);
      InteractionRow row;
      row.Scene = scene.Name;
      row.View = view.Name;
      row.Mapper = mapper;
      row.InteractiveMilliseconds = moving.MedianMilliseconds;
      row.StillMilliseconds = still.MedianMilliseconds;
      row.Interactive = CompareImages(moving.Image, this->ReferenceImages.at(view.Name));
      row.Still = CompareImages(still.Image, this->ReferenceImages.at(view.Name));
      this->Interaction.push_back(row);
      std::cout << "[" << scene.Name << "/" << view.Name << "] " << mapper
                << " interaction: " << Number(row.InteractiveMilliseconds, "%.1f")
                << " ms moving (RMSE " << Number(row.Interactive.RMSE) << "), "
                << Number(row.StillMilliseconds, "%.1f") << " ms still (RMSE "
                << Number(row.Still.RMSE) << ")" << std::endl;
    }
  }
  catch (const lumen::Error& e)
  {
    std::cerr << "lumen-bench: " << scene.Name << " " << mapper << " interaction: " << e.what()
              << std::endl;
    this->Failed = true;
  }
}

void lumen::BenchSuite::RenderMapper(
  const BenchScene& scene, const Preset& preset, Timing& timing, int round)
{
  const std::string& mapper = timing.Mapper;
  const BenchSetting& setting = timing.Setting;
  const double spacing = SmallestSpacing(scene.Volume);
  try
  {
    // A scene and window per setting, as lumen-render builds them: nothing a previous mapper
    // cached can help the next one.
    VolumeScene volume(this->Registry);
    volume.SetImage(scene.Volume);
    volume.Apply(preset, Settings(mapper, this->Options.Size, setting, spacing));
    BenchWindow window(volume, this->Options.Size);
    for (size_t v = 0; v < this->Views.size(); ++v)
    {
      const auto& view = this->Views[v];
      const BenchFrame frame = window.RenderTimed(view, this->Options.Frames);
      if (round > 0)
      {
        // A later round adds its frames to the first round's row (its image is the same scene's).
        if (v < timing.Rows.size())
        {
          BenchRow& row = this->Rows[timing.Rows[v]];
          row.Milliseconds.insert(
            row.Milliseconds.end(), frame.Milliseconds.begin(), frame.Milliseconds.end());
          row.MedianMilliseconds = Median(row.Milliseconds);
          std::cout << "[" << scene.Name << "/" << view.Name << "] " << mapper << " "
                    << setting.Label << " round " << round + 1 << ": median "
                    << Number(frame.MedianMilliseconds, "%.1f") << " ms, all rounds "
                    << Number(row.MedianMilliseconds, "%.1f") << " ms" << std::endl;
        }
        continue;
      }
      BenchRow row;
      row.Scene = scene.Name;
      row.View = view.Name;
      row.Mapper = mapper;
      row.Setting = setting.Label;
      row.Series = mapper + setting.Series;
      row.SampleDistance = setting.Divisor > 0.0 ? spacing / setting.Divisor : 0.0;
      if (const auto* lumenMapper = lumenVolumeMapperBase::SafeDownCast(volume.GetMapper()))
      {
        // What the last render (this view) drew: its planes, and in 2D the stack's spacing.
        const lumenVolumeMapperBase::FrameReport& drawn = lumenMapper->GetLastFrame();
        row.SlicesDrawn = drawn.Slices;
        if (drawn.StackAxis >= 0)
        {
          row.SampleDistance = scene.Volume->GetSpacing()[drawn.StackAxis];
        }
      }
      row.Milliseconds = frame.Milliseconds;
      row.MedianMilliseconds = frame.MedianMilliseconds;
      row.Error = CompareImages(frame.Image, this->ReferenceImages.at(view.Name));
      timing.Rows.push_back(this->Rows.size());
      this->Rows.push_back(row);
      if (v == 0)
      {
        WritePNG(
          frame.Image, this->ImagePath(scene.Name, view.Name, mapper + "-" + setting.FileTag));
      }
      std::cout << "[" << scene.Name << "/" << view.Name << "] " << mapper << " " << setting.Label;
      if (row.SampleDistance > 0.0)
      {
        std::cout << " (" << Number(row.SampleDistance) << " mm)";
      }
      if (row.SlicesDrawn > 0)
      {
        std::cout << " (" << row.SlicesDrawn << " slices drawn)";
      }
      std::cout << ": median " << Number(row.MedianMilliseconds, "%.1f") << " ms, RMSE "
                << Number(row.Error.RMSE) << ", max " << Number(row.Error.MaxAbsError) << ", SSIM "
                << Number(row.Error.SSIM, "%.4f") << std::endl;
    }
  }
  catch (const lumen::Error& e)
  {
    std::cerr << "lumen-bench: " << scene.Name << " " << mapper << " " << setting.Label << ": "
              << e.what() << std::endl;
    this->Failed = true;
  }
}

void lumen::BenchSuite::WriteOutputs() const
{
  const std::string& out = this->Options.OutputDirectory;
  WriteResultsCSV(out + "/results.csv", this->Rows);
  WriteReferenceCSV(out + "/reference.csv", this->References);
  // The plots first: results.md links those it finds beside it.
  for (const auto& scene : this->Run.Scenes)
  {
    if (!scene.Skipped)
    {
      WritePareto(out + "/pareto-" + scene.Name + ".png", this->Run, scene.Name, this->Rows,
        this->References);
    }
  }
  std::vector<std::string> pages = { out + "/results.md" };
  if (!this->Options.MarkdownFile.empty())
  {
    pages.push_back(this->Options.MarkdownFile);
  }
  for (const auto& page : pages)
  {
    WriteResultsMarkdown(page, this->Run, this->Rows, this->References, this->Labels,
      this->NotApplicable, this->Interaction);
  }
}
