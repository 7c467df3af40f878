#include "lumenSliceScene.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkImageResliceMapper.h>
#include <vtkImageSlice.h>
#include <vtkLookupTable.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

struct lumen::SliceScene::Internals
{
  SliceOrientation Orientation;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkImageResliceMapper> Mapper;
  vtkNew<vtkImageSlice> Slice;
  vtkSmartPointer<vtkImageData> Image;
  std::array<double, 3> Cursor{ { 0, 0, 0 } };
  // The label overlay, in its own renderer over the image.
  vtkNew<vtkRenderer> Overlay;
  vtkNew<vtkImageResliceMapper> LabelMapper;
  vtkNew<vtkImageSlice> LabelSlice;
  vtkNew<vtkLookupTable> LabelColors;
  vtkSmartPointer<vtkImageData> Labels;
};

namespace
{
/**
 * VTK 9.1's vtkImageResliceMapper ignores vtkImageData's DirectionMatrix: it places voxels by
 * origin and spacing alone (VTK 9.3 honours it). An oriented image therefore goes to the mapper
 * without its direction (a shallow copy: the same scalars), and the slice prop carries the
 * direction instead, about the origin: world = O + D (x - O). An image without a rotation goes
 * to the mapper as it is, with an identity prop matrix.
 */
vtkSmartPointer<vtkImageData> Unoriented(vtkImageData* image, vtkProp3D* prop)
{
  vtkNew<vtkMatrix4x4> matrix;
  vtkMatrix3x3* d = image->GetDirectionMatrix();
  if (d->IsIdentity())
  {
    prop->SetUserMatrix(matrix);
    return image;
  }
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->ShallowCopy(image);
  copy->SetDirectionMatrix(1, 0, 0, 0, 1, 0, 0, 0, 1);
  const double* o = image->GetOrigin();
  for (int r = 0; r < 3; ++r)
  {
    double shift = o[r];
    for (int c = 0; c < 3; ++c)
    {
      matrix->SetElement(r, c, d->GetElement(r, c));
      shift -= d->GetElement(r, c) * o[c];
    }
    matrix->SetElement(r, 3, shift);
  }
  prop->SetUserMatrix(matrix);
  return copy;
}
}

const char* lumen::ToString(SliceOrientation orientation)
{
  switch (orientation)
  {
    case SliceOrientation::Axial:
      return "axial";
    case SliceOrientation::Coronal:
      return "coronal";
    case SliceOrientation::Sagittal:
      return "sagittal";
  }
  return "unknown";
}

lumen::SliceScene::SliceScene(SliceOrientation orientation)
  : Impl(new Internals)
{
  this->Impl->Orientation = orientation;
  this->Impl->Mapper->SliceFacesCameraOn();
  this->Impl->Mapper->SliceAtFocalPointOn();
  this->Impl->Mapper->SetResampleToScreenPixels(1);
  this->Impl->Slice->SetMapper(this->Impl->Mapper);
  this->Impl->Slice->GetProperty()->SetInterpolationTypeToLinear();
  this->Impl->Renderer->GetActiveCamera()->ParallelProjectionOn();
  this->Impl->Renderer->SetBackground(0, 0, 0);

  this->Impl->Overlay->SetLayer(1);
  this->Impl->Overlay->InteractiveOff();
  this->Impl->Overlay->SetActiveCamera(this->Impl->Renderer->GetActiveCamera());
  this->Impl->LabelMapper->SliceFacesCameraOn();
  this->Impl->LabelMapper->SliceAtFocalPointOn();
  this->Impl->LabelMapper->SetResampleToScreenPixels(1);
  this->Impl->LabelSlice->SetMapper(this->Impl->LabelMapper);
  vtkImageProperty* property = this->Impl->LabelSlice->GetProperty();
  property->SetInterpolationTypeToNearest();
  property->SetLookupTable(this->Impl->LabelColors);
  property->UseLookupTableScalarRangeOn();
  property->SetOpacity(0.5);
  this->Impl->LabelSlice->PickableOff();
}

lumen::SliceScene::~SliceScene() = default;

std::array<double, 3> lumen::SliceScene::GetNormal() const
{
  switch (this->Impl->Orientation)
  {
    case SliceOrientation::Axial:
      return { { 0, 0, 1 } };
    case SliceOrientation::Coronal:
      return { { 0, 1, 0 } };
    case SliceOrientation::Sagittal:
      return { { 1, 0, 0 } };
  }
  return { { 0, 0, 1 } };
}

std::array<double, 2> lumen::SliceScene::DefaultWindowLevel(vtkImageData* image)
{
  if (!image)
  {
    return { { 1.0, 0.5 } };
  }
  double range[2];
  image->GetScalarRange(range);
  if (range[0] <= -900.0 && range[1] >= 300.0)
  {
    return { { 700.0, 150.0 } }; // CT angiography: lumen and bone apart, soft tissue grey
  }
  const double window = std::max(range[1] - range[0], 1e-6);
  return { { window, 0.5 * (range[0] + range[1]) } };
}

void lumen::SliceScene::SetImage(vtkImageData* image)
{
  this->SetLabels(nullptr, SegmentTable());
  this->Impl->Image = image;
  this->Impl->Renderer->RemoveViewProp(this->Impl->Slice);
  if (!image)
  {
    return;
  }
  this->Impl->Mapper->SetInputData(Unoriented(image, this->Impl->Slice));
  this->Impl->Renderer->AddViewProp(this->Impl->Slice);
  const auto wl = DefaultWindowLevel(image);
  this->SetWindowLevel(wl[0], wl[1]);
  double bounds[6];
  image->GetBounds(bounds);
  this->Impl->Cursor = { { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) } };
  this->UpdateCamera(true);
}

void lumen::SliceScene::UpdateCamera(bool reset)
{
  vtkCamera* camera = this->Impl->Renderer->GetActiveCamera();
  const auto n = this->GetNormal();
  // Radiological convention: axial from the feet with anterior (-y) up, coronal from the front,
  // sagittal from the patient's left.
  double direction[3] = { n[0], n[1], n[2] };
  double up[3] = { 0, 0, 1 };
  switch (this->Impl->Orientation)
  {
    case SliceOrientation::Axial:
      up[0] = 0;
      up[1] = -1;
      up[2] = 0;
      break;
    case SliceOrientation::Coronal:
      break;
    case SliceOrientation::Sagittal:
      direction[0] = -1;
      break;
  }
  const auto& c = this->Impl->Cursor;
  double focal[3];
  camera->GetFocalPoint(focal);
  if (reset)
  {
    std::copy(c.begin(), c.end(), focal);
  }
  else
  {
    // Keep the pan: move the focal point only along the normal, to the cursor's plane.
    const double along =
      (c[0] - focal[0]) * n[0] + (c[1] - focal[1]) * n[1] + (c[2] - focal[2]) * n[2];
    for (int i = 0; i < 3; ++i)
    {
      focal[i] += along * n[i];
    }
  }
  const double distance = reset ? 1000.0 : camera->GetDistance();
  camera->SetFocalPoint(focal);
  camera->SetPosition(focal[0] - distance * direction[0], focal[1] - distance * direction[1],
    focal[2] - distance * direction[2]);
  camera->SetViewUp(up);
  if (reset && this->Impl->Image)
  {
    this->Impl->Renderer->ResetCamera();
    // ResetCamera moves the focal point to the bounds' centre; put it back on the cursor plane.
    camera->SetFocalPoint(focal);
    camera->SetPosition(focal[0] - distance * direction[0], focal[1] - distance * direction[1],
      focal[2] - distance * direction[2]);
  }
  this->Impl->Renderer->ResetCameraClippingRange();
}

void lumen::SliceScene::SetCursor(const std::array<double, 3>& world)
{
  this->Impl->Cursor = world;
  if (this->Impl->Image)
  {
    double bounds[6];
    this->Impl->Image->GetBounds(bounds);
    for (int i = 0; i < 3; ++i)
    {
      this->Impl->Cursor[i] = std::clamp(world[i], bounds[2 * i], bounds[2 * i + 1]);
    }
  }
  this->UpdateCamera(false);
}

std::array<double, 3> lumen::SliceScene::GetCursor() const
{
  return this->Impl->Cursor;
}

void lumen::SliceScene::Step(int steps)
{
  if (!this->Impl->Image)
  {
    return;
  }
  const auto n = this->GetNormal();
  const double* s = this->Impl->Image->GetSpacing();
  const double step = std::abs(n[0]) * s[0] + std::abs(n[1]) * s[1] + std::abs(n[2]) * s[2];
  auto c = this->Impl->Cursor;
  for (int i = 0; i < 3; ++i)
  {
    c[i] += steps * step * n[i];
  }
  this->SetCursor(c);
}

void lumen::SliceScene::SetWindowLevel(double window, double level)
{
  this->Impl->Slice->GetProperty()->SetColorWindow(std::max(window, 1e-6));
  this->Impl->Slice->GetProperty()->SetColorLevel(level);
}

double lumen::SliceScene::GetWindow() const
{
  return this->Impl->Slice->GetProperty()->GetColorWindow();
}

double lumen::SliceScene::GetLevel() const
{
  return this->Impl->Slice->GetProperty()->GetColorLevel();
}

lumen::SliceOrientation lumen::SliceScene::GetOrientation() const
{
  return this->Impl->Orientation;
}

vtkRenderer* lumen::SliceScene::GetRenderer() const
{
  return this->Impl->Renderer;
}

vtkRenderer* lumen::SliceScene::GetOverlayRenderer() const
{
  return this->Impl->Overlay;
}

void lumen::SliceScene::SetLabels(vtkImageData* labels, const SegmentTable& table)
{
  this->Impl->Labels = labels;
  this->Impl->Overlay->RemoveViewProp(this->Impl->LabelSlice);
  if (!labels)
  {
    return;
  }
  // One table entry per label value 0..highest; value v falls in entry v over [-0.5, n - 0.5].
  double range[2];
  labels->GetScalarRange(range);
  int highest = std::max(0, static_cast<int>(range[1]));
  for (const Segment& s : table.Segments)
  {
    highest = std::max<int>(highest, s.Id);
  }
  vtkLookupTable* colors = this->Impl->LabelColors;
  colors->SetNumberOfTableValues(highest + 1);
  colors->SetTableRange(-0.5, highest + 0.5);
  for (int v = 0; v <= highest; ++v)
  {
    colors->SetTableValue(v, 0, 0, 0, 0);
  }
  for (const Segment& s : table.Segments)
  {
    if (s.Visible)
    {
      colors->SetTableValue(s.Id, s.Color[0], s.Color[1], s.Color[2], 1.0);
    }
  }
  colors->Modified();
  this->Impl->LabelMapper->SetInputData(Unoriented(labels, this->Impl->LabelSlice));
  this->Impl->Overlay->AddViewProp(this->Impl->LabelSlice);
}

void lumen::SliceScene::SetLabelOpacity(double opacity)
{
  this->Impl->LabelSlice->GetProperty()->SetOpacity(std::clamp(opacity, 0.0, 1.0));
}

double lumen::SliceScene::GetLabelOpacity() const
{
  return this->Impl->LabelSlice->GetProperty()->GetOpacity();
}

std::array<double, 4> lumen::SliceScene::GetLabelColor(int label) const
{
  std::array<double, 4> rgba{ { 0, 0, 0, 0 } };
  if (this->Impl->Labels && label >= 0 && label < this->Impl->LabelColors->GetNumberOfTableValues())
  {
    this->Impl->LabelColors->GetTableValue(label, rgba.data());
  }
  return rgba;
}

vtkImageSlice* lumen::SliceScene::GetSlice() const
{
  return this->Impl->Slice;
}
