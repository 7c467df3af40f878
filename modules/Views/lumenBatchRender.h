#ifndef lumenBatchRender_h
#define lumenBatchRender_h

#include "lumenRenderSettings.h"
#include "lumenRenderingMethodRegistry.h"
#include "lumenSegmentTable.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkImageData;
class vtkRenderWindow;

namespace lumen
{
/**
 * The volume a scene names: the file in settings.Input, or the default phantom. The loader's
 * warnings (tilt and uneven spacing resampled, missing or duplicate slices, skipped files,
 * decoder messages) go to `warnings` when given.
 */
vtkSmartPointer<vtkImageData> LoadSceneVolume(
  const RenderSettings& settings, std::vector<std::string>* warnings = nullptr);

/** A label map on the scene's grid with its segments. */
struct SceneLabels
{
  vtkSmartPointer<vtkImageData> Labels;
  SegmentTable Segments;
  /** What reading the label map had to say (the geometry policy's repairs). */
  std::vector<std::string> Warnings;
};

/**
 * The labels a scene names: settings.Labels read and prepared for `volume` (resampled when
 * settings.ResampleLabels), else the phantom's ground-truth labels when the scene is the phantom,
 * with the segments of settings.Segments. Empty (Labels null) when the settings ask for no labels.
 * Throws lumen::Error naming the file on any problem.
 */
SceneLabels LoadSceneLabels(const RenderSettings& settings, vtkImageData* volume);

struct BatchResult
{
  /** RGB, unsigned char, of settings.Size: the frame at the requested camera. */
  vtkSmartPointer<vtkImageData> Image;
  /** Wall time of each turntable frame in ms (empty unless settings.Frames > 0). */
  std::vector<double> FrameMilliseconds;
  double MedianFrameMilliseconds = 0.0;
};

/**
 * Renders one scene offscreen, the way lumen-render does: builds a VolumeScene for the method
 * in settings.Mapper, applies the camera, renders at settings.Size without multisampling and
 * reads back the image; `labels`, when given with a map, are rendered with their segments. With
 * settings.Frames = N > 0 it then renders N more frames, turning the camera by 360/N degrees of
 * azimuth before each, and times them. Needs an X display (see HeadlessDisplay). Throws
 * lumen::Error on any failure, including errors VTK reports while rendering.
 */
BatchResult RenderScene(vtkImageData* volume, const Preset& preset, const RenderSettings& settings,
  const RenderingMethodRegistry& registry, const SceneLabels* labels = nullptr);

/** The window's back buffer as RGB unsigned char (a deep copy). */
vtkSmartPointer<vtkImageData> CaptureWindow(vtkRenderWindow* window);

/** Writes an image as PNG; throws lumen::Error naming the file when it cannot. */
void WritePNG(vtkImageData* image, const std::string& path);
}

#endif
