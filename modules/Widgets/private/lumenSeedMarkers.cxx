#include "lumenSeedMarkers.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

lumenSeedMarkers::lumenSeedMarkers()
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(this->Points);
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToDirectScalars();
  this->Actor->SetMapper(mapper);
  this->Actor->GetProperty()->SetPointSize(9.0);
  this->Actor->GetProperty()->LightingOff();
  this->Actor->PickableOff();
}

lumenSeedMarkers::~lumenSeedMarkers() = default;

void lumenSeedMarkers::SetSeeds(
  const std::vector<lumen::EditSeed>& seeds, const lumen::SegmentTable& table)
{
  this->Seeds = seeds;
  this->Colors.clear();
  for (const lumen::EditSeed& seed : seeds)
  {
    const lumen::Segment* segment = table.Find(seed.Segment);
    this->Colors.push_back(segment ? segment->Color : std::array<double, 3>{ { 1, 1, 1 } });
  }
}

void lumenSeedMarkers::Update(const std::array<double, 3>& cursor,
  const std::array<double, 3>& normal, double halfThickness, vtkCamera* camera)
{
  double projection[3];
  camera->GetDirectionOfProjection(projection);
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> vertices;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  for (std::size_t n = 0; n < this->Seeds.size(); ++n)
  {
    const auto& w = this->Seeds[n].World;
    const double along = (w[0] - cursor[0]) * normal[0] + (w[1] - cursor[1]) * normal[1] +
      (w[2] - cursor[2]) * normal[2];
    if (std::abs(along) > halfThickness)
    {
      continue;
    }
    // On the plane, moved a little towards the camera.
    double p[3];
    for (int i = 0; i < 3; ++i)
    {
      p[i] = w[i] - along * normal[i] - 0.01 * projection[i];
    }
    const vtkIdType id = points->InsertNextPoint(p);
    vertices->InsertNextCell(1, &id);
    const auto& c = this->Colors[n];
    colors->InsertNextTuple3(255 * c[0], 255 * c[1], 255 * c[2]);
  }
  this->Points->SetPoints(points);
  this->Points->SetVerts(vertices);
  this->Points->GetPointData()->SetScalars(colors);
  this->Points->Modified();
}

vtkActor* lumenSeedMarkers::GetActor() const
{
  return this->Actor;
}
