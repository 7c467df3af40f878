#include "lumenVolumeFileReader.h"

#include "lumenError.h"
#include "lumenVTKMessageCapture.h"

#include <vtkImageData.h>
#include <vtkImageShiftScale.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkNrrdReader.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <vector>

namespace
{
std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

enum class Format
{
  Unknown,
  VTI,
  Meta,
  Nrrd,
  Nifti
};

Format FormatOf(const std::string& path)
{
  const std::string p = Lower(path);
  if (EndsWith(p, ".vti"))
    return Format::VTI;
  if (EndsWith(p, ".mha") || EndsWith(p, ".mhd"))
    return Format::Meta;
  if (EndsWith(p, ".nrrd") || EndsWith(p, ".nhdr"))
    return Format::Nrrd;
  if (EndsWith(p, ".nii") || EndsWith(p, ".nii.gz"))
    return Format::Nifti;
  return Format::Unknown;
}

std::vector<double> Numbers(const std::string& text)
{
  std::string cleaned = text;
  for (char& c : cleaned)
  {
    if (c == '(' || c == ')' || c == ',')
      c = ' ';
  }
  std::istringstream is(cleaned);
  std::vector<double> values;
  double v;
  while (is >> v)
    values.push_back(v);
  return values;
}

// The text header of a MetaImage or NRRD file: lines up to the first empty line (NRRD) or the
// ElementDataFile key (MetaImage), at most 64 KiB, and the byte offset where the data starts.
struct TextHeader
{
  std::vector<std::string> Lines;
  std::streamoff DataOffset = 0;
};

TextHeader ReadTextHeader(const std::string& path, bool meta)
{
  std::ifstream in(path, std::ios::binary);
  TextHeader header;
  std::string line;
  while (std::getline(in, line) && header.DataOffset < 65536)
  {
    header.DataOffset += static_cast<std::streamoff>(line.size()) + 1;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (!meta && line.empty())
      break;
    header.Lines.push_back(line);
    if (meta && line.rfind("ElementDataFile", 0) == 0)
      break;
  }
  return header;
}

// "Key = value" (MetaImage) or "key: value" (NRRD), keys compared case-insensitively.
std::string HeaderValue(const TextHeader& header, const std::string& key, const char* separator)
{
  for (const auto& line : header.Lines)
  {
    const auto at = line.find(separator);
    if (at == std::string::npos)
      continue;
    std::string k = line.substr(0, at);
    k.erase(k.find_last_not_of(" \t") + 1);
    if (Lower(k) == Lower(key))
    {
      std::string v = line.substr(at + std::string(separator).size());
      v.erase(0, v.find_first_not_of(" \t"));
      v.erase(v.find_last_not_of(" \t") + 1);
      return v;
    }
  }
  return "";
}

long long FileSize(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 ? static_cast<long long>(info.st_size) : -1;
}

// Refuses uncompressed data shorter than the header promises: VTK's readers would fill the rest
// with whatever memory held, a silently wrong volume.
void CheckDataSize(const std::string& path, long long available, long long expected)
{
  if (expected > 0 && available >= 0 && available < expected)
  {
    throw lumen::Error(path + ": truncated: " + std::to_string(available) +
      " bytes of voxel data where the header promises " + std::to_string(expected));
  }
}

int MetaTypeSize(const std::string& type)
{
  static const std::pair<const char*, int> sizes[] = { { "MET_CHAR", 1 }, { "MET_UCHAR", 1 },
    { "MET_SHORT", 2 }, { "MET_USHORT", 2 }, { "MET_INT", 4 }, { "MET_UINT", 4 }, { "MET_LONG", 4 },
    { "MET_ULONG", 4 }, { "MET_LONG_LONG", 8 }, { "MET_ULONG_LONG", 8 }, { "MET_FLOAT", 4 },
    { "MET_DOUBLE", 8 } };
  for (const auto& s : sizes)
    if (type == s.first)
      return s.second;
  return 0;
}

int NrrdTypeSize(const std::string& type)
{
  const std::string t = Lower(type);
  if (t == "char" || t == "signed char" || t == "int8" || t == "int8_t" || t == "uchar" ||
    t == "unsigned char" || t == "uint8" || t == "uint8_t")
    return 1;
  if (t.find("short") != std::string::npos || t == "int16" || t == "int16_t" || t == "uint16" ||
    t == "uint16_t")
    return 2;
  if (t == "float" || t == "int" || t == "signed int" || t == "int32" || t == "int32_t" ||
    t == "uint" || t == "unsigned int" || t == "uint32" || t == "uint32_t")
    return 4;
  if (t == "double" || t.find("long") != std::string::npos || t == "int64" || t == "uint64")
    return 8;
  return 0;
}

long long Product(const std::vector<double>& values)
{
  long long n = values.empty() ? 0 : 1;
  for (double v : values)
    n *= static_cast<long long>(v);
  return n;
}

void CheckMetaDataSize(const std::string& path, const TextHeader& header)
{
  if (Lower(HeaderValue(header, "CompressedData", "=")) == "true")
    return;
  const std::string channels = HeaderValue(header, "ElementNumberOfChannels", "=");
  const long long expected = Product(Numbers(HeaderValue(header, "DimSize", "="))) *
    (channels.empty() ? 1 : std::atoll(channels.c_str())) *
    MetaTypeSize(HeaderValue(header, "ElementType", "="));
  const std::string dataFile = HeaderValue(header, "ElementDataFile", "=");
  if (dataFile == "LOCAL")
  {
    CheckDataSize(path, FileSize(path) - header.DataOffset, expected);
  }
  else if (!dataFile.empty() && dataFile.find(' ') == std::string::npos && dataFile != "LIST")
  {
    const std::string dir = path.substr(0, path.find_last_of('/') + 1);
    const std::string data = dataFile[0] == '/' ? dataFile : dir + dataFile;
    CheckDataSize(data, FileSize(data), expected);
  }
}

void CheckNrrdDataSize(const std::string& path, const TextHeader& header)
{
  if (Lower(HeaderValue(header, "encoding", ":")) != "raw" ||
    !HeaderValue(header, "data file", ":").empty() || !HeaderValue(header, "datafile", ":").empty())
    return;
  const long long expected = Product(Numbers(HeaderValue(header, "sizes", ":"))) *
    NrrdTypeSize(HeaderValue(header, "type", ":"));
  CheckDataSize(path, FileSize(path) - header.DataOffset, expected);
}

// Sets a direction whose columns are the given axis vectors, normalised.
void SetDirectionColumns(vtkImageData* image, const std::array<std::array<double, 3>, 3>& axes)
{
  vtkNew<vtkMatrix3x3> direction;
  for (int c = 0; c < 3; ++c)
  {
    const double n =
      std::sqrt(axes[c][0] * axes[c][0] + axes[c][1] * axes[c][1] + axes[c][2] * axes[c][2]);
    for (int r = 0; r < 3; ++r)
      direction->SetElement(r, c, n > 0 ? axes[c][r] / n : (r == c ? 1.0 : 0.0));
  }
  image->SetDirectionMatrix(direction);
}

void ApplyMetaHeader(const TextHeader& header, vtkImageData* image)
{
  for (const auto& line : header.Lines)
  {
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      continue;
    std::string key = line.substr(0, eq);
    key.erase(key.find_last_not_of(" \t") + 1);
    if (key == "TransformMatrix" || key == "Rotation" || key == "Orientation")
    {
      const auto v = Numbers(line.substr(eq + 1));
      if (v.size() == 9)
      {
        // MetaImage stores the matrix column by column: the first three are the i axis.
        SetDirectionColumns(
          image, { { { v[0], v[1], v[2] }, { v[3], v[4], v[5] }, { v[6], v[7], v[8] } } });
      }
    }
  }
}

void ApplyNrrdHeader(const std::string& path, const TextHeader& header, vtkImageData* image)
{
  if (Numbers(HeaderValue(header, "sizes", ":")).size() == 3 &&
    image->GetNumberOfScalarComponents() > 1)
  {
    throw lumen::Error(path + ": vtkNrrdReader takes a first axis of " +
      std::to_string(image->GetNumberOfScalarComponents()) +
      " voxels for vector components; scalar volumes need more than 9 voxels along x");
  }
  const std::string space = Lower(HeaderValue(header, "space", ":"));
  // Anatomical spaces to LPS: RAS flips x and y, LAS flips y; others are taken as they are.
  const bool ras = space == "right-anterior-superior" || space == "ras";
  const bool las = space == "left-anterior-superior" || space == "las";
  std::vector<std::array<double, 3>> axes;
  // Vectors look like (1,0,0); "none" marks a non-spatial axis.
  std::string vector;
  for (char c : HeaderValue(header, "space directions", ":"))
  {
    if (c == '(')
      vector.clear();
    else if (c == ')')
    {
      const auto n = Numbers(vector);
      if (n.size() == 3)
        axes.push_back({ { n[0], n[1], n[2] } });
    }
    else
      vector += c;
  }
  const std::vector<double> origin = Numbers(HeaderValue(header, "space origin", ":"));
  const double flipX = ras ? -1.0 : 1.0;
  const double flipY = (ras || las) ? -1.0 : 1.0;
  if (axes.size() == 3)
  {
    for (auto& a : axes)
    {
      a[0] *= flipX;
      a[1] *= flipY;
    }
    SetDirectionColumns(image, { { axes[0], axes[1], axes[2] } });
    image->SetSpacing(
      std::sqrt(axes[0][0] * axes[0][0] + axes[0][1] * axes[0][1] + axes[0][2] * axes[0][2]),
      std::sqrt(axes[1][0] * axes[1][0] + axes[1][1] * axes[1][1] + axes[1][2] * axes[1][2]),
      std::sqrt(axes[2][0] * axes[2][0] + axes[2][1] * axes[2][1] + axes[2][2] * axes[2][2]));
  }
  if (origin.size() == 3)
  {
    image->SetOrigin(flipX * origin[0], flipY * origin[1], origin[2]);
  }
}

vtkSmartPointer<vtkImageData> ReadNifti(const std::string& path)
{
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkImageData> image = reader->GetOutput();
  const double slope = reader->GetRescaleSlope();
  const double intercept = reader->GetRescaleIntercept();
  if ((slope != 0.0 && slope != 1.0) || intercept != 0.0)
  {
    vtkNew<vtkImageShiftScale> scale;
    scale->SetInputData(image);
    scale->SetScale(slope);
    scale->SetShift(intercept / slope);
    scale->SetOutputScalarTypeToFloat();
    scale->ClampOverflowOff();
    scale->Update();
    image = scale->GetOutput();
  }
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(image);
  // The reader maps data coordinates to RAS world with the qform (or sform) rigid part;
  // LPS = diag(-1, -1, 1) * RAS.
  vtkMatrix4x4* m = reader->GetQFormMatrix() ? reader->GetQFormMatrix() : reader->GetSFormMatrix();
  if (m)
  {
    const double* o = out->GetOrigin();
    vtkNew<vtkMatrix3x3> direction;
    double origin[3];
    for (int r = 0; r < 3; ++r)
    {
      const double flip = r < 2 ? -1.0 : 1.0;
      double t = m->GetElement(r, 3);
      for (int c = 0; c < 3; ++c)
      {
        direction->SetElement(r, c, flip * m->GetElement(r, c));
        t += m->GetElement(r, c) * o[c];
      }
      origin[r] = flip * t;
    }
    // SetDirectionColumns normalises, in case an sform carries scale.
    std::array<std::array<double, 3>, 3> axes;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r)
        axes[c][r] = direction->GetElement(r, c);
    SetDirectionColumns(out, axes);
    out->SetOrigin(origin);
  }
  return out;
}

bool Exists(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}
}

bool lumen::IsVolumeFileName(const std::string& path)
{
  return FormatOf(path) != Format::Unknown;
}

const char* lumen::VolumeFilePatterns()
{
  return "*.vti *.mha *.mhd *.nrrd *.nhdr *.nii *.nii.gz";
}

vtkSmartPointer<vtkImageData> lumen::ReadVolumeFile(const std::string& path)
{
  const Format format = FormatOf(path);
  if (format == Format::Unknown)
  {
    throw lumen::Error(path +
      ": unknown volume format (expected .vti, .mha, .mhd, .nrrd, .nhdr, "
      ".nii or .nii.gz)");
  }
  if (!Exists(path))
  {
    throw lumen::Error(path + ": no such file");
  }

  VTKMessageCapture capture;
  vtkSmartPointer<vtkImageData> image;
  switch (format)
  {
    case Format::VTI:
    {
      vtkNew<vtkXMLImageDataReader> reader;
      reader->SetFileName(path.c_str());
      reader->Update();
      image = reader->GetOutput();
      break;
    }
    case Format::Meta:
    {
      const TextHeader header = ReadTextHeader(path, true);
      CheckMetaDataSize(path, header);
      vtkNew<vtkMetaImageReader> reader;
      reader->SetFileName(path.c_str());
      reader->Update();
      image = reader->GetOutput();
      if (!capture.HasError())
        ApplyMetaHeader(header, image);
      break;
    }
    case Format::Nrrd:
    {
      const TextHeader header = ReadTextHeader(path, false);
      CheckNrrdDataSize(path, header);
      vtkNew<vtkNrrdReader> reader;
      reader->SetFileName(path.c_str());
      reader->Update();
      image = reader->GetOutput();
      if (!capture.HasError())
        ApplyNrrdHeader(path, header, image);
      break;
    }
    case Format::Nifti:
      image = ReadNifti(path);
      break;
    case Format::Unknown:
      break;
  }
  capture.ThrowIfError(path);
  if (!image || image->GetNumberOfPoints() == 0 || !image->GetPointData()->GetScalars())
  {
    throw lumen::Error(path + ": the file holds no voxels");
  }
  if (image->GetNumberOfScalarComponents() != 1)
  {
    throw lumen::Error(path + ": " + std::to_string(image->GetNumberOfScalarComponents()) +
      "-component volumes are not supported (expected one scalar per voxel)");
  }
  auto result = vtkSmartPointer<vtkImageData>::New();
  result->ShallowCopy(image);
  return result;
}
