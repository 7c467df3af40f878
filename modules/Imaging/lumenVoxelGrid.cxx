#include "lumenVoxelGrid.h"

#include "lumenError.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>
#include <vtkType.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

lumen::VoxelGrid lumen::GridOf(vtkImageData* image, const std::string& what)
{
  if (!image || !image->GetPointData() || !image->GetPointData()->GetScalars())
  {
    throw Error(what + ": no image");
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (scalars->GetNumberOfComponents() != 1)
  {
    throw Error(what + ": the image has " + std::to_string(scalars->GetNumberOfComponents()) +
      " components; segmentation takes one");
  }
  VoxelGrid grid;
  image->GetDimensions(grid.Dimensions.data());
  const double* spacing = image->GetSpacing();
  for (int a = 0; a < 3; ++a)
  {
    grid.Spacing[a] = std::abs(spacing[a]);
    if (grid.Dimensions[a] < 1 || !(grid.Spacing[a] > 0.0) || !std::isfinite(grid.Spacing[a]))
    {
      throw Error(what + ": the image is empty or has a non-positive spacing");
    }
  }
  if (static_cast<std::size_t>(scalars->GetNumberOfTuples()) != grid.Count())
  {
    throw Error(what + ": the scalars do not fill the image");
  }
  return grid;
}

std::vector<float> lumen::ScalarsAsFloat(vtkImageData* image, const std::string& what)
{
  const VoxelGrid grid = GridOf(image, what);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  std::vector<float> values(grid.Count());
  const void* data = scalars->GetVoidPointer(0);
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro({
      const VTK_TT* in = static_cast<const VTK_TT*>(data);
      for (std::size_t i = 0; i < values.size(); ++i)
      {
        values[i] = static_cast<float>(in[i]);
      }
    });
    default:
      throw Error(what + ": unsupported scalar type " + scalars->GetDataTypeAsString());
  }
  return values;
}

std::vector<std::uint8_t> lumen::MaskOf(vtkImageData* labels, int label, const std::string& what)
{
  const VoxelGrid grid = GridOf(labels, what);
  vtkDataArray* scalars = labels->GetPointData()->GetScalars();
  const int type = scalars->GetDataType();
  if (type == VTK_FLOAT || type == VTK_DOUBLE)
  {
    throw Error(
      what + ": a label map must have integer voxels, not " + scalars->GetDataTypeAsString());
  }
  std::vector<std::uint8_t> mask(grid.Count());
  const void* data = scalars->GetVoidPointer(0);
  switch (type)
  {
    vtkTemplateMacro({
      const VTK_TT* in = static_cast<const VTK_TT*>(data);
      for (std::size_t i = 0; i < mask.size(); ++i)
      {
        const double v = static_cast<double>(in[i]);
        mask[i] = label < 0 ? (v != 0.0) : (v == label);
      }
    });
    default:
      throw Error(what + ": unsupported scalar type " + scalars->GetDataTypeAsString());
  }
  return mask;
}

void lumen::RequireLabel(int label, int highest, const std::string& what)
{
  if (label < 1 || label > highest)
  {
    throw Error(
      what + " " + std::to_string(label) + " is not in [1, " + std::to_string(highest) + "]");
  }
}

void lumen::RequireSameGrid(vtkImageData* a, vtkImageData* b, const std::string& what)
{
  const VoxelGrid ga = GridOf(a, what);
  const VoxelGrid gb = GridOf(b, what);
  bool same = ga.Dimensions == gb.Dimensions;
  for (int i = 0; i < 3 && same; ++i)
  {
    same = std::abs(ga.Spacing[i] - gb.Spacing[i]) <= 1e-6 * std::max(1.0, ga.Spacing[i]);
  }
  if (!same)
  {
    std::ostringstream s;
    s << what << ": the grids differ (" << gb.Dimensions[0] << "x" << gb.Dimensions[1] << "x"
      << gb.Dimensions[2] << " at " << gb.Spacing[0] << "," << gb.Spacing[1] << "," << gb.Spacing[2]
      << " mm against " << ga.Dimensions[0] << "x" << ga.Dimensions[1] << "x" << ga.Dimensions[2]
      << " at " << ga.Spacing[0] << "," << ga.Spacing[1] << "," << ga.Spacing[2] << " mm)";
    throw Error(s.str());
  }
  const double* oa = a->GetOrigin();
  const double* ob = b->GetOrigin();
  const double tolerance = 1e-3 * std::min({ ga.Spacing[0], ga.Spacing[1], ga.Spacing[2] });
  for (int i = 0; i < 3; ++i)
  {
    if (std::abs(oa[i] - ob[i]) > tolerance)
    {
      std::ostringstream s;
      s << what << ": the origins differ (" << ob[0] << "," << ob[1] << "," << ob[2]
        << " mm against " << oa[0] << "," << oa[1] << "," << oa[2] << " mm)";
      throw Error(s.str());
    }
  }
  for (int e = 0; e < 9; ++e)
  {
    if (std::abs(a->GetDirectionMatrix()->GetData()[e] - b->GetDirectionMatrix()->GetData()[e]) >
      1e-6)
    {
      throw Error(what + ": the direction matrices differ");
    }
  }
}

vtkSmartPointer<vtkImageData> lumen::MakeImageLike(vtkImageData* reference, int vtkType)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(reference->GetExtent());
  image->SetSpacing(reference->GetSpacing());
  image->SetOrigin(reference->GetOrigin());
  image->SetDirectionMatrix(reference->GetDirectionMatrix());
  image->AllocateScalars(vtkType, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  std::memset(scalars->GetVoidPointer(0), 0,
    static_cast<std::size_t>(scalars->GetNumberOfValues()) * scalars->GetDataTypeSize());
  return image;
}

vtkSmartPointer<vtkImageData> lumen::MaskImage(
  vtkImageData* reference, const std::vector<std::uint8_t>& mask)
{
  auto image = MakeImageLike(reference, VTK_UNSIGNED_CHAR);
  std::memcpy(image->GetScalarPointer(), mask.data(), mask.size());
  return image;
}

std::array<int, 3> lumen::SeedIndex(vtkImageData* image, const SeedPoint& seed)
{
  const VoxelGrid grid = GridOf(image, "seed");
  double ijk[3] = { seed.Position[0], seed.Position[1], seed.Position[2] };
  if (seed.World)
  {
    image->TransformPhysicalPointToContinuousIndex(seed.Position.data(), ijk);
    const int* extent = image->GetExtent();
    for (int a = 0; a < 3; ++a)
    {
      ijk[a] -= extent[2 * a];
    }
  }
  std::array<int, 3> index{ { 0, 0, 0 } };
  for (int a = 0; a < 3; ++a)
  {
    if (!std::isfinite(ijk[a]) || std::abs(ijk[a]) > 1e9)
    {
      throw Error("seed: not a finite position");
    }
    index[a] = static_cast<int>(std::lround(ijk[a]));
  }
  if (!grid.Contains(index[0], index[1], index[2]))
  {
    std::ostringstream s;
    s << "seed (" << seed.Position[0] << ", " << seed.Position[1] << ", " << seed.Position[2]
      << (seed.World ? " mm" : "") << ") lies outside the image (voxel " << index[0] << ", "
      << index[1] << ", " << index[2] << " of " << grid.Dimensions[0] << "x" << grid.Dimensions[1]
      << "x" << grid.Dimensions[2] << ")";
    throw Error(s.str());
  }
  return index;
}
