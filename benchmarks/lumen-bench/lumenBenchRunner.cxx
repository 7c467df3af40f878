#include "lumenBenchRunner.h"

#include "lumenVTKMessageCapture.h"
#include "lumenVolumeScene.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <chrono>
#include <sstream>

struct lumen::BenchWindow::Internals
{
  VolumeScene* Scene = nullptr;
  vtkNew<vtkRenderWindow> Window;

  double TimedRender()
  {
    const auto start = std::chrono::steady_clock::now();
    this->Window->Render();
    this->Window->WaitForCompletion();
    const auto end = std::chrono::steady_clock::now();
    return std::chrono::duration<double, std::milli>(end - start).count();
  }

  // The back buffer of the frame just rendered; no re-render (the reference takes seconds).
  vtkSmartPointer<vtkImageData> Grab()
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->Window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
    grab->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(grab->GetOutput());
    return image;
  }
};

lumen::BenchWindow::BenchWindow(VolumeScene& scene, const std::array<int, 2>& size)
  : Impl(new Internals)
{
  this->Impl->Scene = &scene;
  this->Impl->Window->SetOffScreenRendering(1);
  this->Impl->Window->SetMultiSamples(0);
  this->Impl->Window->SetSize(size[0], size[1]);
  this->Impl->Window->AddRenderer(scene.GetRenderer());
}

lumen::BenchWindow::~BenchWindow()
{
  this->Impl->Window->RemoveRenderer(this->Impl->Scene->GetRenderer());
}

lumen::BenchFrame lumen::BenchWindow::RenderTimed(const BenchView& view, int frames)
{
  VTKMessageCapture capture;
  scenes::ApplyView(view, this->Impl->Scene->GetRenderer());
  this->Impl->TimedRender();
  BenchFrame frame;
  for (int f = 0; f < frames; ++f)
  {
    frame.Milliseconds.push_back(this->Impl->TimedRender());
  }
  capture.ThrowIfError("rendering with " + this->Impl->Scene->GetMethodName());
  frame.MedianMilliseconds = Median(frame.Milliseconds);
  frame.Image = this->Impl->Grab();
  return frame;
}

lumen::BenchFrame lumen::BenchWindow::RenderOnce(const BenchView& view)
{
  VTKMessageCapture capture;
  scenes::ApplyView(view, this->Impl->Scene->GetRenderer());
  BenchFrame frame;
  frame.Milliseconds.push_back(this->Impl->TimedRender());
  capture.ThrowIfError("rendering with " + this->Impl->Scene->GetMethodName());
  frame.MedianMilliseconds = frame.Milliseconds[0];
  frame.Image = this->Impl->Grab();
  return frame;
}

void lumen::BenchWindow::SetDesiredUpdateRate(double rate)
{
  this->Impl->Window->SetDesiredUpdateRate(rate);
}

std::string lumen::BenchWindow::OpenGLRenderer() const
{
  const char* report = this->Impl->Window->ReportCapabilities();
  std::istringstream lines(report ? report : "");
  const std::string key = "OpenGL renderer string:";
  for (std::string line; std::getline(lines, line);)
  {
    const auto at = line.find(key);
    if (at != std::string::npos)
    {
      const auto begin = line.find_first_not_of(' ', at + key.size());
      return begin == std::string::npos ? "" : line.substr(begin);
    }
  }
  return "unknown";
}

double lumen::Median(std::vector<double> values)
{
  if (values.empty())
  {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}
