#include "lumenNiftiHeader.h"

#include "lumenCappedInflate.h"
#include "lumenError.h"
#include "lumenHeaderCheck.h"
#include "lumenReaderSupport.h"

#include <vtkImageData.h>
#include <vtkImageShiftScale.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace
{
using lumen::Error;

constexpr std::size_t Nifti1Size = 348;
constexpr std::size_t Nifti2Size = 540;

// A field of `size` bytes at `offset`, byte-swapped when the file's order is not ours.
template <typename T>
T Get(const unsigned char* header, std::size_t offset, bool swap)
{
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, header + offset, sizeof(T));
  if (swap)
    std::reverse(bytes, bytes + sizeof(T));
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

// The scalar datatypes vtkNIFTIImageReader maps, with their sizes; the multi-component ones.
int DataTypeSize(int type, int& components)
{
  components = 1;
  switch (type)
  {
    case 2:   // UINT8
    case 256: // INT8
      return 1;
    case 4:   // INT16
    case 512: // UINT16
      return 2;
    case 8:   // INT32
    case 768: // UINT32
    case 16:  // FLOAT32
      return 4;
    case 64:   // FLOAT64
    case 1024: // INT64
    case 1280: // UINT64
      return 8;
    case 32: // COMPLEX64
      components = 2;
      return 4;
    case 1792: // COMPLEX128
      components = 2;
      return 8;
    case 128: // RGB24
      components = 3;
      return 1;
    case 2304: // RGBA32
      components = 4;
      return 1;
    default:
      return 0;
  }
}

bool IsGzip(const std::string& path)
{
  const std::string start = lumen::ReadFilePrefix(path, 2);
  return start.size() == 2 && static_cast<unsigned char>(start[0]) == 0x1f &&
    static_cast<unsigned char>(start[1]) == 0x8b;
}

// The first `size` bytes of the (possibly gzip-compressed) file, as gzread gives them.
std::size_t ReadStart(const std::string& path, unsigned char* buffer, std::size_t size)
{
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file)
    throw Error(path + ": cannot open");
  const int n = gzread(file, buffer, static_cast<unsigned>(size));
  gzclose(file);
  if (n < 0)
    throw Error(path + ": the gzip stream is corrupt at its start");
  return static_cast<std::size_t>(n);
}

void ParseHeader(
  const std::string& path, const unsigned char* h, std::size_t n, lumen::NiftiHeader& header)
{
  if (n < 4)
    throw Error(path + ": " + std::to_string(n) + " bytes: too short for a NIfTI header");
  const std::int32_t size = Get<std::int32_t>(h, 0, false);
  const std::int32_t swapped = Get<std::int32_t>(h, 0, true);
  bool swap = false;
  if (size == 348 || size == 540)
    header.Version = size == 348 ? 1 : 2;
  else if (swapped == 348 || swapped == 540)
  {
    header.Version = swapped == 348 ? 1 : 2;
    swap = true;
  }
  else
  {
    throw Error(path + ": not a NIfTI-1 or NIfTI-2 header (sizeof_hdr " + std::to_string(size) +
      ", expected 348 or 540)");
  }
  const std::size_t headerSize = header.Version == 1 ? Nifti1Size : Nifti2Size;
  if (n < headerSize)
  {
    throw Error(path + ": truncated: " + std::to_string(n) + " bytes where a NIfTI-" +
      std::to_string(header.Version) + " header needs " + std::to_string(headerSize));
  }
  const char* magic = reinterpret_cast<const char*>(h + (header.Version == 1 ? 344 : 4));
  const char* expected = header.Version == 1 ? "n+1" : "n+2";
  if (std::memcmp(magic, expected, 4) != 0)
  {
    throw Error(path + ": not a single-file NIfTI-" + std::to_string(header.Version) +
      " header (magic is not \"" + expected + "\")");
  }
  if (header.Version == 1)
  {
    for (int i = 0; i < 8; ++i)
    {
      header.Dim[i] = Get<std::int16_t>(h, 40 + 2 * i, swap);
      header.PixDim[i] = Get<float>(h, 76 + 4 * i, swap);
    }
    header.DataType = Get<std::int16_t>(h, 70, swap);
    header.VoxOffset = Get<float>(h, 108, swap);
    header.Slope = Get<float>(h, 112, swap);
    header.Intercept = Get<float>(h, 116, swap);
  }
  else
  {
    for (int i = 0; i < 8; ++i)
    {
      header.Dim[i] = Get<std::int64_t>(h, 16 + 8 * i, swap);
      header.PixDim[i] = Get<double>(h, 104 + 8 * i, swap);
    }
    header.DataType = Get<std::int16_t>(h, 12, swap);
    header.VoxOffset = static_cast<double>(Get<std::int64_t>(h, 168, swap));
    header.Slope = Get<double>(h, 176, swap);
    header.Intercept = Get<double>(h, 184, swap);
  }
}

void CheckValues(const std::string& path, lumen::NiftiHeader& header)
{
  const std::int64_t ndim = header.Dim[0];
  if (ndim < 1 || ndim > 7)
  {
    throw Error(
      path + ": dim[0] = " + std::to_string(ndim) + ": the number of dimensions must be 1 to 7");
  }
  for (int i = 1; i <= ndim; ++i)
  {
    if (header.Dim[i] < 1)
    {
      throw Error(path + ": dim[" + std::to_string(i) + "] = " + std::to_string(header.Dim[i]) +
        ": every dimension needs at least 1 voxel");
    }
  }
  for (int i = static_cast<int>(ndim) + 1; i < 8; ++i)
    header.Dim[i] = 1; // beyond dim[0] the standard ignores them, as VTK does
  int components = 1;
  header.BytesPerVoxel = DataTypeSize(header.DataType, components);
  if (header.BytesPerVoxel == 0)
  {
    throw Error(path + ": datatype " + std::to_string(header.DataType) +
      " is not supported (VTK 9.1 reads 2, 4, 8, 16, 64, 256, 512, 768, 1024, 1280 as scalars)");
  }
  lumen::CheckOneComponent(path, components * header.Dim[5]);
  header.BytesPerVoxel *= components;
  const double offset = header.VoxOffset;
  const double minimum = header.Version == 1 ? Nifti1Size : Nifti2Size;
  if (!std::isfinite(offset) || offset != std::floor(offset) || offset < minimum)
  {
    char text[64];
    std::snprintf(text, sizeof text, "%g", offset);
    throw Error(path + ": vox_offset " + text + " is not a byte offset past the " +
      std::to_string(static_cast<int>(minimum)) + "-byte header");
  }
}

void CheckData(const std::string& path, const lumen::NiftiHeader& header)
{
  lumen::VoxelGrid grid;
  std::copy(header.Dim + 1, header.Dim + 4, grid.Dims);
  grid.BytesPerValue = header.BytesPerVoxel;
  const std::uint64_t volume = lumen::CheckGrid(path, grid);
  // The file holds every time point (dim[4]) and beyond; VTK reads the first.
  long double total = static_cast<long double>(volume);
  for (int i = 4; i < 8; ++i)
    total *= static_cast<long double>(header.Dim[i]);
  total += static_cast<long double>(header.VoxOffset);
  if (total > 9.0e18L)
    throw Error(path + ": the header claims more than 9e18 bytes of data");
  const std::uint64_t expected = static_cast<std::uint64_t>(total);
  if (header.Gzip)
    lumen::InflateCapped(path, 0, -1, expected, "the gzip stream");
  else
    lumen::CheckDataBytes(path, static_cast<std::uint64_t>(header.VoxOffset),
      expected - static_cast<std::uint64_t>(header.VoxOffset));
}

void Rescale(vtkSmartPointer<vtkImageData>& image, double slope, double intercept)
{
  // The standard: slope 0 means no scaling; nifti1_io takes non-finite values as 0.
  if (!std::isfinite(slope) || slope == 0.0)
    return;
  if (!std::isfinite(intercept))
    intercept = 0.0;
  if (slope == 1.0 && intercept == 0.0)
    return;
  vtkNew<vtkImageShiftScale> scale;
  scale->SetInputData(image);
  scale->SetScale(slope);
  scale->SetShift(intercept / slope);
  scale->SetOutputScalarTypeToFloat();
  scale->ClampOverflowOff();
  scale->Update();
  image = scale->GetOutput();
}
}

lumen::NiftiHeader lumen::CheckNiftiHeader(const std::string& path)
{
  unsigned char bytes[Nifti2Size] = {};
  NiftiHeader header;
  header.Gzip = IsGzip(path);
  const std::size_t n = ReadStart(path, bytes, sizeof bytes);
  ParseHeader(path, bytes, n, header);
  CheckValues(path, header);
  CheckData(path, header);
  return header;
}

vtkSmartPointer<vtkImageData> lumen::ReadNifti(const std::string& path)
{
  const NiftiHeader header = CheckNiftiHeader(path);
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(path.c_str());
  UpdateReader(path, reader);
  vtkSmartPointer<vtkImageData> image = reader->GetOutput();
  Rescale(image, reader->GetRescaleSlope(), reader->GetRescaleIntercept());
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(image);
  // VTK replaces a pixdim of 0 by 1; the geometry policy judges the header's own value.
  double spacing[3];
  out->GetSpacing(spacing);
  for (int i = 0; i < 3 && i < header.Dim[0]; ++i)
    if (header.PixDim[i + 1] == 0.0)
      spacing[i] = 0.0;
  out->SetSpacing(spacing);
  // The reader maps data coordinates to RAS world with the qform (or sform) rigid part;
  // LPS = diag(-1, -1, 1) * RAS.
  vtkMatrix4x4* m = reader->GetQFormMatrix() ? reader->GetQFormMatrix() : reader->GetSFormMatrix();
  if (m)
  {
    const double* o = out->GetOrigin();
    std::array<std::array<double, 3>, 3> axes;
    double origin[3];
    for (int r = 0; r < 3; ++r)
    {
      const double flip = r < 2 ? -1.0 : 1.0;
      double t = m->GetElement(r, 3);
      for (int c = 0; c < 3; ++c)
      {
        axes[c][r] = flip * m->GetElement(r, c);
        t += m->GetElement(r, c) * o[c];
      }
      origin[r] = flip * t;
    }
    // SetDirectionColumns normalises, in case an sform carries scale.
    SetDirectionColumns(out, axes);
    out->SetOrigin(origin);
  }
  return out;
}
