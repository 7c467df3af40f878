#ifndef lumenImageQuad_h
#define lumenImageQuad_h

#include <memory>

class vtkRenderer;
class vtkWindow;

namespace lumen
{
/**
 * Draws a CPU mapper's image over a renderer's viewport: premultiplied RGBA8, rows bottom to
 * top, blended "over" what the renderer holds (GL_ONE, GL_ONE_MINUS_SRC_ALPHA), without depth
 * test or depth writes (the rays already stopped at the z-buffer). The image spans the viewport
 * exactly: with the viewport's size each texel lands on its pixel; a coarser image (image
 * sample distance > 1) is magnified linearly with its texel centres where its rays were cast
 * (pixel centres of a width × height grid over the viewport).
 *
 * vtkRayCastImageDisplayHelper, which VTK's CPU mappers use, maps the first and last texel
 * centres onto the viewport's edges instead: an image cast at pixel centres is stretched by
 * W/(W − 1) about the centre, its content moved outwards by up to half a pixel at the edges.
 */
class ImageQuad
{
public:
  ImageQuad();
  ~ImageQuad();
  ImageQuad(const ImageQuad&) = delete;
  ImageQuad& operator=(const ImageQuad&) = delete;

  /**
   * Draws `rgba` (width × height × 4 bytes) over `renderer`'s viewport. Returns an empty
   * string, or what failed (no OpenGL window, a texture or shader that cannot be made).
   */
  const char* Draw(vtkRenderer* renderer, int width, int height, const unsigned char* rgba);
  void ReleaseGraphicsResources(vtkWindow* window);

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
}

#endif
