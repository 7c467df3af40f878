#include "lumenSliceMapper.h"

#include "lumenSliceMapperInternals.h"

#include "lumenClassifier.h"
#include "lumenPreIntegration.h"
#include "lumenSceneDepth.h"
#include "lumenSegmentClasses.h"
#include "lumenSliceGeometry.h"
#include "lumenSliceLabels.h"
#include "lumenSliceTextures.h"
#include "lumenVolumeGrid.h"

#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSMPTools.h>
#include <vtkTextureObject.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

vtkStandardNewMacro(lumenSliceMapper)

namespace
{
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
}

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
  auto upload = [&](lumen::SliceResident& r, const float* data, int c, const std::string& key)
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
