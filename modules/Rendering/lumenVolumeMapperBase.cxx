#include "lumenVolumeMapperBase.h"

#include "lumenClassifier.h"
#include "lumenLabelField.h"
#include "lumenSceneLights.h"
#include "lumenSegmentClasses.h"
#include "lumenVolumeGrid.h"

#include <vtkContourValues.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <string>

struct lumenVolumeMapperBase::Internals
{
  // The volume as float voxels, rebuilt when the input or its scalars change.
  std::vector<float> Voxels;
  vtkImageData* VoxelSource = nullptr;
  vtkMTimeType VoxelTime = 0;
  unsigned long VoxelVersion = 0;
  double Range[2] = { 0, 0 };
  bool IntegerData = false;
  int Dims[3] = { 0, 0, 0 };

  // The property's tables over that range.
  lumen::Classifier Tables;
  vtkVolumeProperty* TableProperty = nullptr;
  vtkMTimeType TableTime = 0;
  double TableRange[2] = { 0, 0 };
  unsigned long TableVersion = 0;

  // The label map, its segments and the field the core reads.
  lumen::SegmentClasses Labels;
};

lumenVolumeMapperBase::lumenVolumeMapperBase()
  : Impl(new Internals)
{
}

lumenVolumeMapperBase::~lumenVolumeMapperBase() = default;

void lumenVolumeMapperBase::SetGradientMode(lumen::GradientMode mode)
{
  if (this->GradientMode != mode)
  {
    this->GradientMode = mode;
    this->Modified();
  }
}

void lumenVolumeMapperBase::SetLabelMap(vtkImageData* labels)
{
  if (this->Impl->Labels.SetLabelMap(labels))
  {
    this->Modified();
  }
}

vtkImageData* lumenVolumeMapperBase::GetLabelMap()
{
  return this->Impl->Labels.GetLabelMap();
}

void lumenVolumeMapperBase::SetSegments(const lumen::SegmentTable& table)
{
  this->Impl->Labels.SetSegments(table);
  this->Modified();
}

const lumen::SegmentTable& lumenVolumeMapperBase::GetSegments() const
{
  return this->Impl->Labels.GetSegments();
}

lumen::SegmentClasses& lumenVolumeMapperBase::GetLabels()
{
  return this->Impl->Labels;
}

void lumenVolumeMapperBase::ApplyOptions(const lumen::MapperOptions& options)
{
  if (options.SampleDistance)
  {
    this->SetSampleDistance(*options.SampleDistance);
  }
  this->SetCubicInterpolation(options.Sampling == lumen::Interpolation::Cubic);
  this->SetPreClassification(options.ClassificationMode == lumen::Classification::Pre);
  this->SetPreIntegration(options.PreIntegration);
  this->SetGradientMode(options.Gradient);
  this->ApplyMapperOptions(options);
}

namespace
{
// VTK's blend modes and Lumen's, one pair a row: both translations read this table.
struct BlendPair
{
  int VTK;
  lumen::BlendMode Lumen;
};
constexpr BlendPair BlendPairs[] = {
  { vtkVolumeMapper::COMPOSITE_BLEND, lumen::BlendMode::Composite },
  { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, lumen::BlendMode::MaximumIntensity },
  { vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, lumen::BlendMode::MinimumIntensity },
  { vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, lumen::BlendMode::AverageIntensity },
  { vtkVolumeMapper::ADDITIVE_BLEND, lumen::BlendMode::Additive },
  { vtkVolumeMapper::ISOSURFACE_BLEND, lumen::BlendMode::IsoSurface },
};
}

bool lumenVolumeMapperBase::ToBlendMode(int vtkBlend, lumen::BlendMode& mode)
{
  for (const auto& pair : BlendPairs)
  {
    if (pair.VTK == vtkBlend)
    {
      mode = pair.Lumen;
      return true;
    }
  }
  return false;
}

int lumenVolumeMapperBase::ToVTKBlendMode(lumen::BlendMode mode)
{
  for (const auto& pair : BlendPairs)
  {
    if (pair.Lumen == mode)
    {
      return pair.VTK;
    }
  }
  return COMPOSITE_BLEND;
}

namespace
{
bool Emission(lumen::BlendMode blend)
{
  return blend == lumen::BlendMode::Composite || blend == lumen::BlendMode::Additive;
}

// "composite", "composite or additive", "composite, additive or mip".
std::string BlendList(const std::set<lumen::BlendMode>& blends)
{
  std::string list;
  size_t i = 0;
  for (lumen::BlendMode b : blends)
  {
    list += (i == 0 ? "" : i + 1 == blends.size() ? " or " : ", ");
    list += lumen::ToString(b);
    ++i;
  }
  return list;
}
}

bool lumenVolumeMapperBase::CheckRequest(vtkVolumeProperty* property, lumen::BlendMode& blend)
{
  const lumen::RenderingCapabilities c = this->GetCapabilities();
  const bool named = ToBlendMode(this->BlendMode, blend);
  if (!named || !c.Blends.count(blend))
  {
    vtkErrorMacro(<< this->GetClassName() << " has no blend mode "
                  << (named ? lumen::ToString(blend) : std::to_string(this->BlendMode)));
    return false;
  }
  const bool twoD = property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D;
  const bool labelled = this->Impl->Labels.GetLabelMap() != nullptr;
  const char* problem = nullptr;
  if (twoD && !c.TransferFunction2D)
  {
    problem = "does not implement 2D transfer functions";
  }
  else if (this->CubicInterpolation && !c.Interpolations.count(lumen::Interpolation::Cubic))
  {
    problem = "does not implement cubic interpolation";
  }
  else if (this->PreClassification && !c.Classifications.count(lumen::Classification::Pre))
  {
    problem = "does not implement pre-classification";
  }
  else if (this->PreIntegration && !c.PreIntegration)
  {
    problem = "does not implement pre-integration";
  }
  else if (!c.Gradients.count(this->GradientMode))
  {
    problem = "does not implement this gradient mode";
  }
  else if (labelled && c.LabelBlends.empty())
  {
    problem = "does not render label maps";
  }
  if (problem)
  {
    vtkErrorMacro(<< this->GetClassName() << " " << problem);
    return false;
  }
  // Combinations the shared core cannot evaluate.
  if (this->PreClassification && twoD)
  {
    problem = "pre-classification classifies voxels by value alone; a 2D transfer function "
              "needs post-classification";
  }
  else if (this->PreClassification && this->CubicInterpolation)
  {
    problem = "pre-classification needs nearest or linear interpolation, not cubic";
  }
  else if (this->PreIntegration && !Emission(blend))
  {
    problem = "pre-integration applies to the composite and additive blends only";
  }
  else if (this->PreIntegration && this->PreClassification)
  {
    problem = "pre-classification and pre-integration exclude each other";
  }
  else if (this->PreIntegration && twoD)
  {
    problem = "pre-integration needs the volume's 1D transfer functions (no 2D table)";
  }
  else if (labelled && this->PreClassification)
  {
    problem = "labels need post-classification";
  }
  else if (labelled && this->PreIntegration)
  {
    problem = "labels do not combine with pre-integration";
  }
  else if (labelled && this->CubicInterpolation)
  {
    problem = "labels need nearest or linear interpolation, not cubic";
  }
  else if (labelled && twoD)
  {
    problem = "labels need the volume's 1D transfer functions (no 2D table)";
  }
  else if (blend == lumen::BlendMode::IsoSurface &&
    property->GetIsoSurfaceValues()->GetNumberOfContours() < 1)
  {
    problem = "the isosurface blend needs an iso-value in the property's IsoSurfaceValues";
  }
  if (problem)
  {
    vtkErrorMacro(<< problem);
    return false;
  }
  if (labelled && !c.LabelBlends.count(blend))
  {
    vtkErrorMacro("labels need the " << BlendList(c.LabelBlends) << " blend");
    return false;
  }
  if (const char* own = this->CheckMapperRequest(property, blend))
  {
    vtkErrorMacro(<< own);
    return false;
  }
  return true;
}

bool lumenVolumeMapperBase::PrepareVolume(vtkVolume* vol, PreparedVolume& volume)
{
  Internals& impl = *this->Impl;
  if (this->GetInputAlgorithm())
  {
    this->GetInputAlgorithm()->Update();
  }
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  if (!input)
  {
    vtkErrorMacro("no input volume (vtkImageData)");
    return false;
  }
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfTuples() == 0)
  {
    vtkErrorMacro("the input volume has no point scalars");
    return false;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(
      "only one-component scalars are supported, not " << scalars->GetNumberOfComponents());
    return false;
  }
  vtkVolumeProperty* property = vol->GetProperty();
  if (!this->CheckRequest(property, volume.Blend))
  {
    return false;
  }

  // Voxels.
  const vtkMTimeType dataTime = std::max(input->GetMTime(), scalars->GetMTime());
  if (impl.VoxelSource != input || impl.VoxelTime != dataTime)
  {
    if (!lumen::ConvertScalars(scalars, impl.Voxels, impl.Range))
    {
      impl.VoxelSource = nullptr;
      vtkErrorMacro("unsupported scalar type " << scalars->GetDataTypeAsString());
      return false;
    }
    impl.IntegerData = scalars->GetDataType() != VTK_FLOAT && scalars->GetDataType() != VTK_DOUBLE;
    input->GetDimensions(impl.Dims);
    impl.VoxelSource = input;
    impl.VoxelTime = dataTime;
    ++impl.VoxelVersion;
  }

  // Classification tables.
  if (impl.TableProperty != property || impl.TableTime != property->GetMTime() ||
    impl.TableRange[0] != impl.Range[0] || impl.TableRange[1] != impl.Range[1])
  {
    impl.Tables.Build(property, impl.Range, impl.IntegerData);
    impl.TableProperty = property;
    impl.TableTime = property->GetMTime();
    impl.TableRange[0] = impl.Range[0];
    impl.TableRange[1] = impl.Range[1];
    ++impl.TableVersion;
  }
  if (this->PreIntegration && impl.Tables.UsesGradientOpacity())
  {
    vtkErrorMacro("pre-integration does not implement gradient opacity (the slab table has no "
                  "gradient axis)");
    return false;
  }

  // Geometry: index (relative to the first voxel of the extent) to world.
  int extent[6];
  input->GetExtent(extent);
  const double* origin = input->GetOrigin();
  const double* spacing = input->GetSpacing();
  vtkMatrix3x3* direction = input->GetDirectionMatrix();
  vtkNew<vtkMatrix4x4> indexToPhysical;
  for (int r = 0; r < 3; ++r)
  {
    double t = origin[r];
    for (int c = 0; c < 3; ++c)
    {
      const double m = direction->GetElement(r, c) * spacing[c];
      indexToPhysical->SetElement(r, c, m);
      t += m * extent[2 * c];
    }
    indexToPhysical->SetElement(r, 3, t);
  }
  vtkNew<vtkMatrix4x4> indexToWorld;
  vtkMatrix4x4::Multiply4x4(vol->GetMatrix(), indexToPhysical, indexToWorld);
  double jacobian[3][3], inverse[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      jacobian[r][c] = indexToWorld->GetElement(r, c);
    }
  }
  if (!(std::abs(vtkMath::Determinant3x3(jacobian)) > 0.0))
  {
    vtkErrorMacro("the volume's index-to-world matrix is singular (zero spacing or scale)");
    return false;
  }
  vtkMath::Invert3x3(jacobian, inverse);
  vtkNew<vtkMatrix4x4> worldToIndex;
  vtkMatrix4x4::Invert(indexToWorld, worldToIndex);
  std::copy(indexToWorld->GetData(), indexToWorld->GetData() + 16, volume.IndexToWorld);
  std::copy(worldToIndex->GetData(), worldToIndex->GetData() + 16, volume.WorldToIndex);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      volume.GradientToWorld[r][c] = inverse[c][r];
    }
  }

  volume.Input = input;
  volume.Property = property;
  volume.Sampling = this->CubicInterpolation                        ? lumen::Interpolation::Cubic
    : property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION ? lumen::Interpolation::Nearest
                                                                    : lumen::Interpolation::Linear;
  volume.Voxels = &impl.Voxels;
  std::copy(impl.Dims, impl.Dims + 3, volume.Dims);
  volume.Range[0] = impl.Range[0];
  volume.Range[1] = impl.Range[1];
  volume.IntegerData = impl.IntegerData;
  volume.VoxelTime = impl.VoxelTime;
  volume.VoxelVersion = impl.VoxelVersion;
  volume.Tables = &impl.Tables;
  volume.TableVersion = impl.TableVersion;
  volume.Labelled = impl.Labels.GetLabelMap() != nullptr;
  return true;
}

bool lumenVolumeMapperBase::PrepareLabels(
  const PreparedVolume& volume, bool shade, double sampleDistance)
{
  const std::string error = this->Impl->Labels.Prepare(volume.Dims, *volume.Tables, shade,
    volume.Range, volume.IntegerData, volume.VoxelTime, sampleDistance,
    this->NearestLabels ? lumen::LabelField::Lookup::Nearest : lumen::LabelField::Lookup::Smooth);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return false;
  }
  return true;
}

void lumenVolumeMapperBase::GatherLights(
  vtkRenderer* ren, std::size_t maximum, std::vector<lumen::ShadingLight>& lights)
{
  const std::size_t on = lumen::CollectLights(ren, maximum, lights);
  if (on > lights.size())
  {
    vtkWarningMacro(
      "the renderer has " << on << " lights on; only the first " << lights.size() << " shade");
  }
}

void lumenVolumeMapperBase::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "CubicInterpolation: " << this->CubicInterpolation << "\n";
  os << indent << "PreClassification: " << this->PreClassification << "\n";
  os << indent << "PreIntegration: " << this->PreIntegration << "\n";
  os << indent << "PreIntegrationTableSize: " << this->PreIntegrationTableSize << "\n";
  os << indent << "GradientMode: " << lumen::ToString(this->GradientMode) << "\n";
  os << indent << "LabelMap: " << this->Impl->Labels.GetLabelMap() << " ("
     << this->Impl->Labels.GetSegments().Segments.size() << " segments)\n";
  os << indent << "NearestLabels: " << this->NearestLabels << "\n";
}
