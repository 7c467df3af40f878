#include "lumenSyntheticVolumes.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

vtkSmartPointer<vtkImageData> lumen::test::MakeVolume(const std::array<int, 3>& dims,
  const std::array<double, 3>& spacing, int type, const std::function<double(int, int, int)>& value,
  const std::array<double, 3>& origin)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->SetOrigin(origin[0], origin[1], origin[2]);
  image->AllocateScalars(type, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        scalars->SetTuple1(id++, value(i, j, k));
  return image;
}

std::vector<double> lumen::test::Values(vtkImageData* image)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  std::vector<double> v(static_cast<std::size_t>(scalars->GetNumberOfTuples()));
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = scalars->GetTuple1(static_cast<vtkIdType>(i));
  return v;
}

std::vector<std::uint8_t> lumen::test::Foreground(vtkImageData* image)
{
  const std::vector<double> v = Values(image);
  std::vector<std::uint8_t> m(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    m[i] = v[i] != 0.0;
  return m;
}

double lumen::test::Hash01(int i, int j, int k, int salt)
{
  std::uint64_t h = 1469598103934665603ull;
  for (int v : { i, j, k, salt })
  {
    h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(v));
    h *= 1099511628211ull;
    h ^= h >> 29;
  }
  return static_cast<double>(h >> 11) / 9007199254740992.0;
}
