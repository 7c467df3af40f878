#ifndef lumenSliceLabels_h
#define lumenSliceLabels_h

// Private to lumenSliceMapper: a label map's textures and its classes' tables, as the fragment
// shader's segment classification (shaders/lumenSliceLabelClassify.glsl) reads them.

#include "lumenSliceTextures.h"

#include <memory>
#include <string>
#include <vector>

class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

namespace lumen
{
class SegmentClasses;

class SliceLabels
{
public:
  SliceLabels();
  ~SliceLabels();
  SliceLabels(const SliceLabels&) = delete;
  SliceLabels& operator=(const SliceLabels&) = delete;

  /**
   * The uint16 label and cell textures of this frame's bricks (3D) or of the stack along `axis`
   * (2D), uploaded when the labels or the partition (`partition`, a key of the bricks) changed;
   * kept per stack (4 bytes per voxel in all). Returns an empty string, or what failed.
   */
  std::string UploadVoxels(vtkOpenGLRenderWindow* context, const SegmentClasses& labels,
    const int dims[3], bool twoD, int axis, const std::vector<SliceBrick>& bricks,
    const std::string& partition);

  /**
   * The classes' tables, uploaded when `key` (what they were made from) changed: each visible
   * class's colour and opacity entry for entry (corrected for the slab when `corrected`: the
   * classes' CorrectFor has run; else per unit distance), its gradient-opacity table and shading,
   * and each label id's class. Hidden segments get no table. Returns an empty string, or what
   * failed (more visible classes than a table texture holds).
   */
  std::string UploadClasses(vtkOpenGLRenderWindow* context, const SegmentClasses& labels,
    bool corrected, const std::string& key);

  /** Whether some visible class shades, or has gradient opacity (after UploadClasses). */
  bool AnyShade() const { return this->Shade; }
  bool AnyGradientOpacity() const { return this->GradientOpacity; }

  /** The label texture of a draw's texture index (after UploadVoxels). */
  vtkTextureObject* Texture(bool twoD, int axis, int index) const;
  /**
   * Its cell texture: per voxel, the label its interpolation cell (the 8 voxels from it, or the
   * 4 of its plane in 2D) holds throughout, else 65535, so that a fragment inside a segment reads
   * one texel instead of eight.
   */
  vtkTextureObject* CellTexture(bool twoD, int axis, int index) const;

  /** Activates the tables and sets their uniforms on `program`; Deactivate after the draws. */
  void Activate(vtkShaderProgram* program, bool nearest);
  void Deactivate();

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
  bool Shade = false;
  bool GradientOpacity = false;
};
}

#endif
