#include "lumenFuzzSeedFiles.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataWriter.h>

#include <iterator>
#include <stdexcept>

namespace
{
struct VTISeed
{
  const char* Name;
  int ScalarType;
  int Mode; // vtkXMLWriterBase::Ascii, Binary (base64 inline) or Appended
  bool EncodeAppended;
  int Compressor; // vtkXMLWriterBase::NONE, ZLIB, LZ4, LZMA
  bool Geometry;  // spacing, origin and a rotated direction
  bool HeaderUInt32;
};

void WriteVTI(const std::string& dir, const VTISeed& seed)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(6, 5, 4);
  image->AllocateScalars(seed.ScalarType, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  scalars->SetName("values");
  const double shift = scalars->GetDataTypeMin() < 0 ? 20 : 0;
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
    scalars->SetTuple1(i, static_cast<double>((i * 7) % 60) - shift);
  if (seed.Geometry)
  {
    image->SetSpacing(0.5, 0.75, 2.0);
    image->SetOrigin(-10, 20.5, 3);
    const double rotation[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 };
    image->SetDirectionMatrix(rotation);
  }
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName((dir + "/" + seed.Name).c_str());
  writer->SetDataMode(seed.Mode);
  writer->SetEncodeAppendedData(seed.EncodeAppended);
  writer->SetCompressorType(seed.Compressor);
  if (seed.Compressor != vtkXMLWriterBase::NONE)
    writer->SetBlockSize(128); // several compressed blocks
  if (seed.HeaderUInt32)
    writer->SetHeaderTypeToUInt32();
  if (writer->Write() != 1)
    throw std::runtime_error(std::string(seed.Name) + ": vtkXMLImageDataWriter failed");
}
}

int lumen::fuzz::WriteVTISeeds(const std::string& dir)
{
  using W = vtkXMLWriterBase;
  const VTISeed seeds[] = {
    { "uchar-ascii.vti", VTK_UNSIGNED_CHAR, W::Ascii, false, W::NONE, false, false },
    { "short-ascii-direction.vti", VTK_SHORT, W::Ascii, false, W::NONE, true, false },
    { "short-base64.vti", VTK_SHORT, W::Binary, false, W::NONE, true, false },
    { "float-base64-uint32.vti", VTK_FLOAT, W::Binary, false, W::NONE, false, true },
    { "ushort-base64-zlib.vti", VTK_UNSIGNED_SHORT, W::Binary, false, W::ZLIB, true, false },
    { "float-appended-raw.vti", VTK_FLOAT, W::Appended, false, W::NONE, true, false },
    { "double-appended-base64.vti", VTK_DOUBLE, W::Appended, true, W::NONE, false, false },
    { "int-appended-zlib.vti", VTK_INT, W::Appended, false, W::ZLIB, true, false },
    { "short-appended-zlib-uint32.vti", VTK_SHORT, W::Appended, false, W::ZLIB, false, true },
    { "char-appended-lz4.vti", VTK_SIGNED_CHAR, W::Appended, false, W::LZ4, false, false },
    { "uint-appended-lzma.vti", VTK_UNSIGNED_INT, W::Appended, false, W::LZMA, true, false },
  };
  for (const auto& seed : seeds)
    WriteVTI(dir, seed);
  return static_cast<int>(std::size(seeds));
}
