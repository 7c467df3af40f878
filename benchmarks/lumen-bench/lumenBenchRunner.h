#ifndef lumenBenchRunner_h
#define lumenBenchRunner_h

#include "lumenBenchScenes.h"

#include <vtkSmartPointer.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

class vtkImageData;

namespace lumen
{
class VolumeScene;

struct BenchFrame
{
  /** RGB unsigned char, read back from the window after the last render. */
  vtkSmartPointer<vtkImageData> Image;
  /** Wall time of each timed render in ms, and their median. */
  std::vector<double> Milliseconds;
  double MedianMilliseconds = 0.0;
};

/**
 * An offscreen render window of fixed size without multisampling, showing one VolumeScene: the
 * same path lumen-render takes (lumen::RenderScene), with the camera and timing the benchmark
 * needs. Needs an X display. VTK errors while rendering throw lumen::Error.
 */
class BenchWindow
{
public:
  BenchWindow(VolumeScene& scene, const std::array<int, 2>& size);
  ~BenchWindow();
  BenchWindow(const BenchWindow&) = delete;
  BenchWindow& operator=(const BenchWindow&) = delete;

  /**
   * Sets the view, renders once untimed (textures, tables and caches are built there), then
   * `frames` times, each timed with std::chrono around Render() and WaitForCompletion().
   */
  BenchFrame RenderTimed(const BenchView& view, int frames);

  /** Sets the view and renders once, timed, without a warm-up (the reference is too slow). */
  BenchFrame RenderOnce(const BenchView& view);

  /** The window's desired update rate (frames/s), which mappers that adapt read. */
  void SetDesiredUpdateRate(double rate);

  /** The OpenGL renderer string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)", after a render. */
  std::string OpenGLRenderer() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

/** The median of the values (the mean of the middle two for an even count); 0 when empty. */
double Median(std::vector<double> values);
}

#endif
