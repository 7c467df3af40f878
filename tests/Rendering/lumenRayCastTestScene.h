#ifndef lumenRayCastTestScene_h
#define lumenRayCastTestScene_h

#include "lumenRayCastMapper.h"
#include "lumenSceneVolumes.h"
#include "lumenVolumeGrid.h"

#include <vtkColorTransferFunction.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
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
using lumen::scenes::Vec3;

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

/**
 * The harness of the ray caster's tests (its scenes come from lumen::Scenes): one
 * lumenRayCastMapper on a volume, without a render window: a renderer, a vtkVolume and a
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
 * "" when every channel of every pixel is finite and within [0, 1] and no colour channel
 * exceeds alpha (premultiplied); otherwise a description of the first pixel that is not.
 */
std::string CheckPremultiplied(const RGBAImage& image);

/** Number of pixels with alpha > threshold. */
int CountCovered(const RGBAImage& image, float threshold = 0.f);

/**
 * A RayCastScene on the small phantom (lumen::scenes::SharedPhantom(SmallPhantomSize)) with a
 * shipped preset applied and the baselines' anterior view (lumen::scenes::AnteriorView()).
 */
struct PhantomScene : RayCastScene
{
  explicit PhantomScene(const std::string& preset);
};

/** Prints a measured value in a form the accuracy document quotes (and ctest -V shows). */
void ReportMeasured(const std::string& what, double value);
}
}

#endif
