#include "lumenBatchRender.h"

#include "lumenError.h"
#include "lumenLabelMap.h"
#include "lumenPhantom.h"
#include "lumenPresetLibrary.h"
#include "lumenVTKMessageCapture.h"
#include "lumenVolumeLoader.h"
#include "lumenVolumeScene.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <chrono>

vtkSmartPointer<vtkImageData> lumen::LoadSceneVolume(
  const RenderSettings& settings, std::vector<std::string>* warnings)
{
  if (settings.Input.empty())
  {
    return MakePhantom().Image;
  }
  LoadedVolume loaded = LoadVolume(settings.Input, settings.Series);
  if (warnings)
  {
    *warnings = loaded.Warnings;
  }
  return loaded.Image;
}

lumen::SceneLabels lumen::LoadSceneLabels(const RenderSettings& settings, vtkImageData* volume)
{
  SceneLabels labels;
  if (settings.Labels.empty() && settings.Segments.empty())
  {
    return labels;
  }
  if (!settings.Labels.empty())
  {
    LabelMapOptions options;
    options.Resample = settings.ResampleLabels;
    labels.Labels = ReadLabelMap(settings.Labels, volume, options, &labels.Warnings);
  }
  else if (settings.Input.empty())
  {
    labels.Labels = MakePhantom().Labels;
  }
  else
  {
    throw lumen::Error("--segments: needs --labels PATH for --input");
  }
  if (!settings.Segments.empty())
  {
    labels.Segments = ReadSegmentTableFile(SegmentTablePath(settings.Segments));
  }
  return labels;
}

lumen::BatchResult lumen::RenderScene(vtkImageData* volume, const Preset& preset,
  const RenderSettings& settings, const RenderingMethodRegistry& registry,
  const SceneLabels* labels)
{
  VolumeScene scene(registry);
  scene.SetImage(volume);
  if (labels && labels->Labels)
  {
    scene.SetLabels(labels->Labels, labels->Segments);
  }
  scene.Apply(preset, settings);

  VTKMessageCapture capture;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(settings.Size[0], settings.Size[1]);
  window->AddRenderer(scene.GetRenderer());
  ApplyCamera(settings.Camera, scene.GetRenderer());
  window->Render();
  capture.ThrowIfError("rendering with " + settings.Mapper);

  BatchResult result;
  result.Image = CaptureWindow(window);

  if (settings.Frames > 0)
  {
    vtkCamera* camera = scene.GetRenderer()->GetActiveCamera();
    for (int f = 0; f < settings.Frames; ++f)
    {
      camera->Azimuth(360.0 / settings.Frames);
      scene.GetRenderer()->ResetCameraClippingRange();
      const auto start = std::chrono::steady_clock::now();
      window->Render();
      window->WaitForCompletion();
      const auto end = std::chrono::steady_clock::now();
      result.FrameMilliseconds.push_back(
        std::chrono::duration<double, std::milli>(end - start).count());
    }
    capture.ThrowIfError("rendering with " + settings.Mapper);
    std::vector<double> sorted = result.FrameMilliseconds;
    std::sort(sorted.begin(), sorted.end());
    const size_t n = sorted.size();
    result.MedianFrameMilliseconds =
      n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  }
  return result;
}

vtkSmartPointer<vtkImageData> lumen::CaptureWindow(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

void lumen::WritePNG(vtkImageData* image, const std::string& path)
{
  VTKMessageCapture capture;
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  capture.ThrowIfError(path);
  if (writer->GetErrorCode() != 0 || !vtksys::SystemTools::FileExists(path, true))
  {
    throw lumen::Error(path + ": cannot write the PNG");
  }
}
