#include "lumenFuzzSeedFiles.h"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using Bytes = std::vector<std::uint8_t>;

// A small grid and its voxels: value(i, j, k) = (7i + 3j + 11k) mod 50, minus 20 for signed
// types, stored little-endian as the element type `T`.
struct Grid
{
  int Size[3] = { 5, 4, 3 };
  long long Count() const { return static_cast<long long>(Size[0]) * Size[1] * Size[2]; }
};

template <typename T>
Bytes Voxels(const Grid& g, bool isSigned)
{
  Bytes out;
  for (int k = 0; k < g.Size[2]; ++k)
    for (int j = 0; j < g.Size[1]; ++j)
      for (int i = 0; i < g.Size[0]; ++i)
      {
        const T value = static_cast<T>((7 * i + 3 * j + 11 * k) % 50 - (isSigned ? 20 : 0));
        std::uint8_t bytes[sizeof(T)];
        std::memcpy(bytes, &value, sizeof(T));
        out.insert(out.end(), bytes, bytes + sizeof(T));
      }
  return out;
}

// zlib (windowBits 15) or gzip (31) streams of `data`.
Bytes Deflate(const Bytes& data, int windowBits)
{
  z_stream s{};
  if (deflateInit2(&s, 6, Z_DEFLATED, windowBits, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("deflateInit2 failed");
  Bytes out(deflateBound(&s, static_cast<uLong>(data.size())) + 32);
  s.next_in = const_cast<Bytef*>(data.data());
  s.avail_in = static_cast<uInt>(data.size());
  s.next_out = out.data();
  s.avail_out = static_cast<uInt>(out.size());
  const int result = deflate(&s, Z_FINISH);
  out.resize(s.total_out);
  deflateEnd(&s);
  if (result != Z_STREAM_END)
    throw std::runtime_error("deflate failed");
  return out;
}

void WriteFile(const std::string& path, const std::string& header, const Bytes& data)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << header;
  out.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
  if (!out)
    throw std::runtime_error(path + ": cannot write");
}

std::string Dims(const Grid& g, const char* separator)
{
  return std::to_string(g.Size[0]) + separator + std::to_string(g.Size[1]) + separator +
    std::to_string(g.Size[2]);
}

// ---- MetaImage (.mha, ElementDataFile = LOCAL) ----
struct MetaSeed
{
  const char* Name;
  const char* Type;
  Bytes Data;
  bool Compressed;
  std::string ExtraKeys; // spacing, offset, direction
};

void WriteMeta(const std::string& dir, const MetaSeed& seed, const Grid& g)
{
  const Bytes data = seed.Compressed ? Deflate(seed.Data, 15) : seed.Data;
  std::ostringstream h;
  h << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n";
  if (seed.Compressed)
    h << "CompressedData = True\nCompressedDataSize = " << data.size() << "\n";
  h << seed.ExtraKeys << "DimSize = " << Dims(g, " ") << "\nElementType = " << seed.Type
    << "\nElementDataFile = LOCAL\n";
  WriteFile(dir + "/" + seed.Name, h.str(), data);
}

// ---- NIfTI-1 and NIfTI-2 (.nii; the .nii.gz seed is the gzip of one) ----
template <typename T>
void Put(Bytes& header, std::size_t at, T value)
{
  std::memcpy(header.data() + at, &value, sizeof(T));
}

struct NiftiSeed
{
  const char* Name;
  short DataType;
  short BitPix;
  Bytes Data;
  int Form; // 0: no transform; 1: qform (a rotation about z); 2: sform; 3: both
  float Slope;
  float Intercept;
};

Bytes Nifti1(const NiftiSeed& seed, const Grid& g)
{
  Bytes h(352, 0);
  Put<int>(h, 0, 348);
  Put<short>(h, 40, 3);
  for (int d = 0; d < 3; ++d)
    Put<short>(h, 42 + 2 * d, static_cast<short>(g.Size[d]));
  for (int d = 4; d < 8; ++d)
    Put<short>(h, 40 + 2 * d, 1);
  Put<short>(h, 70, seed.DataType);
  Put<short>(h, 72, seed.BitPix);
  const float pixdim[4] = { 1.0f, 0.8f, 0.9f, 2.5f };
  for (int d = 0; d < 4; ++d)
    Put<float>(h, 76 + 4 * d, pixdim[d]);
  Put<float>(h, 108, 352.0f);
  Put<float>(h, 112, seed.Slope);
  Put<float>(h, 116, seed.Intercept);
  h[123] = 2; // mm
  if (seed.Form & 1)
  {
    Put<short>(h, 252, 1);
    Put<float>(h, 264, 0.38268343f); // quatern_d: 45 degrees about z
    Put<float>(h, 268, -10.0f);
    Put<float>(h, 272, 5.0f);
    Put<float>(h, 276, 2.0f);
  }
  if (seed.Form & 2)
  {
    Put<short>(h, 254, 2);
    const float rows[3][4] = { { -0.8f, 0, 0, 10 }, { 0, -0.9f, 0, 20 }, { 0, 0, 2.5f, -30 } };
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c)
        Put<float>(h, 280 + 16 * r + 4 * c, rows[r][c]);
  }
  std::memcpy(h.data() + 344, "n+1", 4);
  h.insert(h.end(), seed.Data.begin(), seed.Data.end());
  return h;
}

Bytes Nifti2(const NiftiSeed& seed, const Grid& g)
{
  Bytes h(544, 0);
  Put<int>(h, 0, 540);
  std::memcpy(h.data() + 4, "n+2\0\r\n\032\n", 8);
  Put<short>(h, 12, seed.DataType);
  Put<short>(h, 14, seed.BitPix);
  Put<long long>(h, 16, 3);
  for (int d = 0; d < 7; ++d)
    Put<long long>(h, 24 + 8 * d, d < 3 ? g.Size[d] : 1);
  const double pixdim[4] = { 1.0, 1.25, 1.25, 3.0 };
  for (int d = 0; d < 4; ++d)
    Put<double>(h, 104 + 8 * d, pixdim[d]);
  Put<long long>(h, 168, 544);
  Put<double>(h, 176, seed.Slope);
  Put<double>(h, 184, seed.Intercept);
  Put<int>(h, 344, 1);
  Put<double>(h, 376, 4.0);
  Put<int>(h, 500, 2);
  h.insert(h.end(), seed.Data.begin(), seed.Data.end());
  return h;
}

// ---- NRRD (.nrrd, attached data) ----
struct NrrdSeed
{
  const char* Name;
  const char* Type;
  Bytes Data;        // raw little-endian voxels
  std::string Ascii; // the same voxels as text, for encoding: ascii
  const char* Encoding;
  std::string ExtraKeys;
};

template <typename T>
std::string AsciiVoxels(const Grid& g, bool isSigned)
{
  std::ostringstream s;
  const Bytes raw = Voxels<T>(g, isSigned);
  for (std::size_t i = 0; i < raw.size(); i += sizeof(T))
  {
    T v;
    std::memcpy(&v, raw.data() + i, sizeof(T));
    s << +v << ((i / sizeof(T)) % 5 == 4 ? "\n" : " ");
  }
  return s.str();
}

void WriteNrrd(const std::string& dir, const NrrdSeed& seed, const Grid& g)
{
  std::ostringstream h;
  h << "NRRD0004\n# a Lumen fuzz seed\ntype: " << seed.Type
    << "\ndimension: 3\nsizes: " << Dims(g, " ") << "\nencoding: " << seed.Encoding << "\n";
  if (seed.Data.size() > 1 && std::string(seed.Encoding) != "ascii")
    h << "endian: little\n";
  h << seed.ExtraKeys << "\n";
  const std::string encoding = seed.Encoding;
  if (encoding == "ascii")
    WriteFile(dir + "/" + seed.Name, h.str() + seed.Ascii, {});
  else
    WriteFile(
      dir + "/" + seed.Name, h.str(), encoding == "gzip" ? Deflate(seed.Data, 31) : seed.Data);
}
}

int lumen::fuzz::WriteMetaImageSeeds(const std::string& dir)
{
  const Grid g;
  const std::string geometry = "ElementSpacing = 0.5 0.75 2\nOffset = -10 20.5 3\n";
  const std::string direction =
    "TransformMatrix = 0 1 0 -1 0 0 0 0 1\nCenterOfRotation = 0 0 0\n" + geometry;
  const MetaSeed seeds[] = {
    { "uchar-minimal.mha", "MET_UCHAR", Voxels<std::uint8_t>(g, false), false, "" },
    { "char-spacing.mha", "MET_CHAR", Voxels<std::int8_t>(g, true), false, geometry },
    { "short-direction.mha", "MET_SHORT", Voxels<std::int16_t>(g, true), false, direction },
    { "ushort-compressed.mha", "MET_USHORT", Voxels<std::uint16_t>(g, false), true, geometry },
    { "int-compressed-direction.mha", "MET_INT", Voxels<std::int32_t>(g, true), true, direction },
    { "uint.mha", "MET_UINT", Voxels<std::uint32_t>(g, false), false, "ElementSpacing = 1 1 1\n" },
    { "float-compressed.mha", "MET_FLOAT", Voxels<float>(g, true), true, "" },
    { "double-direction.mha", "MET_DOUBLE", Voxels<double>(g, true), false,
      "ElementNumberOfChannels = 1\n" + direction },
  };
  for (const auto& seed : seeds)
    WriteMeta(dir, seed, g);
  return static_cast<int>(std::size(seeds));
}

int lumen::fuzz::WriteNIfTISeeds(const std::string& dir)
{
  const Grid g;
  const NiftiSeed seeds[] = {
    { "uint8.nii", 2, 8, Voxels<std::uint8_t>(g, false), 0, 0, 0 },
    { "int16-qform.nii", 4, 16, Voxels<std::int16_t>(g, true), 1, 1, 0 },
    { "int32-sform.nii", 8, 32, Voxels<std::int32_t>(g, true), 2, 0, 0 },
    { "float32-both-scaled.nii", 16, 32, Voxels<float>(g, true), 3, 2.0f, -10.0f },
    { "float64.nii", 64, 64, Voxels<double>(g, true), 1, 0, 0 },
    { "int8.nii", 256, 8, Voxels<std::int8_t>(g, true), 0, 1, 5 },
    { "uint16-qform.nii", 512, 16, Voxels<std::uint16_t>(g, false), 1, 0, 0 },
    { "uint32.nii", 768, 32, Voxels<std::uint32_t>(g, false), 2, 0, 0 },
  };
  for (const auto& seed : seeds)
    WriteFile(dir + "/" + seed.Name, "", Nifti1(seed, g));
  const NiftiSeed two = { "int16-nifti2.nii", 4, 16, Voxels<std::int16_t>(g, true), 1, 1, 0 };
  WriteFile(dir + "/" + two.Name, "", Nifti2(two, g));
  // Starts with gzip's magic bytes: the target reads it as a .nii.gz as it is.
  WriteFile(dir + "/int16-qform.nii.gz", "", Deflate(Nifti1(seeds[1], g), 31));
  return static_cast<int>(std::size(seeds)) + 2;
}

int lumen::fuzz::WriteNrrdSeeds(const std::string& dir)
{
  // vtkNrrdReader takes a first axis of up to 9 samples for vector components: x is 10.
  Grid g;
  g.Size[0] = 10;
  const std::string lps = "space: left-posterior-superior\nspace directions: (0.5,0,0) (0,0.75,0) "
                          "(0,0,2)\nspace origin: (-10,20.5,3)\n";
  const std::string ras = "space: right-anterior-superior\nspace directions: (0,0.8,0) (-0.8,0,0) "
                          "(0,0,1.5)\nspace origin: (1,2,3)\nkinds: domain domain domain\n";
  const std::string spacings = "spacings: 0.5 0.5 1.25\n";
  const NrrdSeed seeds[] = {
    { "uchar-raw.nrrd", "uchar", Voxels<std::uint8_t>(g, false), "", "raw", "" },
    { "short-raw-lps.nrrd", "short", Voxels<std::int16_t>(g, true), "", "raw", lps },
    { "ushort-raw-spacings.nrrd", "unsigned short", Voxels<std::uint16_t>(g, false), "", "raw",
      spacings },
    { "int-raw-ras.nrrd", "int", Voxels<std::int32_t>(g, true), "", "raw", ras },
    { "float-raw.nrrd", "float", Voxels<float>(g, true), "", "raw", spacings },
    { "double-raw-lps.nrrd", "double", Voxels<double>(g, true), "", "raw", lps },
    { "short-gzip-lps.nrrd", "short", Voxels<std::int16_t>(g, true), "", "gzip", lps },
    { "float-gzip.nrrd", "float", Voxels<float>(g, true), "", "gzip", "" },
    { "short-ascii-ras.nrrd", "short", {}, AsciiVoxels<std::int16_t>(g, true), "ascii", ras },
    { "uchar-ascii.nrrd", "uchar", {}, AsciiVoxels<std::uint8_t>(g, false), "ascii", spacings },
  };
  for (const auto& seed : seeds)
    WriteNrrd(dir, seed, g);
  return static_cast<int>(std::size(seeds));
}
