#include "lumenRayCastTestScene.h"

#include "lumenPresetLibrary.h"
#include "lumenSceneCameras.h"
#include "lumenScenePhantoms.h"
#include "lumenVolumePropertyBuilder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

lumen::test::RGBAImage lumen::test::ToRGBA(vtkImageData* image)
{
  RGBAImage out;
  int dims[3];
  image->GetDimensions(dims);
  out.Width = dims[0];
  out.Height = dims[1];
  const auto* p = static_cast<const float*>(image->GetScalarPointer());
  out.Pixels.assign(p, p + 4 * static_cast<size_t>(out.Width) * out.Height);
  return out;
}

lumen::VolumeGrid lumen::test::CubeGrid(const std::vector<float>& voxels, int n)
{
  lumen::VolumeGrid grid;
  grid.Data = voxels.data();
  grid.Dims[0] = grid.Dims[1] = grid.Dims[2] = n;
  grid.Stride[0] = 1;
  grid.Stride[1] = n;
  grid.Stride[2] = static_cast<vtkIdType>(n) * n;
  return grid;
}

lumen::test::RayCastScene::RayCastScene(vtkImageData* volume)
  : Image(volume)
{
  this->Mapper->SetInputData(volume);
  this->Property->SetColor(this->Color);
  this->Property->SetScalarOpacity(this->Opacity);
  this->Property->SetInterpolationTypeToLinear();
  this->Property->ShadeOff();
  this->Property->DisableGradientOpacityOn();
  this->Volume->SetMapper(this->Mapper);
  this->Volume->SetProperty(this->Property);
  this->Renderer->AddVolume(this->Volume);
}

void lumen::test::RayCastScene::LookParallel(
  const Vec3& focal, const Vec3& direction, const Vec3& viewUp, double scale)
{
  lumen::scenes::LookParallel(
    this->Renderer->GetActiveCamera(), this->Image, focal, direction, viewUp, scale);
}

lumen::test::Vec3 lumen::test::RayCastScene::PixelCentre(int i, int j, int width, int height) const
{
  return lumen::scenes::ParallelPixelCentre(this->Renderer->GetActiveCamera(), i, j, width, height);
}

lumen::test::RGBAImage lumen::test::RayCastScene::Render(int width, int height)
{
  return ToRGBA(this->Mapper->RenderToImage(this->Renderer, this->Volume, width, height));
}

lumen::test::ImageDifference lumen::test::Compare(const RGBAImage& a, const RGBAImage& b)
{
  ImageDifference d;
  if (a.Pixels.size() != b.Pixels.size() || a.Pixels.empty())
  {
    d.Max = d.Mean = 1e30;
    return d;
  }
  double sum = 0.0;
  for (size_t n = 0; n < a.Pixels.size(); ++n)
  {
    const double e = std::abs(static_cast<double>(a.Pixels[n]) - b.Pixels[n]);
    d.Max = std::max(d.Max, std::isnan(e) ? 1e30 : e);
    sum += e;
  }
  d.Mean = sum / static_cast<double>(a.Pixels.size());
  return d;
}

std::string lumen::test::CheckPremultiplied(const RGBAImage& image)
{
  if (image.Width <= 0 || image.Height <= 0 ||
    image.Pixels.size() != 4 * static_cast<size_t>(image.Width) * image.Height)
  {
    return "empty or malformed image";
  }
  for (int j = 0; j < image.Height; ++j)
  {
    for (int i = 0; i < image.Width; ++i)
    {
      const float* p = image.At(i, j);
      bool bad = false;
      for (int c = 0; c < 4; ++c)
      {
        bad = bad || !std::isfinite(p[c]) || p[c] < 0.f || p[c] > 1.f;
      }
      for (int c = 0; c < 3; ++c)
      {
        bad = bad || p[c] > p[3] + 1e-6f;
      }
      if (bad)
      {
        std::ostringstream why;
        why << "pixel (" << i << ", " << j << ") = (" << p[0] << ", " << p[1] << ", " << p[2]
            << ", " << p[3] << ")";
        return why.str();
      }
    }
  }
  return "";
}

int lumen::test::CountCovered(const RGBAImage& image, float threshold)
{
  int n = 0;
  for (size_t p = 3; p < image.Pixels.size(); p += 4)
  {
    n += image.Pixels[p] > threshold;
  }
  return n;
}

lumen::test::PhantomScene::PhantomScene(const std::string& preset)
  : RayCastScene(lumen::scenes::SharedPhantom(lumen::scenes::SmallPhantomSize).Image)
{
  lumen::ApplyPreset(lumen::PresetLibrary().Load(preset), this->Property);
  lumen::ApplyCamera(lumen::scenes::AnteriorView().Camera, this->Renderer);
  // Half the smallest spacing, as every method gets in lumen::VolumeScene.
  this->Mapper->SetSampleDistance(1.4);
}

void lumen::test::ReportMeasured(const std::string& what, double value)
{
  std::printf("[ measured ] %s = %.6g\n", what.c_str(), value);
  std::fflush(stdout);
}
