#include "lumenCamera.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

void lumen::ApplyCamera(const CameraSpec& spec, vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  // VTK's default camera, whatever the camera did before: ResetCamera keeps the current view
  // direction and view-up, so a reused renderer would otherwise accumulate rotations.
  camera->SetPosition(0, 0, 1);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelProjection(spec.Parallel ? 1 : 0);
  renderer->ResetCamera();
  camera->Azimuth(spec.Azimuth);
  camera->Elevation(spec.Elevation);
  camera->OrthogonalizeViewUp();
  camera->Zoom(spec.Zoom);
  renderer->ResetCameraClippingRange();
}
