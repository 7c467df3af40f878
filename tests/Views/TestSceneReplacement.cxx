// Loading a second volume replaces the first: nothing of the first stays referenced.
#include "lumenBatchRender.h"
#include "lumenBuiltinRenderingMethods.h"
#include "lumenError.h"
#include "lumenPhantom.h"
#include "lumenPresetLibrary.h"
#include "lumenScenePhantoms.h"
#include "lumenSliceScene.h"
#include "lumenTestSupport.h"
#include "lumenVolumeScene.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkVolume.h>
#include <vtkVolumeMapper.h>

namespace
{
lumen::Phantom SmallPhantom(std::uint64_t seed)
{
  return lumen::MakePhantom(lumen::scenes::PhantomParametersOfSize({ { 48, 48, 40 } }, seed));
}
}

TEST(SceneReplacement, ASecondVolumeReleasesTheFirst)
{
  lumen::test::EnsureDisplay();
  vtkSmartPointer<vtkImageData> first = SmallPhantom(1).Image;
  vtkSmartPointer<vtkImageData> second = SmallPhantom(2).Image;
  const int alone = first->GetReferenceCount();

  lumen::VolumeScene volume(lumen::BuiltinRenderingMethods());
  lumen::SliceScene axial(lumen::SliceOrientation::Axial);
  lumen::RenderSettings settings;
  settings.Mapper = "vtk-gpu";
  const auto preset = lumen::PresetLibrary().Load("ct-angio");
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(64, 64);
  window->AddRenderer(volume.GetRenderer());

  volume.SetImage(first);
  volume.Apply(preset, settings);
  axial.SetImage(first);
  window->Render();
  EXPECT_GT(first->GetReferenceCount(), alone);

  volume.SetImage(second);
  volume.Apply(preset, settings);
  axial.SetImage(second);
  window->Render();
  EXPECT_EQ(first->GetReferenceCount(), alone) << "the first volume is still referenced";
  EXPECT_EQ(volume.GetMapper()->GetInput(), second.GetPointer());
}

TEST(SceneReplacement, AFailedApplyKeepsThePreviousConfiguration)
{
  lumen::VolumeScene volume(lumen::BuiltinRenderingMethods());
  volume.SetImage(SmallPhantom(1).Image);
  lumen::RenderSettings settings;
  settings.Mapper = "vtk-fixed";
  const auto preset = lumen::PresetLibrary().Load("ct-angio");
  volume.Apply(preset, settings);
  vtkVolumeMapper* before = volume.GetMapper();

  settings.Blend = lumen::BlendMode::IsoSurface;
  settings.IsoValue = 200;
  EXPECT_THROW(volume.Apply(preset, settings), lumen::Error);
  EXPECT_EQ(volume.GetMapper(), before);
  EXPECT_EQ(volume.GetMethodName(), "vtk-fixed");
  EXPECT_EQ(volume.GetMapper()->GetBlendMode(), vtkVolumeMapper::COMPOSITE_BLEND);
}

TEST(SceneReplacement, AnAbsurdSampleDistanceIsRefusedBeforeRendering)
{
  lumen::VolumeScene volume(lumen::BuiltinRenderingMethods());
  volume.SetImage(SmallPhantom(1).Image);
  lumen::RenderSettings settings;
  settings.Mapper = "vtk-gpu";
  settings.SampleDistance = 1e-6;
  EXPECT_THROW(volume.Apply(lumen::PresetLibrary().Load("ct-angio"), settings), lumen::Error);
}

TEST(SceneReplacement, MethodsThatIgnoreTheDirectionMatrixRefuseARotatedVolume)
{
  auto image = SmallPhantom(1).Image;
  const double mirror[9] = { -1, 0, 0, 0, -1, 0, 0, 0, 1 };
  image->SetDirectionMatrix(mirror);
  const auto preset = lumen::PresetLibrary().Load("ct-angio");
  for (const char* mapper : { "vtk-fixed", "vtk-smart" })
  {
    lumen::VolumeScene volume(lumen::BuiltinRenderingMethods());
    volume.SetImage(image);
    lumen::RenderSettings settings;
    settings.Mapper = mapper;
    try
    {
      volume.Apply(preset, settings);
      ADD_FAILURE() << mapper << " accepted a mirrored volume";
    }
    catch (const lumen::Error& e)
    {
      EXPECT_NE(std::string(e.what()).find("direction matrix"), std::string::npos) << e.what();
    }
  }
  for (const char* mapper : { "vtk-gpu", "lumen-raycast" })
  {
    lumen::VolumeScene volume(lumen::BuiltinRenderingMethods());
    volume.SetImage(image);
    lumen::RenderSettings settings;
    settings.Mapper = mapper;
    EXPECT_NO_THROW(volume.Apply(preset, settings)) << mapper;
  }
}
