#include "lumenCamera.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

void lumen::ApplyCamera(const CameraSpec& spec, vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetParallelProjection(spec.Parallel ? 1 : 0);
  renderer->ResetCamera();
  camera->Azimuth(spec.Azimuth);
  camera->Elevation(spec.Elevation);
  camera->OrthogonalizeViewUp();
  camera->Zoom(spec.Zoom);
  renderer->ResetCameraClippingRange();
}
