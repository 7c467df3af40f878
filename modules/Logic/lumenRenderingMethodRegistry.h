#ifndef lumenRenderingMethodRegistry_h
#define lumenRenderingMethodRegistry_h

#include "lumenRenderSettings.h"
#include "lumenRenderingCapabilities.h"

#include <vtkSmartPointer.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

class vtkImageData;
class vtkVolumeMapper;
class vtkVolumeProperty;

namespace lumen
{
struct SegmentTable;

/** One way to render a volume, found by name by the CLI, the GUI, the tests and the benchmark. */
struct RenderingMethod
{
  std::string Name;
  std::string Description;
  RenderingCapabilities Capabilities;
  /** A new mapper of this method. */
  std::function<vtkSmartPointer<vtkVolumeMapper>()> Create;
  /**
   * Applies the method-specific settings (blend, iso-value, sample distance) to a mapper made by
   * Create. Settings the method does not support never reach it: Validate rejects them first.
   */
  std::function<void(vtkVolumeMapper*, vtkVolumeProperty*, const Preset&, const RenderSettings&)>
    Configure;
  /**
   * Gives a mapper made by Create the label map and its segments, after Configure and with the
   * configured property; labels nullptr removes them. Required when the method takes labels.
   */
  std::function<void(vtkVolumeMapper*, vtkVolumeProperty*, vtkImageData*, const SegmentTable&)>
    ConfigureLabels;
};

/**
 * The registry of rendering methods by name (Slicer's RegisterRenderingMethod).
 * A method is registered once; everything else finds it here.
 */
class RenderingMethodRegistry
{
public:
  /** Adds a method; throws lumen::Error when the name is taken or the method is incomplete. */
  void Register(RenderingMethod method);
  /** The method of that name, or nullptr. */
  const RenderingMethod* Find(const std::string& name) const;
  /** The method of that name; throws lumen::Error listing the known names otherwise. */
  const RenderingMethod& Get(const std::string& name) const;
  /** Names in registration order. */
  std::vector<std::string> Names() const;

  /**
   * Throws lumen::Error naming the first requested feature (from the settings and the effective
   * preset) that the method lacks, e.g. "mapper vtk-fixed does not support --blend isosurface".
   */
  static void Validate(
    const RenderingMethod& method, const Preset& effective, const RenderSettings& settings);

  /**
   * Throws lumen::Error when the method cannot render these labels with this preset: labels at
   * all, the label map's type (uint16 needs WideLabels), the blend, pre-classification, cubic
   * interpolation, 2D or iso-contour transfer functions, pre-integration. `wide`: the map is
   * uint16.
   */
  static void ValidateLabels(const RenderingMethod& method, const Preset& effective,
    const RenderSettings& settings, bool wide);

private:
  std::vector<RenderingMethod> Methods;
};
}

#endif
