// The "3D rendering" panel's texture-slicing controls, offscreen Qt: they follow the chosen
// method's capabilities and edit the settings lumen-render takes (--slices, --pre-integration,
// --no-opacity-correction).
#include "lumenQtTestApplication.h"
#include "lumenRenderSettingsPanel.h"

#include <QCheckBox>
#include <QSpinBox>

#include <gtest/gtest.h>

#include <vector>

namespace
{
template <class T>
T* Find(lumenRenderSettingsPanel& panel, const char* name)
{
  T* widget = panel.findChild<T*>(name);
  EXPECT_NE(widget, nullptr) << name;
  return widget;
}
}

TEST(RenderSettingsPanel, SlicingControlsFollowTheMethod)
{
  lumen::test::QtApplication();
  lumenRenderSettingsPanel panel;
  lumen::RenderSettings settings;
  settings.Mapper = "lumen-raycast";
  panel.setSettings(settings);
  auto* slicesDefault = Find<QCheckBox>(panel, "slicesDefault");
  auto* preIntegration = Find<QCheckBox>(panel, "preIntegration");
  auto* correction = Find<QCheckBox>(panel, "opacityCorrection");
  ASSERT_TRUE(slicesDefault && preIntegration && correction);
  EXPECT_FALSE(slicesDefault->isEnabled());
  EXPECT_TRUE(preIntegration->isEnabled()) << "the ray caster pre-integrates too";
  EXPECT_FALSE(correction->isEnabled());
  EXPECT_TRUE(correction->isChecked()) << "the default is corrected";

  settings.Mapper = "lumen-slice3d";
  panel.setSettings(settings);
  EXPECT_TRUE(slicesDefault->isEnabled());
  EXPECT_TRUE(preIntegration->isEnabled());
  EXPECT_TRUE(correction->isEnabled());

  settings.Mapper = "lumen-slice2d"; // its slices are the voxel planes: no count
  panel.setSettings(settings);
  EXPECT_FALSE(slicesDefault->isEnabled());
  EXPECT_TRUE(preIntegration->isEnabled());

  settings.Mapper = "vtk-fixed";
  panel.setSettings(settings);
  EXPECT_FALSE(preIntegration->isEnabled());
}

TEST(RenderSettingsPanel, SlicingControlsEditTheSettings)
{
  lumen::test::QtApplication();
  lumenRenderSettingsPanel panel;
  lumen::RenderSettings settings;
  settings.Mapper = "lumen-slice3d";
  settings.SampleDistance = 0.4;
  panel.setSettings(settings);
  std::vector<lumen::RenderSettings> emitted;
  QObject::connect(&panel, &lumenRenderSettingsPanel::settingsChanged,
    [&](const lumen::RenderSettings& s) { emitted.push_back(s); });

  auto* slicesDefault = Find<QCheckBox>(panel, "slicesDefault");
  auto* slices = Find<QSpinBox>(panel, "slices");
  ASSERT_TRUE(slicesDefault && slices);
  slicesDefault->click(); // off: a slice count replaces the sample distance
  ASSERT_EQ(emitted.size(), 1u);
  ASSERT_TRUE(emitted.back().Slices.has_value());
  EXPECT_EQ(*emitted.back().Slices, slices->value());
  EXPECT_FALSE(emitted.back().SampleDistance.has_value());
  slices->setValue(97);
  ASSERT_EQ(emitted.size(), 2u);
  EXPECT_EQ(*emitted.back().Slices, 97);

  Find<QCheckBox>(panel, "preIntegration")->click();
  EXPECT_TRUE(emitted.back().PreIntegration);
  Find<QCheckBox>(panel, "opacityCorrection")->click();
  EXPECT_FALSE(emitted.back().OpacityCorrection);
  EXPECT_TRUE(emitted.back().PreIntegration);
  EXPECT_EQ(*emitted.back().Slices, 97);
}
