// A 2D transfer function with a gradient-opacity row: VTK 9.1's SetGradientOpacity resets the
// property to TF_1D, which rendered the shipped 2D preset black. Lumen refuses the combination
// in one line (neither VTK nor Lumen's mappers apply gradient opacity in 2D mode) and builds the
// property with its mode set last.
#include "lumenBuiltinRenderingMethods.h"
#include "lumenError.h"
#include "lumenPresetLibrary.h"
#include "lumenRenderingMethodRegistry.h"
#include "lumenVolumePropertyBuilder.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include <vtkNew.h>
#include <vtkVolumeProperty.h>

namespace
{
lumen::Preset TwoDWithGradient()
{
  lumen::Preset p = lumen::PresetLibrary().Load("ct-angio-2d");
  p.GradientOpacity = { { 0, 0.2 }, { 100, 1 } };
  return p;
}
}

TEST(PresetCombinations, TwoDTransferFunctionWithGradientOpacityIsRefused)
{
  const lumen::Preset p = TwoDWithGradient();
  lumen::RenderSettings settings;
  std::string message;
  try
  {
    lumen::RenderingMethodRegistry::Validate(
      lumen::BuiltinRenderingMethods().Get("lumen-raycast"), p, settings);
  }
  catch (const lumen::Error& e)
  {
    message = e.what();
  }
  EXPECT_EQ(message.rfind("preset ct-angio-2d: transfer_function_2d and gradient_opacity exclude "
                          "each other",
              0),
    0u)
    << message;
  EXPECT_LT(message.size(), 200u);
  vtkNew<vtkVolumeProperty> property;
  EXPECT_THROW(lumen::ApplyPreset(p, property), lumen::Error);
}

TEST(PresetCombinations, TwoDPresetKeepsItsModeAndOneDPresetsTheirGradient)
{
  vtkNew<vtkVolumeProperty> property;
  lumen::ApplyPreset(lumen::PresetLibrary().Load("ct-angio-2d"), property);
  EXPECT_EQ(property->GetTransferFunctionMode(), vtkVolumeProperty::TF_2D);
  EXPECT_NE(property->GetTransferFunction2D(), nullptr);
  EXPECT_TRUE(property->GetDisableGradientOpacity());

  // A 1D preset with a gradient row, applied to the same property: 1D with its gradient.
  lumen::Preset angio = lumen::PresetLibrary().Load("ct-angio");
  ASSERT_FALSE(angio.GradientOpacity.empty());
  lumen::ApplyPreset(angio, property);
  EXPECT_EQ(property->GetTransferFunctionMode(), vtkVolumeProperty::TF_1D);
  EXPECT_FALSE(property->GetDisableGradientOpacity());
}

TEST(PresetCombinations, AFilePresetWithoutANameIsNamedAfterItsFile)
{
  // The message names the preset; one read from a file without "name" used to be called "".
  const std::string path = ::testing::TempDir() + "/tf2d-gradient.json";
  {
    std::ofstream out(path);
    out << R"({"color": [[0, 0, 0, 0], [100, 1, 1, 1]], "opacity": [[0, 0], [100, 0]],
      "gradient_opacity": [[0, 0.2], [100, 1]],
      "transfer_function_2d": [{"value": [10, 70], "gradient": [6, 500], "color": [1, 0, 0],
        "opacity": 0.8}]})";
  }
  const lumen::Preset p = lumen::PresetLibrary().Load(path);
  std::remove(path.c_str());
  EXPECT_EQ(p.Name, "tf2d-gradient");
  vtkNew<vtkVolumeProperty> property;
  try
  {
    lumen::ApplyPreset(p, property);
    ADD_FAILURE() << "applied";
  }
  catch (const lumen::Error& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind("preset tf2d-gradient: transfer_function_2d", 0), 0u)
      << e.what();
  }
}
