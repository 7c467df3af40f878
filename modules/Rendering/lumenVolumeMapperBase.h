#ifndef lumenVolumeMapperBase_h
#define lumenVolumeMapperBase_h

#include "lumenMapperOptions.h"
#include "lumenRenderingCapabilities.h"

#include <vtkVolumeMapper.h>

#include <memory>
#include <vector>

class vtkImageData;
class vtkVolumeProperty;

namespace lumen
{
class Classifier;
class SegmentClasses;
struct SegmentTable;
struct ShadingLight;
}

/**
 * @class lumenVolumeMapperBase
 * @brief The base of Lumen's volume mappers: the settings, the label API, the preparation of a
 * frame's volume and the validation that every mapper of the shared core has alike.
 *
 * A Lumen mapper (the ray caster, the texture slicer, later the path tracer) derives from this
 * class and states what it renders once, in GetCapabilities(); the registry of rendering methods
 * reads the same set to refuse a command line, and PrepareVolume() checks it when a frame is
 * prepared, so a request the mapper lacks is an error in both places, never a fallback.
 *
 * PrepareVolume() is the shared first phase of a frame:
 * - validate: an input vtkImageData with one-component point scalars, a blend mode, an
 *   interpolation, a classification, transfer functions and labels within the capabilities, and
 *   the combinations the core cannot evaluate (pre-classification with cubic interpolation or a
 *   2D transfer function, pre-integration outside the emission blends or with
 *   pre-classification, labels outside their blends or with pre-classification or
 *   pre-integration, the isosurface blend without an iso-value);
 * - voxels: the scalars converted once to float (lumen::ConvertScalars), with their range and
 *   integer-ness, rebuilt when the input or its scalars change (VoxelVersion counts rebuilds);
 * - tables: the property's classification tables (lumen::Classifier), rebuilt when the property
 *   or the range change (TableVersion counts rebuilds);
 * - geometry: index (relative to the extent's first voxel) to world, through origin, spacing,
 *   direction matrix and the vtkVolume's matrix; its inverse; the gradient-to-world matrix (the
 *   inverse transpose of its linear part). A singular index-to-world matrix is an error.
 * PrepareLabels() readies the label field (lumen::SegmentClasses) for that volume, and
 * GatherLights() collects the renderer's lights as the core shades them.
 *
 * Defaults: SampleDistance 1 mm, linear or nearest interpolation from the property (cubic when
 * CubicInterpolation is on), post-classification, no pre-integration (table size 256), central
 * differences, no labels, smooth label classification.
 */
class lumenVolumeMapperBase : public vtkVolumeMapper
{
public:
  vtkTypeMacro(lumenVolumeMapperBase, vtkVolumeMapper)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * What this mapper renders, in its current state (a texture slicer's 2D and 3D modes differ).
   * Stated once: the registry of rendering methods and PrepareVolume() both read it.
   */
  virtual lumen::RenderingCapabilities GetCapabilities() const = 0;

  /**
   * Applies a scene's mapper settings: the shared ones here, the mapper's own in
   * ApplyMapperOptions. The registry checks them against GetCapabilities() first.
   */
  void ApplyOptions(const lumen::MapperOptions& options);

  /** Distance between samples (or slices) along a ray, in world units (mm). Default 1. */
  vtkSetClampMacro(SampleDistance, double, 1e-6, 1e6);
  vtkGetMacro(SampleDistance, double);

  /** Tricubic Catmull-Rom interpolation instead of the property's nearest or linear. Off. */
  vtkSetMacro(CubicInterpolation, bool);
  vtkGetMacro(CubicInterpolation, bool);
  vtkBooleanMacro(CubicInterpolation, bool);

  /** Classify voxels, then interpolate premultiplied colour and opacity. Default off (post). */
  vtkSetMacro(PreClassification, bool);
  vtkGetMacro(PreClassification, bool);
  vtkBooleanMacro(PreClassification, bool);

  /**
   * Pre-integrated classification (Engel, Kraus and Ertl 2001; lumen::PreIntegrationTable): each
   * segment or slab is classified by the table entry of the values at its two ends. Composite and
   * additive blends, 1D transfer functions without gradient opacity, post-classification, no
   * labels. Default off.
   */
  vtkSetMacro(PreIntegration, bool);
  vtkGetMacro(PreIntegration, bool);
  vtkBooleanMacro(PreIntegration, bool);

  /** Entries per axis of the pre-integration table. Default 256. */
  vtkSetClampMacro(PreIntegrationTableSize, int, 16, 1024);
  vtkGetMacro(PreIntegrationTableSize, int);

  /** Finite differences for shading, gradient opacity and Levoy's contours. Default central. */
  void SetGradientMode(lumen::GradientMode mode);
  lumen::GradientMode GetGradientMode() const { return this->GradientMode; }

  /**
   * The label map, uint8 or uint16 with the input's dimensions, taken to lie on the input's grid
   * (lumen::PrepareLabelMap checks or resamples). nullptr (the default): no labels.
   */
  void SetLabelMap(vtkImageData* labels);
  vtkImageData* GetLabelMap();
  /** The segments of the label map: each one's transfer function, shading and visibility. */
  void SetSegments(const lumen::SegmentTable& table);
  const lumen::SegmentTable& GetSegments() const;

  /** Classify by the nearest voxel's label instead of the smooth blend (to compare). Off. */
  vtkSetMacro(NearestLabels, bool);
  vtkGetMacro(NearestLabels, bool);
  vtkBooleanMacro(NearestLabels, bool);

  /** What the last Render drew, for tests and the benchmark (zero before the first). */
  struct FrameReport
  {
    double SampleDistance = 0.0; // the step or slice distance used, mm (0: none drawn)
    int Slices = 0;              // planes drawn (texture slicing)
    int Bricks = 0;              // 3D texture bricks or 2D plane tiles (texture slicing)
    int StackAxis = -1;          // the index axis of a 2D stack, else -1
  };
  const FrameReport& GetLastFrame() const { return this->LastFrame; }

  /** VTK's blend-mode constant as Lumen's; false for one Lumen has no name for. */
  static bool ToBlendMode(int vtkBlend, lumen::BlendMode& mode);
  /** Lumen's blend mode as VTK's constant. */
  static int ToVTKBlendMode(lumen::BlendMode mode);

protected:
  lumenVolumeMapperBase();
  ~lumenVolumeMapperBase() override;

  /** Applies the settings that are the mapper's own (the base has applied the shared ones). */
  virtual void ApplyMapperOptions(const lumen::MapperOptions& options) = 0;

  /**
   * The combinations of the mapper's own settings it refuses, checked by PrepareVolume after the
   * shared ones and before any work: the first problem, or nullptr.
   */
  virtual const char* CheckMapperRequest(vtkVolumeProperty* property, lumen::BlendMode blend)
  {
    (void)property;
    (void)blend;
    return nullptr;
  }

  /** The volume of one frame, as PrepareVolume leaves it (valid until the next call). */
  struct PreparedVolume
  {
    vtkImageData* Input = nullptr;
    vtkVolumeProperty* Property = nullptr;
    lumen::BlendMode Blend = lumen::BlendMode::Composite;
    lumen::Interpolation Sampling = lumen::Interpolation::Linear;
    const std::vector<float>* Voxels = nullptr;
    int Dims[3] = { 0, 0, 0 };
    double Range[2] = { 0.0, 0.0 };
    bool IntegerData = false;
    vtkMTimeType VoxelTime = 0;     // the data's modification time when they were converted
    unsigned long VoxelVersion = 0; // bumped when the voxels are rebuilt
    lumen::Classifier* Tables = nullptr;
    unsigned long TableVersion = 0; // bumped when the tables are rebuilt
    bool Labelled = false;          // a label map is set (PrepareLabels readies it)
    double IndexToWorld[16];        // row-major
    double WorldToIndex[16];
    double GradientToWorld[3][3]; // world gradient = GradientToWorld · index gradient
  };

  /**
   * Validates the request, converts the voxels, builds the tables and the geometry (see the
   * class comment). Reports the first problem with vtkErrorMacro and returns false.
   */
  bool PrepareVolume(vtkVolume* vol, PreparedVolume& volume);

  /**
   * Readies the label field for the prepared volume: class 0 shaded when `shade`, the segments'
   * opacities corrected for `sampleDistance` mm (0: left to SegmentClasses::CorrectFor). Reports
   * an error and returns false when the labels do not fit.
   */
  bool PrepareLabels(const PreparedVolume& volume, bool shade, double sampleDistance);
  lumen::SegmentClasses& GetLabels();

  /** The renderer's lights as the core shades them (at most `maximum`), warning about more. */
  void GatherLights(
    vtkRenderer* ren, std::size_t maximum, std::vector<lumen::ShadingLight>& lights);

  double SampleDistance = 1.0;
  bool CubicInterpolation = false;
  bool PreClassification = false;
  bool PreIntegration = false;
  int PreIntegrationTableSize = 256;
  lumen::GradientMode GradientMode = lumen::GradientMode::Central;
  bool NearestLabels = false;
  FrameReport LastFrame;

private:
  lumenVolumeMapperBase(const lumenVolumeMapperBase&) = delete;
  void operator=(const lumenVolumeMapperBase&) = delete;

  bool CheckRequest(vtkVolumeProperty* property, lumen::BlendMode& blend);

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
