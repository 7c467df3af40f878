#include "lumenRayCastTestScene.h"

#include "lumenTestSupport.h"

#include "lumenCamera.h"
#include "lumenPhantom.h"
#include "lumenPresetLibrary.h"
#include "lumenVolumePropertyBuilder.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkMath.h>
#include <vtkPointData.h>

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

vtkSmartPointer<vtkImageData> lumen::test::MakeVolume(const std::array<int, 3>& dims,
  const Vec3& spacing, const Vec3& origin, int scalarType,
  const std::function<double(int, int, int)>& value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetSpacing(spacing.data());
  image->SetOrigin(origin.data());
  image->AllocateScalars(scalarType, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  vtkIdType n = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        scalars->SetComponent(n++, 0, value(i, j, k));
      }
    }
  }
  scalars->Modified();
  return image;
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
  double bounds[6];
  this->Image->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  // Room for the volume and its one-voxel-thick single-voxel axes on both sides of the focus,
  // in proportion to the volume (so that scaling the volume scales the whole view).
  const double* spacing = this->Image->GetSpacing();
  const double reach = diagonal + std::max({ spacing[0], spacing[1], spacing[2] });
  Vec3 d = direction;
  vtkMath::Normalize(d.data());
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(focal.data());
  camera->SetPosition(
    focal[0] - 2.0 * reach * d[0], focal[1] - 2.0 * reach * d[1], focal[2] - 2.0 * reach * d[2]);
  camera->SetViewUp(viewUp.data());
  camera->OrthogonalizeViewUp();
  camera->SetParallelScale(scale);
  camera->SetClippingRange(0.5 * reach, 3.5 * reach);
}

lumen::test::Vec3 lumen::test::RayCastScene::PixelCentre(int i, int j, int width, int height) const
{
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double focal[3], up[3], d[3], right[3];
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(d);
  vtkMath::Cross(d, up, right);
  const double scale = camera->GetParallelScale();
  const double aspect = static_cast<double>(width) / height;
  const double x = (2.0 * (i + 0.5) / width - 1.0) * scale * aspect;
  const double y = (2.0 * (j + 0.5) / height - 1.0) * scale;
  return { { focal[0] + x * right[0] + y * up[0], focal[1] + x * right[1] + y * up[1],
    focal[2] + x * right[2] + y * up[2] } };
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

vtkImageData* lumen::test::SmallPhantom()
{
  static const lumen::Phantom phantom = []
  {
    lumen::PhantomParameters p;
    p.Dimensions = { { 64, 64, 50 } };
    return lumen::MakePhantom(p);
  }();
  return phantom.Image;
}

lumen::test::PhantomScene::PhantomScene(const std::string& preset)
  : RayCastScene(SmallPhantom())
{
  lumen::ApplyPreset(lumen::PresetLibrary().Load(preset), this->Property);
  lumen::ApplyCamera(AnteriorCamera(), this->Renderer);
  // Half the smallest spacing, as every method gets in lumen::VolumeScene.
  this->Mapper->SetSampleDistance(1.4);
}

void lumen::test::ReportMeasured(const std::string& what, double value)
{
  std::printf("[ measured ] %s = %.6g\n", what.c_str(), value);
  std::fflush(stdout);
}

lumen::Preset lumen::test::MinIPTestPreset()
{
  return ParsePreset(R"({ "name": "minip-test",
    "color": [[-200, 0, 0, 0], [120, 1, 1, 1]], "opacity": [[-600, 0], [-400, 1]],
    "interpolation": "linear", "blend": "minip" })",
    "minip-test");
}

lumen::Preset lumen::test::AverageTestPreset()
{
  return ParsePreset(R"({ "name": "average-test",
    "color": [[-700, 0, 0, 0], [-100, 1, 1, 1]], "opacity": [[-950, 0], [-800, 1]],
    "interpolation": "linear", "blend": "average" })",
    "average-test");
}

lumen::Preset lumen::test::AdditiveTestPreset()
{
  return ParsePreset(R"({ "name": "additive-test",
    "color": [[150, 0.8, 0.2, 0.1], [400, 1, 0.9, 0.8], [3071, 1, 1, 1]],
    "opacity": [[150, 0], [350, 0.03], [1000, 0.015], [3071, 0.02]],
    "interpolation": "linear", "blend": "additive" })",
    "additive-test");
}

vtkSmartPointer<vtkImageData> lumen::test::SteepShellVolume()
{
  return MakeVolume({ { 64, 64, 64 } }, { { 0.5, 0.5, 0.5 } }, { { 0, 0, 0 } }, VTK_FLOAT,
    [](int i, int j, int k)
    {
      const double x = 0.5 * (i - 31.5), y = 0.5 * (j - 31.5), z = 0.5 * (k - 31.5);
      return 10.0 * std::sqrt(x * x + y * y + z * z);
    });
}

lumen::Preset lumen::test::SteepShellPreset(bool shade)
{
  Preset p;
  p.Name = "shell";
  p.Color = { { 90, 1, 0.8, 0.5 }, { 110, 0.5, 0.8, 1 } };
  p.Opacity = { { 96, 0 }, { 100, 0.9 }, { 104, 0 } };
  p.InterpolationMode = Interpolation::Linear;
  p.Shade = shade;
  return p;
}
