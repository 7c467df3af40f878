#ifndef lumenRayCastTestScene_h
#define lumenRayCastTestScene_h

#include "lumenPreset.h"
#include "lumenRayCastMapper.h"
#include "lumenVolumeGrid.h"

#include <vtkColorTransferFunction.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace lumen
{
namespace test
{
using Vec3 = std::array<double, 3>;

/** Float RGBA, premultiplied, rows bottom to top: what lumenRayCastMapper::RenderToImage gives. */
struct RGBAImage
{
  int Width = 0;
  int Height = 0;
  std::vector<float> Pixels;

  const float* At(int i, int j) const
  {
    return &this->Pixels[4 * (static_cast<size_t>(j) * this->Width + i)];
  }
};

RGBAImage ToRGBA(vtkImageData* image);

/** The integration core's grid over n³ float voxels (x fastest), for tests of its parts. */
lumen::VolumeGrid CubeGrid(const std::vector<float>& voxels, int n);

/** A one-component volume of the given VTK scalar type with voxel (i, j, k) = value(i, j, k). */
vtkSmartPointer<vtkImageData> MakeVolume(const std::array<int, 3>& dims, const Vec3& spacing,
  const Vec3& origin, int scalarType, const std::function<double(int, int, int)>& value);

/**
 * One lumenRayCastMapper on a volume, without a render window: a renderer, a vtkVolume and a
 * property with linear interpolation, no shading and no gradient opacity, whose transfer
 * functions are Color and Opacity (empty until a test adds points).
 */
struct RayCastScene
{
  explicit RayCastScene(vtkImageData* volume);

  /**
   * A parallel camera looking along `direction` (any length) at `focal`, with the given view-up
   * and half-height `scale` (mm), far enough back that the whole volume lies between the
   * clipping planes.
   */
  void LookParallel(const Vec3& focal, const Vec3& direction, const Vec3& viewUp, double scale);
  /** The world position of the centre of pixel (i, j) of a width × height image (parallel). */
  Vec3 PixelCentre(int i, int j, int width, int height) const;

  RGBAImage Render(int width, int height);

  vtkNew<lumenRayCastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkPiecewiseFunction> Opacity;
  vtkNew<vtkColorTransferFunction> Color;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkImageData> Image;
};

/** Maximum and mean absolute difference over every channel of two images of one size. */
struct ImageDifference
{
  double Max = 0.0;
  double Mean = 0.0;
};
ImageDifference Compare(const RGBAImage& a, const RGBAImage& b);

/**
 * Transfer functions for the projections the shipped presets leave blank on the default
 * phantom (its minimum along any anterior ray is air, its mean is far below the mip window, and
 * ct-angio's opacities saturate an additive sum); linear interpolation, each with its blend.
 */
Preset MinIPTestPreset();
Preset AverageTestPreset();
Preset AdditiveTestPreset();

/**
 * "" when every channel of every pixel is finite and within [0, 1] and no colour channel
 * exceeds alpha (premultiplied); otherwise a description of the first pixel that is not.
 */
std::string CheckPremultiplied(const RGBAImage& image);

/** Number of pixels with alpha > threshold. */
int CountCovered(const RGBAImage& image, float threshold = 0.f);

/** The phantom at 64 × 64 × 50 voxels (same extent, so 2.8 × 2.8 × 5 mm), made once. */
vtkImageData* SmallPhantom();

/**
 * A RayCastScene on the small phantom with a shipped preset applied and the anterior camera
 * (Elevation −90, Zoom 1.3) of the baselines.
 */
struct PhantomScene : RayCastScene
{
  explicit PhantomScene(const std::string& preset);
};

/**
 * A thin spherical shell for the pre-integration tests: 64³ float voxels of 0.5 mm, the value 10 ×
 * the distance from the centre in mm; SteepShellPreset is opaque only within 4 units of 100
 * (r = 10 mm, 0.8 mm thick), a transfer function far steeper than a coarse step.
 */
vtkSmartPointer<vtkImageData> SteepShellVolume();
Preset SteepShellPreset(bool shade = false);

/** Prints a measured value in a form the accuracy document quotes (and ctest -V shows). */
void ReportMeasured(const std::string& what, double value);
}
}

#endif
