// The MPR views honour vtkImageData's DirectionMatrix: an oriented image and the same voxels laid
// out on an axis-aligned grid (the same world content) render the same slices and pick the same
// world points.
#include "lumenBatchRender.h"
#include "lumenSliceScene.h"
#include "lumenTestSupport.h"

#include <gtest/gtest.h>

#include <vtkCellPicker.h>
#include <vtkImageData.h>
#include <vtkImageSlice.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <cstdlib>
#include <vector>

namespace
{
constexpr int NX = 20, NY = 30, NZ = 12;
constexpr double SX = 1.0, SY = 1.5, SZ = 2.0;

// Blocks of distinct values, so that a turned or shifted slice shows.
unsigned char Value(int i, int j, int k)
{
  return static_cast<unsigned char>(((i / 4) + 2 * (j / 5) + 3 * (k / 3)) % 5 * 50 + 20);
}

// Turned 90 degrees about z: world = O + D (S ijk), D = [0 -1 0; 1 0 0; 0 0 1].
vtkSmartPointer<vtkImageData> Turned()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(NX, NY, NZ);
  image->SetSpacing(SX, SY, SZ);
  image->SetOrigin(10, -5, 3);
  image->SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  for (int k = 0; k < NZ; ++k)
    for (int j = 0; j < NY; ++j)
      for (int i = 0; i < NX; ++i)
        *static_cast<unsigned char*>(image->GetScalarPointer(i, j, k)) = Value(i, j, k);
  return image;
}

// The same voxels on an axis-aligned grid: x runs along the turned image's -j, y along its i.
vtkSmartPointer<vtkImageData> AxisAligned()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(NY, NX, NZ);
  image->SetSpacing(SY, SX, SZ);
  image->SetOrigin(10 - SY * (NY - 1), -5, 3);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  for (int k = 0; k < NZ; ++k)
    for (int j = 0; j < NX; ++j)
      for (int i = 0; i < NY; ++i)
        *static_cast<unsigned char*>(image->GetScalarPointer(i, j, k)) = Value(j, NY - 1 - i, k);
  return image;
}

// The rendered slice, and the world points that picking the slice (as the MPR views' mouse does)
// gives at a few window positions.
vtkSmartPointer<vtkImageData> Render(
  vtkImageData* image, lumen::SliceOrientation orientation, std::vector<double>& picks)
{
  lumen::SliceScene scene(orientation);
  scene.SetImage(image);
  scene.SetWindowLevel(255, 127.5);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(301, 300);
  window->AddRenderer(scene.GetRenderer());
  window->Render();
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.0);
  picker->PickFromListOn();
  picker->AddPickList(scene.GetSlice());
  picks.clear();
  for (const int x : { 120, 150, 190 })
    for (const int y : { 110, 150, 170 })
    {
      picks.push_back(picker->Pick(x, y, 0.0, scene.GetRenderer()));
      for (int i = 0; i < 3; ++i)
        picks.push_back(picker->GetPickPosition()[i]);
    }
  return lumen::CaptureWindow(window);
}

// Pixels whose red channel differs by more than `tolerance`, and lit pixels in `a`.
void Compare(vtkImageData* a, vtkImageData* b, int tolerance, long& differing, long& lit)
{
  const auto* p = static_cast<const unsigned char*>(a->GetScalarPointer());
  const auto* q = static_cast<const unsigned char*>(b->GetScalarPointer());
  const int components = a->GetNumberOfScalarComponents();
  differing = lit = 0;
  for (vtkIdType n = 0; n < a->GetNumberOfPoints(); ++n)
  {
    differing += std::abs(p[n * components] - q[n * components]) > tolerance;
    lit += p[n * components] > 0;
  }
}
}

TEST(SliceSceneDirection, AnOrientedImageShowsWhereItsVoxelsAre)
{
  lumen::test::EnsureDisplay();
  const auto turned = Turned();
  const auto aligned = AxisAligned();
  double b1[6], b2[6];
  turned->GetBounds(b1);
  aligned->GetBounds(b2);
  for (int i = 0; i < 6; ++i)
    ASSERT_NEAR(b1[i], b2[i], 1e-9) << "the two grids must cover the same world box";
  for (auto orientation : { lumen::SliceOrientation::Axial, lumen::SliceOrientation::Coronal,
         lumen::SliceOrientation::Sagittal })
  {
    std::vector<double> pa, pb;
    const auto a = Render(turned, orientation, pa);
    const auto b = Render(aligned, orientation, pb);
    ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
    long differing = 0, lit = 0;
    Compare(a, b, 8, differing, lit);
    EXPECT_GT(lit, a->GetNumberOfPoints() / 10) << lumen::ToString(orientation);
    // Interpolation at the block edges may round differently on the two grids.
    EXPECT_LT(differing, a->GetNumberOfPoints() / 200) << lumen::ToString(orientation);
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t i = 0; i < pa.size(); i += 4)
    {
      EXPECT_EQ(pa[i], 1.0) << "nothing picked, " << lumen::ToString(orientation);
      EXPECT_EQ(pb[i], 1.0) << "nothing picked, " << lumen::ToString(orientation);
      for (std::size_t c = 1; c < 4; ++c)
        EXPECT_NEAR(pa[i + c], pb[i + c], 1e-6) << lumen::ToString(orientation);
    }
  }
}
