#ifndef lumenSliceTestSupport_h
#define lumenSliceTestSupport_h

// Helpers of the texture-slicing tests: scenes (from lumen::Scenes) rendered the way lumen-render
// renders them (lumen::RenderScene, a display), and image differences.

#include "lumenPreset.h"
#include "lumenRenderSettings.h"

#include "lumenSliceMapper.h"

#include <vtkColorTransferFunction.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <string>
#include <vector>

namespace lumen
{
namespace test
{
/** Renders `volume` through the built-in registry; RGB unsigned char. Throws lumen::Error. */
vtkSmartPointer<vtkImageData> RenderVolume(
  vtkImageData* volume, const Preset& preset, const RenderSettings& settings);

/** Settings for a small parallel render with `mapper` at size × size, camera at +z. */
RenderSettings SmallParallel(const std::string& mapper, int size = 64);

/** RGB of pixel (i, j) in [0, 1]. */
void Pixel(vtkImageData* image, int i, int j, double rgb[3]);

/** Mean and maximum absolute difference per RGB channel over two images, in [0, 1]. */
struct RGBDifference
{
  double Mean = 0.0;
  double Max = 0.0;
};
RGBDifference Difference(vtkImageData* a, vtkImageData* b);

/** How many RGB channels of two 8-bit images differ by more than `steps` steps. */
int ChannelsOffBy(vtkImageData* a, vtkImageData* b, int steps);

/**
 * A lumenSliceMapper in an offscreen window of its own (for what RenderScene cannot reach: the
 * mapper's own settings, opaque geometry, VTK's error reports): black background, a parallel
 * camera on +z reset to the volume, linear interpolation, transfer functions empty until a test
 * adds points. Errors the mapper reports are collected in Errors, not printed.
 */
struct SliceScene
{
  explicit SliceScene(vtkImageData* volume, int size = 64);
  ~SliceScene();
  /** Renders and returns the window's RGB image. */
  vtkSmartPointer<vtkImageData> Render();

  vtkNew<lumenSliceMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkPiecewiseFunction> Opacity;
  vtkNew<vtkColorTransferFunction> Color;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  std::vector<std::string> Errors;

private:
  unsigned long Observer = 0;
};
}
}

#endif
