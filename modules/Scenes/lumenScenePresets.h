#ifndef lumenScenePresets_h
#define lumenScenePresets_h

// Transfer functions that go with the scene library's volumes (the label scenes' own are in
// lumenLabelScenes.h); shipped presets are found by name through lumen::PresetLibrary instead.

#include "lumenPreset.h"

namespace lumen
{
namespace scenes
{
/**
 * Transfer functions for the projections the shipped presets leave blank on the default
 * phantom (its minimum along any anterior ray is air, its mean is far below the mip window, and
 * ct-angio's opacities saturate an additive sum); linear interpolation, each with its blend.
 */
Preset PhantomMinIPPreset();
Preset PhantomAveragePreset();
Preset PhantomAdditivePreset();

/**
 * SteepShellVolume's function: opaque only within 4 units of 100 (r = 10 mm, 0.8 mm thick), a
 * transfer function far steeper than a coarse step.
 */
Preset SteepShellPreset(bool shade = false);

/**
 * A preset with linear interpolation, a constant colour (r, g, b), opacity `alpha` per unit
 * distance for every value in [lo, hi] (0 outside, with 1e-3-wide ramps), unshaded.
 */
Preset ConstantPreset(double lo, double hi, double alpha, double r = 1, double g = 1, double b = 1);
}
}

#endif
