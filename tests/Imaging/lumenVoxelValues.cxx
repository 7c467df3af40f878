#include "lumenVoxelValues.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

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
