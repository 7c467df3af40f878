#include "lumenRayCastMapper.h"

#include "lumenClassifier.h"
#include "lumenEmptySpaceMap.h"
#include "lumenImageQuad.h"
#include "lumenLabelField.h"
#include "lumenPreIntegration.h"
#include "lumenRayIntegrator.h"
#include "lumenSceneDepth.h"
#include "lumenSceneLights.h"
#include "lumenSegmentClasses.h"
#include "lumenVisibleFootprint.h"
#include "lumenVolumePropertyBuilder.h"

#include <vtkCamera.h>
#include <vtkContourValues.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkMath.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSMPTools.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(lumenRayCastMapper)

namespace
{
constexpr double MaximumSamplesPerRay = 1e6;

// A deterministic per-pixel value in [0, 1) for jittering.
double PixelHash(int i, int j)
{
  std::uint64_t x = (static_cast<std::uint64_t>(i) << 32) ^ static_cast<std::uint32_t>(j);
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  x ^= x >> 31;
  return static_cast<double>(x >> 11) * 0x1.0p-53;
}

void Transform(const double m[16], const double in[4], double out[4])
{
  for (int r = 0; r < 4; ++r)
  {
    out[r] = m[4 * r] * in[0] + m[4 * r + 1] * in[1] + m[4 * r + 2] * in[2] + m[4 * r + 3] * in[3];
  }
}

lumen::BlendMode LumenBlend(int vtkBlend, bool& supported)
{
  supported = true;
  switch (vtkBlend)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND:
      return lumen::BlendMode::Composite;
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return lumen::BlendMode::MaximumIntensity;
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      return lumen::BlendMode::MinimumIntensity;
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return lumen::BlendMode::AverageIntensity;
    case vtkVolumeMapper::ADDITIVE_BLEND:
      return lumen::BlendMode::Additive;
    case vtkVolumeMapper::ISOSURFACE_BLEND:
      return lumen::BlendMode::IsoSurface;
    default:
      supported = false;
      return lumen::BlendMode::Composite;
  }
}
}

struct lumenRayCastMapper::Internals
{
  // The volume as float voxels, rebuilt when the input or its scalars change, and as 16-bit
  // offsets when its values allow (lumen::MakeCompact), which the rays sample.
  std::vector<float> Voxels;
  std::vector<std::uint16_t> CompactVoxels;
  lumen::VolumeGrid Grid;
  vtkMTimeType VoxelTime = 0;
  vtkImageData* VoxelSource = nullptr;
  double Range[2] = { 0, 0 };
  bool IntegerData = false;

  lumen::Classifier Tables;
  vtkMTimeType TableTime = 0;
  vtkVolumeProperty* TableProperty = nullptr;
  double TableRange[2] = { 0, 0 };
  std::optional<lumen::IsoContourSettings> IsoContour;

  // Lattice gradients: 16-bit when the compact voxels' differences fit (half the memory; their
  // scale is kept in Grid), else float; one of the two is kept.
  std::vector<std::int16_t> CompactGradients;
  std::vector<float> Gradients;
  vtkMTimeType GradientTime = 0;
  int GradientMode = -1;

  // Labels: the map, its segments and the field the integrator reads (shared with the slicer).
  lumen::SegmentClasses Labels;

  struct PreIntegratedSlot
  {
    lumen::PreIntegrationTable Table;
    vtkMTimeType TableTime = 0;
    double Range[2] = { 0, 0 };
    double Distance = 0.0;
    int Size = 0;
  };
  PreIntegratedSlot PreIntegrated[2];
  int NextPreIntegrated = 0;

  lumen::EmptySpaceMap EmptySpace;
  lumen::VisibleFootprint Footprint;
  vtkMTimeType EmptySpaceDataTime = 0;
  const std::uint16_t* EmptySpaceLabels = nullptr; // the labels BuildLabels saw
  unsigned long EmptySpaceLabelVoxelsState = 0;
  unsigned long EmptySpaceLabelState = 0;
  vtkMTimeType EmptySpaceClassTime = 0;
  int EmptySpaceMode = -1;
  float EmptySpaceIso = 0.f;

  lumen::ImageQuad Display;
  // Per-frame buffers, kept so that a frame of the same size allocates nothing.
  std::vector<unsigned char> Texture;
  std::vector<float> Depth;
  std::vector<float> WindowDepth;
  std::vector<float> Pixels;

  // Index (relative to the extent's first voxel) to world, as a 4x4 row-major matrix.
  double IndexToWorld[16];
  double WorldToIndex[16];
  double Box[3][2];
};

lumenRayCastMapper::lumenRayCastMapper()
  : Impl(new Internals)
{
}

lumenRayCastMapper::~lumenRayCastMapper() = default;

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

void lumenRayCastMapper::SetLabelMap(vtkImageData* labels)
{
  if (this->Impl->Labels.SetLabelMap(labels))
  {
    this->Modified();
  }
}

vtkImageData* lumenRayCastMapper::GetLabelMap()
{
  return this->Impl->Labels.GetLabelMap();
}

void lumenRayCastMapper::SetSegments(const lumen::SegmentTable& table)
{
  this->Impl->Labels.SetSegments(table);
  this->Modified();
}

const lumen::SegmentTable& lumenRayCastMapper::GetSegments() const
{
  return this->Impl->Labels.GetSegments();
}

void lumenRayCastMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "InteractiveImageSampleDistance: " << this->InteractiveImageSampleDistance
     << "\n";
  os << indent << "AutoAdjustSampleDistances: " << this->AutoAdjustSampleDistances << "\n";
  os << indent << "InteractiveUpdateRate: " << this->InteractiveUpdateRate << "\n";
  os << indent << "EarlyRayTerminationOpacity: " << this->EarlyRayTerminationOpacity << "\n";
  os << indent << "Jittering: " << this->Jittering << "\n";
  os << indent << "CubicInterpolation: " << this->CubicInterpolation << "\n";
  os << indent << "PreClassification: " << this->PreClassification << "\n";
  os << indent << "PreIntegration: " << this->PreIntegration << "\n";
  os << indent << "PreIntegrationTableSize: " << this->PreIntegrationTableSize << "\n";
  os << indent
     << "GradientMode: " << (this->GradientMode == CENTRAL_DIFFERENCES ? "central" : "forward")
     << "\n";
  os << indent << "BackToFront: " << this->BackToFront << "\n";
  os << indent << "DoublePrecision: " << this->DoublePrecision << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "LabelMap: " << this->Impl->Labels.GetLabelMap() << " ("
     << this->Impl->Labels.GetSegments().Segments.size() << " segments)\n";
  os << indent << "NearestLabels: " << this->NearestLabels << "\n";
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

// Everything one frame needs, prepared once and read by all threads.
struct lumenRayCastMapper::Frame
{
  lumen::IntegrationSetup Setup;
  double InverseProjection[16];
  double WorldToIndex[16];
  double Box[3][2];
  int Width = 0, Height = 0;
  bool Jitter = false;
  bool Double = false;
  const float* Depth = nullptr; // per image pixel, window depth in [0, 1]; nullptr: none
  bool HaveVisibleBox = false;  // rays visit only [VisibleBox] (empty-space skipping on)
  bool NothingVisible = false;
  double VisibleBox[3][2];
  // The pixels whose rays can meet the box the rays visit, inclusive: [I0, I1] × [J0, J1].
  int I0 = 0, I1 = -1, J0 = 0, J1 = -1;
  // Within them, where rays can meet visible blocks; nullptr: everywhere.
  const lumen::VisibleFootprint* Footprint = nullptr;
};

namespace
{
// Rays gathered into bundles for lumen::IntegrateRays, each with the pixel it fills.
template <typename Real>
struct RayBundle
{
  explicit RayBundle(const lumen::IntegrationSetup& setup)
    : Setup(setup)
  {
  }

  const lumen::IntegrationSetup& Setup;
  lumen::IndexRay<Real> Rays[lumen::MaximumBundle];
  float* Pixels[lumen::MaximumBundle];
  int Count = 0;

  void Add(const lumen::IndexRay<Real>& ray, float* pixel)
  {
    this->Rays[this->Count] = ray;
    this->Pixels[this->Count] = pixel;
    if (++this->Count == lumen::MaximumBundle)
    {
      this->Flush();
    }
  }
  void Flush()
  {
    Real rgba[lumen::MaximumBundle][4];
    lumen::IntegrateRays(this->Setup, this->Rays, this->Count, rgba);
    for (int r = 0; r < this->Count; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        this->Pixels[r][c] = static_cast<float>(rgba[r][c]);
      }
    }
    this->Count = 0;
  }
};

// The rays of up to SpanRays neighbouring pixels of a row, set up together: every step is a
// loop over the pixels with no branch, in structure-of-arrays form, which the compiler
// vectorizes (the divisions and square roots of the set-up are most of a coarse frame's cost per
// ray when done one ray at a time).
constexpr int SpanRays = 16;
struct SpanSetup
{
  double Near[3][SpanRays];    // world position on the near plane
  double View[3][SpanRays];    // unit world direction
  double Length[SpanRays];     // near to far plane, or to the depth buffer's surface
  double Origin[3][SpanRays];  // index space
  double Dir[3][SpanRays];     // index space, per world unit
  double Inverse[3][SpanRays]; // 1 / Dir (0 where the ray runs parallel to the axis)
  double Enter[SpanRays], Exit[SpanRays];
  double VisibleEnter[SpanRays], VisibleExit[SpanRays];
};

// The slab test of Count rays against an index-space box, narrowing [t0, t1] (t1 < t0: missed).
// An axis a ray runs parallel to either holds it or misses it.
void ClipSpan(const SpanSetup& s, int count, const double box[3][2], double* t0, double* t1)
{
  for (int a = 0; a < 3; ++a)
  {
    const double lo = box[a][0], hi = box[a][1];
    for (int r = 0; r < count; ++r)
    {
      const double o = s.Origin[a][r];
      const double inv = s.Inverse[a][r];
      const double ta = (lo - o) * inv, tb = (hi - o) * inv;
      const bool parallel = inv == 0.0;
      const bool inside = o >= lo && o <= hi;
      const double near = parallel ? (inside ? t0[r] : 1.0) : std::min(ta, tb);
      const double far = parallel ? (inside ? t1[r] : 0.0) : std::max(ta, tb);
      t0[r] = std::max(t0[r], near);
      t1[r] = std::min(t1[r], far);
    }
  }
}

// Adds the rays of pixels [i0, i1) of row j, whose first pixel is `out`, to `bundle` (which
// fills them when it is flushed); pixels outside the covered rectangle, and those whose rays miss
// the box, stay as they are (transparent).
template <typename Real>
void CastSpan(
  const lumenRayCastMapper::Frame& f, int j, int i0, int i1, float* out, RayBundle<Real>& bundle)
{
  if (j < f.J0 || j > f.J1)
  {
    return;
  }
  // Along a row the pixel's homogeneous near and far points are affine in its x: those of
  // pixel 0 plus i times the inverse projection's first column scaled by the pixel width 2/W.
  const double y = 2.0 * (j + 0.5) / f.Height - 1.0;
  const double x0 = 1.0 / f.Width - 1.0, dx = 2.0 / f.Width;
  double near0[4], far0[4], step[4];
  {
    const double ndcNear[4] = { x0, y, -1.0, 1.0 }, ndcFar[4] = { x0, y, 1.0, 1.0 };
    Transform(f.InverseProjection, ndcNear, near0);
    Transform(f.InverseProjection, ndcFar, far0);
    for (int r = 0; r < 4; ++r)
    {
      step[r] = f.InverseProjection[4 * r] * dx;
    }
  }
  const double* m = f.WorldToIndex;
  SpanSetup s;
  const int last = std::min(f.I1, i1 - 1);
  for (int first = std::max(f.I0, i0); first <= last; first += SpanRays)
  {
    const int count = std::min(SpanRays, last - first + 1);
    for (int r = 0; r < count; ++r)
    {
      const double i = first + r;
      const double nw = 1.0 / (near0[3] + i * step[3]);
      const double fw = 1.0 / (far0[3] + i * step[3]);
      double length2 = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        s.Near[a][r] = (near0[a] + i * step[a]) * nw;
        s.View[a][r] = (far0[a] + i * step[a]) * fw - s.Near[a][r];
        length2 += s.View[a][r] * s.View[a][r];
      }
      const double length = std::sqrt(length2);
      // A degenerate ray (zero or non-finite length) gets no direction and misses below.
      const bool valid = length > 0.0 && length < std::numeric_limits<double>::infinity();
      const double inverseLength = valid ? 1.0 / length : 0.0;
      s.Length[r] = valid ? length : -1.0;
      for (int a = 0; a < 3; ++a)
      {
        s.View[a][r] *= inverseLength;
      }
    }
    if (f.Footprint)
    {
      // A ray that meets no visible block is not cast (kept out of the loop above, which the
      // compiler vectorizes).
      for (int r = 0; r < count; ++r)
      {
        if (!f.Footprint->Covers(first + r, j))
        {
          s.Length[r] = -1.0;
        }
      }
    }
    if (f.Depth)
    {
      // Opaque geometry ends the ray at its surface (few pixels; one at a time).
      for (int r = 0; r < count; ++r)
      {
        const int i = first + r;
        const double z = f.Depth[static_cast<size_t>(j) * f.Width + i];
        if (z < 1.0 && s.Length[r] > 0.0)
        {
          double hitH[4];
          const double x = 2.0 * (i + 0.5) / f.Width - 1.0;
          const double ndcHit[4] = { x, y, 2.0 * z - 1.0, 1.0 };
          Transform(f.InverseProjection, ndcHit, hitH);
          double along = 0;
          for (int a = 0; a < 3; ++a)
          {
            along += (hitH[a] / hitH[3] - s.Near[a][r]) * s.View[a][r];
          }
          s.Length[r] = std::min(s.Length[r], along);
        }
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      const double* row = m + 4 * a;
      for (int r = 0; r < count; ++r)
      {
        s.Origin[a][r] =
          row[0] * s.Near[0][r] + row[1] * s.Near[1][r] + row[2] * s.Near[2][r] + row[3];
        const double d = row[0] * s.View[0][r] + row[1] * s.View[1][r] + row[2] * s.View[2][r];
        s.Dir[a][r] = d;
        s.Inverse[a][r] = std::abs(d) < 1e-300 ? 0.0 : 1.0 / d;
      }
    }
    for (int r = 0; r < count; ++r)
    {
      s.Enter[r] = 0.0;
      s.Exit[r] = s.Length[r];
    }
    ClipSpan(s, count, f.Box, s.Enter, s.Exit);
    if (f.HaveVisibleBox && !f.NothingVisible)
    {
      for (int r = 0; r < count; ++r)
      {
        s.VisibleEnter[r] = s.Enter[r];
        s.VisibleExit[r] = s.Exit[r];
      }
      ClipSpan(s, count, f.VisibleBox, s.VisibleEnter, s.VisibleExit);
    }

    for (int r = 0; r < count; ++r)
    {
      if (!(s.Exit[r] > s.Enter[r]))
      {
        continue; // misses the box (or degenerate): stays transparent
      }
      lumen::IndexRay<Real> ray;
      for (int a = 0; a < 3; ++a)
      {
        ray.Origin[a] = static_cast<Real>(s.Origin[a][r]);
        ray.Direction[a] = static_cast<Real>(s.Dir[a][r]);
        ray.ViewDir[a] = static_cast<Real>(s.View[a][r]);
      }
      ray.Enter = static_cast<Real>(s.Enter[r]);
      ray.Exit = static_cast<Real>(s.Exit[r]);
      ray.VisibleEnter = ray.Enter;
      ray.VisibleExit = ray.Exit;
      if (f.NothingVisible)
      {
        ray.VisibleEnter = ray.Exit;
        ray.VisibleExit = ray.Enter - Real(1);
      }
      else if (f.HaveVisibleBox)
      {
        const bool meets = s.VisibleExit[r] > s.VisibleEnter[r];
        ray.VisibleEnter = static_cast<Real>(s.VisibleEnter[r]);
        ray.VisibleExit =
          meets ? static_cast<Real>(s.VisibleExit[r]) : static_cast<Real>(s.VisibleEnter[r] - 1.0);
      }
      ray.Jitter = f.Jitter ? static_cast<Real>(PixelHash(first + r, j)) : Real(0);
      bundle.Add(ray, out + 4 * (first + r));
    }
  }
}

// Casts the rays of pixels [i0, i1) × [j0, j1) into the image `rgba`, in bundles of up to
// lumen::MaximumBundle across the rows.
template <typename Real>
void CastTile(const lumenRayCastMapper::Frame& f, int i0, int i1, int j0, int j1, float* rgba)
{
  RayBundle<Real> bundle(f.Setup);
  for (int j = j0; j < j1; ++j)
  {
    CastSpan<Real>(f, j, i0, i1, rgba + 4 * static_cast<size_t>(j) * f.Width, bundle);
  }
  bundle.Flush();
}

// The pixels whose rays can meet the index-space box (lumen::ProjectedPixels); every pixel when
// a corner lies at or behind the eye plane.
void CoveredPixels(const double indexToClip[16], const double box[3][2], int width, int height,
  lumenRayCastMapper::Frame& f)
{
  int first[2], last[2];
  if (!lumen::ProjectedPixels(indexToClip, box, width, height, first, last))
  {
    f.I0 = f.J0 = 0;
    f.I1 = width - 1;
    f.J1 = height - 1;
    return;
  }
  f.I0 = first[0];
  f.I1 = last[0];
  f.J0 = first[1];
  f.J1 = last[1];
}
}

bool lumenRayCastMapper::PrepareFrame(vtkRenderer* ren, vtkVolume* vol, int width, int height,
  double aspect, double sampleDistance, Frame& frame)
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
  vtkDataArray* scalars = input ? input->GetPointData()->GetScalars() : nullptr;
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
  bool supported = true;
  const lumen::BlendMode blend = LumenBlend(this->BlendMode, supported);
  if (!supported)
  {
    vtkErrorMacro("blend mode " << this->BlendMode << " is not supported");
    return false;
  }
  if (this->PreClassification && property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D)
  {
    vtkErrorMacro("pre-classification classifies voxels by value alone; a 2D transfer function "
                  "needs post-classification");
    return false;
  }
  if (this->PreClassification && this->CubicInterpolation)
  {
    vtkErrorMacro("pre-classification needs nearest or linear interpolation, not cubic");
    return false;
  }
  if (blend == lumen::BlendMode::IsoSurface &&
    property->GetIsoSurfaceValues()->GetNumberOfContours() < 1)
  {
    vtkErrorMacro("the isosurface blend needs an iso-value in the property's IsoSurfaceValues");
    return false;
  }

  // Voxels.
  const vtkMTimeType dataTime = std::max(input->GetMTime(), scalars->GetMTime());
  if (impl.VoxelSource != input || impl.VoxelTime != dataTime)
  {
    if (!lumen::ConvertScalars(scalars, impl.Voxels, impl.Range))
    {
      vtkErrorMacro("unsupported scalar type " << scalars->GetDataTypeAsString());
      return false;
    }
    impl.IntegerData = scalars->GetDataType() != VTK_FLOAT && scalars->GetDataType() != VTK_DOUBLE;
    int dims[3];
    input->GetDimensions(dims);
    impl.Grid.Data = impl.Voxels.data();
    impl.Grid.Compact = lumen::MakeCompact(impl.Voxels.data(), impl.Voxels.size(), impl.Range,
                          impl.CompactVoxels, impl.Grid.CompactOffset)
      ? impl.CompactVoxels.data()
      : nullptr;
    for (int a = 0; a < 3; ++a)
    {
      impl.Grid.Dims[a] = dims[a];
    }
    impl.Grid.Stride[0] = 1;
    impl.Grid.Stride[1] = dims[0];
    impl.Grid.Stride[2] = static_cast<vtkIdType>(dims[0]) * dims[1];
    impl.VoxelSource = input;
    impl.VoxelTime = dataTime;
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
  }
  impl.Tables.IsoContour = impl.IsoContour;
  impl.Tables.CorrectFor(sampleDistance / impl.Tables.GetUnitDistance());

  // Empty-space map: ranges follow the data, flags the classification.
  lumen::IntegrationSetup& setup = frame.Setup;
  setup.EmptySpace = nullptr;
  const bool skippable = blend == lumen::BlendMode::Composite ||
    blend == lumen::BlendMode::Additive || blend == lumen::BlendMode::IsoSurface;
  setup.Labels = nullptr;
  if (impl.Labels.GetLabelMap())
  {
    if (!this->PrepareLabels(input, property, sampleDistance))
    {
      return false;
    }
    setup.Labels = &impl.Labels.GetField();
  }
  if (this->EmptySpaceSkipping && skippable && !impl.IsoContour)
  {
    const int apron = this->CubicInterpolation ? 3 : 1;
    if (impl.EmptySpaceDataTime != impl.VoxelTime || impl.EmptySpace.GetApron() != apron)
    {
      impl.EmptySpace.Build(impl.Grid, apron);
      impl.EmptySpaceDataTime = impl.VoxelTime;
      impl.EmptySpaceMode = -1;
      impl.EmptySpaceLabels = nullptr;
    }
    const unsigned long labelState = setup.Labels ? impl.Labels.GetVersion() : 0;
    const std::uint16_t* labelVoxels = impl.Labels.GetVoxels().data();
    if (setup.Labels &&
      (impl.EmptySpaceLabels != labelVoxels ||
        impl.EmptySpaceLabelVoxelsState != impl.Labels.GetVoxelsVersion()))
    {
      impl.EmptySpace.BuildLabels(impl.Grid, labelVoxels);
      impl.EmptySpaceLabels = labelVoxels;
      impl.EmptySpaceLabelVoxelsState = impl.Labels.GetVoxelsVersion();
      impl.EmptySpaceMode = -1;
    }
    if (impl.EmptySpaceLabelState != labelState)
    {
      impl.EmptySpaceLabelState = labelState;
      impl.EmptySpaceMode = -1;
    }
    const float iso = blend == lumen::BlendMode::IsoSurface
      ? static_cast<float>(property->GetIsoSurfaceValues()->GetValue(0))
      : 0.f;
    const int mode = blend == lumen::BlendMode::IsoSurface ? 1 : 0;
    if (impl.EmptySpaceMode != mode || impl.EmptySpaceClassTime != impl.TableTime ||
      (mode == 1 && impl.EmptySpaceIso != iso))
    {
      if (mode == 1)
      {
        impl.EmptySpace.ClassifyContaining(iso);
      }
      else if (setup.Labels)
      {
        impl.EmptySpace.ClassifyLabelled(impl.Labels.GetField());
      }
      else
      {
        impl.EmptySpace.Classify(impl.Tables);
      }
      impl.EmptySpaceMode = mode;
      impl.EmptySpaceClassTime = impl.TableTime;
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
  vtkNew<vtkMatrix4x4> worldToIndex;
  vtkMatrix4x4::Invert(indexToWorld, worldToIndex);
  std::copy(worldToIndex->GetData(), worldToIndex->GetData() + 16, frame.WorldToIndex);
  double jacobian[3][3], inverse[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      jacobian[r][c] = indexToWorld->GetElement(r, c);
    }
  }
  vtkMath::Invert3x3(jacobian, inverse);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      setup.GradientToWorld[r][c] = inverse[c][r];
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

  // Camera.
  vtkCamera* camera = ren->GetActiveCamera();
  vtkMatrix4x4* projection = camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  vtkNew<vtkMatrix4x4> inverseProjection;
  vtkMatrix4x4::Invert(projection, inverseProjection);
  std::copy(
    inverseProjection->GetData(), inverseProjection->GetData() + 16, frame.InverseProjection);
  vtkNew<vtkMatrix4x4> indexToClip;
  vtkMatrix4x4::Multiply4x4(projection, indexToWorld, indexToClip);
  CoveredPixels(indexToClip->GetData(), frame.HaveVisibleBox ? frame.VisibleBox : frame.Box, width,
    height, frame);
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

  // Lights: the renderer's, else a headlight.
  const size_t lightsOn =
    lumen::CollectLights(ren, lumen::IntegrationSetup::MaximumLights, setup.Lights);
  if (lightsOn > setup.Lights.size())
  {
    vtkWarningMacro("the renderer has " << lightsOn << " lights on; only the first "
                                        << setup.Lights.size() << " shade");
  }

  setup.Grid = &impl.Grid;
  setup.Tables = &impl.Tables;
  setup.Blend = blend;
  setup.Interpolation = this->CubicInterpolation ? lumen::SampleInterpolation::CatmullRom
    : property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION
    ? lumen::SampleInterpolation::Nearest
    : lumen::SampleInterpolation::Linear;
  setup.PreClassification = this->PreClassification;
  setup.CentralDifferences = this->GradientMode == CENTRAL_DIFFERENCES;
  setup.BackToFront = this->BackToFront;
  setup.Shade = property->GetShade() != 0;
  setup.SampleDistance = sampleDistance;
  setup.PreIntegrated = nullptr;
  if (this->PreIntegration)
  {
    const bool emission =
      blend == lumen::BlendMode::Composite || blend == lumen::BlendMode::Additive;
    const char* refused = !emission ? "applies to the composite and additive blends only"
      : this->PreClassification     ? "and pre-classification exclude each other"
      : this->BackToFront           ? "composites front to back only (no --back-to-front)"
      : setup.Labels                ? "does not combine with label maps"
      : (impl.Tables.Uses2D() || impl.IsoContour)
      ? "needs the volume's 1D transfer functions (no 2D table, no iso-contour opacity)"
      : impl.Tables.UsesGradientOpacity()
      ? "does not implement gradient opacity (the slab table has no gradient axis)"
      : nullptr;
    if (refused)
    {
      vtkErrorMacro("pre-integration " << refused);
      return false;
    }
    // Two tables are kept: the still and the interactive pass differ in their step.
    Internals::PreIntegratedSlot* slot = nullptr;
    for (auto& candidate : impl.PreIntegrated)
    {
      if (candidate.Table.IsBuilt() && candidate.TableTime == impl.TableTime &&
        candidate.Range[0] == impl.Range[0] && candidate.Range[1] == impl.Range[1] &&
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
        slot->Table.Build(impl.Tables, sampleDistance, this->PreIntegrationTableSize);
      }
      catch (const std::exception& e)
      {
        slot->Table = lumen::PreIntegrationTable();
        vtkErrorMacro(<< e.what());
        return false;
      }
      slot->TableTime = impl.TableTime;
      slot->Range[0] = impl.Range[0];
      slot->Range[1] = impl.Range[1];
      slot->Distance = sampleDistance;
      slot->Size = this->PreIntegrationTableSize;
    }
    setup.PreIntegrated = &slot->Table;
  }
  setup.TerminationOpacity = this->EarlyRayTerminationOpacity;
  setup.IsoValue = blend == lumen::BlendMode::IsoSurface
    ? static_cast<float>(property->GetIsoSurfaceValues()->GetValue(0))
    : 0.f;
  setup.Ambient = property->GetAmbient();
  setup.Diffuse = property->GetDiffuse();
  setup.Specular = property->GetSpecular();
  setup.SpecularPower = property->GetSpecularPower();
  setup.TwoSidedLighting = ren->GetTwoSidedLighting() != 0;

  // Lattice gradients, kept while the data and the difference scheme stay, when a gradient is
  // needed and the interpolation is one they reproduce exactly (nearest, trilinear).
  impl.Grid.Lattice = nullptr;
  impl.Grid.CompactLattice = nullptr;
  if (setup.NeedsGradient() && !this->CubicInterpolation)
  {
    if (impl.GradientTime != impl.VoxelTime || impl.GradientMode != this->GradientMode)
    {
      const bool central = this->GradientMode == CENTRAL_DIFFERENCES;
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
      impl.GradientTime = impl.VoxelTime;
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

  frame.Width = width;
  frame.Height = height;
  frame.Jitter = this->Jittering;
  frame.Double = this->DoublePrecision;
  return true;
}

bool lumenRayCastMapper::PrepareLabels(
  vtkImageData* input, vtkVolumeProperty* property, double sampleDistance)
{
  Internals& impl = *this->Impl;
  if (this->BlendMode != COMPOSITE_BLEND && this->BlendMode != ADDITIVE_BLEND)
  {
    vtkErrorMacro("labels need the composite or additive blend");
    return false;
  }
  if (this->PreClassification || this->CubicInterpolation)
  {
    vtkErrorMacro("labels need post-classification with nearest or linear interpolation");
    return false;
  }
  if (impl.Tables.Uses2D() || impl.IsoContour)
  {
    vtkErrorMacro("labels need the volume's 1D transfer functions (no 2D table, no iso-contour "
                  "opacity)");
    return false;
  }
  int dims[3];
  input->GetDimensions(dims);
  const std::string error = impl.Labels.Prepare(dims, impl.Tables, property->GetShade() != 0,
    impl.Range, impl.IntegerData, impl.VoxelTime, sampleDistance,
    this->NearestLabels ? lumen::LabelField::Lookup::Nearest : lumen::LabelField::Lookup::Smooth);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return false;
  }
  return true;
}

namespace
{
// The pixels whose rays are cast: the covered rectangle within the image (empty when no ray can
// meet what the rays visit). Outside it the image is transparent.
lumen::ImagePart CoveredPart(const lumenRayCastMapper::Frame& frame)
{
  lumen::ImagePart part;
  part.X = std::max(frame.I0, 0);
  part.Y = std::max(frame.J0, 0);
  part.Width = std::max(std::min(frame.I1, frame.Width - 1) - part.X + 1, 0);
  part.Height = std::max(std::min(frame.J1, frame.Height - 1) - part.Y + 1, 0);
  return part;
}
}

void lumenRayCastMapper::CastRays(const Frame& frame, float* rgba, unsigned char* bytes)
{
  // Square tiles, not rows: neighbouring rays in both image directions read the same voxels, and
  // a tile's working set stays in the core's cache. Each tile clears its own pixels (rays that
  // cannot meet the box are not cast) and, for the display, converts them while they are hot.
  // Only the covered part is tiled: no pixel outside it is cleared, cast or converted.
  const lumen::ImagePart part = CoveredPart(frame);
  if (part.Empty())
  {
    return;
  }
  constexpr int tile = 16;
  const int tilesX = (part.Width + tile - 1) / tile;
  const int tilesY = (part.Height + tile - 1) / tile;
  vtkSMPTools::For(0, static_cast<vtkIdType>(tilesX) * tilesY, 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        const int i0 = part.X + static_cast<int>(t % tilesX) * tile;
        const int j0 = part.Y + static_cast<int>(t / tilesX) * tile;
        const int i1 = std::min(i0 + tile, part.X + part.Width);
        const int j1 = std::min(j0 + tile, part.Y + part.Height);
        // A tile whose rays cannot meet a visible block is transparent without casting them.
        const bool cast = !frame.Footprint || frame.Footprint->CoversAny(i0, i1, j0, j1);
        for (int j = j0; j < j1; ++j)
        {
          float* row = rgba + 4 * static_cast<size_t>(j) * frame.Width;
          std::fill(row + 4 * i0, row + 4 * i1, 0.f);
        }
        if (cast && frame.Double)
        {
          CastTile<double>(frame, i0, i1, j0, j1, rgba);
        }
        else if (cast)
        {
          CastTile<float>(frame, i0, i1, j0, j1, rgba);
        }
        for (int j = j0; j < j1 && bytes; ++j)
        {
          // Premultiplied RGBA8, rounded to nearest; min and max (the pixels are finite) and an
          // integer conversion, which the compiler vectorizes.
          const float* in = rgba + 4 * (static_cast<size_t>(j) * frame.Width + i0);
          unsigned char* out =
            bytes + 4 * (static_cast<size_t>(j - part.Y) * part.Width + (i0 - part.X));
          for (int c = 0; c < 4 * (i1 - i0); ++c)
          {
            const float v = std::min(std::max(in[c], 0.f), 1.f);
            out[c] = static_cast<unsigned char>(static_cast<int>(v * 255.f + 0.5f));
          }
        }
      }
    });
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
  Frame frame;
  const double sampleDistance = BoundedSampleDistance(this, vol, this->SampleDistance);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_FLOAT, 4);
  float* rgba = static_cast<float*>(image->GetScalarPointer());
  std::fill(rgba, rgba + 4 * static_cast<size_t>(width) * height, 0.f);
  if (this->PrepareFrame(
        ren, vol, width, height, static_cast<double>(width) / height, sampleDistance, frame))
  {
    this->CastRays(frame, rgba, nullptr);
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

  Frame frame;
  if (!this->PrepareFrame(
        ren, vol, width, height, ren->GetTiledAspectRatio(), sampleDistance, frame))
  {
    return;
  }

  // Opaque geometry rendered before the volume bounds the rays: the nearest depth over each
  // image pixel's footprint. A renderer that cleared its depth buffer and holds only volumes
  // (and 2D overlays, drawn after) has none, and its z-buffer is not read back.
  frame.Depth = nullptr;
  if (lumen::SceneMayHaveDepth(ren))
  {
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

  // Premultiplied RGBA8 of the covered part, drawn over the viewport in front of the geometry
  // (the rays already stopped at it), each texel centre where its ray was cast. The part's
  // margin of one pixel holds no ray that meets the volume, so the magnified image of a coarser
  // grid is the same as that of the whole.
  const lumen::ImagePart part = CoveredPart(frame);
  std::vector<float>& rgba = impl.Pixels;
  rgba.resize(4 * static_cast<size_t>(width) * height);
  impl.Texture.resize(4 * static_cast<size_t>(part.Width) * part.Height);
  this->CastRays(frame, rgba.data(), impl.Texture.data());
  const char* error = impl.Display.Draw(ren, width, height, part, impl.Texture.data());
  if (*error)
  {
    vtkErrorMacro(<< error);
  }
}

void lumenRayCastMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Impl->Display.ReleaseGraphicsResources(window);
}
