#ifndef lumenCamera_h
#define lumenCamera_h

class vtkRenderer;

namespace lumen
{
/** A view as lumen-render's --azimuth, --elevation, --zoom and --parallel describe it. */
struct CameraSpec
{
  double Azimuth = 0.0;   // degrees about the view-up axis
  double Elevation = 0.0; // degrees about the right axis
  double Zoom = 1.0;      // > 0; larger magnifies
  bool Parallel = false;
};

/**
 * Puts the renderer's active camera back to VTK's default orientation (at +z looking down −z,
 * y up), resets it on the visible props, then applies the spec in VTK's order: Azimuth, Elevation,
 * OrthogonalizeViewUp, Zoom (Dolly for perspective, ParallelScale for parallel), and resets the
 * clipping range.
 */
void ApplyCamera(const CameraSpec& spec, vtkRenderer* renderer);
}

#endif
