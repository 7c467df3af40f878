#ifndef lumenHeadlessDisplay_h
#define lumenHeadlessDisplay_h

#include <memory>
#include <string>

namespace lumen
{
/**
 * Makes sure an X display exists for offscreen OpenGL rendering.
 *
 * Debian's VTK 9.1 renders through GLX only (no EGL or OSMesa build), so even an offscreen
 * render window needs an X server. When $DISPLAY is set, it is checked with XOpenDisplay (VTK
 * itself aborts on a bad display). When it is not set, a private Xvfb is started with
 * -displayfd, $DISPLAY points at it for the life of this object, and the server is stopped on
 * destruction. Throws lumen::Error when no display can be had.
 */
class HeadlessDisplay
{
public:
  HeadlessDisplay();
  ~HeadlessDisplay();
  HeadlessDisplay(const HeadlessDisplay&) = delete;
  HeadlessDisplay& operator=(const HeadlessDisplay&) = delete;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
}

#endif
