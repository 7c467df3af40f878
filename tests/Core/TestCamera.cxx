// Cameras as lumen-render's --azimuth, --elevation, --zoom and --parallel describe them.
#include "lumenCamera.h"

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>

namespace
{
// A renderer holding a unit cube, for the camera to be reset on.
vtkSmartPointer<vtkRenderer> CubeScene()
{
  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->AddActor(actor);
  return renderer;
}

void DirectionOfProjection(vtkRenderer* renderer, double d[3])
{
  renderer->GetActiveCamera()->GetDirectionOfProjection(d);
}
}

TEST(Camera, ElevationMinus90LooksFromTheFront)
{
  auto renderer = CubeScene();
  lumen::CameraSpec spec;
  spec.Elevation = -90;
  lumen::ApplyCamera(spec, renderer);
  double d[3];
  DirectionOfProjection(renderer, d);
  // From −y (anterior in LPS) towards +y.
  EXPECT_NEAR(d[1], 1.0, 1e-9);
  double up[3];
  renderer->GetActiveCamera()->GetViewUp(up);
  EXPECT_NEAR(up[2], 1.0, 1e-9);
}

TEST(Camera, ApplyingTwiceGivesTheSameView)
{
  auto renderer = CubeScene();
  lumen::CameraSpec spec;
  spec.Azimuth = 30;
  spec.Elevation = -60;
  spec.Zoom = 1.5;
  lumen::ApplyCamera(spec, renderer);
  double first[3], position[3];
  DirectionOfProjection(renderer, first);
  renderer->GetActiveCamera()->GetPosition(position);
  lumen::ApplyCamera(spec, renderer);
  double second[3], again[3];
  DirectionOfProjection(renderer, second);
  renderer->GetActiveCamera()->GetPosition(again);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_NEAR(first[a], second[a], 1e-9);
    EXPECT_NEAR(position[a], again[a], 1e-9);
  }
}
