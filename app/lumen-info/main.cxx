// lumen-info PATH [--json] [--series UID|INDEX]: the series found under a path and the geometry,
// values and warnings of the chosen one (ARCHITECTURE.md, command line).
#include "lumenDICOMScanner.h"
#include "lumenDICOMSeriesLoader.h"
#include "lumenError.h"
#include "lumenVolumeFileReader.h"
#include "lumenVolumeLoader.h"
#include "lumenVoxelValueSummary.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkLogger.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>
#include <vtk_jsoncpp.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <new>
#include <optional>

namespace
{
const char* Usage = "usage: lumen-info PATH [--json] [--series UID|INDEX]\n"
                    "  PATH      a DICOM folder, DICOMDIR or file, or a volume file (.vti, .mha,\n"
                    "            .mhd, .nrrd, .nhdr, .nii, .nii.gz)\n"
                    "  --json    print one JSON object instead of text\n"
                    "  --series  the series to report (SeriesInstanceUID or 0-based index) when\n"
                    "            the path holds several\n";

struct Arguments
{
  std::string Path;
  std::string Series;
  bool Json = false;
  bool Help = false;
};

Arguments Parse(int argc, char* argv[])
{
  Arguments a;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
      a.Help = true;
    else if (arg == "--json")
      a.Json = true;
    else if (arg == "--series")
    {
      if (i + 1 >= argc || std::string(argv[i + 1]).empty())
        throw lumen::Error("--series: missing value");
      a.Series = argv[++i];
    }
    else if (arg.rfind("--", 0) == 0)
      throw lumen::Error(arg + ": unknown option (see --help)");
    else if (a.Path.empty())
      a.Path = arg;
    else
      throw lumen::Error(arg + ": unexpected argument (one PATH only)");
  }
  if (a.Path.empty() && !a.Help)
    throw lumen::Error("missing PATH (see --help)");
  return a;
}

const char* TypeName(int type)
{
  switch (type)
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      return "int8";
    case VTK_UNSIGNED_CHAR:
      return "uint8";
    case VTK_SHORT:
      return "int16";
    case VTK_UNSIGNED_SHORT:
      return "uint16";
    case VTK_INT:
      return "int32";
    case VTK_UNSIGNED_INT:
      return "uint32";
    case VTK_FLOAT:
      return "float32";
    case VTK_DOUBLE:
      return "float64";
    default:
      return "other";
  }
}

Json::Value Array(const double* v, int n)
{
  Json::Value a(Json::arrayValue);
  for (int i = 0; i < n; ++i)
    a.append(v[i]);
  return a;
}

Json::Value SeriesJson(const lumen::DICOMSeries& s)
{
  Json::Value j;
  j["uid"] = s.SeriesUID;
  j["description"] = s.SeriesDescription;
  j["modality"] = s.Modality;
  j["files"] = s.NumberOfFiles;
  j["images"] = static_cast<int>(s.Frames.size());
  j["image_size"] = Json::Value(Json::arrayValue);
  j["image_size"].append(s.Columns);
  j["image_size"].append(s.Rows);
  j["series_number"] = s.SeriesNumber;
  j["patient_name"] = s.PatientName;
  j["patient_id"] = s.PatientID;
  j["study_date"] = s.StudyDate;
  j["study_description"] = s.StudyDescription;
  j["transfer_syntax"] = s.TransferSyntax;
  j["loadable"] = s.Loadable;
  if (!s.Loadable)
    j["not_loadable_reason"] = s.NotLoadableReason;
  return j;
}

void AddVolume(Json::Value& j, const lumen::LoadedVolume& v)
{
  vtkImageData* image = v.Image;
  int dims[3];
  image->GetDimensions(dims);
  j["dimensions"] = Json::Value(Json::arrayValue);
  for (int d : dims)
    j["dimensions"].append(d);
  j["spacing"] = Array(image->GetSpacing(), 3);
  j["origin"] = Array(image->GetOrigin(), 3);
  j["direction"] = Array(image->GetDirectionMatrix()->GetData(), 9);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  j["scalar_type"] = TypeName(scalars->GetDataType());
  // The range of the finite voxels (NaN and infinities are counted in the warnings); null when
  // there is none.
  const lumen::VoxelValueSummary values = lumen::SummarizeVoxelValues(image);
  const double range[2] = { values.Minimum, values.Maximum };
  j["range"] = values.HasFinite ? Array(range, 2) : Json::Value(Json::nullValue);
  if (v.HasWindow)
  {
    j["window"] = Json::Value(Json::arrayValue);
    j["window"].append(v.WindowCenter);
    j["window"].append(v.WindowWidth);
  }
  j["warnings"] = Json::Value(Json::arrayValue);
  for (const auto& w : v.Warnings)
    j["warnings"].append(w);
}

void PrintText(const Json::Value& root, const std::string& path, std::size_t skipped)
{
  const Json::Value& list = root["series"];
  std::cout << path << ": " << list.size() << " series";
  if (skipped > 0)
    std::cout << ", " << skipped << " files skipped";
  std::cout << "\n";
  for (Json::ArrayIndex i = 0; i < list.size(); ++i)
  {
    const Json::Value& s = list[i];
    std::cout << "[" << i << "] " << s["modality"].asString() << " series "
              << s["series_number"].asString() << " '" << s["description"].asString() << "' "
              << s["image_size"][0].asInt() << "x" << s["image_size"][1].asInt() << ", "
              << s["images"].asInt() << " images in " << s["files"].asInt() << " files"
              << "; patient '" << s["patient_name"].asString() << "' ("
              << s["patient_id"].asString() << "); study " << s["study_date"].asString() << " '"
              << s["study_description"].asString() << "'; uid "
              << (s["uid"].asString().empty() ? "(empty)" : s["uid"].asString()) << "; "
              << (s["loadable"].asBool() ? "loadable"
                                         : "not loadable: " + s["not_loadable_reason"].asString())
              << "\n";
  }
  if (root["selected"].isNull())
  {
    // With a series selected, the skipped files are among its warnings.
    for (const auto& f : root["skipped"])
      std::cout << "skipped: " << f["file"].asString() << ": " << f["reason"].asString() << "\n";
    if (list.size() > 1)
      std::cout << "choose a series with --series UID|INDEX for its geometry\n";
    return;
  }
  const Json::Value& s = list[root["selected"].asUInt()];
  auto numbers = [](const Json::Value& a)
  {
    std::string t;
    for (const auto& v : a)
      t += (t.empty() ? "" : " ") + v.asString();
    return t;
  };
  std::cout << "selected: " << root["selected"].asUInt() << "\n"
            << "  dimensions: " << numbers(s["dimensions"]) << "\n"
            << "  spacing: " << numbers(s["spacing"]) << "\n"
            << "  origin: " << numbers(s["origin"]) << "\n"
            << "  direction: " << numbers(s["direction"]) << "\n"
            << "  scalar type: " << s["scalar_type"].asString() << "\n"
            << "  range: "
            << (s["range"].isNull() ? std::string("none (no finite voxels)") : numbers(s["range"]))
            << "\n"
            << "  modality: " << s["modality"].asString() << "\n"
            << "  series uid: " << s["uid"].asString() << "\n"
            << "  description: " << s["description"].asString() << "\n"
            << "  files: " << s["files"].asInt() << "\n";
  if (s.isMember("window"))
    std::cout << "  window: center " << s["window"][0].asString() << ", width "
              << s["window"][1].asString() << "\n";
  for (const auto& w : s["warnings"])
    std::cout << "  warning: " << w.asString() << "\n";
}

int Run(const Arguments& a)
{
  Json::Value root;
  root["series"] = Json::Value(Json::arrayValue);
  root["selected"] = Json::Value(Json::nullValue);
  root["skipped"] = Json::Value(Json::arrayValue);
  std::size_t skipped = 0;
  std::error_code ec;
  if (lumen::IsVolumeFileName(a.Path) && !std::filesystem::is_directory(a.Path, ec))
  {
    const lumen::LoadedVolume v = lumen::LoadVolume(a.Path, a.Series);
    Json::Value j;
    j["uid"] = "";
    j["description"] = std::filesystem::path(a.Path).filename().string();
    j["modality"] = "";
    j["files"] = 1;
    int dims[3];
    v.Image->GetDimensions(dims);
    j["images"] = dims[2];
    j["image_size"] = Json::Value(Json::arrayValue);
    j["image_size"].append(dims[0]);
    j["image_size"].append(dims[1]);
    j["loadable"] = true;
    AddVolume(j, v);
    root["series"].append(j);
    root["selected"] = 0;
  }
  else
  {
    const lumen::DICOMScanResult scan = lumen::ScanDICOM(a.Path);
    skipped = scan.Skipped.size();
    for (const auto& f : scan.Skipped)
    {
      Json::Value j;
      j["file"] = f.File;
      j["reason"] = f.Reason;
      root["skipped"].append(j);
    }
    for (const auto& s : scan.Series)
      root["series"].append(SeriesJson(s));
    if (!a.Series.empty() || scan.Series.size() == 1 || scan.Series.empty())
    {
      const lumen::DICOMSeries& chosen = lumen::SelectDICOMSeries(scan, a.Series, a.Path);
      const auto index = static_cast<Json::ArrayIndex>(&chosen - scan.Series.data());
      const lumen::DICOMVolume volume = lumen::LoadDICOMSeries(chosen);
      lumen::LoadedVolume v;
      v.Image = volume.Image;
      v.Warnings = volume.Warnings;
      for (auto& w : lumen::SkippedFileWarnings(scan))
        v.Warnings.push_back(w);
      v.HasWindow = volume.HasWindow;
      v.WindowCenter = volume.WindowCenter;
      v.WindowWidth = volume.WindowWidth;
      lumen::CheckLoadedVolume(v, a.Path);
      AddVolume(root["series"][index], v);
      root["selected"] = index;
    }
  }
  if (a.Json)
  {
    Json::StreamWriterBuilder builder;
    builder["indentation"] = "";
    std::cout << Json::writeString(builder, root) << "\n";
  }
  else
  {
    PrintText(root, a.Path, skipped);
  }
  return 0;
}
}

int main(int argc, char* argv[])
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  Arguments arguments;
  try
  {
    arguments = Parse(argc, argv);
  }
  catch (const lumen::Error& e)
  {
    std::cerr << "lumen-info: " << e.what() << "\n";
    return 2;
  }
  if (arguments.Help)
  {
    std::cout << Usage;
    return 0;
  }
  try
  {
    return Run(arguments);
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "lumen-info: out of memory\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "lumen-info: " << e.what() << "\n";
  }
  return 1;
}
