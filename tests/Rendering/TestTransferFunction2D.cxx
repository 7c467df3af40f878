// The ray caster's 2D transfer function over (value, gradient magnitude).
#include "lumenPreset.h"
#include "lumenRayCastMapper.h"
#include "lumenVolumePropertyBuilder.h"

#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <cmath>

namespace
{
// A constant box of 100 (zero gradient everywhere) viewed along z with a parallel camera; the
// centre pixel of the ray-cast image.
std::array<float, 4> CentrePixel(const std::vector<lumen::TransferFunction2DRegion>& regions)
{
  auto box = vtkSmartPointer<vtkImageData>::New();
  box->SetDimensions(16, 16, 21);
  box->SetSpacing(1, 1, 1);
  box->AllocateScalars(VTK_FLOAT, 1);
  float* v = static_cast<float*>(box->GetScalarPointer());
  std::fill(v, v + box->GetNumberOfPoints(), 100.f);

  lumen::Preset preset;
  preset.Name = "tf2d";
  preset.Color = { { 0, 0, 0, 0 }, { 200, 1, 1, 1 } };
  preset.Opacity = { { 0, 1 }, { 200, 1 } }; // the 1D functions must not be used
  preset.TransferFunction2D = regions;
  preset.InterpolationMode = lumen::Interpolation::Linear;
  vtkNew<vtkVolumeProperty> property;
  lumen::ApplyPreset(preset, property);

  vtkNew<lumenRayCastMapper> mapper;
  mapper->SetInputData(box);
  mapper->SetSampleDistance(0.3);
  mapper->SetEarlyRayTerminationOpacity(1.0);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->GetActiveCamera()->ParallelProjectionOn();
  renderer->ResetCamera();
  auto image = mapper->RenderToImage(renderer, volume, 9, 9);
  const float* p = static_cast<const float*>(image->GetScalarPointer(4, 4, 0));
  return { { p[0], p[1], p[2], p[3] } };
}
}

TEST(TransferFunction2D, ARegionAtZeroGradientClassifiesTheInterior)
{
  // Opacity 0.3 per unit distance across 20 mm: 1 - 0.7^20.
  const auto p = CentrePixel({ { 50, 150, 0, 1, 0.25, 0.5, 1.0, 0.3 } });
  const double alpha = 1 - std::pow(0.7, 20.0);
  EXPECT_NEAR(p[3], alpha, 2e-3);
  EXPECT_NEAR(p[0], 0.25 * alpha, 2e-3);
  EXPECT_NEAR(p[2], 1.0 * alpha, 2e-3);
}

TEST(TransferFunction2D, ARegionOfHighGradientLeavesAHomogeneousBoxTransparent)
{
  const auto p = CentrePixel({ { 50, 150, 5, 10, 1, 1, 1, 1.0 } });
  EXPECT_EQ(p[3], 0.f);
  EXPECT_EQ(p[0], 0.f);
}

TEST(TransferFunction2D, ARegionOutsideTheValueLeavesItTransparent)
{
  const auto p = CentrePixel({ { 150, 250, 0, 10, 1, 1, 1, 1.0 } });
  EXPECT_EQ(p[3], 0.f);
}
