#ifndef lumenImageQuad_h
#define lumenImageQuad_h

#include <memory>

class vtkRenderer;
class vtkWindow;

namespace lumen
{
/** A rectangle of image pixels: columns [X, X + Width), rows [Y, Y + Height). */
struct ImagePart
{
  int X = 0;
  int Y = 0;
  int Width = 0;
  int Height = 0;

  bool Empty() const { return this->Width <= 0 || this->Height <= 0; }
};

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
 *
 * Only a part of the image need be given and drawn, the rectangle outside which it is
 * transparent (where a mapper's rays cannot meet the volume): it is uploaded and blended alone,
 * each texel where it would be in the whole image. Provided the part's edge texels are
 * transparent where the part does not reach the image's edge (as for a margin of one pixel with
 * no ray cast into the volume), a magnified image is the same as if the whole were drawn.
 */
class ImageQuad
{
public:
  ImageQuad();
  ~ImageQuad();
  ImageQuad(const ImageQuad&) = delete;
  ImageQuad& operator=(const ImageQuad&) = delete;

  /**
   * Draws the part `part` of a width × height image over `renderer`'s viewport: `rgba` holds
   * that part's pixels (part.Width × part.Height × 4 bytes, rows bottom to top). An empty part
   * draws nothing. Returns an empty string, or what failed (no OpenGL window, a texture or
   * shader that cannot be made, a part outside the image).
   */
  const char* Draw(
    vtkRenderer* renderer, int width, int height, const ImagePart& part, const unsigned char* rgba);
  void ReleaseGraphicsResources(vtkWindow* window);

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
}

#endif
