// render-volume OUT.png: renders a shaded sphere with lumenRayCastMapper, Lumen's CPU ray caster,
// in an offscreen VTK render window and writes the image. Lumen's mapper is a vtkVolumeMapper:
// everything else here is plain VTK (vtkVolumeProperty, vtkVolume, vtkRenderer), apart from
// lumen::HeadlessDisplay, which starts a private Xvfb when DISPLAY is unset.
#include <lumenError.h>
#include <lumenHeadlessDisplay.h>
#include <lumenRayCastMapper.h>

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "Usage: render-volume OUT.png\n";
    return 2;
  }
  // Debian's VTK opens an X display even for offscreen windows: $DISPLAY, checked, or a private
  // Xvfb for the life of `display`.
  std::unique_ptr<lumen::HeadlessDisplay> display;
  try
  {
    display = std::make_unique<lumen::HeadlessDisplay>();
  }
  catch (const lumen::Error& e)
  {
    std::cerr << "render-volume: " << e.what() << "\n";
    return 1;
  }

  // A 64³ float volume of 1 mm voxels: a ball whose value falls from 400 at its centre to 0 at
  // 28 mm, with a smooth denser shell (600 more at 20 mm, Gaussian profile of 2 mm).
  const int n = 64;
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(n, n, n);
  volume->SetSpacing(1.0, 1.0, 1.0);
  volume->AllocateScalars(VTK_FLOAT, 1);
  auto* voxels = static_cast<float*>(volume->GetScalarPointer());
  const double centre = 0.5 * (n - 1);
  for (int z = 0; z < n; ++z)
  {
    for (int y = 0; y < n; ++y)
    {
      for (int x = 0; x < n; ++x)
      {
        const double r = std::sqrt(
          (x - centre) * (x - centre) + (y - centre) * (y - centre) + (z - centre) * (z - centre));
        const double ball = std::max(0.0, 1.0 - r / 28.0) * 400.0;
        const double shell = 600.0 * std::exp(-0.5 * (r - 20.0) * (r - 20.0) / 4.0);
        voxels[(z * n + y) * n + x] = static_cast<float>(ball + shell);
      }
    }
  }

  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  colour->AddRGBPoint(300.0, 0.8, 0.3, 0.2);
  colour->AddRGBPoint(1000.0, 1.0, 0.95, 0.85);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(100.0, 0.0);
  opacity->AddPoint(400.0, 0.05);
  opacity->AddPoint(700.0, 0.6);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();

  vtkNew<lumenRayCastMapper> mapper;
  mapper->SetInputData(volume);
  mapper->SetSampleDistance(0.5);
  vtkNew<vtkVolume> actor;
  actor->SetMapper(mapper);
  actor->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(actor);
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30.0);
  renderer->GetActiveCamera()->Elevation(20.0);
  renderer->GetActiveCamera()->Zoom(1.6);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(256, 256);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(argv[1]);
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    std::cerr << "render-volume: cannot write " << argv[1] << "\n";
    return 1;
  }
  std::cout << "render-volume: wrote " << argv[1] << "\n";
  return 0;
}
