#ifndef lumenRayCastMapper_h
#define lumenRayCastMapper_h

#include "lumenVolumeMapperBase.h"

#include <memory>

class vtkImageData;

namespace lumen
{
struct RayCastFrame;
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
 * Acceleration that leaves the image unchanged: empty-space skipping over 4³-voxel min-max blocks
 * classified against the current transfer function (rebuilt when the data or the transfer
 * function change), rays cast only where visible blocks project, early ray termination at
 * EarlyRayTerminationOpacity, and 16-pixel tiles rendered in parallel with vtkSMPTools (their
 * rays eight at a time in SIMD lanes where the build has AVX2; docs/ray-caster.md).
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
class lumenRayCastMapper : public lumenVolumeMapperBase
{
public:
  static lumenRayCastMapper* New();
  vtkTypeMacro(lumenRayCastMapper, lumenVolumeMapperBase)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Every blend, nearest/linear/cubic, pre/post, 2D and Levoy opacity, labels in uint16. */
  lumen::RenderingCapabilities GetCapabilities() const override;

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

  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  lumenRayCastMapper();
  ~lumenRayCastMapper() override;

  void ApplyMapperOptions(const lumen::MapperOptions& options) override;
  const char* CheckMapperRequest(vtkVolumeProperty* property, lumen::BlendMode blend) override;

  int ImageSampleDistance = 1;
  int InteractiveImageSampleDistance = 2;
  bool AutoAdjustSampleDistances = true;
  double InteractiveUpdateRate = 1.0;
  double EarlyRayTerminationOpacity = 1.0 - 1.0 / 512.0;
  bool Jittering = false;
  bool BackToFront = false;
  bool DoublePrecision = false;
  bool EmptySpaceSkipping = true;

private:
  lumenRayCastMapper(const lumenRayCastMapper&) = delete;
  void operator=(const lumenRayCastMapper&) = delete;

  struct Internals;
  // The phases of a frame, in order (PrepareFrame calls them; each returns false after an
  // error it reported).
  bool PrepareFrame(vtkRenderer* ren, vtkVolume* vol, int width, int height, double aspect,
    double sampleDistance, lumen::RayCastFrame& frame);
  void PrepareGrid(const PreparedVolume& volume);
  void PrepareEmptySpace(const PreparedVolume& volume, lumen::RayCastFrame& frame);
  void PrepareView(vtkRenderer* ren, const PreparedVolume& volume, int width, int height,
    double aspect, lumen::RayCastFrame& frame);
  void PrepareIntegration(vtkRenderer* ren, const PreparedVolume& volume, double sampleDistance,
    lumen::RayCastFrame& frame);
  bool PreparePreIntegration(
    const PreparedVolume& volume, double sampleDistance, lumen::RayCastFrame& frame);
  void PrepareLattice(const lumen::RayCastFrame& frame);
  /** Reads the z-buffer of geometry drawn before the volume into the frame (Render only). */
  void ReadSceneDepth(vtkRenderer* ren, int isd, int width, int height, lumen::RayCastFrame& frame);
  std::unique_ptr<Internals> Impl;
};

#endif
