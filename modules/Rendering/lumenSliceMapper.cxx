#include "lumenSliceMapper.h"

#include "lumenClassifier.h"
#include "lumenPreIntegration.h"
#include "lumenSceneDepth.h"
#include "lumenSceneLights.h"
#include "lumenSegmentClasses.h"
#include "lumenSliceGeometry.h"
#include "lumenSliceLabels.h"
#include "lumenSliceTextures.h"
#include "lumenVolumeGrid.h"

#include "lumenSliceClassify.h"
#include "lumenSliceFS.h"
#include "lumenSliceLabelClassify.h"
#include "lumenSliceResolveFS.h"
#include "lumenSliceVS.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLBufferObject.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkSMPTools.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

vtkStandardNewMacro(lumenSliceMapper)

namespace
{
enum class Blend
{
  Composite,
  Additive,
  Maximum,
  Minimum,
  Average
};

// A texture list and what it was made from.
struct Resident
{
  lumen::TextureList Textures;
  std::string Key;
};

std::string Key(std::initializer_list<double> parts)
{
  std::ostringstream s;
  s.precision(17);
  for (double p : parts)
  {
    s << p << '/';
  }
  return s.str();
}

// A fragment shader's source with the shared classification code, the segment classification
// and the defines put in.
std::string WithClassify(const char* shader, const std::string& defines)
{
  std::string source = shader;
  for (const auto& [marker, text] :
    { std::pair<std::string, std::string>("//LUMEN::Defines", defines),
      std::pair<std::string, std::string>("//LUMEN::Classify", lumenSliceClassify),
      std::pair<std::string, std::string>("//LUMEN::Labels", lumenSliceLabelClassify) })
  {
    const size_t at = source.find(marker);
    if (at != std::string::npos)
    {
      source.replace(at, marker.size(), text);
    }
  }
  return source;
}

// Column-major float[9] of a row-major 3x3, as glUniformMatrix3fv takes it untransposed.
void ColumnMajor(const double m[3][3], float out[9])
{
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[3 * c + r] = static_cast<float>(m[r][c]);
    }
  }
}
}

struct lumenSliceMapper::Internals
{
  // CPU side.
  std::vector<float> Voxels;
  vtkImageData* VoxelSource = nullptr;
  vtkMTimeType VoxelTime = 0;
  double DataVersion = 0;
  double Range[2] = { 0, 0 };
  bool IntegerData = false;
  int Dims[3] = { 0, 0, 0 };

  std::vector<float> Lattice;
  std::string LatticeKey;
  std::vector<float> PreClassified;
  std::string PreClassifiedKey;

  lumen::Classifier Tables;
  vtkVolumeProperty* TableProperty = nullptr;
  vtkMTimeType TableTime = 0;
  double TableRange[2] = { 0, 0 };
  double TableVersion = 0;
  lumen::PreIntegrationTable PreIntegrated;
  std::string PreIntegratedKey;
  lumen::SegmentClasses Labels;

  // GPU side.
  vtkOpenGLRenderWindow* Context = nullptr;
  Resident Bricks, BricksPre;
  Resident Stacks[3], StacksPre[3];
  vtkNew<vtkTextureObject> Table;
  std::string TableKey;
  int TableWidth = 0, TableEntries = 0;
  vtkNew<vtkTextureObject> GradientTable;
  std::string GradientKey;
  int GradientWidth = 0, GradientEntries = 0;
  vtkNew<vtkTextureObject> PreTable;
  std::string PreTableKey;
  lumen::SliceLabels LabelTextures;
  vtkNew<vtkTextureObject> Depth;
  bool DepthCleared = false; // Depth holds 1 everywhere (no geometry was read into it)
  vtkNew<vtkTextureObject> Target;
  vtkNew<vtkOpenGLFramebufferObject> Framebuffer;
  vtkNew<vtkOpenGLBufferObject> Vertices;
  vtkNew<vtkOpenGLVertexArrayObject> Layout;
  vtkShaderProgram* LayoutProgram = nullptr;
  std::unique_ptr<vtkOpenGLQuadHelper> Resolve;
  std::map<std::string, std::string> FragmentSources; // by the defines they were made with
  std::vector<float> DepthPixels;

  int LastSlices = 0;
  int LastBricks = 0;
  int LastAxis = -1;

  void ReleaseTextures(vtkWindow* window)
  {
    for (Resident* r : { &this->Bricks, &this->BricksPre, &this->Stacks[0], &this->Stacks[1],
           &this->Stacks[2], &this->StacksPre[0], &this->StacksPre[1], &this->StacksPre[2] })
    {
      for (auto& t : r->Textures)
      {
        t->ReleaseGraphicsResources(window);
      }
      r->Textures.clear();
      r->Key.clear();
    }
  }
};

lumenSliceMapper::lumenSliceMapper()
  : Impl(new Internals)
{
}

lumenSliceMapper::~lumenSliceMapper() = default;

int lumenSliceMapper::GetLastSliceCount() const
{
  return this->Impl->LastSlices;
}

int lumenSliceMapper::GetLastBrickCount() const
{
  return this->Impl->LastBricks;
}

int lumenSliceMapper::GetLastStackAxis() const
{
  return this->Impl->LastAxis;
}

void lumenSliceMapper::SetLabelMap(vtkImageData* labels)
{
  if (this->Impl->Labels.SetLabelMap(labels))
  {
    this->Modified();
  }
}

vtkImageData* lumenSliceMapper::GetLabelMap()
{
  return this->Impl->Labels.GetLabelMap();
}

void lumenSliceMapper::SetSegments(const lumen::SegmentTable& table)
{
  this->Impl->Labels.SetSegments(table);
  this->Modified();
}

const lumen::SegmentTable& lumenSliceMapper::GetSegments() const
{
  return this->Impl->Labels.GetSegments();
}

void lumenSliceMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SliceMode: " << (this->SliceMode == SLICES_2D ? "2D" : "3D") << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "NumberOfSlices: " << this->NumberOfSlices << "\n";
  os << indent << "OpacityCorrection: " << this->OpacityCorrection << "\n";
  os << indent << "PreClassification: " << this->PreClassification << "\n";
  os << indent << "PreIntegration: " << this->PreIntegration << "\n";
  os << indent << "PreIntegrationTableSize: " << this->PreIntegrationTableSize << "\n";
  os << indent
     << "GradientMode: " << (this->GradientMode == CENTRAL_DIFFERENCES ? "central" : "forward")
     << "\n";
  os << indent << "MaximumTextureMemory: " << this->MaximumTextureMemory << " MiB\n";
  os << indent << "LabelMap: " << this->Impl->Labels.GetLabelMap() << " ("
     << this->Impl->Labels.GetSegments().Segments.size() << " segments)\n";
  os << indent << "NearestLabels: " << this->NearestLabels << "\n";
}

void lumenSliceMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& impl = *this->Impl;
  impl.LastSlices = 0;
  impl.LastBricks = 0;
  impl.LastAxis = -1;
  auto* context = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!context)
  {
    vtkErrorMacro("lumenSliceMapper needs an OpenGL render window");
    return;
  }
  if (impl.Context && impl.Context != context)
  {
    this->ReleaseGraphicsResources(impl.Context);
  }
  impl.Context = context;
  if (!vtkTextureObject::IsSupported(context, true, false, false))
  {
    vtkErrorMacro("this OpenGL context has no float textures, which lumenSliceMapper needs");
    return;
  }

  // Input and settings.
  if (this->GetInputAlgorithm())
  {
    this->GetInputAlgorithm()->Update();
  }
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  vtkDataArray* scalars = input ? input->GetPointData()->GetScalars() : nullptr;
  if (!input || !scalars || scalars->GetNumberOfTuples() == 0)
  {
    vtkErrorMacro("no input volume with point scalars");
    return;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(
      "only one-component scalars are supported, not " << scalars->GetNumberOfComponents());
    return;
  }
  Blend blend;
  switch (this->BlendMode)
  {
    case COMPOSITE_BLEND:
      blend = Blend::Composite;
      break;
    case ADDITIVE_BLEND:
      blend = Blend::Additive;
      break;
    case MAXIMUM_INTENSITY_BLEND:
      blend = Blend::Maximum;
      break;
    case MINIMUM_INTENSITY_BLEND:
      blend = Blend::Minimum;
      break;
    case AVERAGE_INTENSITY_BLEND:
      blend = Blend::Average;
      break;
    default:
      vtkErrorMacro("lumenSliceMapper has no blend mode " << this->BlendMode
                                                          << " (blending cannot find a first hit)");
      return;
  }
  const bool emission = blend == Blend::Composite || blend == Blend::Additive;
  vtkVolumeProperty* property = vol->GetProperty();
  if (property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D)
  {
    vtkErrorMacro("lumenSliceMapper does not implement 2D transfer functions");
    return;
  }
  if ((this->PreClassification || this->PreIntegration) && !emission)
  {
    vtkErrorMacro(<< (this->PreIntegration ? "pre-integration" : "pre-classification")
                  << " applies to the composite and additive blends only");
    return;
  }
  if (this->PreClassification && this->PreIntegration)
  {
    vtkErrorMacro("pre-classification and pre-integration exclude each other");
    return;
  }
  const bool labelled = impl.Labels.GetLabelMap() != nullptr;
  if (labelled && !emission)
  {
    vtkErrorMacro("labels need the composite or additive blend");
    return;
  }
  if (labelled && (this->PreClassification || this->PreIntegration))
  {
    vtkErrorMacro("labels need post-classification without pre-integration");
    return;
  }
  if (this->PreIntegration && !this->OpacityCorrection)
  {
    vtkErrorMacro("pre-integration integrates over the true slab length; it needs opacity "
                  "correction on");
    return;
  }

  // Voxels.
  const vtkMTimeType dataTime = std::max(input->GetMTime(), scalars->GetMTime());
  if (impl.VoxelSource != input || impl.VoxelTime != dataTime)
  {
    if (!lumen::ConvertScalars(scalars, impl.Voxels, impl.Range))
    {
      vtkErrorMacro("unsupported scalar type " << scalars->GetDataTypeAsString());
      return;
    }
    impl.IntegerData = scalars->GetDataType() != VTK_FLOAT && scalars->GetDataType() != VTK_DOUBLE;
    input->GetDimensions(impl.Dims);
    impl.VoxelSource = input;
    impl.VoxelTime = dataTime;
    impl.DataVersion += 1;
  }

  // Classification tables of the shared core.
  if (impl.TableProperty != property || impl.TableTime != property->GetMTime() ||
    impl.TableRange[0] != impl.Range[0] || impl.TableRange[1] != impl.Range[1])
  {
    impl.Tables.Build(property, impl.Range, impl.IntegerData);
    impl.TableProperty = property;
    impl.TableTime = property->GetMTime();
    impl.TableRange[0] = impl.Range[0];
    impl.TableRange[1] = impl.Range[1];
    impl.TableVersion += 1;
  }
  // Without labels the property says what needs the gradient; with labels, the visible classes.
  bool shade = emission && property->GetShade() != 0;
  bool gradientOpacity = emission && impl.Tables.UsesGradientOpacity();
  if (labelled)
  {
    const std::string error = impl.Labels.Prepare(impl.Dims, impl.Tables, shade, impl.Range,
      impl.IntegerData, impl.VoxelTime, 0.0,
      this->NearestLabels ? lumen::LabelField::Lookup::Nearest : lumen::LabelField::Lookup::Smooth);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return;
    }
  }
  const bool gradient = labelled ? impl.Labels.GetField().AnyGradient : (shade || gradientOpacity);
  if (this->PreIntegration && gradientOpacity)
  {
    vtkErrorMacro("pre-integration does not implement gradient opacity (the slab table has no "
                  "gradient axis)");
    return;
  }

  // Index (relative to the extent's first voxel) to world.
  int extent[6];
  input->GetExtent(extent);
  vtkNew<vtkMatrix4x4> shift;
  for (int a = 0; a < 3; ++a)
  {
    shift->SetElement(a, 3, extent[2 * a]);
  }
  vtkNew<vtkMatrix4x4> indexToPhysical;
  vtkMatrix4x4::Multiply4x4(input->GetIndexToPhysicalMatrix(), shift, indexToPhysical);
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
    return;
  }
  vtkMath::Invert3x3(jacobian, inverse);

  // Proxy geometry.
  vtkCamera* camera = ren->GetActiveCamera();
  double direction[3], eye[3];
  camera->GetDirectionOfProjection(direction);
  camera->GetPosition(eye);
  vtkMath::Normalize(direction);
  const bool twoD = this->SliceMode == SLICES_2D;
  const int components = gradient ? 4 : 1;
  std::vector<lumen::SliceBrick> bricks;
  lumen::SliceStack stack;
  const double bytes = this->MaximumTextureMemory * 1024.0 * 1024.0;
  const int widest = this->PreClassification ? 4 : components;
  const long long maxVoxels = static_cast<long long>(std::min(bytes / (4.0 * widest), 9.0e18));
  if (twoD)
  {
    const int axis = lumen::FacingStackAxis(indexToWorld->GetData(), direction);
    if (axis < 0)
    {
      vtkErrorMacro("no object-aligned stack faces this view");
      return;
    }
    const int limit = vtkTextureObject::GetMaximumTextureSize(context);
    bricks = lumen::PartitionPlaneTiles(impl.Dims, axis, std::max(limit, 2), maxVoxels);
    if (bricks.empty())
    {
      vtkErrorMacro("the volume's slices cannot be tiled within "
        << this->MaximumTextureMemory << " MiB per texture and " << limit << " voxels per side");
      return;
    }
    stack = lumen::ObjectAlignedSlices(indexToWorld->GetData(), impl.Dims, direction, bricks);
  }
  else
  {
    const int limit = vtkTextureObject::GetMaximumTextureSize3D(context);
    bricks = lumen::PartitionBricks(impl.Dims, std::max(limit, 2), maxVoxels);
    if (bricks.empty())
    {
      vtkErrorMacro("the volume cannot be bricked within "
        << this->MaximumTextureMemory << " MiB per texture and " << limit << " voxels per axis");
      return;
    }
    double spacing = this->SampleDistance;
    const int count = this->NumberOfSlices;
    double bounds[6];
    vol->GetBounds(bounds);
    const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
    if (count == 0 && diagonal / spacing > MaximumSlices)
    {
      spacing = diagonal / MaximumSlices;
      vtkWarningMacro("sample distance " << this->SampleDistance << " gives more than "
                                         << MaximumSlices << " slices; using " << spacing);
    }
    stack = lumen::CutViewAlignedSlices(
      indexToWorld->GetData(), impl.Dims, bricks, direction, spacing, count);
  }
  const double ratio = stack.Spacing / impl.Tables.GetUnitDistance();

  // CPU arrays of the core: the gradient lattice, pre-classified voxels.
  lumen::VolumeGrid grid;
  grid.Data = impl.Voxels.data();
  for (int a = 0; a < 3; ++a)
  {
    grid.Dims[a] = impl.Dims[a];
  }
  grid.Stride[0] = 1;
  grid.Stride[1] = impl.Dims[0];
  grid.Stride[2] = static_cast<vtkIdType>(impl.Dims[0]) * impl.Dims[1];
  const std::string latticeKey = Key({ impl.DataVersion, double(this->GradientMode) });
  if (gradient && impl.LatticeKey != latticeKey)
  {
    lumen::ComputeLattice(grid, this->GradientMode == CENTRAL_DIFFERENCES, impl.Lattice);
    impl.LatticeKey = latticeKey;
  }
  const std::string preKey = Key({ impl.DataVersion, impl.TableVersion });
  if (this->PreClassification && impl.PreClassifiedKey != preKey)
  {
    impl.PreClassified.resize(4 * impl.Voxels.size());
    vtkSMPTools::For(0, static_cast<vtkIdType>(impl.Voxels.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          float* out = &impl.PreClassified[4 * static_cast<size_t>(i)];
          const float a = impl.Tables.Opacity(impl.Voxels[i]);
          impl.Tables.Color(impl.Voxels[i], out);
          out[0] *= a;
          out[1] *= a;
          out[2] *= a;
          out[3] = a;
        }
      });
    impl.PreClassifiedKey = preKey;
  }
  const float* volumeData = gradient ? impl.Lattice.data() : impl.Voxels.data();
  std::string partition;
  for (const lumen::SliceBrick& b : bricks)
  {
    partition += Key({ double(b.Lo[0]), double(b.Lo[1]), double(b.Lo[2]), double(b.Hi[0]),
      double(b.Hi[1]), double(b.Hi[2]) });
  }
  const std::string volumeKey =
    Key({ impl.DataVersion, double(components), gradient ? double(this->GradientMode) : -1.0 }) +
    partition;

  // Textures.
  Resident& values = twoD ? impl.Stacks[stack.Axis] : impl.Bricks;
  Resident& classified = twoD ? impl.StacksPre[stack.Axis] : impl.BricksPre;
  auto upload = [&](Resident& r, const float* data, int c, const std::string& key)
  {
    if (r.Key == key && !r.Textures.empty())
    {
      return std::string();
    }
    std::string error = twoD
      ? lumen::UploadStack(context, data, c, impl.Dims, stack.Axis, bricks, r.Textures)
      : lumen::UploadBricks(context, data, c, impl.Dims, bricks, r.Textures);
    r.Key = error.empty() ? key : std::string();
    return error;
  };
  std::string error = upload(values, volumeData, components, volumeKey);
  if (error.empty() && this->PreClassification)
  {
    error = upload(classified, impl.PreClassified.data(), 4, volumeKey + preKey);
  }
  if (error.empty() && labelled)
  {
    error = impl.LabelTextures.UploadVoxels(
      context, impl.Labels, impl.Dims, twoD, stack.Axis, bricks, partition);
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return;
  }
  const bool linear = property->GetInterpolationType() != VTK_NEAREST_INTERPOLATION;
  lumen::SetFiltering(values.Textures, linear);
  if (this->PreClassification)
  {
    lumen::SetFiltering(classified.Textures, linear);
  }

  // The classification table: corrected for the slab when it composites with correction on.
  const int tableMode = emission && this->OpacityCorrection && !this->PreClassification ? 1 : 0;
  const std::string tableKey =
    Key({ impl.TableVersion, double(tableMode), tableMode ? ratio : 0.0 });
  if (impl.TableKey != tableKey || !impl.Table->GetHandle())
  {
    // 0: uncorrected (projections, or correction off); 1: corrected for the slab.
    if (tableMode == 1)
    {
      impl.Tables.CorrectFor(ratio);
    }
    std::vector<float> texels;
    impl.TableEntries = lumen::AppendTableTexels(impl.Tables, tableMode == 1, texels);
    const int maxSize = vtkTextureObject::GetMaximumTextureSize(context);
    impl.TableWidth = std::min({ impl.TableEntries, 4096, std::max(maxSize, 64) });
    error = lumen::UploadTable(context, texels, 4, impl.TableEntries, impl.TableWidth, impl.Table);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return;
    }
    impl.TableKey = tableKey;
  }
  if (labelled)
  {
    // Each visible class's table, corrected as the volume's (tableMode), over its own unit.
    if (tableMode == 1)
    {
      impl.Tables.CorrectFor(ratio);
      impl.Labels.CorrectFor(stack.Spacing);
    }
    error = impl.LabelTextures.UploadClasses(context, impl.Labels, tableMode == 1,
      Key({ double(impl.Labels.GetVersion()), impl.TableVersion, double(tableMode),
        tableMode ? stack.Spacing : 0.0 }));
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return;
    }
    shade = impl.LabelTextures.AnyShade();
    gradientOpacity = impl.LabelTextures.AnyGradientOpacity();
  }
  if (gradientOpacity && !labelled &&
    (impl.GradientKey != Key({ impl.TableVersion }) || !impl.GradientTable->GetHandle()))
  {
    impl.GradientEntries = impl.Tables.GetGradientEntries();
    std::vector<float> texels(impl.GradientEntries);
    for (int i = 0; i < impl.GradientEntries; ++i)
    {
      texels[i] =
        impl.Tables.GradientFactor(static_cast<float>(i) / impl.Tables.GetGradientScale());
    }
    impl.GradientWidth = std::min(impl.GradientEntries, 4096);
    error = lumen::UploadTable(
      context, texels, 1, impl.GradientEntries, impl.GradientWidth, impl.GradientTable);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return;
    }
    impl.GradientKey = Key({ impl.TableVersion });
  }
  if (this->PreIntegration)
  {
    const std::string key =
      Key({ impl.TableVersion, stack.Spacing, double(this->PreIntegrationTableSize) });
    if (impl.PreTableKey != key || !impl.PreTable->GetHandle())
    {
      try
      {
        impl.PreIntegrated.Build(impl.Tables, stack.Spacing, this->PreIntegrationTableSize);
      }
      catch (const std::exception& e)
      {
        vtkErrorMacro(<< e.what());
        return;
      }
      const int n = impl.PreIntegrated.GetResolution();
      impl.PreTable->SetContext(context);
      if (!impl.PreTable->Create2DFromRaw(
            n, n, 4, VTK_FLOAT, const_cast<float*>(impl.PreIntegrated.GetData().data())))
      {
        vtkErrorMacro("cannot create the " << n << "x" << n << " pre-integration texture");
        return;
      }
      impl.PreTable->SetWrapS(vtkTextureObject::ClampToEdge);
      impl.PreTable->SetWrapT(vtkTextureObject::ClampToEdge);
      impl.PreTable->SetMinificationFilter(vtkTextureObject::Linear);
      impl.PreTable->SetMagnificationFilter(vtkTextureObject::Linear);
      impl.PreTableKey = key;
    }
  }

  int size[2], lowerLeft[2];
  ren->GetTiledSizeAndOrigin(&size[0], &size[1], &lowerLeft[0], &lowerLeft[1]);
  if (size[0] <= 0 || size[1] <= 0 || stack.Vertices.empty())
  {
    return;
  }

  // The opaque geometry's depth, per viewport pixel; a scene without any keeps a cleared texture
  // of the viewport's size instead of reading the z-buffer back each frame.
  const bool geometry = lumen::SceneMayHaveDepth(ren);
  const bool sameSize = impl.Depth->GetHandle() &&
    impl.Depth->GetWidth() == static_cast<unsigned int>(size[0]) &&
    impl.Depth->GetHeight() == static_cast<unsigned int>(size[1]);
  if (geometry || !impl.DepthCleared || !sameSize)
  {
    impl.DepthPixels.assign(static_cast<size_t>(size[0]) * size[1], 1.f);
    if (geometry &&
      context->GetZbufferData(lowerLeft[0], lowerLeft[1], lowerLeft[0] + size[0] - 1,
        lowerLeft[1] + size[1] - 1, impl.DepthPixels.data()) != VTK_OK)
    {
      std::fill(impl.DepthPixels.begin(), impl.DepthPixels.end(), 1.f);
    }
    impl.Depth->SetContext(context);
    if (!impl.Depth->Create2DFromRaw(size[0], size[1], 1, VTK_FLOAT, impl.DepthPixels.data()))
    {
      impl.DepthCleared = false;
      vtkErrorMacro("cannot create the depth texture");
      return;
    }
    impl.Depth->SetMinificationFilter(vtkTextureObject::Nearest);
    impl.Depth->SetMagnificationFilter(vtkTextureObject::Nearest);
    impl.DepthCleared = !geometry;
  }

  // The float target.
  impl.Target->SetContext(context);
  if (impl.Target->GetWidth() != static_cast<unsigned int>(size[0]) ||
    impl.Target->GetHeight() != static_cast<unsigned int>(size[1]) || !impl.Target->GetHandle())
  {
    impl.Target->SetInternalFormat(GL_RGBA32F);
    impl.Target->SetFormat(GL_RGBA);
    if (!impl.Target->Allocate2D(size[0], size[1], 4, VTK_FLOAT))
    {
      vtkErrorMacro("cannot create a " << size[0] << "x" << size[1] << " RGBA float target");
      return;
    }
    impl.Target->SetMinificationFilter(vtkTextureObject::Nearest);
    impl.Target->SetMagnificationFilter(vtkTextureObject::Nearest);
  }

  // The program for this combination.
  std::string defines;
  auto define = [&](bool on, const char* name)
  {
    if (on)
    {
      defines += std::string("#define ") + name + "\n";
    }
  };
  define(twoD, "LUMEN_2D");
  define(blend == Blend::Maximum || blend == Blend::Minimum, "LUMEN_PROJECTION");
  define(blend == Blend::Average, "LUMEN_AVERAGE");
  define(gradient, "LUMEN_LATTICE");
  define(this->PreClassification, "LUMEN_PRE");
  define(this->PreIntegration, "LUMEN_PREINTEGRATE");
  define(shade, "LUMEN_SHADE");
  define(gradientOpacity, "LUMEN_GRADIENT_OPACITY");
  define(this->OpacityCorrection, "LUMEN_CORRECT");
  define(labelled, "LUMEN_LABELS");
  // The fragment shader's source per combination of defines, made once.
  std::string& fragment = impl.FragmentSources[defines];
  if (fragment.empty())
  {
    fragment = WithClassify(lumenSliceFS, defines);
  }

  vtkOpenGLState* state = context->GetState();
  vtkOpenGLState::ScopedglViewport savedViewport(state);
  vtkOpenGLState::ScopedglScissor savedScissor(state);
  vtkOpenGLState::ScopedglClearColor savedClear(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlend(state);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  vtkOpenGLState::ScopedglEnableDisable savedBlending(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedCull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);

  state->PushFramebufferBindings();
  impl.Framebuffer->SetContext(context);
  impl.Framebuffer->Bind();
  impl.Framebuffer->AddColorAttachment(0, impl.Target);
  impl.Framebuffer->ActivateDrawBuffers(1);
  if (glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
  {
    state->PopFramebufferBindings();
    vtkErrorMacro("this OpenGL context cannot render into an RGBA float target");
    return;
  }
  const float big = std::numeric_limits<float>::max();
  const float empty = blend == Blend::Maximum ? -big : (blend == Blend::Minimum ? big : 0.f);
  state->vtkglViewport(0, 0, size[0], size[1]);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglClearColor(empty, empty, empty, empty);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglEnable(GL_BLEND);
  switch (blend)
  {
    case Blend::Composite:
      state->vtkglBlendEquation(GL_FUNC_ADD);
      state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      break;
    case Blend::Additive:
    case Blend::Average:
      state->vtkglBlendEquation(GL_FUNC_ADD);
      state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
      break;
    case Blend::Maximum:
      state->vtkglBlendEquation(GL_MAX);
      break;
    case Blend::Minimum:
      state->vtkglBlendEquation(GL_MIN);
      break;
  }

  vtkShaderProgram* program =
    context->GetShaderCache()->ReadyShaderProgram(lumenSliceVS, fragment.c_str(), "");
  if (!program)
  {
    state->vtkglBlendEquation(GL_FUNC_ADD);
    state->PopFramebufferBindings();
    vtkErrorMacro("the slicing shaders do not compile in this OpenGL context");
    return;
  }
  vtkMatrix4x4* projection =
    camera->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1);
  vtkNew<vtkMatrix4x4> worldToClip; // transposed: vtkShaderProgram uploads row-major data
  vtkMatrix4x4::Transpose(projection, worldToClip);
  program->SetUniformMatrix("worldToClip", worldToClip);
  impl.Depth->Activate();
  program->SetUniformi("sceneDepth", impl.Depth->GetTextureUnit());
  impl.Table->Activate();
  program->SetUniformi("table", impl.Table->GetTextureUnit());
  program->SetUniformi("tableWidth", impl.TableWidth);
  program->SetUniformi("tableLast", impl.TableEntries - 1);
  program->SetUniformf("tableMinimum", static_cast<float>(impl.Range[0]));
  const double span = impl.Range[1] - impl.Range[0];
  const float tableScale = span > 0.0 ? static_cast<float>((impl.TableEntries - 1) / span) : 0.f;
  program->SetUniformf("tableScale", tableScale);
  if (labelled)
  {
    impl.LabelTextures.Activate(program, this->NearestLabels);
  }
  else if (gradientOpacity)
  {
    impl.GradientTable->Activate();
    program->SetUniformi("gradientTable", impl.GradientTable->GetTextureUnit());
    program->SetUniformi("gradientWidth", impl.GradientWidth);
    program->SetUniformi("gradientLast", impl.GradientEntries - 1);
    program->SetUniformf("gradientScale", impl.Tables.GetGradientScale());
  }
  if (this->PreIntegration)
  {
    impl.PreTable->Activate();
    program->SetUniformi("preintegrated", impl.PreTable->GetTextureUnit());
    program->SetUniformf(
      "preintegratedSize", static_cast<float>(impl.PreIntegrated.GetResolution()));
  }
  const bool perspective = !camera->GetParallelProjection();
  program->SetUniformi("perspective", perspective ? 1 : 0);
  const float eyeWC[3] = { static_cast<float>(eye[0]), static_cast<float>(eye[1]),
    static_cast<float>(eye[2]) };
  const float viewWC[3] = { static_cast<float>(direction[0]), static_cast<float>(direction[1]),
    static_cast<float>(direction[2]) };
  const float normalWC[3] = { static_cast<float>(stack.Normal[0]),
    static_cast<float>(stack.Normal[1]), static_cast<float>(stack.Normal[2]) };
  program->SetUniform3f("eyeWC", eyeWC);
  program->SetUniform3f("viewDirectionWC", viewWC);
  program->SetUniform3f("slabNormalWC", normalWC);
  program->SetUniformf(
    "slabCosine", static_cast<float>(std::abs(vtkMath::Dot(direction, stack.Normal))));
  program->SetUniformf("slabSpacing", static_cast<float>(stack.Spacing));
  program->SetUniformf("extraRatio", this->PreClassification ? static_cast<float>(ratio) : 1.f);
  if (gradient)
  {
    double toWorld[3][3]; // the inverse transpose of the Jacobian
    vtkMath::Transpose3x3(inverse, toWorld);
    float m[9];
    ColumnMajor(toWorld, m);
    program->SetUniformMatrix3x3("gradientToWorld", m);
  }
  if (shade)
  {
    std::vector<lumen::ShadingLight> lights;
    const size_t on = lumen::CollectLights(ren, 16, lights);
    if (on > lights.size())
    {
      vtkWarningMacro("the renderer has " << on << " lights on; only the first 16 shade");
    }
    float dirs[16][3] = {}, diffuse[16][3] = {}, specular[16][3] = {};
    for (size_t i = 0; i < lights.size(); ++i)
    {
      for (int a = 0; a < 3; ++a)
      {
        dirs[i][a] = static_cast<float>(lights[i].Direction[a]);
        diffuse[i][a] = static_cast<float>(lights[i].Diffuse[a]);
        specular[i][a] = static_cast<float>(lights[i].Specular[a]);
      }
    }
    program->SetUniformi("lightCount", static_cast<int>(lights.size()));
    program->SetUniform3fv("lightDirection", 16, dirs);
    program->SetUniform3fv("lightDiffuse", 16, diffuse);
    program->SetUniform3fv("lightSpecular", 16, specular);
    program->SetUniformf("ambient", static_cast<float>(property->GetAmbient()));
    program->SetUniformf("diffuse", static_cast<float>(property->GetDiffuse()));
    program->SetUniformf("specular", static_cast<float>(property->GetSpecular()));
    program->SetUniformf("specularPower", static_cast<float>(property->GetSpecularPower()));
    program->SetUniformi("twoSided", ren->GetTwoSidedLighting() ? 1 : 0);
  }

  impl.Vertices->Upload(stack.Vertices, vtkOpenGLBufferObject::ArrayBuffer);
  impl.Layout->Bind();
  if (impl.LayoutProgram != program)
  {
    impl.Layout->ReleaseGraphicsResources();
    impl.Layout->Bind();
    const int stride = 6 * sizeof(float);
    if (!impl.Layout->AddAttributeArray(
          program, impl.Vertices, "vertexWC", 0, stride, VTK_FLOAT, 3, false) ||
      !impl.Layout->AddAttributeArray(
        program, impl.Vertices, "texCoordIn", 3 * sizeof(float), stride, VTK_FLOAT, 3, false))
    {
      vtkErrorMacro("cannot bind the slice vertices to the shader");
    }
    impl.LayoutProgram = program;
  }

  // The draws, back to front, each with its brick's or plane's texture.
  for (size_t d = 0; d < stack.Draws.size(); ++d)
  {
    const lumen::SliceDraw& draw = stack.Draws[d];
    vtkTextureObject* v = values.Textures[draw.Texture];
    vtkTextureObject* back = nullptr;
    if (twoD && this->PreIntegration)
    {
      // The slab from this plane to the one behind it; the farthest plane has none.
      if (draw.Back < 0)
      {
        continue;
      }
      back = values.Textures[draw.Back];
    }
    v->Activate();
    program->SetUniformi("volume", v->GetTextureUnit());
    if (back)
    {
      back->Activate();
      program->SetUniformi("volumeBack", back->GetTextureUnit());
    }
    vtkTextureObject* c =
      this->PreClassification ? classified.Textures[draw.Texture].Get() : nullptr;
    if (c)
    {
      c->Activate();
      program->SetUniformi("classified", c->GetTextureUnit());
    }
    vtkTextureObject* l =
      labelled ? impl.LabelTextures.Texture(twoD, stack.Axis, draw.Texture) : nullptr;
    vtkTextureObject* cells =
      labelled ? impl.LabelTextures.CellTexture(twoD, stack.Axis, draw.Texture) : nullptr;
    if (l && cells)
    {
      l->Activate();
      program->SetUniformi("labels", l->GetTextureUnit());
      cells->Activate();
      program->SetUniformi("labelCells", cells->GetTextureUnit());
    }
    if (this->PreIntegration)
    {
      // World direction -> texture-coordinate step of this draw's texture.
      double toTexture[3][3];
      for (int a = 0; a < 3; ++a)
      {
        double scale;
        int row = a;
        if (twoD)
        {
          const int p = stack.Axis == 0 ? 1 : 0, q = stack.Axis == 2 ? 1 : 2;
          row = a == 0 ? p : (a == 1 ? q : stack.Axis);
          const lumen::SliceBrick& tile = bricks[draw.Texture / impl.Dims[stack.Axis]];
          scale = a == 2 ? 1.0 : 1.0 / tile.Size(row);
        }
        else
        {
          scale = 1.0 / bricks[draw.Texture].Size(a);
        }
        for (int col = 0; col < 3; ++col)
        {
          toTexture[a][col] = inverse[row][col] * scale;
        }
      }
      float m[9];
      ColumnMajor(toTexture, m);
      program->SetUniformMatrix3x3("worldToTexture", m);
    }
    glDrawArrays(GL_TRIANGLES, draw.First, draw.Count);
    if (l && cells)
    {
      cells->Deactivate();
      l->Deactivate();
    }
    if (c)
    {
      c->Deactivate();
    }
    if (back)
    {
      back->Deactivate();
    }
    v->Deactivate();
  }
  impl.Layout->Release();
  if (this->PreIntegration)
  {
    impl.PreTable->Deactivate();
  }
  if (labelled)
  {
    impl.LabelTextures.Deactivate();
  }
  else if (gradientOpacity)
  {
    impl.GradientTable->Deactivate();
  }
  impl.Depth->Deactivate();
  state->vtkglBlendEquation(GL_FUNC_ADD);
  state->PopFramebufferBindings();

  // The slices over the viewport, premultiplied.
  state->vtkglViewport(lowerLeft[0], lowerLeft[1], size[0], size[1]);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (!impl.Resolve)
  {
    const std::string resolveSource = WithClassify(lumenSliceResolveFS, "");
    impl.Resolve.reset(new vtkOpenGLQuadHelper(context, nullptr, resolveSource.c_str(), ""));
  }
  else
  {
    context->GetShaderCache()->ReadyShaderProgram(impl.Resolve->Program);
  }
  if (!impl.Resolve->Program)
  {
    impl.Table->Deactivate();
    vtkErrorMacro("the slice resolve shader does not compile in this OpenGL context");
    return;
  }
  vtkShaderProgram* resolve = impl.Resolve->Program;
  impl.Target->Activate();
  resolve->SetUniformi("slices", impl.Target->GetTextureUnit());
  const int mode = blend == Blend::Composite ? 0
    : blend == Blend::Additive               ? 1
    : blend == Blend::Average                ? 3
                                             : 2;
  resolve->SetUniformi("resolveMode", mode);
  resolve->SetUniformf("emptyValue", empty);
  resolve->SetUniformi("table", impl.Table->GetTextureUnit());
  resolve->SetUniformi("tableWidth", impl.TableWidth);
  resolve->SetUniformi("tableLast", impl.TableEntries - 1);
  resolve->SetUniformf("tableMinimum", static_cast<float>(impl.Range[0]));
  resolve->SetUniformf("tableScale", tableScale);
  impl.Resolve->Render();
  impl.Target->Deactivate();
  impl.Table->Deactivate();
  impl.LastSlices = stack.Polygons;
  impl.LastBricks = static_cast<int>(bricks.size());
  impl.LastAxis = twoD ? stack.Axis : -1;
}

void lumenSliceMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  Internals& impl = *this->Impl;
  impl.ReleaseTextures(window);
  impl.Table->ReleaseGraphicsResources(window);
  impl.TableKey.clear();
  impl.GradientTable->ReleaseGraphicsResources(window);
  impl.GradientKey.clear();
  impl.PreTable->ReleaseGraphicsResources(window);
  impl.PreTableKey.clear();
  impl.LabelTextures.ReleaseGraphicsResources(window);
  impl.Depth->ReleaseGraphicsResources(window);
  impl.DepthCleared = false;
  impl.Target->ReleaseGraphicsResources(window);
  impl.Framebuffer->ReleaseGraphicsResources(window);
  impl.Vertices->ReleaseGraphicsResources();
  impl.Layout->ReleaseGraphicsResources();
  impl.LayoutProgram = nullptr;
  impl.Resolve.reset();
  impl.Context = nullptr;
}
