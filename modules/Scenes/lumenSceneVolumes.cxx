#include "lumenSceneVolumes.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <cmath>
#include <cstdint>

vtkSmartPointer<vtkImageData> lumen::scenes::MakeVolume(const std::array<int, 3>& dims,
  const Vec3& spacing, const Vec3& origin, int type,
  const std::function<double(int, int, int)>& value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetSpacing(spacing.data());
  image->SetOrigin(origin.data());
  image->AllocateScalars(type, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  vtkIdType n = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        scalars->SetComponent(n++, 0, value(i, j, k));
      }
    }
  }
  scalars->Modified();
  return image;
}

vtkSmartPointer<vtkImageData> lumen::scenes::MakeVolume(const std::array<int, 3>& dims,
  const Vec3& spacing, int type, const std::function<double(int, int, int)>& value)
{
  return MakeVolume(dims, spacing, { { 0.0, 0.0, 0.0 } }, type, value);
}

vtkSmartPointer<vtkImageData> lumen::scenes::ConstantVolume(
  const std::array<int, 3>& dims, const Vec3& spacing, const Vec3& origin, int type, double value)
{
  return MakeVolume(dims, spacing, origin, type, [value](int, int, int) { return value; });
}

double lumen::scenes::VoxelDistance(double i, double j, double k, const Vec3& c)
{
  return std::sqrt((i - c[0]) * (i - c[0]) + (j - c[1]) * (j - c[1]) + (k - c[2]) * (k - c[2]));
}

vtkSmartPointer<vtkImageData> lumen::scenes::SteepShellVolume()
{
  return MakeVolume({ { 64, 64, 64 } }, { { 0.5, 0.5, 0.5 } }, { { 0, 0, 0 } }, VTK_FLOAT,
    [](int i, int j, int k)
    {
      const double x = 0.5 * (i - 31.5), y = 0.5 * (j - 31.5), z = 0.5 * (k - 31.5);
      return 10.0 * std::sqrt(x * x + y * y + z * z);
    });
}

double lumen::scenes::Hash01(int i, int j, int k, int salt)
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
