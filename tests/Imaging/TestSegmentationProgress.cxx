// Every segmentation operation reports progress from 0 to 1 without going back, and stops with
// lumen::Cancelled (leaving nothing) when the callback returns false.
#include "lumenConnectedComponents.h"
#include "lumenMorphology.h"
#include "lumenRegionGrowing.h"
#include "lumenSceneVolumes.h"
#include "lumenSplit.h"
#include "lumenThreshold.h"
#include "lumenVesselness.h"

#include <vtkImageData.h>

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

using lumen::scenes::MakeVolume;

namespace
{
// A 40³ ball of 100 on 0: large enough that the flood fills report along the way.
vtkSmartPointer<vtkImageData> Ball(int type)
{
  return MakeVolume({ { 40, 40, 40 } }, { { 0.5, 0.5, 0.5 } }, type,
    [](int i, int j, int k)
    { return (i - 20) * (i - 20) + (j - 20) * (j - 20) + (k - 20) * (k - 20) <= 225 ? 100 : 0; });
}

lumen::SeedPoint Centre(int label = 1)
{
  lumen::SeedPoint s;
  s.Position = { { 20, 20, 20 } };
  s.Label = label;
  return s;
}

using Operation = std::function<void(const lumen::ImagingProgress&)>;

std::vector<std::pair<std::string, Operation>> Operations()
{
  auto image = Ball(VTK_SHORT);
  auto mask = Ball(VTK_UNSIGNED_CHAR);
  using Op = lumen::MorphologyOperation;
  return {
    { "threshold",
      [=](const lumen::ImagingProgress& p) { lumen::Threshold(image, 50, 150, 1, p); } },
    { "grow range",
      [=](const lumen::ImagingProgress& p)
      {
        lumen::RegionGrowingParameters g;
        g.Seeds = { Centre() };
        g.Lower = 50;
        g.Upper = 150;
        lumen::GrowRegion(image, g, p);
      } },
    { "grow confidence",
      [=](const lumen::ImagingProgress& p)
      {
        lumen::RegionGrowingParameters g;
        g.Seeds = { Centre() };
        g.Criterion = lumen::GrowingCriterion::Confidence;
        lumen::GrowRegion(image, g, p);
      } },
    { "vesselness",
      [=](const lumen::ImagingProgress& p)
      {
        lumen::VesselnessParameters v;
        v.Scales = { 1, 2 };
        lumen::Vesselness(image, v, p);
      } },
    { "dilate",
      [=](const lumen::ImagingProgress& p)
      { lumen::Morphology(mask, Op::Dilate, lumen::StructuringElement::Ball, 1.0, -1, 1, p); } },
    { "close box",
      [=](const lumen::ImagingProgress& p)
      { lumen::Morphology(mask, Op::Close, lumen::StructuringElement::Box, 1.0, -1, 1, p); } },
    { "fill holes", [=](const lumen::ImagingProgress& p) { lumen::FillHoles(mask, -1, 1, p); } },
    { "components",
      [=](const lumen::ImagingProgress& p)
      { lumen::ConnectedComponents(mask, lumen::Connectivity::Full26, -1, p); } },
    { "split",
      [=](const lumen::ImagingProgress& p)
      {
        lumen::SplitParameters s;
        lumen::SeedPoint other;
        other.Position = { { 20, 20, 10 } };
        other.Label = 2;
        s.Seeds = { Centre(1), other };
        lumen::SplitBySeeds(image, mask, s, -1, p);
      } },
  };
}
}

TEST(SegmentationProgress, RisesToOne)
{
  for (const auto& [name, run] : Operations())
  {
    std::vector<double> seen;
    run(
      [&seen](double f)
      {
        seen.push_back(f);
        return true;
      });
    ASSERT_FALSE(seen.empty()) << name;
    EXPECT_DOUBLE_EQ(seen.back(), 1.0) << name;
    for (std::size_t i = 1; i < seen.size(); ++i)
    {
      EXPECT_GE(seen[i], seen[i - 1] - 1e-12) << name << " went back at report " << i;
    }
    EXPECT_GE(seen.front(), 0.0) << name;
  }
}

TEST(SegmentationProgress, CancelThrowsCancelled)
{
  for (const auto& [name, run] : Operations())
  {
    int calls = 0;
    try
    {
      run([&calls](double) { return ++calls < 2; });
      ADD_FAILURE() << name << ": not cancelled";
    }
    catch (const lumen::Cancelled& e)
    {
      EXPECT_NE(std::string(e.what()).find("cancelled"), std::string::npos) << name;
    }
    EXPECT_EQ(calls, 2) << name << ": called again after it asked to stop";
  }
}
