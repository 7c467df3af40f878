#ifndef lumenRayCastMapper_h
#define lumenRayCastMapper_h

#include <vtkVolumeMapper.h>

#include <memory>

class vtkImageData;
class vtkVolumeProperty;

namespace lumen
{
struct SegmentTable;
}

/**
 * @class lumenRayCastMapper
 * @brief Lumen's CPU ray caster: the image-order evaluation of the volume rendering integral.
 *
 * For every pixel a ray leaves the camera (parallel or perspective, inside or outside the
 * volume), is clipped to the volume's box in index space (spacing, origin, direction matrix and
 * the vtkVolume's matrix honoured) and to the depth of opaque geometry already in the z-buffer,
 * and is integrated by the shared integration core (lumenRayIntegrator.h): equidistant samples
 * SampleDistance mm apart, nearest, trilinear or Catmull-Rom interpolation, pre- or
 * post-classification through the property's transfer functions, opacity corrected for the
 * segment length against the property's scalar-opacity unit distance, gradient-magnitude opacity,
 * Levoy's iso-contour opacity, Blinn-Phong shading by the renderer's lights, and VTK's blend modes
 * (composite front to back or back to front, MIP, MinIP, average, additive, first-hit
 * isosurface). Gradients are computed only for samples that are not transparent, and only when
 * shading, gradient opacity or Levoy's opacity use them.
 *
 * Acceleration that leaves the image unchanged: empty-space skipping over 8³-voxel min-max blocks
 * classified against the current transfer function (rebuilt when the data or the transfer
 * function change), early ray termination at EarlyRayTerminationOpacity, and rows rendered in
 * parallel with vtkSMPTools.
 *
 * Defaults: SampleDistance 1 mm, ImageSampleDistance 1, InteractiveImageSampleDistance 2,
 * AutoAdjustSampleDistances on, EarlyRayTerminationOpacity 1 − 1/512, no jitter, interpolation
 * from the property (Cubic overrides it), post-classification, central differences, front to back,
 * single precision, empty-space skipping on, no pre-integration (table size 256).
 *
 * Memory: the volume is kept as float voxels (4 bytes each), plus lattice gradients (12 bytes per
 * voxel) while shading, gradient opacity or Levoy's opacity need them with nearest or trilinear
 * interpolation; they are computed once per data change, not per frame.
 *
 * Segments (SetLabelMap, SetSegments): each sample is classified by the transfer functions of
 * the segments around it, the trilinear one-hot weights of its eight voxels' labels blending
 * their classifications of the interpolated value (lumenLabelField.h; NearestLabels for the
 * nearest voxel's label alone). Label 0 and ids without a segment use the property's functions;
 * hidden segments contribute nothing and their blocks are skipped as empty space. Labels need the
 * composite or additive blend, post-classification, nearest or linear interpolation, and 1D
 * transfer functions without Levoy's opacity; anything else is an error. The labels are kept as
 * 2 bytes per voxel, with the distinct labels of each empty-space block.
 *
 * Limits: one-component point scalars of any type (converted once to float; NaN voxels read as
 * the lowest finite value, ±Inf as the extreme finite values); at most 1e6 samples per ray (a
 * finer step is coarsened with a warning); pre-classification needs nearest or linear
 * interpolation. Axes of a single voxel are given a thickness of one voxel.
 */
class lumenRayCastMapper : public vtkVolumeMapper
{
public:
  static lumenRayCastMapper* New();
  vtkTypeMacro(lumenRayCastMapper, vtkVolumeMapper)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Distance between samples along a ray, in world units (mm). Default 1. */
  vtkSetClampMacro(SampleDistance, double, 1e-6, 1e6);
  vtkGetMacro(SampleDistance, double);

  /** Pixels per ray along each image axis (1: a ray per pixel). Default 1. */
  vtkSetClampMacro(ImageSampleDistance, int, 1, 16);
  vtkGetMacro(ImageSampleDistance, int);

  /** Image sample distance while the camera moves, when AutoAdjustSampleDistances is on. */
  vtkSetClampMacro(InteractiveImageSampleDistance, int, 1, 16);
  vtkGetMacro(InteractiveImageSampleDistance, int);

  /**
   * When on, a render whose desired update rate exceeds InteractiveUpdateRate (an interactor
   * moving the camera) uses InteractiveImageSampleDistance and twice the sample distance; the
   * still render afterwards is full quality. Default on.
   */
  vtkSetMacro(AutoAdjustSampleDistances, bool);
  vtkGetMacro(AutoAdjustSampleDistances, bool);
  vtkBooleanMacro(AutoAdjustSampleDistances, bool);
  vtkSetClampMacro(InteractiveUpdateRate, double, 1e-6, 1e6);
  vtkGetMacro(InteractiveUpdateRate, double);

  /** Front-to-back compositing stops once a ray's opacity reaches this. Default 1 − 1/512. */
  vtkSetClampMacro(EarlyRayTerminationOpacity, double, 0.5, 1.0);
  vtkGetMacro(EarlyRayTerminationOpacity, double);

  /** Offsets each ray's sample lattice by a deterministic per-pixel fraction of a step. */
  vtkSetMacro(Jittering, bool);
  vtkGetMacro(Jittering, bool);
  vtkBooleanMacro(Jittering, bool);

  /** Tricubic Catmull-Rom interpolation instead of the property's nearest or linear. */
  vtkSetMacro(CubicInterpolation, bool);
  vtkGetMacro(CubicInterpolation, bool);
  vtkBooleanMacro(CubicInterpolation, bool);

  /** Classify voxels, then interpolate premultiplied colour and opacity. Default off (post). */
  vtkSetMacro(PreClassification, bool);
  vtkGetMacro(PreClassification, bool);
  vtkBooleanMacro(PreClassification, bool);

  /**
   * Pre-integrated classification (Engel, Kraus and Ertl 2001; lumen::PreIntegrationTable): each
   * segment of the ray is classified by the slab table entry of the values at its two ends, for
   * slabs of the sample distance, and shaded with the mean of the two ends' gradients. Composite
   * (front to back) and additive blends, 1D transfer functions without gradient opacity,
   * post-classification, no labels; anything else is an error. Default off.
   */
  vtkSetMacro(PreIntegration, bool);
  vtkGetMacro(PreIntegration, bool);
  vtkBooleanMacro(PreIntegration, bool);

  /** Entries per axis of the pre-integration table. Default 256. */
  vtkSetClampMacro(PreIntegrationTableSize, int, 16, 1024);
  vtkGetMacro(PreIntegrationTableSize, int);

  enum GradientModes
  {
    CENTRAL_DIFFERENCES = 0,
    FORWARD_DIFFERENCES = 1
  };
  vtkSetClampMacro(GradientMode, int, CENTRAL_DIFFERENCES, FORWARD_DIFFERENCES);
  vtkGetMacro(GradientMode, int);

  /** Composite back to front instead of front to back (no early termination), to verify. */
  vtkSetMacro(BackToFront, bool);
  vtkGetMacro(BackToFront, bool);
  vtkBooleanMacro(BackToFront, bool);

  /** Accumulate in double instead of float (the benchmark's reference). */
  vtkSetMacro(DoublePrecision, bool);
  vtkGetMacro(DoublePrecision, bool);
  vtkBooleanMacro(DoublePrecision, bool);

  /** Skip blocks the transfer function makes transparent. Default on. */
  vtkSetMacro(EmptySpaceSkipping, bool);
  vtkGetMacro(EmptySpaceSkipping, bool);
  vtkBooleanMacro(EmptySpaceSkipping, bool);

  /**
   * The label map, uint8 or uint16 with the input's dimensions; it is taken to lie on the input's
   * grid (lumen::PrepareLabelMap checks or resamples). nullptr (the default): no labels.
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

  /** Levoy's iso-contour opacity: replaces the scalar opacity by α_v at f_v falling off over r. */
  void SetIsoContourOpacity(bool enabled, double value, double opacity, double radiusMm);

  /**
   * Renders the volume into an RGBA float image of the given size with the given camera state of
   * the renderer, without OpenGL: what Render draws, for tests and the benchmark. The image is
   * premultiplied, with rows bottom to top. Needs no render window; no z-buffer is used.
   */
  vtkSmartPointer<vtkImageData> RenderToImage(
    vtkRenderer* ren, vtkVolume* vol, int width, int height);

  void Render(vtkRenderer* ren, vtkVolume* vol) override;

  /** One frame's rays and integration setup (defined in the implementation). */
  struct Frame;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  lumenRayCastMapper();
  ~lumenRayCastMapper() override;

  double SampleDistance = 1.0;
  int ImageSampleDistance = 1;
  int InteractiveImageSampleDistance = 2;
  bool AutoAdjustSampleDistances = true;
  double InteractiveUpdateRate = 1.0;
  double EarlyRayTerminationOpacity = 1.0 - 1.0 / 512.0;
  bool Jittering = false;
  bool CubicInterpolation = false;
  bool PreClassification = false;
  bool PreIntegration = false;
  int PreIntegrationTableSize = 256;
  int GradientMode = CENTRAL_DIFFERENCES;
  bool BackToFront = false;
  bool DoublePrecision = false;
  bool EmptySpaceSkipping = true;
  bool NearestLabels = false;

private:
  lumenRayCastMapper(const lumenRayCastMapper&) = delete;
  void operator=(const lumenRayCastMapper&) = delete;

  struct Internals;
  /** The label field for this frame (validated), or false after an error. */
  bool PrepareLabels(vtkImageData* input, vtkVolumeProperty* property, double sampleDistance);
  /** Prepares voxels, tables, the empty-space map and the frame; false after an error. */
  bool PrepareFrame(vtkRenderer* ren, vtkVolume* vol, int width, int height, double aspect,
    double sampleDistance, Frame& frame);
  /**
   * Casts the rays of the frame's covered pixels (CoveredPart) into premultiplied float RGBA
   * `rgba`, the whole image with rows bottom to top, and, unless `bytes` is nullptr, into RGBA8
   * `bytes`, which holds the covered part alone. Pixels outside the part are not touched.
   */
  void CastRays(const Frame& frame, float* rgba, unsigned char* bytes);
  std::unique_ptr<Internals> Impl;
};

#endif
