#include "lumenRayCastMapper.h"

#include "lumenClassifier.h"
#include "lumenEmptySpaceMap.h"
#include "lumenImageQuad.h"
#include "lumenLabelField.h"
#include "lumenPreIntegration.h"
#include "lumenRayCastFrame.h"
#include "lumenRayIntegrator.h"
#include "lumenSceneDepth.h"
#include "lumenSceneLights.h"
#include "lumenSegmentClasses.h"
#include "lumenVisibleFootprint.h"

#include <vtkCamera.h>
#include <vtkContourValues.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

vtkStandardNewMacro(lumenRayCastMapper)

namespace
{
constexpr double MaximumSamplesPerRay = 1e6;
}

struct lumenRayCastMapper::Internals
{
  // The base's float voxels as the rays sample them, and as 16-bit offsets when their values
  // allow (lumen::MakeCompact); rebuilt when the base's voxels are.
  std::vector<std::uint16_t> CompactVoxels;
  lumen::VolumeGrid Grid;
  unsigned long GridVersion = 0;
  std::optional<lumen::IsoContourSettings> IsoContour;

  // Lattice gradients: 16-bit when the compact voxels' differences fit (half the memory; their
  // scale is kept in Grid), else float; one of the two is kept.
  std::vector<std::int16_t> CompactGradients;
  std::vector<float> Gradients;
  unsigned long GradientVersion = 0;
  lumen::GradientMode GradientMode = lumen::GradientMode::Central;

  struct PreIntegratedSlot
  {
    lumen::PreIntegrationTable Table;
    unsigned long TableVersion = 0;
    double Range[2] = { 0, 0 };
    double Distance = 0.0;
    int Size = 0;
  };
  PreIntegratedSlot PreIntegrated[2];
  int NextPreIntegrated = 0;

  lumen::EmptySpaceMap EmptySpace;
  lumen::VisibleFootprint Footprint;
  unsigned long EmptySpaceDataVersion = 0;
  const std::uint16_t* EmptySpaceLabels = nullptr; // the labels BuildLabels saw
  unsigned long EmptySpaceLabelVoxelsState = 0;
  unsigned long EmptySpaceLabelState = 0;
  unsigned long EmptySpaceClassVersion = 0;
  int EmptySpaceMode = -1;
  float EmptySpaceIso = 0.f;

  lumen::ImageQuad Display;
  // Per-frame buffers, kept so that a frame of the same size allocates nothing.
  std::vector<unsigned char> Texture;
  std::vector<float> Depth;
  std::vector<float> WindowDepth;
  std::vector<float> Pixels;
};

lumenRayCastMapper::lumenRayCastMapper()
  : Impl(new Internals)
{
}

lumenRayCastMapper::~lumenRayCastMapper() = default;

lumen::RenderingCapabilities lumenRayCastMapper::GetCapabilities() const
{
  using lumen::BlendMode;
  lumen::RenderingCapabilities c;
  c.Blends = { BlendMode::Composite, BlendMode::MaximumIntensity, BlendMode::MinimumIntensity,
    BlendMode::AverageIntensity, BlendMode::Additive, BlendMode::IsoSurface };
  c.Interpolations = { lumen::Interpolation::Nearest, lumen::Interpolation::Linear,
    lumen::Interpolation::Cubic };
  c.Classifications = { lumen::Classification::Pre, lumen::Classification::Post };
  c.Gradients = { lumen::GradientMode::Central, lumen::GradientMode::Forward };
  c.IsoContourOpacity = true;
  c.TransferFunction2D = true;
  c.ImageSampleDistance = true;
  c.Jitter = true;
  c.EarlyTermination = true;
  c.BackToFront = true;
  c.PreIntegration = true;
  c.DoublePrecision = true;
  c.LabelBlends = { BlendMode::Composite, BlendMode::Additive };
  c.WideLabels = true;
  return c;
}

void lumenRayCastMapper::ApplyMapperOptions(const lumen::MapperOptions& options)
{
  this->SetAutoAdjustSampleDistances(options.Interactive);
  this->SetImageSampleDistance(options.ImageSampleDistance.value_or(1));
  this->SetJittering(options.Jitter);
  this->SetBackToFront(options.BackToFront);
  this->SetDoublePrecision(options.DoublePrecision);
  this->SetEarlyRayTerminationOpacity(options.EarlyTermination.value_or(1.0 - 1.0 / 512.0));
  if (options.IsoContour)
  {
    this->SetIsoContourOpacity(
      true, options.IsoContour->Value, options.IsoContour->Opacity, options.IsoContour->Radius);
  }
  else
  {
    this->SetIsoContourOpacity(false, 0.0, 1.0, 1.0);
  }
}

void lumenRayCastMapper::SetIsoContourOpacity(
  bool enabled, double value, double opacity, double radiusMm)
{
  this->Impl->IsoContour.reset();
  if (enabled)
  {
    this->Impl->IsoContour =
      lumen::IsoContourSettings{ value, std::clamp(opacity, 0.0, 1.0), std::max(radiusMm, 1e-9) };
  }
  this->Modified();
}

void lumenRayCastMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "InteractiveImageSampleDistance: " << this->InteractiveImageSampleDistance
     << "\n";
  os << indent << "AutoAdjustSampleDistances: " << this->AutoAdjustSampleDistances << "\n";
  os << indent << "InteractiveUpdateRate: " << this->InteractiveUpdateRate << "\n";
  os << indent << "EarlyRayTerminationOpacity: " << this->EarlyRayTerminationOpacity << "\n";
  os << indent << "Jittering: " << this->Jittering << "\n";
  os << indent << "BackToFront: " << this->BackToFront << "\n";
  os << indent << "DoublePrecision: " << this->DoublePrecision << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  const auto& iso = this->Impl->IsoContour;
  os << indent << "IsoContourOpacity: ";
  if (iso)
  {
    os << "f_v " << iso->Value << " alpha_v " << iso->Opacity << " r " << iso->Radius << "\n";
  }
  else
  {
    os << "off\n";
  }
}

bool lumenRayCastMapper::PrepareFrame(vtkRenderer* ren, vtkVolume* vol, int width, int height,
  double aspect, double sampleDistance, lumen::RayCastFrame& frame)
{
  Internals& impl = *this->Impl;
  PreparedVolume volume;
  if (!this->PrepareVolume(vol, volume))
  {
    return false;
  }
  this->PrepareGrid(volume);
  volume.Tables->IsoContour = impl.IsoContour;
  volume.Tables->CorrectFor(sampleDistance / volume.Tables->GetUnitDistance());
  frame.Setup.Labels = nullptr;
  if (volume.Labelled)
  {
    if (!this->PrepareLabels(volume, volume.Property->GetShade() != 0, sampleDistance))
    {
      return false;
    }
    frame.Setup.Labels = &this->GetLabels().GetField();
  }
  frame.Width = width;
  frame.Height = height;
  this->PrepareEmptySpace(volume, frame);
  this->PrepareView(ren, volume, width, height, aspect, frame);
  this->PrepareIntegration(ren, volume, sampleDistance, frame);
  if (this->PreIntegration && !this->PreparePreIntegration(volume, sampleDistance, frame))
  {
    return false;
  }
  this->PrepareLattice(frame);
  frame.Jitter = this->Jittering;
  frame.Double = this->DoublePrecision;
  this->LastFrame = FrameReport();
  this->LastFrame.SampleDistance = sampleDistance;
  return true;
}

// What the ray caster alone refuses: the combinations of its own settings that the shared core
// cannot evaluate.
const char* lumenRayCastMapper::CheckMapperRequest(vtkVolumeProperty*, lumen::BlendMode)
{
  if (this->PreIntegration && this->BackToFront)
  {
    return "pre-integration composites front to back only (no --back-to-front)";
  }
  if (this->PreIntegration && this->Impl->IsoContour)
  {
    return "pre-integration needs the volume's 1D transfer functions (no iso-contour opacity)";
  }
  if (this->GetLabelMap() && this->Impl->IsoContour)
  {
    return "labels need the volume's 1D transfer functions (no iso-contour opacity)";
  }
  return nullptr;
}

// The grid the rays sample: the base's float voxels and their 16-bit copy.
void lumenRayCastMapper::PrepareGrid(const PreparedVolume& volume)
{
  Internals& impl = *this->Impl;
  if (impl.GridVersion == volume.VoxelVersion && impl.Grid.Data == volume.Voxels->data())
  {
    return;
  }
  double range[2] = { volume.Range[0], volume.Range[1] };
  impl.Grid.Data = volume.Voxels->data();
  impl.Grid.Compact = lumen::MakeCompact(volume.Voxels->data(), volume.Voxels->size(), range,
                        impl.CompactVoxels, impl.Grid.CompactOffset)
    ? impl.CompactVoxels.data()
    : nullptr;
  for (int a = 0; a < 3; ++a)
  {
    impl.Grid.Dims[a] = volume.Dims[a];
  }
  impl.Grid.Stride[0] = 1;
  impl.Grid.Stride[1] = volume.Dims[0];
  impl.Grid.Stride[2] = static_cast<vtkIdType>(volume.Dims[0]) * volume.Dims[1];
  impl.GridVersion = volume.VoxelVersion;
}

// The empty-space map (ranges follow the data, flags the classification) and the box of the
// visible blocks, for the blends whose transparent samples contribute nothing.
void lumenRayCastMapper::PrepareEmptySpace(const PreparedVolume& volume, lumen::RayCastFrame& frame)
{
  Internals& impl = *this->Impl;
  lumen::IntegrationSetup& setup = frame.Setup;
  setup.EmptySpace = nullptr;
  const lumen::BlendMode blend = volume.Blend;
  const bool skippable = blend == lumen::BlendMode::Composite ||
    blend == lumen::BlendMode::Additive || blend == lumen::BlendMode::IsoSurface;
  if (!this->EmptySpaceSkipping || !skippable || impl.IsoContour)
  {
    return;
  }
  const lumen::SegmentClasses& labels = this->GetLabels();
  const int apron = this->CubicInterpolation ? 3 : 1;
  if (impl.EmptySpaceDataVersion != volume.VoxelVersion || impl.EmptySpace.GetApron() != apron)
  {
    impl.EmptySpace.Build(impl.Grid, apron);
    impl.EmptySpaceDataVersion = volume.VoxelVersion;
    impl.EmptySpaceMode = -1;
    impl.EmptySpaceLabels = nullptr;
  }
  const unsigned long labelState = setup.Labels ? labels.GetVersion() : 0;
  const std::uint16_t* labelVoxels = labels.GetVoxels().data();
  if (setup.Labels &&
    (impl.EmptySpaceLabels != labelVoxels ||
      impl.EmptySpaceLabelVoxelsState != labels.GetVoxelsVersion()))
  {
    impl.EmptySpace.BuildLabels(impl.Grid, labelVoxels);
    impl.EmptySpaceLabels = labelVoxels;
    impl.EmptySpaceLabelVoxelsState = labels.GetVoxelsVersion();
    impl.EmptySpaceMode = -1;
  }
  if (impl.EmptySpaceLabelState != labelState)
  {
    impl.EmptySpaceLabelState = labelState;
    impl.EmptySpaceMode = -1;
  }
  const float iso = blend == lumen::BlendMode::IsoSurface
    ? static_cast<float>(volume.Property->GetIsoSurfaceValues()->GetValue(0))
    : 0.f;
  const int mode = blend == lumen::BlendMode::IsoSurface ? 1 : 0;
  if (impl.EmptySpaceMode != mode || impl.EmptySpaceClassVersion != volume.TableVersion ||
    (mode == 1 && impl.EmptySpaceIso != iso))
  {
    if (mode == 1)
    {
      impl.EmptySpace.ClassifyContaining(iso);
    }
    else if (setup.Labels)
    {
      impl.EmptySpace.ClassifyLabelled(labels.GetField());
    }
    else
    {
      impl.EmptySpace.Classify(*volume.Tables);
    }
    impl.EmptySpaceMode = mode;
    impl.EmptySpaceClassVersion = volume.TableVersion;
    impl.EmptySpaceIso = iso;
  }
  setup.EmptySpace = &impl.EmptySpace;
  // Composite and additive rays visit only the box of the visible blocks (the isosurface search
  // keeps its whole range: it compares each sample with the one before).
  if (mode == 0)
  {
    double lo[3], hi[3];
    frame.HaveVisibleBox = impl.EmptySpace.VisibleBounds(lo, hi);
    frame.NothingVisible = !frame.HaveVisibleBox;
    for (int a = 0; a < 3; ++a)
    {
      frame.VisibleBox[a][0] = lo[a];
      frame.VisibleBox[a][1] = hi[a];
    }
  }
}

// The volume's box in index space, the camera, the covered pixels and the footprint of the
// visible blocks.
void lumenRayCastMapper::PrepareView(vtkRenderer* ren, const PreparedVolume& volume, int width,
  int height, double aspect, lumen::RayCastFrame& frame)
{
  Internals& impl = *this->Impl;
  std::copy(volume.WorldToIndex, volume.WorldToIndex + 16, frame.WorldToIndex);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      frame.Setup.GradientToWorld[r][c] = volume.GradientToWorld[r][c];
    }
  }
  // The closed box of the voxel centres, widened by a millionth of a voxel: a ray along a face
  // or an edge belongs to the volume whatever the last bit of its computed origin (its samples
  // are clamped onto the face), and the chord grows by at most that much.
  constexpr double boundaryTolerance = 1e-6;
  for (int a = 0; a < 3; ++a)
  {
    const int n = impl.Grid.Dims[a];
    frame.Box[a][0] = (n > 1 ? 0.0 : -0.5) - boundaryTolerance;
    frame.Box[a][1] = (n > 1 ? n - 1.0 : 0.5) + boundaryTolerance;
  }

  vtkCamera* camera = ren->GetActiveCamera();
  vtkMatrix4x4* projection = camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  vtkNew<vtkMatrix4x4> inverseProjection;
  vtkMatrix4x4::Invert(projection, inverseProjection);
  std::copy(
    inverseProjection->GetData(), inverseProjection->GetData() + 16, frame.InverseProjection);
  vtkNew<vtkMatrix4x4> indexToWorld;
  indexToWorld->DeepCopy(volume.IndexToWorld);
  vtkNew<vtkMatrix4x4> indexToClip;
  vtkMatrix4x4::Multiply4x4(projection, indexToWorld, indexToClip);
  lumen::CoverPixels(
    indexToClip->GetData(), frame.HaveVisibleBox ? frame.VisibleBox : frame.Box, frame);
  if (frame.NothingVisible)
  {
    frame.I1 = frame.J1 = -1;
  }
  // Within that rectangle, the cells whose rays can meet a visible block.
  frame.Footprint = nullptr;
  if (frame.HaveVisibleBox)
  {
    impl.Footprint.Build(impl.EmptySpace, indexToClip->GetData(), width, height);
    frame.Footprint = &impl.Footprint;
  }
}

// The integration core's setup: lights, blend, sampling, classification and shading.
void lumenRayCastMapper::PrepareIntegration(
  vtkRenderer* ren, const PreparedVolume& volume, double sampleDistance, lumen::RayCastFrame& frame)
{
  Internals& impl = *this->Impl;
  lumen::IntegrationSetup& setup = frame.Setup;
  vtkVolumeProperty* property = volume.Property;
  this->GatherLights(ren, lumen::IntegrationSetup::MaximumLights, setup.Lights);
  setup.Grid = &impl.Grid;
  setup.Tables = volume.Tables;
  setup.Blend = volume.Blend;
  setup.Interpolation = volume.Sampling;
  setup.PreClassification = this->PreClassification;
  setup.CentralDifferences = this->GradientMode == lumen::GradientMode::Central;
  setup.BackToFront = this->BackToFront;
  setup.Shade = property->GetShade() != 0;
  setup.SampleDistance = sampleDistance;
  setup.PreIntegrated = nullptr;
  setup.TerminationOpacity = this->EarlyRayTerminationOpacity;
  setup.IsoValue = volume.Blend == lumen::BlendMode::IsoSurface
    ? static_cast<float>(property->GetIsoSurfaceValues()->GetValue(0))
    : 0.f;
  setup.Ambient = property->GetAmbient();
  setup.Diffuse = property->GetDiffuse();
  setup.Specular = property->GetSpecular();
  setup.SpecularPower = property->GetSpecularPower();
  setup.TwoSidedLighting = ren->GetTwoSidedLighting() != 0;
}

// The slab table of pre-integration; two are kept, since the still and the interactive pass
// differ in their step.
bool lumenRayCastMapper::PreparePreIntegration(
  const PreparedVolume& volume, double sampleDistance, lumen::RayCastFrame& frame)
{
  Internals& impl = *this->Impl;
  Internals::PreIntegratedSlot* slot = nullptr;
  for (auto& candidate : impl.PreIntegrated)
  {
    if (candidate.Table.IsBuilt() && candidate.TableVersion == volume.TableVersion &&
      candidate.Range[0] == volume.Range[0] && candidate.Range[1] == volume.Range[1] &&
      candidate.Distance == sampleDistance && candidate.Size == this->PreIntegrationTableSize)
    {
      slot = &candidate;
      break;
    }
  }
  if (!slot)
  {
    slot = &impl.PreIntegrated[impl.NextPreIntegrated];
    impl.NextPreIntegrated = 1 - impl.NextPreIntegrated;
    try
    {
      slot->Table.Build(*volume.Tables, sampleDistance, this->PreIntegrationTableSize);
    }
    catch (const std::exception& e)
    {
      slot->Table = lumen::PreIntegrationTable();
      vtkErrorMacro(<< e.what());
      return false;
    }
    slot->TableVersion = volume.TableVersion;
    slot->Range[0] = volume.Range[0];
    slot->Range[1] = volume.Range[1];
    slot->Distance = sampleDistance;
    slot->Size = this->PreIntegrationTableSize;
  }
  frame.Setup.PreIntegrated = &slot->Table;
  return true;
}

// Lattice gradients, kept while the data and the difference scheme stay, when a gradient is
// needed and the interpolation is one they reproduce exactly (nearest, trilinear).
void lumenRayCastMapper::PrepareLattice(const lumen::RayCastFrame& frame)
{
  Internals& impl = *this->Impl;
  impl.Grid.Lattice = nullptr;
  impl.Grid.CompactLattice = nullptr;
  if (!frame.Setup.NeedsGradient() || this->CubicInterpolation)
  {
    return;
  }
  if (impl.GradientVersion != impl.GridVersion || impl.GradientMode != this->GradientMode)
  {
    const bool central = this->GradientMode == lumen::GradientMode::Central;
    if (lumen::ComputeCompactLattice(
          impl.Grid, central, impl.CompactGradients, impl.Grid.CompactLatticeScale))
    {
      std::vector<float>().swap(impl.Gradients);
    }
    else
    {
      std::vector<std::int16_t>().swap(impl.CompactGradients);
      lumen::ComputeLattice(impl.Grid, central, impl.Gradients);
    }
    impl.GradientVersion = impl.GridVersion;
    impl.GradientMode = this->GradientMode;
  }
  if (!impl.CompactGradients.empty())
  {
    impl.Grid.CompactLattice = impl.CompactGradients.data();
  }
  else
  {
    impl.Grid.Lattice = impl.Gradients.data();
  }
}

namespace
{
// The sample distance, coarsened when it would put more than MaximumSamplesPerRay across the
// volume's diagonal.
double BoundedSampleDistance(vtkObject* self, vtkVolume* vol, double requested)
{
  double bounds[6];
  vol->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  if (std::isfinite(diagonal) && diagonal / requested > MaximumSamplesPerRay)
  {
    const double coarser = diagonal / MaximumSamplesPerRay;
    vtkWarningWithObjectMacro(self,
      "sample distance " << requested << " gives more than " << MaximumSamplesPerRay
                         << " samples per ray; using " << coarser);
    return coarser;
  }
  return requested;
}
}

vtkSmartPointer<vtkImageData> lumenRayCastMapper::RenderToImage(
  vtkRenderer* ren, vtkVolume* vol, int width, int height)
{
  lumen::RayCastFrame frame;
  const double sampleDistance = BoundedSampleDistance(this, vol, this->SampleDistance);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_FLOAT, 4);
  float* rgba = static_cast<float*>(image->GetScalarPointer());
  std::fill(rgba, rgba + 4 * static_cast<size_t>(width) * height, 0.f);
  if (this->PrepareFrame(
        ren, vol, width, height, static_cast<double>(width) / height, sampleDistance, frame))
  {
    lumen::CastRays(frame, rgba, nullptr);
  }
  return image;
}

void lumenRayCastMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& impl = *this->Impl;
  vtkRenderWindow* window = ren->GetRenderWindow();
  int viewport[2], lowerLeft[2];
  ren->GetTiledSizeAndOrigin(&viewport[0], &viewport[1], &lowerLeft[0], &lowerLeft[1]);
  if (viewport[0] <= 0 || viewport[1] <= 0)
  {
    this->LastFrame = FrameReport();
    return;
  }
  int isd = this->ImageSampleDistance;
  double sampleDistance = this->SampleDistance;
  if (this->AutoAdjustSampleDistances && window &&
    window->GetDesiredUpdateRate() > this->InteractiveUpdateRate)
  {
    isd = std::max(isd, this->InteractiveImageSampleDistance);
    sampleDistance *= 2.0;
  }
  sampleDistance = BoundedSampleDistance(this, vol, sampleDistance);
  const int width = (viewport[0] + isd - 1) / isd;
  const int height = (viewport[1] + isd - 1) / isd;

  lumen::RayCastFrame frame;
  if (!this->PrepareFrame(
        ren, vol, width, height, ren->GetTiledAspectRatio(), sampleDistance, frame))
  {
    return;
  }
  this->ReadSceneDepth(ren, isd, width, height, frame);

  // Premultiplied RGBA8 of the covered part, drawn over the viewport in front of the geometry
  // (the rays already stopped at it), each texel centre where its ray was cast. The part's
  // margin of one pixel holds no ray that meets the volume, so the magnified image of a coarser
  // grid is the same as that of the whole.
  const lumen::ImagePart part = lumen::CoveredPart(frame);
  std::vector<float>& rgba = impl.Pixels;
  rgba.resize(4 * static_cast<size_t>(width) * height);
  impl.Texture.resize(4 * static_cast<size_t>(part.Width) * part.Height);
  lumen::CastRays(frame, rgba.data(), impl.Texture.data());
  const char* error = impl.Display.Draw(ren, width, height, part, impl.Texture.data());
  if (*error)
  {
    vtkErrorMacro(<< error);
  }
}

// Opaque geometry rendered before the volume bounds the rays: the nearest depth over each image
// pixel's footprint. A renderer that cleared its depth buffer and holds only volumes (and 2D
// overlays, drawn after) has none, and its z-buffer is not read back.
void lumenRayCastMapper::ReadSceneDepth(
  vtkRenderer* ren, int isd, int width, int height, lumen::RayCastFrame& frame)
{
  Internals& impl = *this->Impl;
  frame.Depth = nullptr;
  if (!lumen::SceneMayHaveDepth(ren))
  {
    return;
  }
  vtkRenderWindow* window = ren->GetRenderWindow();
  int viewport[2], lowerLeft[2];
  ren->GetTiledSizeAndOrigin(&viewport[0], &viewport[1], &lowerLeft[0], &lowerLeft[1]);
  std::vector<float>& windowDepth = impl.WindowDepth;
  windowDepth.assign(static_cast<size_t>(viewport[0]) * viewport[1], 1.f);
  if (window &&
    window->GetZbufferData(lowerLeft[0], lowerLeft[1], lowerLeft[0] + viewport[0] - 1,
      lowerLeft[1] + viewport[1] - 1, windowDepth.data()) != VTK_OK)
  {
    std::fill(windowDepth.begin(), windowDepth.end(), 1.f);
  }
  impl.Depth.assign(static_cast<size_t>(width) * height, 1.f);
  bool anyDepth = false;
  for (int y = 0; y < viewport[1]; ++y)
  {
    for (int x = 0; x < viewport[0]; ++x)
    {
      const float z = windowDepth[static_cast<size_t>(y) * viewport[0] + x];
      float& d = impl.Depth[static_cast<size_t>(y / isd) * width + x / isd];
      d = std::min(d, z);
      anyDepth = anyDepth || z < 1.f;
    }
  }
  frame.Depth = anyDepth ? impl.Depth.data() : nullptr;
}

void lumenRayCastMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Impl->Display.ReleaseGraphicsResources(window);
}
