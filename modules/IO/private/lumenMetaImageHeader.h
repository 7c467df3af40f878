#ifndef lumenMetaImageHeader_h
#define lumenMetaImageHeader_h

#include <vtkSmartPointer.h>

#include <cstdint>
#include <map>
#include <string>

class vtkImageData;

namespace lumen
{
/** A MetaImage header as MetaIO will read it, once CheckMetaImageHeader accepted it. */
struct MetaImageHeader
{
  std::map<std::string, std::string> Fields; // key -> value, as MetaIO matches them (case kept)
  int NDims = 0;
  std::int64_t Dims[3] = { 1, 1, 1 };
  std::string ElementType;
  int TypeSize = 0;
  std::uint64_t DataOffset = 0; // the byte after the ElementDataFile line
  double Spacing[3] = { 1, 1, 1 };
};

/**
 * Parses a .mha/.mhd header the way MetaIO does (Key = Value lines up to ElementDataFile, keys
 * case-sensitive, fields that depend on NDims after it) within MaxTextHeaderBytes and refuses,
 * in one lumen::Error naming the file, what VTK 9.1's vtkMetaImageReader crashes on, loops on,
 * over-allocates on or reads as silently wrong data: binary or over-long header lines, a
 * missing NDims, DimSize or ElementType, NDims outside 1..3, numbers MetaIO cannot read (nan
 * included), sizes below 1 or a product over the memory limit, 64-bit integer or unknown
 * element types, more than one channel, data shorter than promised (LOCAL, a data file, each
 * LIST slice; ASCII data counted), missing LIST slices, file-name patterns, and compressed data
 * that does not decompress to exactly the promised size (checked under a cap).
 */
MetaImageHeader CheckMetaImageHeader(const std::string& path);

/**
 * CheckMetaImageHeader, then vtkMetaImageReader, then what the reader drops or gets wrong:
 * TransformMatrix (Rotation, Orientation) as the direction, the header's spacing with its sign
 * (VTK takes its absolute value), and MET_LONG/MET_ULONG voxels as the 4-byte integers MetaIO
 * reads (MET_ValueTypeSize is 4; VTK allocates 8-byte longs and would show pairs of values).
 */
vtkSmartPointer<vtkImageData> ReadMetaImage(const std::string& path);
}

#endif
