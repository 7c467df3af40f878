#ifndef lumenSliceTextures_h
#define lumenSliceTextures_h

// Private to lumenSliceMapper: the OpenGL textures of texture slicing, made from float arrays of
// the shared core (values, the gradient lattice, pre-classified voxels, tables).

#include "lumenSliceGeometry.h"

#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <vector>

class vtkOpenGLRenderWindow;
class vtkTextureObject;

namespace lumen
{
class Classifier;

using TextureList = std::vector<vtkSmartPointer<vtkTextureObject>>;

/**
 * One float 3D texture per brick of `voxels` (`components` floats per voxel, x fastest, `dims`
 * voxels), clamped to the edge. Returns an empty string, or what failed.
 */
std::string UploadBricks(vtkOpenGLRenderWindow* context, const float* voxels, int components,
  const int dims[3], const std::vector<SliceBrick>& bricks, TextureList& out);

/** The same of a label map: one uint16 (R16UI) texture per brick, nearest. */
std::string UploadBricks(vtkOpenGLRenderWindow* context, const std::uint16_t* labels,
  const int dims[3], const std::vector<SliceBrick>& bricks, TextureList& out);

/**
 * One float 2D texture per tile and voxel plane along `axis` (texture s, t: the tile's other
 * axes in order), tile t's plane k at t·dims[axis] + k; `tiles` as lumen::PartitionPlaneTiles.
 */
std::string UploadStack(vtkOpenGLRenderWindow* context, const float* voxels, int components,
  const int dims[3], int axis, const std::vector<SliceBrick>& tiles, TextureList& out);

/** The same of a label map: one uint16 (R16UI) texture per tile and plane, nearest. */
std::string UploadStack(vtkOpenGLRenderWindow* context, const std::uint16_t* labels,
  const int dims[3], int axis, const std::vector<SliceBrick>& tiles, TextureList& out);

/**
 * A 1D table of `entries` entries of `components` floats as a 2D texture with rows of at most
 * `width` entries (texelFetch(i % width, i / width)), nearest filtering.
 */
std::string UploadTable(vtkOpenGLRenderWindow* context, const std::vector<float>& texels,
  int components, int entries, int width, vtkTextureObject* out);

/**
 * Appends the core's 1D table as RGBA texels, entry for entry (Classifier::GetTableSize, at
 * least 2, evenly over its range): the colour and the opacity per unit distance, or the opacity
 * corrected for the sample distance when `corrected` (Classifier::CorrectFor has run). Returns the
 * number of entries appended.
 */
int AppendTableTexels(const Classifier& tables, bool corrected, std::vector<float>& texels);

/** Sets nearest or linear filtering on every texture of the list. */
void SetFiltering(TextureList& textures, bool linear);
}

#endif
