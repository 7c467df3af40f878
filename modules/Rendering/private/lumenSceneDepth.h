#ifndef lumenSceneDepth_h
#define lumenSceneDepth_h

class vtkRenderer;

namespace lumen
{
/**
 * Whether opaque geometry may lie in `renderer`'s depth buffer when its volumes are drawn, as
 * every mapper of the core asks before reading the z-buffer back: false when the renderer clears
 * its depth buffer (PreserveDepthBuffer off) and its visible props are volumes and 2D overlays
 * only (drawn after the volumes); true otherwise, which is always safe.
 */
bool SceneMayHaveDepth(vtkRenderer* renderer);
}

#endif
