#include "lumenSceneCameras.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

const std::vector<lumen::scenes::View>& lumen::scenes::StandardViews()
{
  static const std::vector<View> views = []
  {
    std::vector<View> v(3);
    v[0].Name = "anterior";
    v[0].Description = "elevation -90 (rays along the patient's y axis)";
    v[0].Camera.Elevation = -90.0;
    // Lateral is the anterior view turned about its view-up axis, so that the head stays up
    // and rays run along x; azimuth before elevation would only roll the anterior view.
    v[1].Name = "lateral";
    v[1].Description = "elevation -90, then azimuth 90 (rays along x)";
    v[1].Camera.Elevation = -90.0;
    v[1].AzimuthAfterElevation = 90.0;
    v[2].Name = "axial";
    v[2].Description = "VTK's default camera (rays along z)";
    for (auto& view : v)
    {
      view.Camera.Zoom = 1.3;
    }
    return v;
  }();
  return views;
}

const lumen::scenes::View& lumen::scenes::AnteriorView()
{
  return StandardViews()[0];
}

void lumen::scenes::ApplyView(const View& view, vtkRenderer* renderer)
{
  vtkNew<vtkCamera> camera;
  renderer->SetActiveCamera(camera);
  ApplyCamera(view.Camera, renderer);
  if (view.AzimuthAfterElevation != 0.0)
  {
    camera->Azimuth(view.AzimuthAfterElevation);
    camera->OrthogonalizeViewUp();
    renderer->ResetCameraClippingRange();
  }
}

void lumen::scenes::LookParallel(vtkCamera* camera, vtkImageData* volume,
  const std::array<double, 3>& focal, const std::array<double, 3>& direction,
  const std::array<double, 3>& viewUp, double scale)
{
  double bounds[6];
  volume->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  // Room for the volume and its one-voxel-thick single-voxel axes on both sides of the focus,
  // in proportion to the volume (so that scaling the volume scales the whole view).
  const double* spacing = volume->GetSpacing();
  const double reach = diagonal + std::max({ spacing[0], spacing[1], spacing[2] });
  std::array<double, 3> d = direction;
  vtkMath::Normalize(d.data());
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(focal.data());
  camera->SetPosition(
    focal[0] - 2.0 * reach * d[0], focal[1] - 2.0 * reach * d[1], focal[2] - 2.0 * reach * d[2]);
  camera->SetViewUp(viewUp.data());
  camera->OrthogonalizeViewUp();
  camera->SetParallelScale(scale);
  camera->SetClippingRange(0.5 * reach, 3.5 * reach);
}

std::array<double, 3> lumen::scenes::ParallelPixelCentre(
  vtkCamera* camera, int i, int j, int width, int height)
{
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
