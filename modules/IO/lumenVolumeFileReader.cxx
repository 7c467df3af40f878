#include "lumenVolumeFileReader.h"

#include "lumenError.h"
#include "lumenMetaImageHeader.h"
#include "lumenNiftiHeader.h"
#include "lumenNrrdHeader.h"
#include "lumenReaderSupport.h"
#include "lumenVTIHeader.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>

#include <algorithm>
#include <cctype>
#include <sys/stat.h>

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

// "" for a regular file, else why it cannot be read as one.
std::string NotAFile(const std::string& path)
{
  struct stat info;
  if (stat(path.c_str(), &info) != 0)
    return "no such file";
  return S_ISREG(info.st_mode) ? "" : "not a regular file";
}

vtkSmartPointer<vtkImageData> ReadVTI(const std::string& path)
{
  lumen::CheckVTIFile(path);
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  lumen::UpdateReader(path, reader);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  return image;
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
  const std::string why = NotAFile(path);
  if (!why.empty())
  {
    throw lumen::Error(path + ": " + why);
  }

  // Each format's header is checked first (private/lumen*Header.h), then VTK's reader runs
  // with its messages and stderr captured, then the geometry it drops is restored.
  vtkSmartPointer<vtkImageData> image;
  switch (format)
  {
    case Format::VTI:
      image = ReadVTI(path);
      break;
    case Format::Meta:
      image = ReadMetaImage(path);
      break;
    case Format::Nrrd:
      image = ReadNrrd(path);
      break;
    case Format::Nifti:
      image = ReadNifti(path);
      break;
    case Format::Unknown:
      break;
  }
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
