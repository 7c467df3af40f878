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
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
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

// Reads the text header of a MetaImage or NRRD file: lines up to the first empty line (NRRD) or
// the ElementDataFile key (MetaImage), at most 64 KiB.
std::vector<std::string> HeaderLines(const std::string& path, bool meta)
{
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  std::string line;
  size_t total = 0;
  while (std::getline(in, line) && total < 65536)
  {
    total += line.size() + 1;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (!meta && line.empty())
      break;
    lines.push_back(line);
    if (meta && line.rfind("ElementDataFile", 0) == 0)
      break;
  }
  return lines;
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

// Sets a direction whose columns are the given axis vectors, normalised.
void SetDirectionColumns(vtkImageData* image, const std::array<std::array<double, 3>, 3>& axes)
{
  vtkNew<vtkMatrix3x3> direction;
  for (int c = 0; c < 3; ++c)
  {
    const double n = std::sqrt(
      axes[c][0] * axes[c][0] + axes[c][1] * axes[c][1] + axes[c][2] * axes[c][2]);
    for (int r = 0; r < 3; ++r)
      direction->SetElement(r, c, n > 0 ? axes[c][r] / n : (r == c ? 1.0 : 0.0));
  }
  image->SetDirectionMatrix(direction);
}

void ApplyMetaHeader(const std::string& path, vtkImageData* image)
{
  for (const auto& line : HeaderLines(path, true))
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
        SetDirectionColumns(image, { { { v[0], v[1], v[2] }, { v[3], v[4], v[5] },
                                     { v[6], v[7], v[8] } } });
      }
    }
  }
}

void ApplyNrrdHeader(const std::string& path, vtkImageData* image)
{
  bool ras = false;
  std::vector<std::array<double, 3>> axes;
  std::vector<double> origin;
  for (const auto& line : HeaderLines(path, false))
  {
    const auto colon = line.find(':');
    if (colon == std::string::npos)
      continue;
    const std::string key = Lower(line.substr(0, colon));
    const std::string value = line.substr(colon + 1);
    if (key == "space")
    {
      const std::string v = Lower(value);
      ras = v.find("right-anterior-superior") != std::string::npos ||
        v.find("ras") != std::string::npos;
    }
    else if (key == "space directions")
    {
      std::string vector;
      // Vectors look like (1,0,0); "none" marks a non-spatial axis.
      for (char c : value)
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
    }
    else if (key == "space origin")
    {
      origin = Numbers(value);
    }
  }
  const double flip = ras ? -1.0 : 1.0;
  if (axes.size() == 3)
  {
    for (auto& a : axes)
    {
      a[0] *= flip;
      a[1] *= flip;
    }
    SetDirectionColumns(image, { { axes[0], axes[1], axes[2] } });
    image->SetSpacing(std::sqrt(axes[0][0] * axes[0][0] + axes[0][1] * axes[0][1] + axes[0][2] * axes[0][2]),
      std::sqrt(axes[1][0] * axes[1][0] + axes[1][1] * axes[1][1] + axes[1][2] * axes[1][2]),
      std::sqrt(axes[2][0] * axes[2][0] + axes[2][1] * axes[2][1] + axes[2][2] * axes[2][2]));
  }
  if (origin.size() == 3)
  {
    image->SetOrigin(flip * origin[0], flip * origin[1], origin[2]);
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
    throw lumen::Error(path + ": unknown volume format (expected .vti, .mha, .mhd, .nrrd, .nhdr, "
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
      vtkNew<vtkMetaImageReader> reader;
      reader->SetFileName(path.c_str());
      reader->Update();
      image = reader->GetOutput();
      if (!capture.HasError())
        ApplyMetaHeader(path, image);
      break;
    }
    case Format::Nrrd:
    {
      vtkNew<vtkNrrdReader> reader;
      reader->SetFileName(path.c_str());
      reader->Update();
      image = reader->GetOutput();
      if (!capture.HasError())
        ApplyNrrdHeader(path, image);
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
