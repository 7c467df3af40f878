#ifndef lumenRenderSettings_h
#define lumenRenderSettings_h

#include "lumenCamera.h"
#include "lumenPreset.h"
#include "lumenRenderingCapabilities.h"

#include <array>
#include <optional>
#include <string>

namespace lumen
{
/**
 * The scene document: what to render and how, as lumen-render's options and the main window's
 * controls set it. Unset optionals leave the preset's (and then the mapper's) choice in force.
 */
struct RenderSettings
{
  std::string Input;                    // empty: the embedded phantom
  std::string Series;                   // DICOM series UID or index; empty: the only one
  std::string Labels;                   // --labels: a label map file; empty: none
  std::string Segments;                 // --segments: a segment table (JSON); empty: none
  bool ResampleLabels = false;          // nearest-label resampling of --labels onto the image grid
  std::string PresetName = "ct-angio";  // shipped preset name or a .json path
  std::string Mapper = "lumen-raycast"; // a rendering-method registry name
  std::array<int, 2> Size{ { 512, 512 } };
  std::optional<BlendMode> Blend;
  std::optional<double> IsoValue;
  std::optional<double> SampleDistance; // mm
  std::optional<Interpolation> InterpolationMode;
  std::optional<Classification> ClassificationMode;
  std::optional<bool> Shade;
  std::optional<GradientMode> Gradient;
  CameraSpec Camera;
  std::array<double, 3> Background{ { 0.0, 0.0, 0.0 } };
  std::optional<int> ImageSampleDistance; // pixels per ray along each axis, 1..16
  bool Jitter = false;                    // per-pixel offset of the ray start
  std::optional<double> EarlyTermination; // front-to-back stops at this opacity, 0.5..1
  bool BackToFront = false;               // composite back to front (to verify)
  std::optional<int> Slices;              // slices across the volume (texture slicing), 1..16384
  bool PreIntegration = false;            // pre-integrated classification (texture slicing)
  bool OpacityCorrection = true;          // false: no correction for the slab length (slicing)
  int Frames = 0;                         // > 0: a turntable of that many frames, timed
  bool Interactive = false;               // the mapper may coarsen sampling while the camera moves
  bool DoublePrecision = false;           // accumulate in double (lumen-bench's reference; no option)
  std::string Output;                     // PNG path
};

/**
 * The preset with the settings' overrides applied (blend, interpolation, shading), i.e. what the
 * mapper is asked to do. The iso-value, when the blend is isosurface, must be given.
 */
Preset EffectivePreset(const Preset& preset, const RenderSettings& settings);
}

#endif
