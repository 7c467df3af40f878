// lumen-raycast's label rendering against vtk-gpu's label maps (the reference adapter), on the
// small phantom with its ground-truth uint8 labels, through lumen::RenderScene (a display).
#include "Rendering/lumenRayCastTestScene.h"
#include "lumenTestSupport.h"

#include "lumenBatchRender.h"
#include "lumenBuiltinRenderingMethods.h"
#include "lumenGPULabelMapAdapter.h"
#include "lumenPhantom.h"
#include "lumenPresetLibrary.h"
#include "lumenScenePhantoms.h"
#include "lumenSegmentTable.h"

#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <array>
#include <cmath>
#include <cstdio>

namespace
{
const lumen::Phantom& SmallPhantomWithLabels()
{
  return lumen::scenes::SharedPhantom(lumen::scenes::SmallPhantomSize);
}

lumen::Segment Segment(std::uint16_t id, double r, double g, double b, double opacity)
{
  lumen::Segment s;
  s.Id = id;
  s.TransferFunction.Color = { { -1024, r, g, b }, { 3071, r, g, b } };
  s.TransferFunction.Opacity = { { -1024, 0 }, { 120, 0 }, { 250, opacity }, { 3071, opacity } };
  s.TransferFunction.GradientOpacity = { { 0, 0.2 }, { 100, 1 } };
  s.TransferFunction.Shade = true; // as ct-angio: vtk-gpu shades every segment as the volume
  return s;
}

struct Difference
{
  double Mean = 0.0;
  double Max = 0.0;
};

// sampleDistance 0: VolumeScene's default, half the smallest spacing (1.4 mm).
vtkSmartPointer<vtkImageData> RenderWith(
  const std::string& mapper, const lumen::SegmentTable* table, double sampleDistance = 0.0)
{
  lumen::test::EnsureDisplay();
  lumen::RenderSettings settings = lumen::test::BaselineSettings(mapper);
  if (sampleDistance > 0.0)
  {
    settings.SampleDistance = sampleDistance;
  }
  const lumen::Preset preset = lumen::PresetLibrary().Load("ct-angio");
  lumen::SceneLabels labels;
  if (table)
  {
    labels.Labels = SmallPhantomWithLabels().Labels;
    labels.Segments = *table;
  }
  return lumen::RenderScene(
    SmallPhantomWithLabels().Image, preset, settings, lumen::BuiltinRenderingMethods(), &labels)
    .Image;
}

Difference Compare(vtkImageData* a, vtkImageData* b)
{
  Difference d;
  d.Mean = lumen::test::MeanAbsoluteDifference(a, b, &d.Max);
  return d;
}
}

// With the segments below, both mappers render the labels (each image differs from its own
// image without labels by far more than the two differ from each other), and they agree within
// the stated tolerance: mean |diff| over RGB < 0.01 and max |diff| ≤ 0.6, at the default sample
// distance (1.4 mm) and at 0.5 mm (measured values are printed and quoted in
// docs/label-maps.md). The phantom's map holds label 0 (air), which is what VTK 9.1's label lookup
// needs to be right (LookupIsRightWhenTheMaskHoldsLabelZero).
TEST(GPULabelMap, AgreesWithLumenOnContiguousLabels)
{
  lumen::SegmentTable table;
  table.Segments = { Segment(1, 0.8, 0.6, 0.5, 0.0), Segment(2, 0.6, 0.6, 0.65, 0.05),
    Segment(3, 1.0, 0.2, 0.15, 0.6), Segment(4, 1.0, 0.85, 0.2, 0.6) };
  for (double step : { 0.0, 0.5 })
  {
    const std::string name =
      std::string("labels 1..4, step ") + (step > 0.0 ? "0.5 mm" : "1.4 mm (default)");
    const auto lumenImage = RenderWith("lumen-raycast", &table, step);
    const auto gpuImage = RenderWith("vtk-gpu", &table, step);
    const std::string stem = lumen::test::OutputDirectory() + "/" + lumen::test::CurrentTestName() +
      (step > 0.0 ? "-s0.5" : "");
    lumen::WritePNG(lumenImage, stem + "-lumen-raycast.png");
    lumen::WritePNG(gpuImage, stem + "-vtk-gpu.png");
    const Difference between = Compare(lumenImage, gpuImage);
    const Difference lumenEffect = Compare(lumenImage, RenderWith("lumen-raycast", nullptr, step));
    const Difference gpuEffect = Compare(gpuImage, RenderWith("vtk-gpu", nullptr, step));
    lumen::test::ReportMeasured(name + ": lumen vs gpu mean |diff|", between.Mean);
    lumen::test::ReportMeasured(name + ": lumen vs gpu max |diff|", between.Max);
    lumen::test::ReportMeasured(name + ": lumen with vs without labels, mean", lumenEffect.Mean);
    lumen::test::ReportMeasured(name + ": gpu with vs without labels, mean", gpuEffect.Mean);
    EXPECT_GT(lumenEffect.Mean, 4 * between.Mean) << name;
    EXPECT_GT(gpuEffect.Mean, 4 * between.Mean) << name;
    EXPECT_LT(between.Mean, 0.01) << name;
    EXPECT_LE(between.Max, 0.6) << name;
  }
}

// Tables that leave labels of the map out (the adapter gives those the volume's functions, as
// lumen-raycast treats them): label 3 alone, and labels 2 and 4. Same tolerance.
TEST(GPULabelMap, AgreesWithLumenOnPartialTables)
{
  lumen::SegmentTable vesselsOnly;
  vesselsOnly.Segments = { Segment(3, 1.0, 0.2, 0.15, 0.6) };
  lumen::SegmentTable skipping;
  skipping.Segments = { Segment(2, 0.6, 0.6, 0.65, 0.05), Segment(4, 1.0, 0.85, 0.2, 0.6) };
  for (const auto* table : { &vesselsOnly, &skipping })
  {
    const auto lumenImage = RenderWith("lumen-raycast", table);
    const auto gpuImage = RenderWith("vtk-gpu", table);
    const std::string name = table == &vesselsOnly ? "label 3 only" : "labels 2 and 4";
    const std::string stem = lumen::test::OutputDirectory() + "/" + lumen::test::CurrentTestName() +
      (table == &vesselsOnly ? "-3" : "-2-4");
    lumen::WritePNG(lumenImage, stem + "-lumen-raycast.png");
    lumen::WritePNG(gpuImage, stem + "-vtk-gpu.png");
    const Difference d = Compare(lumenImage, gpuImage);
    lumen::test::ReportMeasured(name + ": lumen vs gpu mean |diff|", d.Mean);
    lumen::test::ReportMeasured(name + ": lumen vs gpu max |diff|", d.Max);
    EXPECT_LT(d.Mean, 0.01) << name;
    EXPECT_LE(d.Max, 0.6) << name;
  }
}

namespace
{
// vtk-gpu alone: a constant volume in three slabs along x with mask labels `ids`, each label
// given a pure colour (red, green, blue) when `defined`; the colour seen through each slab's
// middle, in [0, 1].
std::array<std::array<double, 3>, 3> SlabColours(
  const std::array<int, 3>& ids, const std::array<bool, 3>& defined)
{
  lumen::test::EnsureDisplay();
  auto volume = lumen::scenes::ConstantVolume(
    { { 30, 10, 10 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } }, VTK_UNSIGNED_CHAR, 100.0);
  auto mask = lumen::scenes::MakeVolume({ { 30, 10, 10 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } },
    VTK_UNSIGNED_CHAR, [&](int i, int, int) { return static_cast<double>(ids[i / 10]); });
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> grey;
  grey->AddRGBPoint(0, 0.5, 0.5, 0.5);
  vtkNew<vtkPiecewiseFunction> opaque;
  opaque->AddPoint(0, 1.0);
  opaque->AddPoint(255, 1.0);
  property->SetColor(grey);
  property->SetScalarOpacity(opaque);
  const double pure[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  std::vector<vtkSmartPointer<vtkColorTransferFunction>> colours;
  for (int s = 0; s < 3; ++s)
  {
    if (defined[s])
    {
      auto c = vtkSmartPointer<vtkColorTransferFunction>::New();
      c->AddRGBPoint(0, pure[s][0], pure[s][1], pure[s][2]);
      colours.push_back(c);
      property->SetLabelColor(ids[s], c);
      property->SetLabelScalarOpacity(ids[s], opaque);
    }
  }
  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(volume);
  mapper->SetMaskInput(mask);
  mapper->SetMaskTypeToLabelMap();
  mapper->SetMaskBlendFactor(1.0f);
  vtkNew<vtkVolume> actor;
  actor->SetMapper(mapper);
  actor->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(actor);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(14.5, 4.5, 4.5);
  camera->SetPosition(14.5, 4.5, 100);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(5.0);
  camera->SetClippingRange(50, 150);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(150, 50);
  window->AddRenderer(renderer);
  window->Render();
  auto image = lumen::CaptureWindow(window);
  std::array<std::array<double, 3>, 3> out{};
  for (int s = 0; s < 3; ++s)
  {
    // Pixel x = 25 + 50·s is the middle of slab s (x = 4.5 + 10·s); row 25 the middle in y.
    const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer(25 + 50 * s, 25, 0));
    for (int c = 0; c < 3; ++c)
    {
      out[s][c] = p[c] / 255.0;
    }
  }
  return out;
}

std::string Describe(const std::array<std::array<double, 3>, 3>& colours)
{
  std::string text;
  for (const auto& c : colours)
  {
    char part[64];
    std::snprintf(part, sizeof(part), " (%.2f %.2f %.2f)", c[0], c[1], c[2]);
    text += part;
  }
  return text;
}
}

// VTK 9.1's label lookup (docs/label-maps.md): the mask texture is normalised by the mask's
// value range, so labels come out right only when that range starts at 0, i.e. when the mask
// holds unlabelled voxels. Slab 0 is label 0 (the volume's grey), slabs 1 and 2 show their own
// labels' colours, whichever the ids. Without label 0 in the mask the lookup shifts: the
// measured colours are printed for the documentation (and the adapter refuses such maps).
TEST(GPULabelMap, LookupIsRightWhenTheMaskHoldsLabelZero)
{
  const double expected[3][3] = { { 0.5, 0.5, 0.5 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (const std::array<int, 3>& ids : { std::array<int, 3>{ { 0, 1, 2 } },
         std::array<int, 3>{ { 0, 2, 5 } }, std::array<int, 3>{ { 0, 7, 3 } } })
  {
    const auto colours = SlabColours(ids, { { false, true, true } });
    std::printf(
      "[ measured ] mask labels %d %d %d:%s\n", ids[0], ids[1], ids[2], Describe(colours).c_str());
    for (int s = 0; s < 3; ++s)
    {
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_NEAR(colours[s][c], expected[s][c], 0.05)
          << "slab " << s << " label " << ids[s] << " channel " << c;
      }
    }
  }
  for (const std::array<int, 3>& ids :
    { std::array<int, 3>{ { 1, 2, 3 } }, std::array<int, 3>{ { 2, 5, 9 } } })
  {
    const auto colours = SlabColours(ids, { { true, true, true } });
    std::printf("[ measured ] mask labels %d %d %d (no 0; red, green, blue expected):%s\n", ids[0],
      ids[1], ids[2], Describe(colours).c_str());
  }
}

// VTK 9.1 applies label opacities per sample uncorrected; the adapter corrects them for the
// mapper's sample distance. A label of opacity 0.1 per mm seen through 10 mm (the volume's own
// function transparent) must give 1 − 0.9¹⁰ = 0.651 at steps of 0.25, 0.5 and 1 mm (uncorrected,
// VTK gives 0.984 at 0.25 mm). At 2 mm VTK takes 4 samples over the 10 mm (0.569 = 1 − 0.81⁴
// measured, against 0.345 uncorrected): its own sampling of the chord, not the correction, so
// that step is left out.
TEST(GPULabelMap, LabelOpacityIsCorrectedForTheSampleDistance)
{
  lumen::test::EnsureDisplay();
  auto volume = lumen::scenes::ConstantVolume(
    { { 12, 12, 11 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } }, VTK_UNSIGNED_CHAR, 100.0);
  // Label 0 on the x = 0 face (the lookup needs it), label 1 elsewhere.
  auto mask = lumen::scenes::MakeVolume({ { 12, 12, 11 } }, { { 1, 1, 1 } }, { { 0, 0, 0 } },
    VTK_UNSIGNED_CHAR, [&](int i, int, int) { return i == 0 ? 0.0 : 1.0; });
  lumen::SegmentTable table;
  lumen::Segment s;
  s.Id = 1;
  s.TransferFunction.Color = { { 0, 1, 1, 1 } };
  s.TransferFunction.Opacity = { { 0, 0.1 }, { 255, 0.1 } };
  table.Segments = { s };
  for (double step : { 0.25, 0.5, 1.0 })
  {
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkColorTransferFunction> white;
    white->AddRGBPoint(0, 1, 1, 1);
    vtkNew<vtkPiecewiseFunction> clear;
    clear->AddPoint(0, 0.0);
    property->SetColor(white);
    property->SetScalarOpacity(clear);
    vtkNew<vtkGPUVolumeRayCastMapper> mapper;
    mapper->SetInputData(volume);
    mapper->SetAutoAdjustSampleDistances(0);
    mapper->SetLockSampleDistanceToInputSpacing(0);
    mapper->SetSampleDistance(static_cast<float>(step));
    lumen::ConfigureGPULabelMap(mapper, property, mask, table);
    vtkNew<vtkVolume> actor;
    actor->SetMapper(mapper);
    actor->SetProperty(property);
    vtkNew<vtkRenderer> renderer;
    renderer->AddVolume(actor);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(5.5, 5.5, 5);
    camera->SetPosition(5.5, 5.5, 100);
    camera->SetViewUp(0, 1, 0);
    camera->SetParallelScale(3.0);
    camera->SetClippingRange(50, 150);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(50, 50);
    window->AddRenderer(renderer);
    window->Render();
    auto image = lumen::CaptureWindow(window);
    const double alpha =
      static_cast<const unsigned char*>(image->GetScalarPointer(25, 25, 0))[0] / 255.0;
    lumen::test::ReportMeasured(
      "vtk-gpu label opacity through 10 mm, step " + std::to_string(step) + " (expected 0.651)",
      alpha);
    EXPECT_NEAR(alpha, 1.0 - std::pow(0.9, 10.0), 0.02) << "step " << step;
  }
}
