#include "lumenSegmentationTool.h"

#include "lumenConnectedComponents.h"
#include "lumenError.h"
#include "lumenMorphology.h"
#include "lumenRegionGrowing.h"
#include "lumenSplit.h"
#include "lumenThreshold.h"
#include "lumenVesselness.h"
#include "lumenVoxelGrid.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <set>
#include <sstream>

namespace
{
lumen::Connectivity Neighbours(const lumen::SegmentationToolParameters& p)
{
  return p.Connectivity26 ? lumen::Connectivity::Full26 : lumen::Connectivity::Faces6;
}

std::size_t CountNonZero(vtkImageData* image)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  std::size_t count = 0;
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    count += scalars->GetComponent(i, 0) != 0.0;
  }
  return count;
}

vtkImageData* RequireSource(const lumen::SegmentationToolInput& input, const char* what)
{
  if (!input.Source)
  {
    throw lumen::Error(std::string(what) + ": no source segment");
  }
  return input.Source;
}
}

const char* lumen::ToString(SegmentationOperation operation)
{
  switch (operation)
  {
    case SegmentationOperation::Threshold:
      return "threshold";
    case SegmentationOperation::Window:
      return "window";
    case SegmentationOperation::Grow:
      return "grow";
    case SegmentationOperation::Vesselness:
      return "vesselness";
    case SegmentationOperation::Dilate:
      return "dilate";
    case SegmentationOperation::Erode:
      return "erode";
    case SegmentationOperation::Open:
      return "open";
    case SegmentationOperation::Close:
      return "close";
    case SegmentationOperation::FillHoles:
      return "fill-holes";
    case SegmentationOperation::Components:
      return "components";
    case SegmentationOperation::KeepLargest:
      return "keep-largest";
    case SegmentationOperation::RemoveIslands:
      return "remove-islands";
    case SegmentationOperation::Split:
      return "split";
  }
  return "unknown";
}

std::vector<lumen::SegmentationOperation> lumen::SegmentationOperations()
{
  std::vector<SegmentationOperation> all;
  for (int i = 0; i <= static_cast<int>(SegmentationOperation::Split); ++i)
  {
    all.push_back(static_cast<SegmentationOperation>(i));
  }
  return all;
}

bool lumen::TakesImage(SegmentationOperation operation)
{
  return operation == SegmentationOperation::Threshold ||
    operation == SegmentationOperation::Window || operation == SegmentationOperation::Grow ||
    operation == SegmentationOperation::Vesselness;
}

bool lumen::TakesSeeds(SegmentationOperation operation)
{
  return operation == SegmentationOperation::Grow || operation == SegmentationOperation::Split;
}

lumen::SegmentationToolInput lumen::MakeToolInput(
  const LabelEditModel& model, SegmentationOperation operation, std::uint16_t source)
{
  const std::string what = ToString(operation);
  if (!model.GetImage() || !model.GetLabels())
  {
    throw lumen::Error(what + ": no volume to segment");
  }
  SegmentationToolInput input;
  input.Image = model.GetImage();
  input.Image->GetScalarRange(input.Range.data());
  if (!TakesImage(operation))
  {
    const std::vector<std::uint8_t> mask =
      MaskOf(model.GetLabels(), source == 0 ? -1 : static_cast<int>(source), what);
    input.Source = MaskImage(model.GetImage(), mask);
  }
  if (TakesSeeds(operation))
  {
    std::set<std::uint16_t> segments;
    for (const EditSeed& s : model.GetSeeds())
    {
      SeedPoint seed;
      seed.Position = s.World;
      seed.World = true;
      seed.Label = operation == SegmentationOperation::Split ? s.Segment : 1;
      input.Seeds.push_back(seed);
      segments.insert(s.Segment);
    }
    if (input.Seeds.empty())
    {
      throw lumen::Error(what + ": no seeds (Ctrl+click in a slice view adds one)");
    }
    if (operation == SegmentationOperation::Split && segments.size() < 2)
    {
      throw lumen::Error(what + ": needs seeds of at least two segments");
    }
  }
  return input;
}

lumen::SegmentationToolResult lumen::RunSegmentationTool(const SegmentationToolParameters& p,
  const SegmentationToolInput& input, const ImagingProgress& progress)
{
  const std::string what = ToString(p.Operation);
  if (!input.Image)
  {
    throw lumen::Error(what + ": no volume to segment");
  }
  vtkImageData* image = input.Image;
  SegmentationToolResult out;
  std::ostringstream summary;
  summary << what << ": ";
  switch (p.Operation)
  {
    case SegmentationOperation::Threshold:
      out.Result = Threshold(image, p.Lower, p.Upper, 1, progress);
      break;
    case SegmentationOperation::Window:
    {
      std::array<double, 2> range = input.Range;
      if (range[0] > range[1])
      {
        image->GetScalarRange(range.data());
      }
      out.Result = WindowThreshold(image, p.Center, p.Width, range[0], range[1], 1, progress);
      break;
    }
    case SegmentationOperation::Grow:
    {
      RegionGrowingParameters grow;
      grow.Seeds = input.Seeds;
      grow.Neighbours = Neighbours(p);
      grow.Criterion = p.Confidence ? GrowingCriterion::Confidence : GrowingCriterion::Range;
      grow.Lower = p.Lower;
      grow.Upper = p.Upper;
      grow.Multiplier = p.Multiplier;
      grow.Iterations = p.Iterations;
      grow.InitialRadius = p.InitialRadius;
      const RegionGrowingResult r = GrowRegion(image, grow, progress);
      out.Result = r.Labels;
      summary << "interval [" << r.Lower << ", " << r.Upper << "], ";
      break;
    }
    case SegmentationOperation::Vesselness:
    {
      if (!(p.Lower <= p.Upper))
      {
        throw lumen::Error(what + ": the intensity range is inverted");
      }
      VesselnessParameters v;
      v.Scales = p.Scales;
      v.C = p.C;
      const ProgressStage stage(progress, what);
      const VesselnessResult r = Vesselness(image, v, stage.Sub(0, 0.95).Callback());
      const std::vector<float> values = ScalarsAsFloat(image, what);
      const auto* response = static_cast<const float*>(r.Response->GetScalarPointer());
      std::vector<std::uint8_t> mask(values.size());
      for (std::size_t i = 0; i < mask.size(); ++i)
      {
        mask[i] = response[i] > p.ResponseThreshold && values[i] >= p.Lower && values[i] <= p.Upper;
      }
      stage.Report(1.0);
      out.Result = MaskImage(image, mask);
      summary << "c = " << r.C << ", ";
      break;
    }
    case SegmentationOperation::Dilate:
    case SegmentationOperation::Erode:
    case SegmentationOperation::Open:
    case SegmentationOperation::Close:
    {
      const MorphologyOperation op = p.Operation == SegmentationOperation::Dilate
        ? MorphologyOperation::Dilate
        : p.Operation == SegmentationOperation::Erode ? MorphologyOperation::Erode
        : p.Operation == SegmentationOperation::Open  ? MorphologyOperation::Open
                                                      : MorphologyOperation::Close;
      out.Result = Morphology(RequireSource(input, what.c_str()), op,
        p.Box ? StructuringElement::Box : StructuringElement::Ball, p.Radius, -1, 1, progress);
      break;
    }
    case SegmentationOperation::FillHoles:
      out.Result = FillHoles(RequireSource(input, what.c_str()), -1, 1, progress);
      break;
    case SegmentationOperation::Components:
      out.Result =
        ConnectedComponents(RequireSource(input, what.c_str()), Neighbours(p), -1, progress);
      break;
    case SegmentationOperation::KeepLargest:
      out.Result = KeepLargestComponents(
        RequireSource(input, what.c_str()), Neighbours(p), p.Count, -1, 1, progress);
      break;
    case SegmentationOperation::RemoveIslands:
      out.Result = RemoveIslands(RequireSource(input, what.c_str()), Neighbours(p),
        MinimumVoxelsForVolume(image, p.MinimumVolume), -1, 1, progress);
      break;
    case SegmentationOperation::Split:
    {
      SplitParameters split;
      split.Seeds = input.Seeds;
      split.GradientScale = p.GradientScale;
      split.Neighbours = Neighbours(p);
      out.Result = SplitBySeeds(image, RequireSource(input, what.c_str()), split, -1, progress);
      break;
    }
  }
  if (p.Operation == SegmentationOperation::Components)
  {
    double range[2];
    out.Result->GetScalarRange(range);
    summary << static_cast<long>(range[1]) << " components";
  }
  else
  {
    summary << CountNonZero(out.Result) << " voxels";
  }
  out.Summary = summary.str();
  return out;
}

std::size_t lumen::ApplyToolResult(LabelEditModel& model, const SegmentationToolParameters& p,
  const SegmentationToolResult& result, std::uint16_t target, std::uint16_t source, ApplyMode mode)
{
  switch (p.Operation)
  {
    case SegmentationOperation::Split:
      return model.ApplyLabels(result.Result, "split");
    case SegmentationOperation::Components:
    {
      const std::size_t before = model.CountVoxels(source);
      model.SplitComponents(result.Result, source, p.Count);
      return before - model.CountVoxels(source);
    }
    default:
      return model.ApplyMask(result.Result, target, mode,
        std::string(ToString(p.Operation)) + " (" + ToString(mode) + ")");
  }
}
