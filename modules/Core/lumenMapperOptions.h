#ifndef lumenMapperOptions_h
#define lumenMapperOptions_h

#include "lumenRenderingCapabilities.h"

#include <optional>

namespace lumen
{
/**
 * The settings of a Lumen mapper that a scene asks for, as one value: what the registry's
 * generic Configure hands to lumenVolumeMapperBase::ApplyOptions. Every field is a request the
 * registry has checked against the mapper's RenderingCapabilities, so a mapper never receives
 * one it lacks (unset optionals and false flags leave the mapper's defaults).
 */
struct MapperOptions
{
  std::optional<double> SampleDistance; // mm
  Interpolation Sampling = Interpolation::Linear;
  Classification ClassificationMode = Classification::Post;
  GradientMode Gradient = GradientMode::Central;
  bool PreIntegration = false;
  std::optional<IsoContourSettings> IsoContour;
  std::optional<int> ImageSampleDistance; // pixels per ray along each image axis
  bool Interactive = false;               // coarser sampling while the camera moves
  bool Jitter = false;
  std::optional<double> EarlyTermination; // front-to-back stops at this opacity
  bool BackToFront = false;
  bool DoublePrecision = false;
  std::optional<int> Slices; // texture slicing: slices across the volume's depth
  bool OpacityCorrection = true;
};
}

#endif
