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
  // CPU side: the arrays the textures are made from.
  std::vector<float> Lattice;
  std::string LatticeKey;
  std::vector<float> PreClassified;
  std::string PreClassifiedKey;
  lumen::PreIntegrationTable PreIntegrated;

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
  std::unique_ptr<vtkOpenGLQuadHelper> ResolveQuad;
  std::map<std::string, std::string> FragmentSources; // by the defines they were made with
  std::vector<float> DepthPixels;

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

// One frame of Render: what each phase leaves for the next.
struct lumenSliceMapper::Frame
{
  PreparedVolume Volume;
  lumen::BlendMode Blend = lumen::BlendMode::Composite;
  bool Emission = true; // composite or additive
  bool TwoD = false;
  bool Shade = false;
  bool GradientOpacity = false;
  bool Gradient = false; // the textures carry lattice differences
  int Components = 1;
  double Inverse[3][3]; // world to index, the linear part
  double Direction[3], Eye[3];
  std::vector<lumen::SliceBrick> Bricks;
  lumen::SliceStack Stack;
  double Ratio = 1.0; // slab spacing over the unit distance
  std::string Partition;
  Resident* Values = nullptr;
  Resident* Classified = nullptr;
  int TableMode = 0; // 0: uncorrected tables, 1: corrected for the slab
  float TableScale = 0.f;
  int Size[2] = { 0, 0 }, LowerLeft[2] = { 0, 0 };
  float Empty = 0.f; // the target's clear value
};

lumenSliceMapper::lumenSliceMapper()
  : Impl(new Internals)
{
}

lumenSliceMapper::~lumenSliceMapper() = default;

lumen::RenderingCapabilities lumenSliceMapper::GetCapabilities() const
{
  using lumen::BlendMode;
  lumen::RenderingCapabilities c;
  c.Blends = { BlendMode::Composite, BlendMode::MaximumIntensity, BlendMode::MinimumIntensity,
    BlendMode::AverageIntensity, BlendMode::Additive };
  c.Classifications = { lumen::Classification::Pre, lumen::Classification::Post };
  c.Gradients = { lumen::GradientMode::Central, lumen::GradientMode::Forward };
  const bool threeD = this->SliceMode == SLICES_3D;
  c.SampleDistance = threeD; // 2D: the slices are the voxel planes
  c.Slices = threeD;
  c.PreIntegration = true;
  c.OpacityCorrectionSwitch = true;
  c.LabelBlends = { BlendMode::Composite, BlendMode::Additive };
  c.WideLabels = true;
  return c;
}

void lumenSliceMapper::ApplyMapperOptions(const lumen::MapperOptions& options)
{
  this->SetNumberOfSlices(options.Slices.value_or(0));
  this->SetOpacityCorrection(options.OpacityCorrection);
}

int lumenSliceMapper::GetLastSliceCount() const
{
  return this->LastFrame.Slices;
}

int lumenSliceMapper::GetLastBrickCount() const
{
  return this->LastFrame.Bricks;
}

int lumenSliceMapper::GetLastStackAxis() const
{
  return this->LastFrame.StackAxis;
}

void lumenSliceMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SliceMode: " << (this->SliceMode == SLICES_2D ? "2D" : "3D") << "\n";
  os << indent << "NumberOfSlices: " << this->NumberOfSlices << "\n";
  os << indent << "OpacityCorrection: " << this->OpacityCorrection << "\n";
  os << indent << "MaximumTextureMemory: " << this->MaximumTextureMemory << " MiB\n";
}

void lumenSliceMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  this->LastFrame = FrameReport();
  Frame frame;
  if (!this->PrepareContext(ren) || !this->PrepareVolume(vol, frame.Volume) ||
    !this->PrepareClassification(frame) || !this->PrepareGeometry(ren, vol, frame))
  {
    return;
  }
  this->PrepareArrays(frame);
  if (!this->UploadVolume(frame) || !this->UploadTables(frame) ||
    !this->UploadPreIntegration(frame))
  {
    return;
  }
  ren->GetTiledSizeAndOrigin(
    &frame.Size[0], &frame.Size[1], &frame.LowerLeft[0], &frame.LowerLeft[1]);
  if (frame.Size[0] <= 0 || frame.Size[1] <= 0 || frame.Stack.Vertices.empty())
  {
    return;
  }
  if (!this->PrepareTarget(ren, frame) || !this->DrawSlices(ren, frame))
  {
    return;
  }
  this->LastFrame.SampleDistance = frame.Stack.Spacing;
  this->LastFrame.Slices = frame.Stack.Polygons;
  this->LastFrame.Bricks = static_cast<int>(frame.Bricks.size());
  this->LastFrame.StackAxis = frame.TwoD ? frame.Stack.Axis : -1;
}

// The OpenGL context, with the float textures the slicer needs.
bool lumenSliceMapper::PrepareContext(vtkRenderer* ren)
{
  Internals& impl = *this->Impl;
  auto* context = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!context)
  {
    vtkErrorMacro("lumenSliceMapper needs an OpenGL render window");
    return false;
  }
  if (impl.Context && impl.Context != context)
  {
    this->ReleaseGraphicsResources(impl.Context);
  }
  impl.Context = context;
  if (!vtkTextureObject::IsSupported(context, true, false, false))
  {
    vtkErrorMacro("this OpenGL context has no float textures, which lumenSliceMapper needs");
    return false;
  }
  return true;
}

// What the slicer alone refuses, beyond the base's checks of its capabilities.
const char* lumenSliceMapper::CheckMapperRequest(vtkVolumeProperty*, lumen::BlendMode blend)
{
  const bool emission = blend == lumen::BlendMode::Composite || blend == lumen::BlendMode::Additive;
  if (this->PreClassification && !emission)
  {
    return "pre-classification applies to the composite and additive blends only";
  }
  if (this->PreIntegration && !this->OpacityCorrection)
  {
    return "pre-integration integrates over the true slab length; it needs opacity correction on";
  }
  return nullptr;
}

// Which gradients the frame needs: without labels the property says (shading, gradient
// opacity); with labels, the visible classes.
bool lumenSliceMapper::PrepareClassification(Frame& frame)
{
  const PreparedVolume& volume = frame.Volume;
  frame.Blend = volume.Blend;
  frame.Emission =
    volume.Blend == lumen::BlendMode::Composite || volume.Blend == lumen::BlendMode::Additive;
  frame.Shade = frame.Emission && volume.Property->GetShade() != 0;
  frame.GradientOpacity = frame.Emission && volume.Tables->UsesGradientOpacity();
  if (volume.Labelled && !this->PrepareLabels(volume, frame.Shade, 0.0))
  {
    return false;
  }
  frame.Gradient = volume.Labelled ? this->GetLabels().GetField().AnyGradient
                                   : (frame.Shade || frame.GradientOpacity);
  frame.Components = frame.Gradient ? 4 : 1;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      frame.Inverse[r][c] = volume.GradientToWorld[c][r];
    }
  }
  return true;
}

// Proxy geometry: the stack facing the view (2D) or the view-aligned planes cut from the bricks
// (3D).
bool lumenSliceMapper::PrepareGeometry(vtkRenderer* ren, vtkVolume* vol, Frame& frame)
{
  auto* context = this->Impl->Context;
  const int* dims = frame.Volume.Dims;
  vtkCamera* camera = ren->GetActiveCamera();
  camera->GetDirectionOfProjection(frame.Direction);
  camera->GetPosition(frame.Eye);
  vtkMath::Normalize(frame.Direction);
  frame.TwoD = this->SliceMode == SLICES_2D;
  const double bytes = this->MaximumTextureMemory * 1024.0 * 1024.0;
  const int widest = this->PreClassification ? 4 : frame.Components;
  const long long maxVoxels = static_cast<long long>(std::min(bytes / (4.0 * widest), 9.0e18));
  if (frame.TwoD)
  {
    const int axis = lumen::FacingStackAxis(frame.Volume.IndexToWorld, frame.Direction);
    if (axis < 0)
    {
      vtkErrorMacro("no object-aligned stack faces this view");
      return false;
    }
    const int limit = vtkTextureObject::GetMaximumTextureSize(context);
    frame.Bricks = lumen::PartitionPlaneTiles(dims, axis, std::max(limit, 2), maxVoxels);
    if (frame.Bricks.empty())
    {
      vtkErrorMacro("the volume's slices cannot be tiled within "
        << this->MaximumTextureMemory << " MiB per texture and " << limit << " voxels per side");
      return false;
    }
    frame.Stack =
      lumen::ObjectAlignedSlices(frame.Volume.IndexToWorld, dims, frame.Direction, frame.Bricks);
  }
  else
  {
    const int limit = vtkTextureObject::GetMaximumTextureSize3D(context);
    frame.Bricks = lumen::PartitionBricks(dims, std::max(limit, 2), maxVoxels);
    if (frame.Bricks.empty())
    {
      vtkErrorMacro("the volume cannot be bricked within "
        << this->MaximumTextureMemory << " MiB per texture and " << limit << " voxels per axis");
      return false;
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
    frame.Stack = lumen::CutViewAlignedSlices(
      frame.Volume.IndexToWorld, dims, frame.Bricks, frame.Direction, spacing, count);
  }
  frame.Ratio = frame.Stack.Spacing / frame.Volume.Tables->GetUnitDistance();
  for (const lumen::SliceBrick& b : frame.Bricks)
  {
    frame.Partition += Key({ double(b.Lo[0]), double(b.Lo[1]), double(b.Lo[2]), double(b.Hi[0]),
      double(b.Hi[1]), double(b.Hi[2]) });
  }
  return true;
}

// The core's CPU arrays the textures hold: the gradient lattice and the pre-classified voxels.
void lumenSliceMapper::PrepareArrays(Frame& frame)
{
  Internals& impl = *this->Impl;
  const PreparedVolume& volume = frame.Volume;
  const std::vector<float>& voxels = *volume.Voxels;
  const double voxelVersion = static_cast<double>(volume.VoxelVersion);
  const double tableVersion = static_cast<double>(volume.TableVersion);
  lumen::VolumeGrid grid;
  grid.Data = voxels.data();
  for (int a = 0; a < 3; ++a)
  {
    grid.Dims[a] = volume.Dims[a];
  }
  grid.Stride[0] = 1;
  grid.Stride[1] = volume.Dims[0];
  grid.Stride[2] = static_cast<vtkIdType>(volume.Dims[0]) * volume.Dims[1];
  const bool central = this->GradientMode == lumen::GradientMode::Central;
  const std::string latticeKey = Key({ voxelVersion, central ? 0.0 : 1.0 });
  if (frame.Gradient && impl.LatticeKey != latticeKey)
  {
    lumen::ComputeLattice(grid, central, impl.Lattice);
    impl.LatticeKey = latticeKey;
  }
  const std::string preKey = Key({ voxelVersion, tableVersion });
  if (this->PreClassification && impl.PreClassifiedKey != preKey)
  {
    const lumen::Classifier& tables = *volume.Tables;
    impl.PreClassified.resize(4 * voxels.size());
    vtkSMPTools::For(0, static_cast<vtkIdType>(voxels.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          float* out = &impl.PreClassified[4 * static_cast<size_t>(i)];
          const float a = tables.Opacity(voxels[i]);
          tables.Color(voxels[i], out);
          out[0] *= a;
          out[1] *= a;
          out[2] *= a;
          out[3] = a;
        }
      });
    impl.PreClassifiedKey = preKey;
  }
}

// The volume's textures (values or lattice, pre-classified voxels, labels), kept while what
// they were made from stays.
bool lumenSliceMapper::UploadVolume(Frame& frame)
{
  Internals& impl = *this->Impl;
  auto* context = impl.Context;
  const PreparedVolume& volume = frame.Volume;
  const int* dims = volume.Dims;
  const double voxelVersion = static_cast<double>(volume.VoxelVersion);
  const bool central = this->GradientMode == lumen::GradientMode::Central;
  const float* volumeData = frame.Gradient ? impl.Lattice.data() : volume.Voxels->data();
  const std::string volumeKey =
    Key({ voxelVersion, double(frame.Components), frame.Gradient ? (central ? 0.0 : 1.0) : -1.0 }) +
    frame.Partition;
  const int axis = frame.Stack.Axis;
  frame.Values = frame.TwoD ? &impl.Stacks[axis] : &impl.Bricks;
  frame.Classified = frame.TwoD ? &impl.StacksPre[axis] : &impl.BricksPre;
  auto upload = [&](Resident& r, const float* data, int c, const std::string& key)
  {
    if (r.Key == key && !r.Textures.empty())
    {
      return std::string();
    }
    std::string error = frame.TwoD
      ? lumen::UploadStack(context, data, c, dims, axis, frame.Bricks, r.Textures)
      : lumen::UploadBricks(context, data, c, dims, frame.Bricks, r.Textures);
    r.Key = error.empty() ? key : std::string();
    return error;
  };
  std::string error = upload(*frame.Values, volumeData, frame.Components, volumeKey);
  if (error.empty() && this->PreClassification)
  {
    error = upload(*frame.Classified, impl.PreClassified.data(), 4,
      volumeKey + Key({ voxelVersion, static_cast<double>(volume.TableVersion) }));
  }
  if (error.empty() && volume.Labelled)
  {
    error = impl.LabelTextures.UploadVoxels(
      context, this->GetLabels(), dims, frame.TwoD, axis, frame.Bricks, frame.Partition);
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return false;
  }
  const bool linear = volume.Sampling != lumen::Interpolation::Nearest;
  lumen::SetFiltering(frame.Values->Textures, linear);
  if (this->PreClassification)
  {
    lumen::SetFiltering(frame.Classified->Textures, linear);
  }
  return true;
}

// The classification table (corrected for the slab when it composites with correction on), the
// label classes' tables and the gradient-opacity table.
bool lumenSliceMapper::UploadTables(Frame& frame)
{
  Internals& impl = *this->Impl;
  auto* context = impl.Context;
  lumen::Classifier& tables = *frame.Volume.Tables;
  const double tableVersion = static_cast<double>(frame.Volume.TableVersion);
  const double ratio = frame.Ratio;
  frame.TableMode = frame.Emission && this->OpacityCorrection && !this->PreClassification ? 1 : 0;
  const int tableMode = frame.TableMode;
  const std::string tableKey = Key({ tableVersion, double(tableMode), tableMode ? ratio : 0.0 });
  std::string error;
  if (impl.TableKey != tableKey || !impl.Table->GetHandle())
  {
    // 0: uncorrected (projections, or correction off); 1: corrected for the slab.
    if (tableMode == 1)
    {
      tables.CorrectFor(ratio);
    }
    std::vector<float> texels;
    impl.TableEntries = lumen::AppendTableTexels(tables, tableMode == 1, texels);
    const int maxSize = vtkTextureObject::GetMaximumTextureSize(context);
    impl.TableWidth = std::min({ impl.TableEntries, 4096, std::max(maxSize, 64) });
    error = lumen::UploadTable(context, texels, 4, impl.TableEntries, impl.TableWidth, impl.Table);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return false;
    }
    impl.TableKey = tableKey;
  }
  if (frame.Volume.Labelled)
  {
    lumen::SegmentClasses& labels = this->GetLabels();
    // Each visible class's table, corrected as the volume's (tableMode), over its own unit.
    if (tableMode == 1)
    {
      tables.CorrectFor(ratio);
      labels.CorrectFor(frame.Stack.Spacing);
    }
    error = impl.LabelTextures.UploadClasses(context, labels, tableMode == 1,
      Key({ double(labels.GetVersion()), tableVersion, double(tableMode),
        tableMode ? frame.Stack.Spacing : 0.0 }));
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return false;
    }
    frame.Shade = impl.LabelTextures.AnyShade();
    frame.GradientOpacity = impl.LabelTextures.AnyGradientOpacity();
  }
  if (frame.GradientOpacity && !frame.Volume.Labelled &&
    (impl.GradientKey != Key({ tableVersion }) || !impl.GradientTable->GetHandle()))
  {
    impl.GradientEntries = tables.GetGradientEntries();
    std::vector<float> texels(impl.GradientEntries);
    for (int i = 0; i < impl.GradientEntries; ++i)
    {
      texels[i] = tables.GradientFactor(static_cast<float>(i) / tables.GetGradientScale());
    }
    impl.GradientWidth = std::min(impl.GradientEntries, 4096);
    error = lumen::UploadTable(
      context, texels, 1, impl.GradientEntries, impl.GradientWidth, impl.GradientTable);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return false;
    }
    impl.GradientKey = Key({ tableVersion });
  }
  const double span = frame.Volume.Range[1] - frame.Volume.Range[0];
  frame.TableScale = span > 0.0 ? static_cast<float>((impl.TableEntries - 1) / span) : 0.f;
  return true;
}

// The slab table of pre-integration, for the stack's spacing.
bool lumenSliceMapper::UploadPreIntegration(Frame& frame)
{
  if (!this->PreIntegration)
  {
    return true;
  }
  Internals& impl = *this->Impl;
  const std::string key = Key({ static_cast<double>(frame.Volume.TableVersion), frame.Stack.Spacing,
    double(this->PreIntegrationTableSize) });
  if (impl.PreTableKey == key && impl.PreTable->GetHandle())
  {
    return true;
  }
  try
  {
    impl.PreIntegrated.Build(
      *frame.Volume.Tables, frame.Stack.Spacing, this->PreIntegrationTableSize);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return false;
  }
  const int n = impl.PreIntegrated.GetResolution();
  impl.PreTable->SetContext(impl.Context);
  if (!impl.PreTable->Create2DFromRaw(
        n, n, 4, VTK_FLOAT, const_cast<float*>(impl.PreIntegrated.GetData().data())))
  {
    vtkErrorMacro("cannot create the " << n << "x" << n << " pre-integration texture");
    return false;
  }
  impl.PreTable->SetWrapS(vtkTextureObject::ClampToEdge);
  impl.PreTable->SetWrapT(vtkTextureObject::ClampToEdge);
  impl.PreTable->SetMinificationFilter(vtkTextureObject::Linear);
  impl.PreTable->SetMagnificationFilter(vtkTextureObject::Linear);
  impl.PreTableKey = key;
  return true;
}

// The opaque geometry's depth per viewport pixel (a scene without any keeps a cleared texture of
// the viewport's size instead of reading the z-buffer back each frame), and the float target.
bool lumenSliceMapper::PrepareTarget(vtkRenderer* ren, Frame& frame)
{
  Internals& impl = *this->Impl;
  auto* context = impl.Context;
  const int* size = frame.Size;
  const int* lowerLeft = frame.LowerLeft;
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
      return false;
    }
    impl.Depth->SetMinificationFilter(vtkTextureObject::Nearest);
    impl.Depth->SetMagnificationFilter(vtkTextureObject::Nearest);
    impl.DepthCleared = !geometry;
  }

  impl.Target->SetContext(context);
  if (impl.Target->GetWidth() != static_cast<unsigned int>(size[0]) ||
    impl.Target->GetHeight() != static_cast<unsigned int>(size[1]) || !impl.Target->GetHandle())
  {
    impl.Target->SetInternalFormat(GL_RGBA32F);
    impl.Target->SetFormat(GL_RGBA);
    if (!impl.Target->Allocate2D(size[0], size[1], 4, VTK_FLOAT))
    {
      vtkErrorMacro("cannot create a " << size[0] << "x" << size[1] << " RGBA float target");
      return false;
    }
    impl.Target->SetMinificationFilter(vtkTextureObject::Nearest);
    impl.Target->SetMagnificationFilter(vtkTextureObject::Nearest);
  }
  return true;
}

namespace
{
// The fragment shader's defines for a frame.
std::string SliceDefines(bool twoD, lumen::BlendMode blend, bool gradient, bool pre,
  bool preIntegrate, bool shade, bool gradientOpacity, bool correct, bool labelled)
{
  std::string defines;
  auto define = [&](bool on, const char* name)
  {
    if (on)
    {
      defines += std::string("#define ") + name + "\n";
    }
  };
  define(twoD, "LUMEN_2D");
  define(blend == lumen::BlendMode::MaximumIntensity || blend == lumen::BlendMode::MinimumIntensity,
    "LUMEN_PROJECTION");
  define(blend == lumen::BlendMode::AverageIntensity, "LUMEN_AVERAGE");
  define(gradient, "LUMEN_LATTICE");
  define(pre, "LUMEN_PRE");
  define(preIntegrate, "LUMEN_PREINTEGRATE");
  define(shade, "LUMEN_SHADE");
  define(gradientOpacity, "LUMEN_GRADIENT_OPACITY");
  define(correct, "LUMEN_CORRECT");
  define(labelled, "LUMEN_LABELS");
  return defines;
}

// The blending that combines the slices in the float target.
void SetSliceBlending(vtkOpenGLState* state, lumen::BlendMode blend)
{
  switch (blend)
  {
    case lumen::BlendMode::Composite:
    case lumen::BlendMode::IsoSurface:
      state->vtkglBlendEquation(GL_FUNC_ADD);
      state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      break;
    case lumen::BlendMode::Additive:
    case lumen::BlendMode::AverageIntensity:
      state->vtkglBlendEquation(GL_FUNC_ADD);
      state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
      break;
    case lumen::BlendMode::MaximumIntensity:
      state->vtkglBlendEquation(GL_MAX);
      break;
    case lumen::BlendMode::MinimumIntensity:
      state->vtkglBlendEquation(GL_MIN);
      break;
  }
}
}

// Draws the planes into the float target with the program for this combination of settings,
// then (Resolve) the target over the viewport. The OpenGL state is restored on return.
bool lumenSliceMapper::DrawSlices(vtkRenderer* ren, Frame& frame)
{
  Internals& impl = *this->Impl;
  auto* context = impl.Context;
  const std::string defines = SliceDefines(frame.TwoD, frame.Blend, frame.Gradient,
    this->PreClassification, this->PreIntegration, frame.Shade, frame.GradientOpacity,
    this->OpacityCorrection, frame.Volume.Labelled);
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
    return false;
  }
  const float big = std::numeric_limits<float>::max();
  frame.Empty = frame.Blend == lumen::BlendMode::MaximumIntensity ? -big
    : frame.Blend == lumen::BlendMode::MinimumIntensity           ? big
                                                                  : 0.f;
  state->vtkglViewport(0, 0, frame.Size[0], frame.Size[1]);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglClearColor(frame.Empty, frame.Empty, frame.Empty, frame.Empty);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglEnable(GL_BLEND);
  SetSliceBlending(state, frame.Blend);

  vtkShaderProgram* program =
    context->GetShaderCache()->ReadyShaderProgram(lumenSliceVS, fragment.c_str(), "");
  if (!program)
  {
    state->vtkglBlendEquation(GL_FUNC_ADD);
    state->PopFramebufferBindings();
    vtkErrorMacro("the slicing shaders do not compile in this OpenGL context");
    return false;
  }
  this->SetUniforms(ren, program, frame);
  this->BindVertices(program, frame);
  this->DrawPlanes(program, frame);
  impl.Layout->Release();
  if (this->PreIntegration)
  {
    impl.PreTable->Deactivate();
  }
  if (frame.Volume.Labelled)
  {
    impl.LabelTextures.Deactivate();
  }
  else if (frame.GradientOpacity)
  {
    impl.GradientTable->Deactivate();
  }
  impl.Depth->Deactivate();
  state->vtkglBlendEquation(GL_FUNC_ADD);
  state->PopFramebufferBindings();

  // The slices over the viewport, premultiplied.
  state->vtkglViewport(frame.LowerLeft[0], frame.LowerLeft[1], frame.Size[0], frame.Size[1]);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  return this->Resolve(frame);
}

// The program's uniforms for the frame: camera, tables, slab, gradients and lights.
void lumenSliceMapper::SetUniforms(vtkRenderer* ren, vtkShaderProgram* program, const Frame& frame)
{
  Internals& impl = *this->Impl;
  const PreparedVolume& volume = frame.Volume;
  vtkCamera* camera = ren->GetActiveCamera();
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
  program->SetUniformf("tableMinimum", static_cast<float>(volume.Range[0]));
  program->SetUniformf("tableScale", frame.TableScale);
  if (volume.Labelled)
  {
    impl.LabelTextures.Activate(program, this->NearestLabels);
  }
  else if (frame.GradientOpacity)
  {
    impl.GradientTable->Activate();
    program->SetUniformi("gradientTable", impl.GradientTable->GetTextureUnit());
    program->SetUniformi("gradientWidth", impl.GradientWidth);
    program->SetUniformi("gradientLast", impl.GradientEntries - 1);
    program->SetUniformf("gradientScale", volume.Tables->GetGradientScale());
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
  const double* eye = frame.Eye;
  const double* direction = frame.Direction;
  const double* normal = frame.Stack.Normal;
  const float eyeWC[3] = { static_cast<float>(eye[0]), static_cast<float>(eye[1]),
    static_cast<float>(eye[2]) };
  const float viewWC[3] = { static_cast<float>(direction[0]), static_cast<float>(direction[1]),
    static_cast<float>(direction[2]) };
  const float normalWC[3] = { static_cast<float>(normal[0]), static_cast<float>(normal[1]),
    static_cast<float>(normal[2]) };
  program->SetUniform3f("eyeWC", eyeWC);
  program->SetUniform3f("viewDirectionWC", viewWC);
  program->SetUniform3f("slabNormalWC", normalWC);
  program->SetUniformf("slabCosine", static_cast<float>(std::abs(vtkMath::Dot(direction, normal))));
  program->SetUniformf("slabSpacing", static_cast<float>(frame.Stack.Spacing));
  program->SetUniformf(
    "extraRatio", this->PreClassification ? static_cast<float>(frame.Ratio) : 1.f);
  if (frame.Gradient)
  {
    float m[9];
    ColumnMajor(volume.GradientToWorld, m); // the inverse transpose of the Jacobian
    program->SetUniformMatrix3x3("gradientToWorld", m);
  }
  if (frame.Shade)
  {
    std::vector<lumen::ShadingLight> lights;
    this->GatherLights(ren, 16, lights);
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
    vtkVolumeProperty* property = volume.Property;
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
}

// The planes' vertices, and their layout for this program.
void lumenSliceMapper::BindVertices(vtkShaderProgram* program, const Frame& frame)
{
  Internals& impl = *this->Impl;
  impl.Vertices->Upload(frame.Stack.Vertices, vtkOpenGLBufferObject::ArrayBuffer);
  impl.Layout->Bind();
  if (impl.LayoutProgram == program)
  {
    return;
  }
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

// The draws, back to front, each with its brick's or plane's textures.
void lumenSliceMapper::DrawPlanes(vtkShaderProgram* program, const Frame& frame)
{
  Internals& impl = *this->Impl;
  const lumen::SliceStack& stack = frame.Stack;
  const bool twoD = frame.TwoD;
  const bool labelled = frame.Volume.Labelled;
  for (size_t d = 0; d < stack.Draws.size(); ++d)
  {
    const lumen::SliceDraw& draw = stack.Draws[d];
    vtkTextureObject* v = frame.Values->Textures[draw.Texture];
    vtkTextureObject* back = nullptr;
    if (twoD && this->PreIntegration)
    {
      // The slab from this plane to the one behind it; the farthest plane has none.
      if (draw.Back < 0)
      {
        continue;
      }
      back = frame.Values->Textures[draw.Back];
    }
    v->Activate();
    program->SetUniformi("volume", v->GetTextureUnit());
    if (back)
    {
      back->Activate();
      program->SetUniformi("volumeBack", back->GetTextureUnit());
    }
    vtkTextureObject* c =
      this->PreClassification ? frame.Classified->Textures[draw.Texture].Get() : nullptr;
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
          const lumen::SliceBrick& tile =
            frame.Bricks[draw.Texture / frame.Volume.Dims[stack.Axis]];
          scale = a == 2 ? 1.0 : 1.0 / tile.Size(row);
        }
        else
        {
          scale = 1.0 / frame.Bricks[draw.Texture].Size(a);
        }
        for (int col = 0; col < 3; ++col)
        {
          toTexture[a][col] = frame.Inverse[row][col] * scale;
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
}

// The float target over the viewport, premultiplied; projections and the average classified
// here (the blending state is the caller's).
bool lumenSliceMapper::Resolve(const Frame& frame)
{
  Internals& impl = *this->Impl;
  auto* context = impl.Context;
  if (!impl.ResolveQuad)
  {
    const std::string resolveSource = WithClassify(lumenSliceResolveFS, "");
    impl.ResolveQuad.reset(new vtkOpenGLQuadHelper(context, nullptr, resolveSource.c_str(), ""));
  }
  else
  {
    context->GetShaderCache()->ReadyShaderProgram(impl.ResolveQuad->Program);
  }
  if (!impl.ResolveQuad->Program)
  {
    impl.Table->Deactivate();
    vtkErrorMacro("the slice resolve shader does not compile in this OpenGL context");
    return false;
  }
  vtkShaderProgram* resolve = impl.ResolveQuad->Program;
  impl.Target->Activate();
  resolve->SetUniformi("slices", impl.Target->GetTextureUnit());
  const int mode = frame.Blend == lumen::BlendMode::Composite ? 0
    : frame.Blend == lumen::BlendMode::Additive               ? 1
    : frame.Blend == lumen::BlendMode::AverageIntensity       ? 3
                                                              : 2;
  resolve->SetUniformi("resolveMode", mode);
  resolve->SetUniformf("emptyValue", frame.Empty);
  resolve->SetUniformi("table", impl.Table->GetTextureUnit());
  resolve->SetUniformi("tableWidth", impl.TableWidth);
  resolve->SetUniformi("tableLast", impl.TableEntries - 1);
  resolve->SetUniformf("tableMinimum", static_cast<float>(frame.Volume.Range[0]));
  resolve->SetUniformf("tableScale", frame.TableScale);
  impl.ResolveQuad->Render();
  impl.Target->Deactivate();
  impl.Table->Deactivate();
  return true;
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
  impl.ResolveQuad.reset();
  impl.Context = nullptr;
}
