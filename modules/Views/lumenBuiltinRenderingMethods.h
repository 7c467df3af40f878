#ifndef lumenBuiltinRenderingMethods_h
#define lumenBuiltinRenderingMethods_h

#include "lumenRenderingMethodRegistry.h"

namespace lumen
{
/**
 * Registers VTK's own mappers, Lumen's reference peers:
 * - vtk-gpu:   vtkGPUVolumeRayCastMapper, every VTK blend mode;
 * - vtk-fixed: vtkFixedPointVolumeRayCastMapper, composite, MIP, MinIP and additive;
 * - vtk-smart: vtkSmartVolumeMapper, limited to what both of its back ends render, since it
 *   may pick either.
 * vtk-fixed (and so vtk-smart) ignores vtkImageData's direction matrix in VTK 9.1; a volume with
 * a non-identity direction is refused for them.
 * All three classify after interpolation and take central-difference gradients, so `pre`
 * classification, forward gradients and cubic interpolation are refused for them.
 */
void RegisterVTKRenderingMethods(RenderingMethodRegistry& registry);

/**
 * Registers Lumen's own mappers:
 * - lumen-raycast: lumenRayCastMapper, every blend mode, nearest, linear and Catmull-Rom cubic
 *   interpolation, pre- and post-classification, central and forward differences.
 */
void RegisterLumenRenderingMethods(RenderingMethodRegistry& registry);

/** The registry with every built-in method (Lumen's first, then VTK's), made once. */
const RenderingMethodRegistry& BuiltinRenderingMethods();
}

#endif
