#ifndef lumenRenderingMethodRegistry_h
#define lumenRenderingMethodRegistry_h

#include "lumenRenderSettings.h"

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

/** What a rendering method can do; a request outside it is an error, never a fallback. */
struct RenderingCapabilities
{
  std::set<BlendMode> Blends;
  std::set<Interpolation> Interpolations{ Interpolation::Nearest, Interpolation::Linear };
  std::set<Classification> Classifications{ Classification::Post };
  std::set<GradientMode> Gradients{ GradientMode::Central };
  bool Shading = true;
  bool GradientOpacity = true;
  bool TransferFunction2D = false;
  bool IsoContourOpacity = false; // Levoy's gradient-based iso-contour opacity
  bool SampleDistance = true;
  bool DirectionMatrix = true; // honours vtkImageData's direction matrix
  bool ImageSampleDistance = false;
  bool Jitter = false;
  bool EarlyTermination = false; // a configurable early-ray-termination opacity
  bool BackToFront = false;
  bool Slices = false;                  // --slices N: a slice count instead of a sample distance
  bool PreIntegration = false;          // --pre-integration
  bool OpacityCorrectionSwitch = false; // --no-opacity-correction
  /** Label maps with per-segment transfer functions, in these blends (empty: no labels). */
  std::set<BlendMode> LabelBlends;
  bool WideLabels = false; // uint16 label maps (else uint8 only)
};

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
