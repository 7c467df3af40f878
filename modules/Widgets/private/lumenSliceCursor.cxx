#include "lumenSliceCursor.h"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkLineSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

#include <algorithm>
#include <cmath>

lumenSliceCursor::lumenSliceCursor()
{
  vtkNew<vtkAppendPolyData> append;
  append->AddInputConnection(this->Lines[0]->GetOutputPort());
  append->AddInputConnection(this->Lines[1]->GetOutputPort());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(append->GetOutputPort());
  this->Actor->SetMapper(mapper);
  this->Actor->GetProperty()->SetColor(1.0, 0.85, 0.2);
  this->Actor->GetProperty()->SetOpacity(0.6);
  this->Actor->GetProperty()->SetLineWidth(1.0);
  this->Actor->GetProperty()->LightingOff();
  this->Actor->PickableOff();
}

lumenSliceCursor::~lumenSliceCursor() = default;

void lumenSliceCursor::Update(const std::array<double, 3>& cursor,
  const std::array<double, 3>& normal, const double bounds[6], vtkCamera* camera)
{
  double projection[3];
  camera->GetDirectionOfProjection(projection);
  const double diagonal = std::sqrt(std::pow(bounds[1] - bounds[0], 2) +
    std::pow(bounds[3] - bounds[2], 2) + std::pow(bounds[5] - bounds[4], 2));
  // Negative: against the direction of projection, towards the camera.
  const double offset = -1e-3 * std::max(diagonal, 1.0);

  int line = 0;
  for (int axis = 0; axis < 3 && line < 2; ++axis)
  {
    if (std::abs(normal[axis]) > 0.5)
    {
      continue;
    }
    double a[3], b[3];
    for (int i = 0; i < 3; ++i)
    {
      a[i] = b[i] = cursor[i] + offset * projection[i];
    }
    a[axis] = bounds[2 * axis];
    b[axis] = bounds[2 * axis + 1];
    this->Lines[line]->SetPoint1(a);
    this->Lines[line]->SetPoint2(b);
    ++line;
  }
}

vtkActor* lumenSliceCursor::GetActor() const
{
  return this->Actor;
}
