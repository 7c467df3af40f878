#include "lumenVolumeFileWriter.h"

#include "lumenError.h"
#include "lumenVTKMessageCapture.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataWriter.h>

#include <fstream>
#include <iomanip>
#include <sstream>

namespace
{
bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

const char* MetaType(int vtkType)
{
  switch (vtkType)
  {
    case VTK_SIGNED_CHAR:
    case VTK_CHAR:
      return "MET_CHAR";
    case VTK_UNSIGNED_CHAR:
      return "MET_UCHAR";
    case VTK_SHORT:
      return "MET_SHORT";
    case VTK_UNSIGNED_SHORT:
      return "MET_USHORT";
    case VTK_INT:
      return "MET_INT";
    case VTK_UNSIGNED_INT:
      return "MET_UINT";
    case VTK_FLOAT:
      return "MET_FLOAT";
    case VTK_DOUBLE:
      return "MET_DOUBLE";
    default:
      return nullptr;
  }
}

void WriteMetaImage(vtkImageData* image, const std::string& path)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const char* type = scalars ? MetaType(scalars->GetDataType()) : nullptr;
  if (!type || scalars->GetNumberOfComponents() != 1)
    throw lumen::Error(path + ": only single-component integer or float volumes can be written");
  int dims[3];
  image->GetDimensions(dims);
  const double* spacing = image->GetSpacing();
  const double* origin = image->GetOrigin();
  vtkMatrix3x3* d = image->GetDirectionMatrix();
  std::ostringstream header;
  header << std::setprecision(17);
  header << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
         << "CompressedData = False\nTransformMatrix =";
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      header << " " << d->GetElement(r, c);
  header << "\nOffset = " << origin[0] << " " << origin[1] << " " << origin[2]
         << "\nCenterOfRotation = 0 0 0\nAnatomicalOrientation = ???\nElementSpacing = "
         << spacing[0] << " " << spacing[1] << " " << spacing[2] << "\nDimSize = " << dims[0] << " "
         << dims[1] << " " << dims[2] << "\nElementType = " << type
         << "\nElementDataFile = LOCAL\n";
  std::ofstream out(path, std::ios::binary);
  if (!out)
    throw lumen::Error(path + ": cannot be opened for writing");
  const std::string text = header.str();
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  const std::streamsize bytes =
    static_cast<std::streamsize>(scalars->GetNumberOfValues()) * scalars->GetDataTypeSize();
  out.write(static_cast<const char*>(scalars->GetVoidPointer(0)), bytes);
  if (!out)
    throw lumen::Error(path + ": write failed");
}
}

void lumen::WriteVolumeFile(vtkImageData* image, const std::string& path)
{
  if (EndsWith(path, ".mha") || EndsWith(path, ".MHA"))
  {
    WriteMetaImage(image, path);
    return;
  }
  if (EndsWith(path, ".vti") || EndsWith(path, ".VTI"))
  {
    VTKMessageCapture capture;
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(path.c_str());
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToZLib();
    const int ok = writer->Write();
    capture.ThrowIfError(path);
    if (!ok)
      throw lumen::Error(path + ": write failed");
    return;
  }
  throw lumen::Error(path + ": unknown output format (expected .mha or .vti)");
}
