#include "lumenDICOMScanner.h"

#include "lumenDICOMPixelDecoder.h"
#include "lumenDICOMStructureCheck.h"
#include "lumenDICOMTags.h"
#include "lumenError.h"
#include "lumenParallelFor.h"

#include <gdcmMediaStorage.h>
#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmStringFilter.h>
#include <gdcmTransferSyntax.h>
#include <gdcmUIDs.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
using lumen::DICOMFrame;
using lumen::DICOMSeries;

// The attributes that split a UID group into volumes, with the name used in notes.
const char* const SplitNames[] = { "orientation", "image size", "pixel spacing",
  "frame of reference", "localizer", "stack", "echo", "temporal position", "pixel format",
  "positions" };

struct SplitKey
{
  std::vector<std::string> Values; // one per SplitNames entry
  std::string Text() const
  {
    std::string t;
    for (const auto& v : Values)
      t += v + "|";
    return t;
  }
};

// One file's header: the series attributes and its frames with their split keys.
struct FileHeader
{
  bool Image = false;
  std::string SkipReason;
  DICOMSeries Series; // attributes only; Frames unused
  std::string GroupKey;
  std::vector<DICOMFrame> Frames;
  std::vector<SplitKey> Keys;
};

std::string Rounded(const double* v, int n, double step)
{
  std::ostringstream os;
  for (int i = 0; i < n; ++i)
  {
    const double r = std::round(v[i] / step) * step;
    os << (r == 0.0 ? 0.0 : r) << (i + 1 < n ? "," : "");
  }
  return os.str();
}

// Values of one frame from the functional groups of an enhanced object: the per-frame item
// first, then the shared one.
struct FunctionalGroups
{
  const gdcm::DataSet* PerFrame = nullptr;
  const gdcm::DataSet* Shared = nullptr;

  std::string Get(
    const lumen::DICOMTagReader& tags, const gdcm::Tag& sequence, const gdcm::Tag& tag) const
  {
    for (const gdcm::DataSet* ds : { PerFrame, Shared })
    {
      gdcm::DataSet item;
      if (ds && lumen::DICOMTagReader::FirstItem(*ds, sequence, item) && item.FindDataElement(tag))
        return tags.String(item, tag);
    }
    return "";
  }
};

const gdcm::Tag PositionTag(0x0020, 0x0032);
const gdcm::Tag OrientationTag(0x0020, 0x0037);
const gdcm::Tag PixelSpacingTag(0x0028, 0x0030);
const gdcm::Tag InterceptTag(0x0028, 0x1052);
const gdcm::Tag SlopeTag(0x0028, 0x1053);
const gdcm::Tag CenterTag(0x0028, 0x1050);
const gdcm::Tag WidthTag(0x0028, 0x1051);

void SetPosition(DICOMFrame& frame, const std::string& text)
{
  const auto v = lumen::DICOMNumbers(text);
  if (v.size() >= 3)
  {
    frame.HasPosition = true;
    std::copy(v.begin(), v.begin() + 3, frame.Position.begin());
  }
}

void SetOrientation(DICOMFrame& frame, const std::string& text)
{
  const auto v = lumen::DICOMNumbers(text);
  if (v.size() >= 6)
  {
    frame.HasOrientation = true;
    std::copy(v.begin(), v.begin() + 6, frame.Orientation.begin());
  }
}

// A PixelSpacing (or ImagerPixelSpacing) of two positive sizes; one that is written but is not
// (zero, negative, NaN, one value) is kept as text for the geometry to refuse (an empty one is
// absent).
void SetSpacing(DICOMFrame& frame, const std::string& text)
{
  const auto v = lumen::DICOMNumbers(text);
  if (v.size() >= 2 && v[0] > 0 && v[1] > 0)
  {
    frame.HasPixelSpacing = true;
    frame.PixelSpacing = { { v[0], v[1] } };
    frame.InvalidPixelSpacing.clear();
  }
  else if (text.find_first_not_of(std::string(" \\\t\0", 4)) != std::string::npos)
  {
    frame.InvalidPixelSpacing = text.substr(0, 64);
  }
}

void SetRescale(DICOMFrame& frame, const std::string& slope, const std::string& intercept)
{
  const auto s = lumen::DICOMNumbers(slope);
  const auto i = lumen::DICOMNumbers(intercept);
  if (!s.empty() && s[0] != 0.0)
    frame.RescaleSlope = s[0];
  if (!i.empty())
    frame.RescaleIntercept = i[0];
}

void SetWindow(DICOMFrame& frame, const std::string& center, const std::string& width)
{
  const auto c = lumen::DICOMNumbers(center);
  const auto w = lumen::DICOMNumbers(width);
  if (!c.empty() && !w.empty() && w[0] > 0)
  {
    frame.WindowCenter = c[0];
    frame.WindowWidth = w[0];
  }
}

std::string Trimmed(std::string s)
{
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0'))
    s.pop_back();
  return s;
}

// Why a parsed file is no image to scan ("" when it is one); sets its SOP class's name and its
// modality.
std::string NotAnImage(const lumen::DICOMTagReader& tags, const gdcm::File& file,
  std::string& sopName, std::string& modality)
{
  const gdcm::DataSet& ds = file.GetDataSet();
  std::string sopClass = tags.String(ds, gdcm::Tag(0x0008, 0x0016));
  if (sopClass.empty())
    sopClass = Trimmed(tags.String(file.GetHeader(), gdcm::Tag(0x0002, 0x0002)));
  const bool hasRows = ds.FindDataElement(gdcm::Tag(0x0028, 0x0010));
  if (sopClass.empty() && !hasRows)
    return "not a DICOM file (no SOP class and no image attributes)";
  gdcm::UIDs uid;
  sopName = uid.SetFromUID(sopClass.c_str()) && uid.GetName() ? uid.GetName() : sopClass;
  const gdcm::MediaStorage::MSType ms = gdcm::MediaStorage::GetMSType(sopClass.c_str());
  if (ms == gdcm::MediaStorage::MediaStorageDirectoryStorage)
    return "DICOMDIR (a media directory, not an image; its images are scanned as files)";
  modality = tags.String(ds, gdcm::Tag(0x0008, 0x0060));
  if ((ms != gdcm::MediaStorage::MS_END && !gdcm::MediaStorage::IsImage(ms)) || !hasRows)
    return "not an image: " + sopName + (modality.empty() ? "" : " (" + modality + ")");
  return "";
}

// The series attributes of a file, its image size and its pixel format.
void ReadSeriesAttributes(const lumen::DICOMTagReader& tags, const gdcm::File& file, DICOMSeries& s)
{
  const gdcm::DataSet& ds = file.GetDataSet();
  s.SeriesUID = tags.String(ds, gdcm::Tag(0x0020, 0x000e));
  s.StudyUID = tags.String(ds, gdcm::Tag(0x0020, 0x000d));
  s.PatientName = tags.String(ds, gdcm::Tag(0x0010, 0x0010));
  s.PatientID = tags.String(ds, gdcm::Tag(0x0010, 0x0020));
  s.StudyDate = tags.String(ds, gdcm::Tag(0x0008, 0x0020));
  s.StudyDescription = tags.String(ds, gdcm::Tag(0x0008, 0x1030));
  s.SeriesNumber = tags.String(ds, gdcm::Tag(0x0020, 0x0011));
  s.SeriesDescription = tags.String(ds, gdcm::Tag(0x0008, 0x103e));
  s.TransferSyntax = Trimmed(tags.String(file.GetHeader(), gdcm::Tag(0x0002, 0x0010)));
  s.FrameOfReference = tags.String(ds, gdcm::Tag(0x0020, 0x0052));
  s.Columns = tags.Int(ds, gdcm::Tag(0x0028, 0x0011));
  s.Rows = tags.Int(ds, gdcm::Tag(0x0028, 0x0010));
  s.GantryTilt = tags.Double(ds, gdcm::Tag(0x0018, 0x1120));
  s.SpacingBetweenSlices = tags.Double(ds, gdcm::Tag(0x0018, 0x0088));
  s.SliceThickness = tags.Double(ds, gdcm::Tag(0x0018, 0x0050));
  lumen::DICOMPixelFormat& f = s.Format;
  f.SamplesPerPixel =
    ds.FindDataElement(gdcm::Tag(0x0028, 0x0002)) ? tags.Int(ds, gdcm::Tag(0x0028, 0x0002)) : 1;
  f.BitsAllocated = tags.Int(ds, gdcm::Tag(0x0028, 0x0100));
  f.BitsStored = ds.FindDataElement(gdcm::Tag(0x0028, 0x0101))
    ? tags.Int(ds, gdcm::Tag(0x0028, 0x0101))
    : f.BitsAllocated;
  f.HighBit = ds.FindDataElement(gdcm::Tag(0x0028, 0x0102))
    ? tags.Int(ds, gdcm::Tag(0x0028, 0x0102))
    : f.BitsStored - 1;
  f.Signed = tags.Int(ds, gdcm::Tag(0x0028, 0x0103)) == 1;
  f.Photometric = tags.String(ds, gdcm::Tag(0x0028, 0x0004));
  if (f.Photometric.empty())
    f.Photometric = "MONOCHROME2";
}

// Marks a series whose pixel format Lumen does not load as not loadable, with the reason.
void CheckPixelFormat(DICOMSeries& s)
{
  const lumen::DICOMPixelFormat& f = s.Format;
  if (f.SamplesPerPixel != 1 || (f.Photometric != "MONOCHROME1" && f.Photometric != "MONOCHROME2"))
  {
    s.Loadable = false;
    s.NotLoadableReason = "colour image (" + f.Photometric + ", " +
      std::to_string(f.SamplesPerPixel) + " samples per pixel), not a scalar volume";
  }
  else if (f.BitsAllocated != 8 && f.BitsAllocated != 12 && f.BitsAllocated != 16 &&
    f.BitsAllocated != 32)
  {
    s.Loadable = false;
    s.NotLoadableReason = std::to_string(f.BitsAllocated) + " bits allocated per pixel";
  }
  else if (f.BitsStored < 1 || f.BitsStored > f.BitsAllocated || f.HighBit != f.BitsStored - 1)
  {
    // DICOM allows a HighBit above BitsStored - 1, but GDCM asserts on it: refuse it here.
    s.Loadable = false;
    s.NotLoadableReason = "inconsistent BitsStored " + std::to_string(f.BitsStored) +
      " / HighBit " + std::to_string(f.HighBit) + " for " + std::to_string(f.BitsAllocated) +
      " bits allocated";
  }
}

// The top-level values of a frame, which enhanced objects leave out in favour of functional
// groups; `reader` stands at the pixel data.
DICOMFrame ReadTopLevelFrame(const std::string& path, const gdcm::Reader& reader,
  const lumen::DICOMTagReader& tags, int instance)
{
  const gdcm::File& file = reader.GetFile();
  const gdcm::DataSet& ds = file.GetDataSet();
  DICOMFrame top;
  top.File = path;
  const gdcm::TransferSyntax& syntax = file.GetHeader().GetDataSetTransferSyntax();
  std::error_code sizeError;
  const auto fileSize = fs::file_size(path, sizeError);
  const size_t at = reader.GetStreamCurrentPosition();
  // (A deflated data set's stream position is not an offset into the file.)
  if (!syntax.IsEncapsulated() && syntax != gdcm::TransferSyntax::DeflatedExplicitVRLittleEndian &&
    !sizeError && at > 0)
    top.PixelBytesInFile = static_cast<long long>(fileSize) - static_cast<long long>(at);
  top.InstanceNumber = instance;
  SetPosition(top, tags.String(ds, PositionTag));
  SetOrientation(top, tags.String(ds, OrientationTag));
  SetSpacing(top, tags.String(ds, PixelSpacingTag));
  if (!top.HasPixelSpacing && top.InvalidPixelSpacing.empty())
    SetSpacing(top, tags.String(ds, gdcm::Tag(0x0018, 0x1164))); // ImagerPixelSpacing
  SetRescale(top, tags.String(ds, SlopeTag), tags.String(ds, InterceptTag));
  SetWindow(top, tags.String(ds, CenterTag), tags.String(ds, WidthTag));
  return top;
}

// The per-frame values of one frame that split a series, beside its geometry.
struct FrameSplitValues
{
  std::string Stack;
  std::string Temporal;
  std::string Echo;
};

// Overrides a frame's values with those of its functional groups; the series' slice thickness
// too, when it has none.
void ApplyFunctionalGroups(const FunctionalGroups& groups, const lumen::DICOMTagReader& tags,
  DICOMFrame& frame, FrameSplitValues& split, DICOMSeries& s)
{
  const gdcm::Tag plane(0x0020, 0x9113), orient(0x0020, 0x9116), measures(0x0028, 0x9110),
    values(0x0028, 0x9145), voi(0x0028, 0x9132), content(0x0020, 0x9111), mrEcho(0x0018, 0x9114);
  const std::string p = groups.Get(tags, plane, PositionTag);
  if (!p.empty())
    SetPosition(frame, p);
  const std::string o = groups.Get(tags, orient, OrientationTag);
  if (!o.empty())
    SetOrientation(frame, o);
  const std::string px = groups.Get(tags, measures, PixelSpacingTag);
  if (!px.empty())
    SetSpacing(frame, px);
  const std::string slope = groups.Get(tags, values, SlopeTag);
  const std::string intercept = groups.Get(tags, values, InterceptTag);
  if (!slope.empty() || !intercept.empty())
    SetRescale(frame, slope, intercept);
  const std::string c = groups.Get(tags, voi, CenterTag);
  if (!c.empty())
    SetWindow(frame, c, groups.Get(tags, voi, WidthTag));
  split.Stack = groups.Get(tags, content, gdcm::Tag(0x0020, 0x9056));
  const std::string t = groups.Get(tags, content, gdcm::Tag(0x0020, 0x9128));
  if (!t.empty())
    split.Temporal = t;
  const std::string e = groups.Get(tags, mrEcho, gdcm::Tag(0x0018, 0x9082));
  if (!e.empty())
    split.Echo = e;
  const auto thickness = lumen::DICOMNumbers(groups.Get(tags, measures, gdcm::Tag(0x0018, 0x0050)));
  if (s.SliceThickness == 0.0 && !thickness.empty())
    s.SliceThickness = thickness.front();
}

// The values of a frame that split its UID group into volumes, in SplitNames order.
SplitKey MakeSplitKey(const DICOMFrame& frame, const DICOMSeries& s, bool localizer,
  const FrameSplitValues& split, int frames, const std::string& path)
{
  const lumen::DICOMPixelFormat& f = s.Format;
  SplitKey key;
  key.Values.push_back(frame.HasOrientation ? Rounded(frame.Orientation.data(), 6, 1e-4) : "none");
  key.Values.push_back(std::to_string(s.Columns) + "x" + std::to_string(s.Rows));
  key.Values.push_back(Rounded(frame.PixelSpacing.data(), 2, 1e-4));
  key.Values.push_back(s.FrameOfReference);
  key.Values.push_back(localizer ? "localizer" : "");
  key.Values.push_back(split.Stack);
  key.Values.push_back(split.Echo);
  key.Values.push_back(split.Temporal);
  key.Values.push_back(std::to_string(f.BitsAllocated) + "/" + std::to_string(f.BitsStored) + "/" +
    std::to_string(f.HighBit) + (f.Signed ? "s" : "u") + f.Photometric +
    std::to_string(f.SamplesPerPixel));
  key.Values.push_back(frame.HasPosition ? "" : (frames > 1 ? path : "none"));
  return key;
}

/**
 * Why a file cannot hold the NumberOfFrames it states ("" when it can): each frame is listed
 * before any pixel is read, so a count that the file's size rules out (uncompressed: more bytes
 * than follow the pixel data header; encapsulated: more frames than 8-byte fragment headers fit
 * in the file) is refused here. One frame is left to the loader, which names a truncated file.
 */
std::string ImpossibleFrameCount(
  const std::string& path, const DICOMFrame& top, const DICOMSeries& s, int frames)
{
  if (frames <= 1)
    return "";
  const lumen::DICOMPixelFormat& f = s.Format;
  const long long frameBytes = static_cast<long long>(s.Columns) * s.Rows *
    std::max(1, f.SamplesPerPixel) * f.BitsAllocated / 8;
  if (top.PixelBytesInFile >= 0)
  {
    const long long promised = frameBytes * frames;
    if (promised > top.PixelBytesInFile)
      return "truncated: " + std::to_string(top.PixelBytesInFile) +
        " bytes of pixel data where the header promises " + std::to_string(promised) + " (" +
        std::to_string(frames) + " frames)";
    return "";
  }
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (!ec && static_cast<unsigned long long>(frames) > size / 8)
    return "NumberOfFrames " + std::to_string(frames) + " cannot fit in a file of " +
      std::to_string(size) + " bytes";
  return "";
}

// Every frame of a file with its split key: the top-level values, overridden per frame by the
// functional groups of an enhanced object.
void ReadFrames(const std::string& path, const gdcm::Reader& reader,
  const lumen::DICOMTagReader& tags, FileHeader& h)
{
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  DICOMSeries& s = h.Series;
  const std::string imageType = tags.String(ds, gdcm::Tag(0x0008, 0x0008));
  const bool localizer = imageType.find("LOCALIZER") != std::string::npos;
  const int frames = std::max(1, tags.Int(ds, gdcm::Tag(0x0028, 0x0008)));
  const std::string echo = tags.String(ds, gdcm::Tag(0x0018, 0x0086));
  const std::string temporal = tags.String(ds, gdcm::Tag(0x0020, 0x0100));
  const int instance = tags.Int(ds, gdcm::Tag(0x0020, 0x0013));
  const DICOMFrame top = ReadTopLevelFrame(path, reader, tags, instance);
  h.SkipReason = ImpossibleFrameCount(path, top, s, frames);
  if (!h.SkipReason.empty())
    return;

  const gdcm::Tag perFrameTag(0x5200, 0x9230);
  gdcm::SmartPointer<gdcm::SequenceOfItems> perFrame;
  if (ds.FindDataElement(perFrameTag))
    perFrame = ds.GetDataElement(perFrameTag).GetValueAsSQ();
  gdcm::DataSet sharedItem;
  const gdcm::DataSet* shared =
    lumen::DICOMTagReader::FirstItem(ds, gdcm::Tag(0x5200, 0x9229), sharedItem) ? &sharedItem
                                                                                : nullptr;

  for (int i = 0; i < frames; ++i)
  {
    DICOMFrame frame = top;
    frame.Frame = i;
    FunctionalGroups groups;
    groups.Shared = shared;
    if (perFrame &&
      perFrame->GetNumberOfItems() >= static_cast<gdcm::SequenceOfItems::SizeType>(i + 1))
      groups.PerFrame = &perFrame->GetItem(i + 1).GetNestedDataSet();
    FrameSplitValues split;
    split.Temporal = temporal;
    split.Echo = echo;
    if (groups.PerFrame || groups.Shared)
    {
      ApplyFunctionalGroups(groups, tags, frame, split, s);
    }
    else if (frames > 1)
    {
      // A classic multi-frame object: one position for all frames, so no per-frame geometry.
      frame.HasPosition = false;
    }
    h.Frames.push_back(frame);
    h.Keys.push_back(MakeSplitKey(frame, s, localizer, split, frames, path));
  }
}

FileHeader ReadHeader(const std::string& path)
{
  FileHeader h;
  // GDCM aborts on some corrupt encodings: only structurally sound headers reach it. A file
  // whose problem lies in its pixel data stays in its series, whose loading then names it.
  bool headerSound = false;
  const std::string problem = lumen::CheckDICOMHeaderStructure(path, headerSound);
  if (!problem.empty() && !headerSound)
  {
    h.SkipReason = problem;
    return h;
  }
  gdcm::Reader reader;
  reader.SetFileName(path.c_str());
  // Skipping the pixel data leaves the stream at its value: the header is all that is read.
  const gdcm::Tag pixelData(0x7fe0, 0x0010);
  if (!reader.ReadUpToTag(pixelData, { pixelData }))
  {
    h.SkipReason = "not a DICOM file (GDCM cannot parse it)";
    return h;
  }
  const gdcm::File& file = reader.GetFile();
  lumen::DICOMTagReader tags(file);
  std::string sopName, modality;
  h.SkipReason = NotAnImage(tags, file, sopName, modality);
  if (!h.SkipReason.empty())
    return h;

  DICOMSeries& s = h.Series;
  ReadSeriesAttributes(tags, file, s);
  s.Modality = modality;
  s.SOPClass = sopName;
  if (s.Columns <= 0 || s.Rows <= 0)
  {
    h.SkipReason = "not an image: Rows or Columns is zero or missing";
    return h;
  }
  CheckPixelFormat(s);
  ReadFrames(path, reader, tags, h);
  if (!h.SkipReason.empty())
    return h;
  h.GroupKey = !s.SeriesUID.empty() ? "uid:" + s.SeriesUID
                                    : "attributes:" + s.StudyUID + "|" + s.PatientID + "|" +
      s.StudyDate + "|" + s.SeriesNumber + "|" + s.SeriesDescription + "|" + s.Modality;
  h.Image = true;
  return h;
}

// The files a DICOMDIR references (IMAGE records), resolved against its folder. Exports that
// moved the DICOMDIR keep references relative to the old root: when a reference is missing, its
// leading components are dropped until it resolves.
std::vector<std::string> DICOMDIRFiles(const std::string& path, lumen::DICOMScanResult& result)
{
  gdcm::Reader reader;
  reader.SetFileName(path.c_str());
  if (!reader.Read())
    throw lumen::Error(path + ": not a readable DICOMDIR");
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  lumen::DICOMTagReader tags(reader.GetFile());
  const gdcm::Tag records(0x0004, 0x1220);
  std::vector<std::string> files;
  if (!ds.FindDataElement(records))
    return files;
  gdcm::SmartPointer<gdcm::SequenceOfItems> sq = ds.GetDataElement(records).GetValueAsSQ();
  if (!sq)
    return files;
  const fs::path root = fs::path(path).parent_path();
  int relocated = 0;
  for (gdcm::SequenceOfItems::SizeType i = 1; i <= sq->GetNumberOfItems(); ++i)
  {
    const gdcm::DataSet& item = sq->GetItem(i).GetNestedDataSet();
    const std::string id = tags.String(item, gdcm::Tag(0x0004, 0x1500));
    if (id.empty())
      continue;
    std::vector<std::string> parts;
    std::string part;
    std::istringstream is(id);
    while (std::getline(is, part, '\\'))
      if (!part.empty())
        parts.push_back(Trimmed(part));
    bool found = false;
    for (size_t skip = 0; skip < parts.size() && !found; ++skip)
    {
      fs::path candidate = root;
      for (size_t k = skip; k < parts.size(); ++k)
        candidate /= parts[k];
      std::error_code ec;
      if (fs::is_regular_file(candidate, ec))
      {
        files.push_back(candidate.string());
        found = true;
        relocated += skip > 0;
      }
    }
    if (!found)
      result.Skipped.push_back({ (root / id).string(), "referenced by the DICOMDIR but missing" });
  }
  if (relocated > 0)
  {
    result.Notes.push_back(path + ": " + std::to_string(relocated) +
      " references resolved after dropping leading folders (the DICOMDIR was moved)");
  }
  return files;
}

// Why a path that is neither a regular file nor a folder cannot be scanned.
std::string NotAFileOrFolder(const std::string& path)
{
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(path, ec);
  if (ec || link.type() == fs::file_type::not_found)
    return "no such file or folder";
  const fs::file_status target = fs::status(path, ec);
  if (link.type() == fs::file_type::symlink && (ec || target.type() == fs::file_type::not_found))
    return "a symbolic link to nothing (no such file or folder)";
  switch (target.type())
  {
    case fs::file_type::fifo:
      return "not a regular file or folder (a FIFO)";
    case fs::file_type::socket:
      return "not a regular file or folder (a socket)";
    case fs::file_type::character:
      return "not a regular file or folder (a character device)";
    case fs::file_type::block:
      return "not a regular file or folder (a block device)";
    default:
      return "not a regular file or folder";
  }
}

std::string SplitNote(const std::vector<SplitKey>& keys, size_t which)
{
  std::string differ;
  for (size_t p = 0; p < keys[which].Values.size(); ++p)
  {
    for (size_t k = 0; k < keys.size(); ++k)
    {
      if (keys[k].Values[p] != keys[which].Values[p])
      {
        differ += std::string(differ.empty() ? "" : ", ") + SplitNames[p];
        break;
      }
    }
  }
  return "split from a series of " + std::to_string(keys.size()) +
    " volumes sharing its identity (different " + differ + ")";
}
}

lumen::DICOMScanResult lumen::ScanDICOM(const std::string& path, const DICOMProgress& progress)
{
  InitializeDICOMLibrary();
  DICOMScanResult result;
  std::error_code ec;
  std::vector<std::string> files;
  if (fs::is_directory(path, ec))
  {
    for (fs::recursive_directory_iterator
           it(path, fs::directory_options::skip_permission_denied, ec),
         end;
         !ec && it != end; it.increment(ec))
    {
      std::error_code fileError;
      if (it->is_regular_file(fileError))
        files.push_back(it->path().string());
    }
    if (ec)
      throw Error(path + ": cannot list the folder: " + ec.message());
    std::sort(files.begin(), files.end());
    if (files.empty())
      throw Error(path + ": the folder holds no files");
  }
  else if (fs::is_regular_file(path, ec))
  {
    bool headerSound = false;
    const std::string problem = CheckDICOMHeaderStructure(path, headerSound);
    if (!problem.empty() && !headerSound)
      throw Error(path + ": " + problem);
    gdcm::Reader probe;
    probe.SetFileName(path.c_str());
    if (probe.ReadUpToTag(gdcm::Tag(0x0008, 0x0000)) &&
      gdcm::MediaStorage::GetMSType(
        Trimmed(DICOMTagReader(probe.GetFile())
                  .String(probe.GetFile().GetHeader(), gdcm::Tag(0x0002, 0x0002)))
          .c_str()) == gdcm::MediaStorage::MediaStorageDirectoryStorage)
      files = DICOMDIRFiles(path, result);
    else
      files.push_back(path);
  }
  else
  {
    throw Error(path + ": " + NotAFileOrFolder(path));
  }

  // With a cold cache, each header read would wait on the disk in turn: ask for the beginnings of
  // all files at once (the pixel data is left alone: most of a folder may never be loaded).
  for (const auto& file : files)
    PrefetchDICOMFile(file, 0, 64 * 1024);
  std::vector<FileHeader> headers(files.size());
  ParallelFor(
    files.size(), 0, [&](size_t i) { headers[i] = ReadHeader(files[i]); }, progress,
    "scanning " + path);

  // Group by identity, keeping the order in which groups appear.
  std::map<std::string, std::vector<size_t>> groups;
  std::vector<std::string> groupOrder;
  for (size_t i = 0; i < headers.size(); ++i)
  {
    if (!headers[i].Image)
    {
      result.Skipped.push_back({ files[i], headers[i].SkipReason });
      continue;
    }
    auto& g = groups[headers[i].GroupKey];
    if (g.empty())
      groupOrder.push_back(headers[i].GroupKey);
    g.push_back(i);
  }
  for (const auto& groupKey : groupOrder)
  {
    // Split by the volume keys, frame by frame.
    std::map<std::string, size_t> partIndex;
    std::vector<DICOMSeries> parts;
    std::vector<SplitKey> partKeys;
    std::vector<std::vector<std::string>> partFiles;
    for (size_t i : groups[groupKey])
    {
      const FileHeader& h = headers[i];
      for (size_t f = 0; f < h.Frames.size(); ++f)
      {
        const std::string k = h.Keys[f].Text();
        auto it = partIndex.find(k);
        if (it == partIndex.end())
        {
          it = partIndex.emplace(k, parts.size()).first;
          parts.push_back(h.Series);
          partKeys.push_back(h.Keys[f]);
          partFiles.emplace_back();
        }
        DICOMSeries& s = parts[it->second];
        s.Frames.push_back(h.Frames[f]);
        if (partFiles[it->second].empty() || partFiles[it->second].back() != h.Frames[f].File)
          partFiles[it->second].push_back(h.Frames[f].File);
        if (!h.Series.Loadable && s.Loadable)
        {
          s.Loadable = false;
          s.NotLoadableReason = h.Series.NotLoadableReason;
        }
      }
    }
    for (size_t p = 0; p < parts.size(); ++p)
    {
      parts[p].NumberOfFiles = static_cast<int>(partFiles[p].size());
      if (parts.size() > 1)
        parts[p].Notes.push_back(SplitNote(partKeys, p));
      if (parts[p].SeriesUID.empty())
        parts[p].Notes.push_back("empty SeriesInstanceUID: grouped by study, patient, series "
                                 "number, description and modality");
      result.Series.push_back(std::move(parts[p]));
    }
  }
  std::stable_sort(result.Series.begin(), result.Series.end(),
    [](const DICOMSeries& a, const DICOMSeries& b)
    {
      const double na = std::atof(a.SeriesNumber.c_str());
      const double nb = std::atof(b.SeriesNumber.c_str());
      if (na != nb)
        return na < nb;
      if (a.SeriesDescription != b.SeriesDescription)
        return a.SeriesDescription < b.SeriesDescription;
      return a.SeriesUID < b.SeriesUID;
    });
  return result;
}

const lumen::DICOMSeries& lumen::SelectDICOMSeries(
  const DICOMScanResult& result, const std::string& selector, const std::string& path)
{
  if (result.Series.empty())
  {
    throw Error(path + ": no DICOM image series found" +
      (result.Skipped.empty() ? std::string()
                              : " (" + std::to_string(result.Skipped.size()) + " files skipped; " +
            result.Skipped.front().File + ": " + result.Skipped.front().Reason + ")"));
  }
  if (selector.empty())
  {
    if (result.Series.size() > 1)
    {
      throw Error(path + ": holds " + std::to_string(result.Series.size()) +
        " series; choose one with --series UID|INDEX");
    }
    return result.Series.front();
  }
  for (const auto& s : result.Series)
    if (!s.SeriesUID.empty() && s.SeriesUID == selector)
      return s;
  const bool digits = std::all_of(selector.begin(), selector.end(), ::isdigit);
  if (digits && selector.size() < 9)
  {
    const size_t index = std::stoul(selector);
    if (index < result.Series.size())
      return result.Series[index];
  }
  throw Error(path + ": no series '" + selector +
    "' (expected a SeriesInstanceUID or an index 0.." + std::to_string(result.Series.size() - 1) +
    ")");
}
