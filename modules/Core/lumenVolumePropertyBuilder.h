#ifndef lumenVolumePropertyBuilder_h
#define lumenVolumePropertyBuilder_h

#include "lumenPreset.h"

class vtkVolumeProperty;

namespace lumen
{
/**
 * Configures a vtkVolumeProperty from a preset: colour and scalar opacity transfer functions,
 * gradient opacity (disabled when the preset has none), unit distance, shading coefficients and
 * interpolation. Cubic interpolation and 2D transfer functions are not expressible in VTK 9.1's
 * property for its own mappers; callers check mapper capabilities before calling this, and this
 * function throws lumen::Error rather than drop them.
 */
void ApplyPreset(const Preset& preset, vtkVolumeProperty* property);
}

#endif
