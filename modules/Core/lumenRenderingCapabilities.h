#ifndef lumenRenderingCapabilities_h
#define lumenRenderingCapabilities_h

#include "lumenPreset.h"

#include <set>
#include <string>

namespace lumen
{
/** Classify the interpolated value (post) or interpolate classified voxels (pre). */
enum class Classification
{
  Pre,
  Post
};

/** The finite differences of gradients (shading, gradient opacity, Levoy's contours). */
enum class GradientMode
{
  Central,
  Forward
};

/** "pre", "post"; "central", "forward" (lumen-render's --classification and --gradient). */
const char* ToString(Classification mode);
const char* ToString(GradientMode mode);
/** Parses those names; returns false on an unknown one. */
bool FromString(const std::string& text, Classification& mode);
bool FromString(const std::string& text, GradientMode& mode);

/**
 * What a rendering method can do; a request outside it is an error, never a fallback.
 *
 * Lumen's mappers state theirs once (lumenVolumeMapperBase::GetCapabilities); the registry of
 * rendering methods reads it from there to refuse a command line, and the mapper checks the same
 * set when it renders. VTK's mappers are described by their registrations.
 */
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
  bool DoublePrecision = false;         // accumulation in double (the benchmark's reference)
  /** Label maps with per-segment transfer functions, in these blends (empty: no labels). */
  std::set<BlendMode> LabelBlends;
  bool WideLabels = false; // uint16 label maps (else uint8 only)
};
}

#endif
