// The registry of rendering methods: lookup by name and refusal of what a method cannot do.
#include "lumenBuiltinRenderingMethods.h"
#include "lumenError.h"
#include "lumenRenderingMethodRegistry.h"
#include "lumenVolumeMapperBase.h"

#include <gtest/gtest.h>

#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkSmartVolumeMapper.h>
#include <vtkVolumeProperty.h>

#include <iterator>
#include <set>

namespace
{
lumen::Preset Composite()
{
  lumen::Preset p;
  p.Name = "test";
  p.Color = { { 0, 0, 0, 0 }, { 1, 1, 1, 1 } };
  p.Opacity = { { 0, 0 }, { 1, 1 } };
  return p;
}

std::string ErrorOf(
  const std::string& mapper, const lumen::Preset& preset, const lumen::RenderSettings& settings)
{
  try
  {
    const auto& method = lumen::BuiltinRenderingMethods().Get(mapper);
    lumen::RenderingMethodRegistry::Validate(
      method, lumen::EffectivePreset(preset, settings), settings);
  }
  catch (const lumen::Error& e)
  {
    return e.what();
  }
  return "";
}
}

TEST(RenderingMethodRegistry, BuiltinMethodsCreateTheirVTKMappers)
{
  const auto& registry = lumen::BuiltinRenderingMethods();
  EXPECT_EQ(registry.Names(),
    (std::vector<std::string>{
      "lumen-raycast", "lumen-slice2d", "lumen-slice3d", "vtk-gpu", "vtk-fixed", "vtk-smart" }));
  EXPECT_TRUE(vtkGPUVolumeRayCastMapper::SafeDownCast(registry.Get("vtk-gpu").Create()));
  EXPECT_TRUE(vtkFixedPointVolumeRayCastMapper::SafeDownCast(registry.Get("vtk-fixed").Create()));
  EXPECT_TRUE(vtkSmartVolumeMapper::SafeDownCast(registry.Get("vtk-smart").Create()));
}

TEST(RenderingMethodRegistry, UnknownNameListsTheKnownOnes)
{
  try
  {
    lumen::BuiltinRenderingMethods().Get("lumen-raycast-typo");
    FAIL();
  }
  catch (const lumen::Error& e)
  {
    const std::string message = e.what();
    EXPECT_NE(message.find("lumen-raycast-typo"), std::string::npos);
    EXPECT_NE(message.find("vtk-fixed"), std::string::npos);
  }
}

TEST(RenderingMethodRegistry, RegisteringANameTwiceIsAnError)
{
  lumen::RenderingMethodRegistry registry;
  lumen::RegisterVTKRenderingMethods(registry);
  EXPECT_THROW(lumen::RegisterVTKRenderingMethods(registry), lumen::Error);
  lumen::RegisterLumenRenderingMethods(registry);
  EXPECT_THROW(lumen::RegisterLumenRenderingMethods(registry), lumen::Error);
  lumen::RenderingMethod incomplete;
  incomplete.Name = "incomplete";
  EXPECT_THROW(registry.Register(incomplete), lumen::Error);
}

TEST(RenderingMethodRegistry, EveryBlendOfTheGPUMapperValidates)
{
  for (auto blend : { lumen::BlendMode::Composite, lumen::BlendMode::MaximumIntensity,
         lumen::BlendMode::MinimumIntensity, lumen::BlendMode::AverageIntensity,
         lumen::BlendMode::Additive })
  {
    lumen::RenderSettings s;
    s.Blend = blend;
    EXPECT_EQ(ErrorOf("vtk-gpu", Composite(), s), "") << lumen::ToString(blend);
  }
  lumen::RenderSettings iso;
  iso.Blend = lumen::BlendMode::IsoSurface;
  iso.IsoValue = 0.5;
  EXPECT_EQ(ErrorOf("vtk-gpu", Composite(), iso), "");
}

TEST(RenderingMethodRegistry, UnsupportedFeaturesAreErrorsNotFallbacks)
{
  lumen::RenderSettings s;
  s.Blend = lumen::BlendMode::IsoSurface;
  s.IsoValue = 100;
  EXPECT_NE(ErrorOf("vtk-fixed", Composite(), s).find("--blend isosurface"), std::string::npos);
  s = {};
  s.Blend = lumen::BlendMode::AverageIntensity;
  EXPECT_NE(ErrorOf("vtk-fixed", Composite(), s).find("average"), std::string::npos);
  EXPECT_NE(ErrorOf("vtk-smart", Composite(), s).find("average"), std::string::npos);
  s = {};
  s.InterpolationMode = lumen::Interpolation::Cubic;
  EXPECT_NE(ErrorOf("vtk-gpu", Composite(), s).find("cubic"), std::string::npos);
  s = {};
  s.ClassificationMode = lumen::Classification::Pre;
  EXPECT_NE(ErrorOf("vtk-gpu", Composite(), s).find("--classification pre"), std::string::npos);
  s = {};
  s.Gradient = lumen::GradientMode::Forward;
  EXPECT_NE(ErrorOf("vtk-fixed", Composite(), s).find("--gradient forward"), std::string::npos);
  auto twoD = Composite();
  twoD.TransferFunction2D = { { 0, 1, 0, 1, 1, 1, 1, 1 } };
  EXPECT_NE(ErrorOf("vtk-gpu", twoD, {}).find("2D transfer"), std::string::npos);
}

TEST(RenderingMethodRegistry, IsoValueAndIsoBlendGoTogether)
{
  lumen::RenderSettings s;
  s.Blend = lumen::BlendMode::IsoSurface;
  EXPECT_NE(ErrorOf("vtk-gpu", Composite(), s).find("--iso"), std::string::npos);
  s = {};
  s.IsoValue = 3;
  EXPECT_NE(ErrorOf("vtk-gpu", Composite(), s).find("--iso"), std::string::npos);
}

TEST(RenderingMethodRegistry, PresetBlendCountsLikeTheOption)
{
  auto mip = Composite();
  mip.Blend = lumen::BlendMode::AverageIntensity;
  EXPECT_NE(ErrorOf("vtk-fixed", mip, {}), "");
  lumen::RenderSettings s;
  s.Blend = lumen::BlendMode::Composite; // the option overrides the preset
  EXPECT_EQ(ErrorOf("vtk-fixed", mip, s), "");
}

TEST(RenderingMethodRegistry, LumenExtensionsAreRefusedByMethodsWithoutThem)
{
  lumen::RenderSettings s;
  s.Jitter = true;
  EXPECT_NE(ErrorOf("vtk-fixed", Composite(), s).find("--jitter"), std::string::npos);
  EXPECT_EQ(ErrorOf("vtk-gpu", Composite(), s), "");
  EXPECT_EQ(ErrorOf("lumen-raycast", Composite(), s), "");
  s = {};
  s.ImageSampleDistance = 2;
  EXPECT_NE(
    ErrorOf("vtk-smart", Composite(), s).find("--image-sample-distance"), std::string::npos);
  s = {};
  s.EarlyTermination = 0.9;
  EXPECT_NE(ErrorOf("vtk-gpu", Composite(), s).find("--early-termination"), std::string::npos);
  s = {};
  s.BackToFront = true;
  EXPECT_NE(ErrorOf("vtk-gpu", Composite(), s).find("--back-to-front"), std::string::npos);
  EXPECT_EQ(ErrorOf("lumen-raycast", Composite(), s), "");
  s.Blend = lumen::BlendMode::MaximumIntensity;
  EXPECT_NE(ErrorOf("lumen-raycast", Composite(), s).find("composite only"), std::string::npos);
  auto levoy = Composite();
  levoy.IsoContour = lumen::IsoContourSettings{ 0.5, 1.0, 2.0 };
  EXPECT_NE(ErrorOf("vtk-gpu", levoy, {}).find("iso-contour"), std::string::npos);
  EXPECT_EQ(ErrorOf("lumen-raycast", levoy, {}), "");
}

TEST(RenderingMethodRegistry, SlicingOptionsGoWhereTheyApply)
{
  lumen::RenderSettings s;
  s.Slices = 200;
  EXPECT_EQ(ErrorOf("lumen-slice3d", Composite(), s), "");
  EXPECT_NE(ErrorOf("lumen-slice2d", Composite(), s).find("--slices"), std::string::npos);
  EXPECT_NE(ErrorOf("lumen-raycast", Composite(), s).find("--slices"), std::string::npos);
  s.SampleDistance = 0.5;
  EXPECT_NE(ErrorOf("lumen-slice3d", Composite(), s).find("exclude each other"), std::string::npos);
  s = {};
  s.SampleDistance = 0.5;
  EXPECT_NE(ErrorOf("lumen-slice2d", Composite(), s).find("--sample-distance"), std::string::npos);
  s = {};
  s.PreIntegration = true;
  for (const char* mapper : { "lumen-slice2d", "lumen-slice3d", "lumen-raycast" })
  {
    EXPECT_EQ(ErrorOf(mapper, Composite(), s), "") << mapper;
  }
  EXPECT_NE(ErrorOf("vtk-gpu", Composite(), s).find("--pre-integration"), std::string::npos);
  {
    lumen::RenderSettings t = s;
    t.BackToFront = true;
    EXPECT_NE(ErrorOf("lumen-raycast", Composite(), t).find("--back-to-front"), std::string::npos);
    auto contour = Composite();
    contour.IsoContour = lumen::IsoContourSettings{ 100, 0.5, 1.0 };
    EXPECT_NE(ErrorOf("lumen-raycast", contour, s).find("1D transfer function"), std::string::npos);
  }
  auto withGradient = Composite();
  withGradient.GradientOpacity = { { 0, 0.2 }, { 100, 1 } };
  EXPECT_NE(ErrorOf("lumen-slice3d", withGradient, s).find("gradient opacity"), std::string::npos);
  s.Blend = lumen::BlendMode::MaximumIntensity;
  EXPECT_NE(
    ErrorOf("lumen-slice3d", Composite(), s).find("composite and additive"), std::string::npos);
  s.Blend.reset();
  s.ClassificationMode = lumen::Classification::Pre;
  EXPECT_NE(ErrorOf("lumen-slice3d", Composite(), s).find("exclude each other"), std::string::npos);
  s = {};
  s.PreIntegration = true;
  s.OpacityCorrection = false;
  EXPECT_NE(ErrorOf("lumen-slice3d", Composite(), s).find("opacity correction"), std::string::npos);
  s = {};
  s.OpacityCorrection = false;
  EXPECT_EQ(ErrorOf("lumen-slice2d", Composite(), s), "");
  EXPECT_NE(
    ErrorOf("lumen-raycast", Composite(), s).find("--no-opacity-correction"), std::string::npos);
  s = {};
  s.Blend = lumen::BlendMode::IsoSurface;
  s.IsoValue = 0.5;
  EXPECT_NE(ErrorOf("lumen-slice3d", Composite(), s).find("isosurface"), std::string::npos);
}

TEST(RenderingMethodRegistry, TheRayCasterTakesEveryInterpolationClassificationAndGradient)
{
  for (auto interpolation :
    { lumen::Interpolation::Nearest, lumen::Interpolation::Linear, lumen::Interpolation::Cubic })
  {
    lumen::RenderSettings s;
    s.InterpolationMode = interpolation;
    EXPECT_EQ(ErrorOf("lumen-raycast", Composite(), s), "");
  }
  lumen::RenderSettings s;
  s.ClassificationMode = lumen::Classification::Pre;
  s.Gradient = lumen::GradientMode::Forward;
  s.Blend = lumen::BlendMode::AverageIntensity;
  EXPECT_EQ(ErrorOf("lumen-raycast", Composite(), s), "");
}

// Labels reach the methods that render them (lumen-raycast and the slicers; vtk-gpu for uint8
// maps and the composite blend); every other request is an error naming what is missing.
TEST(RenderingMethodRegistry, LabelsOnlyWhereSupported)
{
  lumen::RenderSettings s;
  s.Segments = "segments.json";
  EXPECT_EQ(ErrorOf("lumen-raycast", Composite(), s), "");
  EXPECT_EQ(ErrorOf("vtk-gpu", Composite(), s), "");
  for (const char* name : { "lumen-slice2d", "lumen-slice3d" })
  {
    EXPECT_EQ(ErrorOf(name, Composite(), s), "") << name;
    lumen::RenderSettings t = s;
    t.PreIntegration = true;
    EXPECT_NE(
      ErrorOf(name, Composite(), t).find("label maps do not combine with --pre-integration"),
      std::string::npos)
      << name;
    t = s;
    t.Blend = lumen::BlendMode::MaximumIntensity;
    EXPECT_NE(ErrorOf(name, Composite(), t).find("label maps with --blend mip"), std::string::npos)
      << name;
    t.Blend = lumen::BlendMode::Additive;
    EXPECT_EQ(ErrorOf(name, Composite(), t), "") << name;
  }
  for (const char* name : { "vtk-fixed", "vtk-smart" })
  {
    EXPECT_NE(ErrorOf(name, Composite(), s).find("does not support label maps"), std::string::npos)
      << name;
  }
  s.Blend = lumen::BlendMode::MaximumIntensity;
  EXPECT_NE(
    ErrorOf("vtk-gpu", Composite(), s).find("label maps with --blend mip"), std::string::npos);
  EXPECT_NE(ErrorOf("lumen-raycast", Composite(), s).find("label maps with --blend mip"),
    std::string::npos);
  s.Blend = lumen::BlendMode::Additive;
  EXPECT_EQ(ErrorOf("lumen-raycast", Composite(), s), "");
  EXPECT_NE(ErrorOf("vtk-gpu", Composite(), s).find("additive"), std::string::npos);
  s.Blend.reset();
  s.ClassificationMode = lumen::Classification::Pre;
  EXPECT_NE(ErrorOf("lumen-raycast", Composite(), s).find("label maps need --classification post"),
    std::string::npos);
  s.ClassificationMode.reset();
  lumen::Preset contour = Composite();
  contour.IsoContour = lumen::IsoContourSettings{ 100, 0.5, 1.0 };
  EXPECT_NE(ErrorOf("lumen-raycast", contour, s).find("1D transfer function"), std::string::npos);

  // uint16 label maps: Lumen's mappers only.
  const auto& registry = lumen::BuiltinRenderingMethods();
  for (const char* name : { "lumen-raycast", "lumen-slice2d", "lumen-slice3d" })
  {
    EXPECT_NO_THROW(
      lumen::RenderingMethodRegistry::ValidateLabels(registry.Get(name), Composite(), s, true))
      << name;
  }
  try
  {
    lumen::RenderingMethodRegistry::ValidateLabels(registry.Get("vtk-gpu"), Composite(), s, true);
    ADD_FAILURE() << "vtk-gpu accepted a uint16 label map";
  }
  catch (const lumen::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("uint16 label maps"), std::string::npos) << e.what();
  }
}

TEST(RenderingMethodRegistry, AMethodTakingLabelsNeedsConfigureLabels)
{
  lumen::RenderingMethodRegistry registry;
  lumen::RenderingMethod m = lumen::BuiltinRenderingMethods().Get("lumen-raycast");
  m.Name = "copy";
  m.ConfigureLabels = nullptr;
  EXPECT_THROW(registry.Register(m), lumen::Error);
  m.Capabilities.LabelBlends.clear();
  EXPECT_NO_THROW(registry.Register(m));
}

namespace
{
// Field by field: RenderingCapabilities has no operator==.
void ExpectSameCapabilities(const lumen::RenderingCapabilities& a,
  const lumen::RenderingCapabilities& b, const std::string& name)
{
  EXPECT_EQ(a.Blends, b.Blends) << name;
  EXPECT_EQ(a.Interpolations, b.Interpolations) << name;
  EXPECT_EQ(a.Classifications, b.Classifications) << name;
  EXPECT_EQ(a.Gradients, b.Gradients) << name;
  EXPECT_EQ(a.LabelBlends, b.LabelBlends) << name;
  const bool flagsA[] = { a.Shading, a.GradientOpacity, a.TransferFunction2D, a.IsoContourOpacity,
    a.SampleDistance, a.DirectionMatrix, a.ImageSampleDistance, a.Jitter, a.EarlyTermination,
    a.BackToFront, a.Slices, a.PreIntegration, a.OpacityCorrectionSwitch, a.DoublePrecision,
    a.WideLabels };
  const bool flagsB[] = { b.Shading, b.GradientOpacity, b.TransferFunction2D, b.IsoContourOpacity,
    b.SampleDistance, b.DirectionMatrix, b.ImageSampleDistance, b.Jitter, b.EarlyTermination,
    b.BackToFront, b.Slices, b.PreIntegration, b.OpacityCorrectionSwitch, b.DoublePrecision,
    b.WideLabels };
  for (size_t i = 0; i < sizeof(flagsA) / sizeof(flagsA[0]); ++i)
  {
    EXPECT_EQ(flagsA[i], flagsB[i]) << name << " flag " << i;
  }
}
}

// Lumen's methods state no capabilities of their own: the registry holds what the mapper it
// creates says of itself (one place), in that method's variant (the slicer's 2D and 3D modes).
TEST(RenderingMethodRegistry, LumenMethodsHoldTheirMappersCapabilities)
{
  const auto& registry = lumen::BuiltinRenderingMethods();
  for (const char* name : { "lumen-raycast", "lumen-slice2d", "lumen-slice3d" })
  {
    const auto& method = registry.Get(name);
    auto mapper = method.Create();
    auto* lumenMapper = lumenVolumeMapperBase::SafeDownCast(mapper);
    ASSERT_NE(lumenMapper, nullptr) << name;
    ExpectSameCapabilities(method.Capabilities, lumenMapper->GetCapabilities(), name);
  }
  EXPECT_FALSE(registry.Get("lumen-slice2d").Capabilities.SampleDistance);
  EXPECT_TRUE(registry.Get("lumen-slice3d").Capabilities.SampleDistance);
  EXPECT_TRUE(registry.Get("lumen-raycast").Capabilities.DoublePrecision);
}

// The generic Configure of Lumen's methods sets the shared settings through the base.
TEST(RenderingMethodRegistry, LumenSettingsReachTheMapperThroughTheBase)
{
  for (const char* name : { "lumen-raycast", "lumen-slice3d" })
  {
    const auto& method = lumen::BuiltinRenderingMethods().Get(name);
    auto mapper = method.Create();
    vtkNew<vtkVolumeProperty> property;
    lumen::RenderSettings settings;
    settings.SampleDistance = 2.5;
    settings.Gradient = lumen::GradientMode::Forward;
    settings.ClassificationMode = lumen::Classification::Pre;
    method.Configure(mapper, property, Composite(), settings);
    auto* base = lumenVolumeMapperBase::SafeDownCast(mapper);
    ASSERT_NE(base, nullptr) << name;
    EXPECT_EQ(base->GetSampleDistance(), 2.5) << name;
    EXPECT_EQ(base->GetGradientMode(), lumen::GradientMode::Forward) << name;
    EXPECT_TRUE(base->GetPreClassification()) << name;
    EXPECT_FALSE(base->GetPreIntegration()) << name;
    EXPECT_FALSE(base->GetCubicInterpolation()) << name;
  }
}

// Double-precision accumulation (lumen-bench's reference) is a capability like any other.
TEST(RenderingMethodRegistry, DoublePrecisionOnlyWhereSupported)
{
  lumen::RenderSettings settings;
  settings.DoublePrecision = true;
  EXPECT_EQ(ErrorOf("lumen-raycast", Composite(), settings), "");
  for (const char* name : { "lumen-slice3d", "vtk-fixed", "vtk-gpu" })
  {
    EXPECT_NE(ErrorOf(name, Composite(), settings).find("double-precision"), std::string::npos)
      << name;
  }
}

TEST(RenderingMethodRegistry, BlendModesTranslateBothWaysAndOnlyKnownOnes)
{
  const lumen::BlendMode all[] = { lumen::BlendMode::Composite, lumen::BlendMode::MaximumIntensity,
    lumen::BlendMode::MinimumIntensity, lumen::BlendMode::AverageIntensity,
    lumen::BlendMode::Additive, lumen::BlendMode::IsoSurface };
  std::set<int> vtkModes;
  for (auto mode : all)
  {
    const int vtk = lumenVolumeMapperBase::ToVTKBlendMode(mode);
    vtkModes.insert(vtk);
    lumen::BlendMode back = lumen::BlendMode::Composite;
    ASSERT_TRUE(lumenVolumeMapperBase::ToBlendMode(vtk, back)) << lumen::ToString(mode);
    EXPECT_EQ(back, mode) << lumen::ToString(mode);
  }
  EXPECT_EQ(vtkModes.size(), std::size(all)) << "two Lumen modes map to one VTK mode";
  EXPECT_EQ(lumenVolumeMapperBase::ToVTKBlendMode(lumen::BlendMode::MaximumIntensity),
    vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
  lumen::BlendMode unchanged = lumen::BlendMode::Additive;
  EXPECT_FALSE(lumenVolumeMapperBase::ToBlendMode(-1, unchanged));
  EXPECT_EQ(unchanged, lumen::BlendMode::Additive);
}
