// Shipped presets found by name.
#include "lumenError.h"
#include "lumenPresetLibrary.h"
#include "lumenResourceDirectory.h"

#include <gtest/gtest.h>

#include <vtksys/SystemTools.hxx>

#include <algorithm>

TEST(PresetLibrary, ShipsTheRequiredPresets)
{
  const auto names = lumen::PresetLibrary().Names();
  for (const char* required : { "ct-angio", "ct-bone", "ct-soft-tissue", "mr-default", "mip" })
  {
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
  }
}

TEST(PresetLibrary, LoadsByNameAndByFile)
{
  const lumen::PresetLibrary library;
  const auto byName = library.Load("mip");
  EXPECT_EQ(byName.Blend, lumen::BlendMode::MaximumIntensity);
  const auto byFile = library.Load(std::string(LUMEN_SOURCE_DIR) + "/resources/presets/mip.json");
  EXPECT_EQ(byFile.Name, "mip");
}

TEST(PresetLibrary, UnknownNameListsTheKnownOnes)
{
  try
  {
    lumen::PresetLibrary().Load("ct-angoi");
    FAIL();
  }
  catch (const lumen::Error& e)
  {
    const std::string message = e.what();
    EXPECT_NE(message.find("ct-angoi"), std::string::npos);
    EXPECT_NE(message.find("ct-angio"), std::string::npos);
  }
}

TEST(PresetLibrary, SearchesOnlyTheGivenDirectories)
{
  const lumen::PresetLibrary empty(std::vector<std::string>{ "/nonexistent" });
  EXPECT_TRUE(empty.Names().empty());
  EXPECT_THROW(empty.Load("mip"), lumen::Error);
}

// build/bin finds the shipped resources through build/share/lumen, links to the source tree's
// resources/ (the installed layout, share/lumen beside bin; cmake/LumenInstallDirs.cmake).
TEST(PresetLibrary, BuildTreeFindsTheSourceTreesResources)
{
  for (const char* kind : { "presets", "segments" })
  {
    const std::string dir = lumen::ShippedResourceDirectory(kind);
    EXPECT_EQ(vtksys::SystemTools::GetRealPath(dir),
      vtksys::SystemTools::GetRealPath(std::string(LUMEN_SOURCE_DIR) + "/resources/" + kind))
      << dir;
  }
  EXPECT_EQ(vtksys::SystemTools::GetRealPath(lumen::SegmentTablePath("phantom-vessels")),
    vtksys::SystemTools::GetRealPath(
      std::string(LUMEN_SOURCE_DIR) + "/resources/segments/phantom-vessels.json"));
}
