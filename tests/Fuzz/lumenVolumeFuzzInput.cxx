#include "lumenVolumeFuzzInput.h"

#include "lumenFuzzSupport.h"
#include "lumenVolumeLoader.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
[[noreturn]] void Violated(const std::string& path, const char* what)
{
  std::fprintf(stderr,
    "lumen fuzz: LoadVolumeFile(%s) returned a volume that breaks its contract: %s\n", path.c_str(),
    what);
  std::abort();
}

void CheckContract(const std::string& path, vtkImageData* image)
{
  if (!image)
    Violated(path, "no image");
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
    Violated(path, "a dimension below 1");
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
    Violated(path, "no scalars");
  if (scalars->GetNumberOfComponents() != 1)
    Violated(path, "more than one component");
  const double points = static_cast<double>(dims[0]) * dims[1] * static_cast<double>(dims[2]);
  if (static_cast<double>(scalars->GetNumberOfTuples()) != points)
    Violated(path, "the scalars do not have one value per point");
  const double* spacing = image->GetSpacing();
  const double* origin = image->GetOrigin();
  for (int i = 0; i < 3; ++i)
  {
    if (!std::isfinite(spacing[i]) || !(spacing[i] > 0))
      Violated(path, "a spacing that is not finite and positive");
    if (!std::isfinite(origin[i]))
      Violated(path, "a non-finite origin");
  }
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(direction->GetElement(r, c)))
        Violated(path, "a non-finite direction");
  if (!(std::abs(direction->Determinant()) > 1e-6))
    Violated(path, "a singular direction");
}

void Read(const std::string& path)
{
  lumen::fuzz::Guarded([&] { CheckContract(path, lumen::LoadVolumeFile(path).Image); });
  lumen::fuzz::RemoveInput(path);
}
}

void lumen::fuzz::ReadVolumeInput(
  const std::uint8_t* data, std::size_t size, const std::string& name)
{
  Initialize();
  Read(WriteInput(data, size, name));
}

void lumen::fuzz::ReadGzipVolumeInput(
  const std::uint8_t* data, std::size_t size, const std::string& name)
{
  Initialize();
  Read(WriteGzipInput(data, size, name));
}
