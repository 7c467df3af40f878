#ifndef lumenSceneLights_h
#define lumenSceneLights_h

#include "lumenRayIntegrator.h"

#include <cstddef>
#include <vector>

class vtkRenderer;

namespace lumen
{
/**
 * The lights that shade a volume in `renderer`, as every mapper of the core sees them: each
 * light that is switched on with a positive intensity, its direction towards the light (from its
 * transformed focal point to its transformed position) and its diffuse and specular colours
 * times its intensity. A renderer without any light gets a white headlight at the camera (VTK
 * creates one on the first render; a mapper may render before that). At most `maximum` lights
 * are kept, in the renderer's order; returns how many were on, so that the caller can warn.
 */
std::size_t CollectLights(
  vtkRenderer* renderer, std::size_t maximum, std::vector<ShadingLight>& out);
}

#endif
