// lumen-segment OPERATION [options] --out FILE: one segmentation operation of lumen::Imaging on a
// volume (file or DICOM, through lumen::LoadVolume) or a label map, written through IO's writer.
#include "lumenConnectedComponents.h"
#include "lumenError.h"
#include "lumenLabelEditModel.h"
#include "lumenMorphology.h"
#include "lumenOptionParsing.h"
#include "lumenPhantom.h"
#include "lumenRegionGrowing.h"
#include "lumenSegmentArguments.h"
#include "lumenSplit.h"
#include "lumenThreshold.h"
#include "lumenVesselness.h"
#include "lumenVolumeFileWriter.h"
#include "lumenVolumeLoader.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkLogger.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <new>
#include <sstream>
#include <string>
#include <vector>

namespace
{
// A usage error found after parsing (a malformed or out-of-range value): exit 2.
struct UsageError : lumen::Error
{
  using lumen::Error::Error;
};

double Number(const lumen::SegmentArguments& a, const std::string& option)
{
  try
  {
    return lumen::ParseNumber(option, a.Required(option));
  }
  catch (const lumen::Error& e)
  {
    throw UsageError(e.what());
  }
}

double NumberOr(const lumen::SegmentArguments& a, const std::string& option, double fallback)
{
  return a.Has(option) ? Number(a, option) : fallback;
}

int Integer(
  const lumen::SegmentArguments& a, const std::string& option, int fallback, int lo, int hi)
{
  try
  {
    return a.Has(option) ? lumen::ParseInteger(option, a.Required(option), lo, hi) : fallback;
  }
  catch (const lumen::Error& e)
  {
    throw UsageError(e.what());
  }
}

std::vector<double> NumberList(const std::string& option, const std::string& text)
{
  std::vector<double> values;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ','))
  {
    try
    {
      values.push_back(lumen::ParseNumber(option, item));
    }
    catch (const lumen::Error& e)
    {
      throw UsageError(e.what());
    }
  }
  if (values.empty())
    throw UsageError(option + ": '" + text + "' is not a list of numbers");
  return values;
}

lumen::Connectivity ConnectivityOf(const lumen::SegmentArguments& a)
{
  const std::string c = a.Optional("--connectivity", "6");
  if (c == "6")
    return lumen::Connectivity::Faces6;
  if (c == "26")
    return lumen::Connectivity::Full26;
  throw UsageError("--connectivity: '" + c + "' is not 6 or 26");
}

// --seed I,J,K[:LABEL] and --seed-mm X,Y,Z[:LABEL]; labels only where `labelled`.
std::vector<lumen::SeedPoint> Seeds(const lumen::SegmentArguments& a, bool labelled)
{
  std::vector<lumen::SeedPoint> seeds;
  for (const std::string option : { "--seed", "--seed-mm" })
  {
    const auto it = a.Options.find(option);
    if (it == a.Options.end())
      continue;
    for (const std::string& text : it->second)
    {
      lumen::SeedPoint seed;
      seed.World = option == "--seed-mm";
      std::string position = text;
      const auto colon = text.find(':');
      if (colon != std::string::npos)
      {
        if (!labelled)
          throw UsageError(option + ": '" + text + "': " + a.Operation + " takes no seed labels");
        position = text.substr(0, colon);
        try
        {
          seed.Label = lumen::ParseInteger(option, text.substr(colon + 1), 1, 65535);
        }
        catch (const lumen::Error& e)
        {
          throw UsageError(e.what());
        }
      }
      else if (labelled)
        throw UsageError(option + ": '" + text + "' has no :LABEL");
      const auto p = NumberList(option, position);
      if (p.size() != 3)
        throw UsageError(option + ": '" + text + "' is not three numbers");
      if (!seed.World)
        for (double v : p)
          if (v != std::floor(v) || std::abs(v) > 2147483647.0) // compared before any cast
            throw UsageError(option + ": '" + text + "' is not a voxel index (integers)");
      seed.Position = { { p[0], p[1], p[2] } };
      seeds.push_back(seed);
    }
  }
  if (seeds.empty())
    throw UsageError(a.Operation + ": give at least one --seed or --seed-mm");
  return seeds;
}

// The loader's warnings (skipped files, a resampled tilt), printed once the operation succeeded.
std::vector<std::string>& LoaderWarnings()
{
  static std::vector<std::string> warnings;
  return warnings;
}

vtkSmartPointer<vtkImageData> Image(const lumen::SegmentArguments& a)
{
  if (a.Has("--phantom"))
  {
    return lumen::MakePhantom().Image;
  }
  lumen::LoadedVolume loaded = lumen::LoadVolume(a.Required("--input"), a.Optional("--series", ""));
  auto& warnings = LoaderWarnings();
  warnings.insert(warnings.end(), loaded.Warnings.begin(), loaded.Warnings.end());
  return loaded.Image;
}

// A label map file (--labels, --into) under the geometry policy, its warnings kept for the end.
vtkSmartPointer<vtkImageData> LabelFile(const std::string& path)
{
  lumen::LoadedVolume loaded = lumen::LoadVolumeFile(path);
  auto& warnings = LoaderWarnings();
  warnings.insert(warnings.end(), loaded.Warnings.begin(), loaded.Warnings.end());
  return loaded.Image;
}

vtkSmartPointer<vtkImageData> Labels(const lumen::SegmentArguments& a)
{
  return LabelFile(a.Required("--labels"));
}

std::size_t Count(vtkImageData* labels)
{
  vtkDataArray* s = labels->GetPointData()->GetScalars();
  std::size_t n = 0;
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
    n += s->GetTuple1(i) != 0.0;
  return n;
}

// The label map of one operation, with what the summary line adds to the voxel count.
struct Outcome
{
  vtkSmartPointer<vtkImageData> Result;
  std::ostringstream Summary;
};

// threshold: the voxels within --lower..--upper.
void RunThreshold(const lumen::SegmentArguments& a, int label, Outcome& o)
{
  const double lower = Number(a, "--lower"), upper = Number(a, "--upper");
  if (lower > upper)
    throw UsageError("--lower: " + a.Required("--lower") + " is above --upper");
  o.Result = lumen::Threshold(Image(a), lower, upper, label);
}

// window: the voxels within a window of --center and --width.
void RunWindow(const lumen::SegmentArguments& a, int label, Outcome& o)
{
  const double centre = Number(a, "--center"), width = Number(a, "--width");
  if (width < 0.0)
    throw UsageError("--width: " + a.Required("--width") + " is negative");
  auto image = Image(a);
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range, 0);
  o.Result = lumen::WindowThreshold(image, centre, width, range[0], range[1], label);
}

// grow: region growing from seeds, by a range or by confidence.
void RunGrow(const lumen::SegmentArguments& a, int label, Outcome& o)
{
  lumen::RegionGrowingParameters p;
  p.Seeds = Seeds(a, false);
  p.Neighbours = ConnectivityOf(a);
  p.Label = label;
  const bool range = a.Has("--lower") || a.Has("--upper");
  if (range == a.Has("--confidence"))
    throw UsageError("grow: give either --lower and --upper or --confidence");
  if (range)
  {
    if (a.Has("--iterations") || a.Has("--initial-radius"))
      throw UsageError("grow: --iterations and --initial-radius go with --confidence");
    p.Criterion = lumen::GrowingCriterion::Range;
    p.Lower = Number(a, "--lower");
    p.Upper = Number(a, "--upper");
    if (p.Lower > p.Upper)
      throw UsageError("--lower: " + a.Required("--lower") + " is above --upper");
  }
  else
  {
    p.Criterion = lumen::GrowingCriterion::Confidence;
    p.Multiplier = Number(a, "--confidence");
    if (!(p.Multiplier > 0.0))
      throw UsageError("--confidence: " + a.Required("--confidence") + " is not positive");
    p.Iterations = Integer(a, "--iterations", 4, 0, 100);
    p.InitialRadius = Integer(a, "--initial-radius", 1, 0, 10);
  }
  const auto grown = lumen::GrowRegion(Image(a), p);
  o.Result = grown.Labels;
  o.Summary << " (interval " << grown.Lower << " to " << grown.Upper << ")";
}

// vesselness: Frangi's response (and its scale with --scale-out).
void RunVesselness(const lumen::SegmentArguments& a, Outcome& o)
{
  lumen::VesselnessParameters p;
  if (a.Has("--scales"))
    p.Scales = NumberList("--scales", a.Required("--scales"));
  for (double s : p.Scales)
    if (!(s > 0.0))
      throw UsageError("--scales: every scale must be positive");
  p.Alpha = NumberOr(a, "--alpha", p.Alpha);
  p.Beta = NumberOr(a, "--beta", p.Beta);
  p.C = NumberOr(a, "--c", p.C);
  if (!(p.Alpha > 0.0) || !(p.Beta > 0.0) || p.C < 0.0)
    throw UsageError("vesselness: --alpha and --beta must be positive, --c not negative");
  const auto v = lumen::Vesselness(Image(a), p);
  o.Result = v.Response;
  if (a.Has("--scale-out"))
    lumen::WriteVolumeFile(v.Scale, a.Required("--scale-out"));
  double range[2];
  v.Response->GetPointData()->GetScalars()->GetRange(range, 0);
  std::cout << "lumen-segment: vesselness c=" << v.C << " max=" << range[1] << "\n";
}

// dilate, erode, open, close: morphology of the labels with a ball or a box.
void RunMorphology(const lumen::SegmentArguments& a, int label, int select, Outcome& o)
{
  const std::string& op = a.Operation;
  const double radius = Number(a, "--radius");
  if (radius < 0.0)
    throw UsageError("--radius: " + a.Required("--radius") + " is negative");
  const std::string shape = a.Optional("--shape", "ball");
  if (shape != "ball" && shape != "box")
    throw UsageError("--shape: '" + shape + "' is not ball or box");
  const auto operation = op == "dilate" ? lumen::MorphologyOperation::Dilate
    : op == "erode"                     ? lumen::MorphologyOperation::Erode
    : op == "open"                      ? lumen::MorphologyOperation::Open
                                        : lumen::MorphologyOperation::Close;
  o.Result = lumen::Morphology(Labels(a), operation,
    shape == "ball" ? lumen::StructuringElement::Ball : lumen::StructuringElement::Box, radius,
    select, label);
}

// remove-islands: components below --min-voxels or --min-volume removed.
void RunRemoveIslands(const lumen::SegmentArguments& a, int label, int select, Outcome& o)
{
  if (a.Has("--min-voxels") == a.Has("--min-volume"))
    throw UsageError("remove-islands: give one of --min-voxels and --min-volume");
  auto labels = Labels(a);
  std::size_t minimum = 0;
  if (a.Has("--min-voxels"))
    minimum =
      static_cast<std::size_t>(Integer(a, "--min-voxels", 0, 0, std::numeric_limits<int>::max()));
  else
  {
    const double volume = Number(a, "--min-volume");
    if (volume < 0.0)
      throw UsageError("--min-volume: " + a.Required("--min-volume") + " is negative");
    minimum = lumen::MinimumVoxelsForVolume(labels, volume);
  }
  o.Result = lumen::RemoveIslands(labels, ConnectivityOf(a), minimum, select, label);
}

// split: the labels divided among labelled seeds along the image's gradient.
void RunSplit(const lumen::SegmentArguments& a, int select, Outcome& o)
{
  lumen::SplitParameters p;
  p.Seeds = Seeds(a, true);
  p.Neighbours = ConnectivityOf(a);
  auto image = Image(a);
  const double* s = image->GetSpacing();
  p.GradientScale = NumberOr(a, "--gradient-scale", std::min({ s[0], s[1], s[2] }));
  if (!(p.GradientScale > 0.0))
    throw UsageError("--gradient-scale: " + a.Required("--gradient-scale") + " is not positive");
  o.Result = lumen::SplitBySeeds(image, Labels(a), p, select);
}

// The operation a.Operation names.
void Operate(const lumen::SegmentArguments& a, int label, int select, Outcome& o)
{
  const std::string& op = a.Operation;
  if (op == "threshold")
    RunThreshold(a, label, o);
  else if (op == "window")
    RunWindow(a, label, o);
  else if (op == "grow")
    RunGrow(a, label, o);
  else if (op == "vesselness")
    RunVesselness(a, o);
  else if (op == "dilate" || op == "erode" || op == "open" || op == "close")
    RunMorphology(a, label, select, o);
  else if (op == "fill-holes")
    o.Result = lumen::FillHoles(Labels(a), select, label);
  else if (op == "components")
  {
    o.Result = lumen::ConnectedComponents(Labels(a), ConnectivityOf(a), select);
    double range[2];
    o.Result->GetPointData()->GetScalars()->GetRange(range, 0);
    o.Summary << " in " << static_cast<long>(range[1]) << " components";
  }
  else if (op == "keep-largest")
    o.Result = lumen::KeepLargestComponents(
      Labels(a), ConnectivityOf(a), Integer(a, "--count", 1, 1, 1 << 30), select, label);
  else if (op == "remove-islands")
    RunRemoveIslands(a, label, select, o);
  else if (op == "split")
    RunSplit(a, select, o);
}

// --into: the result applied into a label map as the GUI does (lumen::LabelEditModel::ApplyMask).
void ApplyInto(const lumen::SegmentArguments& a, int label, Outcome& o)
{
  if (a.Has("--into"))
  {
    const std::string mode = a.Optional("--mode", "add");
    const auto applyMode = mode == "add" ? lumen::ApplyMode::Add
      : mode == "replace"                ? lumen::ApplyMode::Replace
      : mode == "remove"                 ? lumen::ApplyMode::Remove
                         : throw UsageError("--mode: '" + mode + "' is not add, replace or remove");
    lumen::SegmentTable table;
    table.Segments.resize(1);
    table.Segments[0].Id = static_cast<std::uint16_t>(label);
    lumen::LabelEditModel model;
    model.Reset(o.Result, LabelFile(a.Required("--into")), table, a.Required("--into"));
    model.ApplyMask(o.Result, static_cast<std::uint16_t>(label), applyMode, a.Operation);
    o.Result = model.GetLabels();
    o.Summary << " (into " << a.Required("--into") << ", " << mode << " label " << label << ")";
  }
  else if (a.Has("--mode"))
  {
    throw UsageError("--mode: goes with --into");
  }
}

int Run(const lumen::SegmentArguments& a)
{
  const std::string& op = a.Operation;
  const std::string out = a.Required("--out");
  const int label = Integer(a, "--label", 1, 1, 255);
  const int select = Integer(a, "--select", -1, 0, 65535);
  Outcome o;
  Operate(a, label, select, o);
  ApplyInto(a, label, o);
  lumen::WriteVolumeFile(o.Result, out);
  for (const std::string& warning : LoaderWarnings())
  {
    std::cerr << "lumen-segment: warning: " << warning << "\n";
  }
  if (op != "vesselness")
    std::cout << "lumen-segment: " << op << " wrote " << out << ": " << Count(o.Result)
              << " voxels labelled" << o.Summary.str() << "\n";
  else
    std::cout << "lumen-segment: vesselness wrote " << out << "\n";
  return 0;
}
}

int main(int argc, char* argv[])
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  lumen::SegmentArguments arguments;
  try
  {
    arguments = lumen::ParseSegmentArguments(argc, argv);
  }
  catch (const lumen::Error& e)
  {
    std::cerr << "lumen-segment: " << e.what() << "\n";
    return 2;
  }
  if (arguments.Help)
  {
    std::cout << lumen::SegmentUsage();
    return 0;
  }
  try
  {
    return Run(arguments);
  }
  catch (const UsageError& e)
  {
    std::cerr << "lumen-segment: " << e.what() << "\n";
    return 2;
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "lumen-segment: out of memory\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "lumen-segment: " << e.what() << "\n";
  }
  return 1;
}
