#ifndef lumenVolumeScene_h
#define lumenVolumeScene_h

#include "lumenRenderSettings.h"
#include "lumenRenderingMethodRegistry.h"
#include "lumenSegmentTable.h"

#include <vtkSmartPointer.h>

#include <memory>

class vtkImageData;
class vtkRenderer;
class vtkVolume;
class vtkVolumeMapper;
class vtkVolumeProperty;

namespace lumen
{
/**
 * The 3D view's pipeline for one scene: a vtkVolume with its property and the mapper of the
 * chosen rendering method, in a renderer. lumen-render, the tests and the main window all build
 * their volume through this class.
 *
 * Setting a new image or new settings replaces what was there; nothing of the previous volume is
 * kept. When the settings give no sample distance, half the smallest voxel spacing is used, the
 * same for every method, so that methods are compared at equal sampling.
 */
class VolumeScene
{
public:
  explicit VolumeScene(const RenderingMethodRegistry& registry);
  ~VolumeScene();
  VolumeScene(const VolumeScene&) = delete;
  VolumeScene& operator=(const VolumeScene&) = delete;

  /** The volume to render; the previous one is released. */
  void SetImage(vtkImageData* image);
  vtkImageData* GetImage() const;

  /**
   * A label map on the image's grid (uint8 or uint16; see lumen::PrepareLabelMap) and its
   * segments, rendered by methods that take labels; nullptr removes them. Takes effect at the
   * next Apply, which refuses a method that cannot render them.
   */
  void SetLabels(vtkImageData* labels, const SegmentTable& table);
  vtkImageData* GetLabels() const;

  /**
   * Validates the settings against the method (throws lumen::Error on anything it cannot do)
   * and applies preset, overrides and method settings. On error the scene keeps its previous
   * configuration.
   */
  void Apply(const Preset& preset, const RenderSettings& settings);

  vtkRenderer* GetRenderer() const;
  vtkVolumeMapper* GetMapper() const;
  vtkVolumeProperty* GetProperty() const;
  const std::string& GetMethodName() const;

  /** The most samples a ray across the volume's diagonal may take; finer steps are an error. */
  static constexpr double MaximumSamplesPerRay = 1e5;

  /**
   * The most samples one frame may take: rays (settings.Size, over the image sample distance)
   * times samples per ray (the diagonal over the sample distance, or settings.Slices). 2^38
   * (2.7e11) is the largest image --size allows (8192 x 8192) with 4096 samples per ray, a
   * 2048-voxel diagonal at the default half-voxel step, so every realistic volume renders at
   * every size at the default step; it cuts the worst case the per-ray limit leaves (8192² rays
   * of 1e5 samples, 6.7e12) by 24 times.
   */
  static constexpr double MaximumSamplesPerFrame = 8192.0 * 8192.0 * 4096.0;

  /**
   * Throws lumen::Error, in one line naming the options involved (--sample-distance or the
   * default step with the spacing it came from, --size, --slices), when `distance` is not a
   * positive finite length or would exceed MaximumSamplesPerRay or MaximumSamplesPerFrame on
   * `image`. Apply() calls it with the distance it resolved.
   */
  static void CheckSampling(vtkImageData* image, const RenderSettings& settings, double distance);

  /** Half the smallest spacing of the image, the default sample distance. */
  static double DefaultSampleDistance(vtkImageData* image);

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
}

#endif
