#ifndef lumenSliceGeometry_h
#define lumenSliceGeometry_h

#include <vector>

namespace lumen
{
/**
 * One box of voxels that a texture holds: voxels Lo..Hi (inclusive) per axis. Neighbouring
 * bricks share one plane of voxels, so that interpolation inside each brick's box of voxel
 * centres is seamless across bricks.
 */
struct SliceBrick
{
  int Lo[3] = { 0, 0, 0 };
  int Hi[3] = { 0, 0, 0 };
  int Size(int axis) const { return this->Hi[axis] - this->Lo[axis] + 1; }
};

/**
 * Splits a volume of `dims` voxels into bricks of at most `maxEdge` voxels per axis and at most
 * `maxVoxels` voxels each (one brick when it fits). Each axis is cut into equal parts, the axis
 * with the most voxels first. Returns no bricks when even 2 voxels per axis exceed the limits.
 */
std::vector<SliceBrick> PartitionBricks(const int dims[3], int maxEdge, long long maxVoxels);

/** One draw of a slice stack: `Count` vertices from `First`, with brick or slice `Texture`. */
struct SliceDraw
{
  int Texture = 0;
  int First = 0;
  int Count = 0;
  /** 2D mode: the texture of the plane behind this one in the same tile; -1 for the farthest. */
  int Back = -1;
};

/**
 * Proxy geometry of texture slicing, ordered back to front. Per vertex six floats: world x, y, z
 * (mm), then the texture coordinates s, t, r of the draw's texture; three vertices per triangle.
 */
struct SliceStack
{
  std::vector<float> Vertices;
  std::vector<SliceDraw> Draws;
  int Slices = 0;   // planes of the lattice (some may miss the box near its corners)
  int Polygons = 0; // planes that cut the box
  /** Distance between neighbouring planes along their normal (mm). */
  double Spacing = 0.0;
  /** The planes' unit normal (world), pointing away from the eye along the view direction. */
  double Normal[3] = { 0, 0, 1 };
  int Axis = -1; // object-aligned stacks: the index axis the slices are perpendicular to
};

/**
 * 3D mode: planes perpendicular to `viewDirection` (world, any length), cut with the box of the
 * voxel centres of the volume (`dims` voxels placed in the world by the row-major 4x4
 * `indexToWorld`; an axis of one voxel is one voxel thick), each a convex polygon of 3 to 6
 * vertices, sorted by angle and triangulated as a fan. The planes lie `spacing` mm apart on a
 * lattice fixed to the centre of the box's depth range, at centre ± (m + ½)·spacing for
 * m < n = round(range / 2 / spacing) (one plane at the centre when n = 0), so that the planes do
 * not jump as the view turns and their slabs add up to the depth range within one spacing;
 * `count` > 0 instead divides the depth range into `count` equal slabs with a plane at each
 * slab's centre. With several bricks, each plane is cut
 * with each brick's box in turn (one draw per plane and brick), so every plane is complete
 * before the next one nearer the eye; texture coordinates are (index − Lo + 0.5) / size within
 * the brick, so that texel centres fall on voxel centres.
 */
SliceStack CutViewAlignedSlices(const double indexToWorld[16], const int dims[3],
  const std::vector<SliceBrick>& bricks, const double viewDirection[3], double spacing, int count);

/**
 * 2D mode: the index axis whose voxel planes face `viewDirection` most squarely (their world
 * normal has the largest |cos| with it); -1 for a singular matrix or a zero direction.
 */
int FacingStackAxis(const double indexToWorld[16], const double viewDirection[3]);

/**
 * 2D mode: the object-aligned stack of FacingStackAxis: per voxel plane (back to front) and per
 * tile, one quad (two triangles) over the tile's box of voxel centres in the plane. `tiles`
 * split the two in-plane axes only (each spans the whole stack axis; empty: one tile of the
 * whole plane); the draw of plane k in tile t has texture t·dims[axis] + k, and Back the
 * texture of plane k ± 1 behind it in the same tile. s, t are the texture coordinates within the
 * tile's 2D texture (its two in-plane axes in increasing order), r the plane index. Spacing is
 * the distance between neighbouring planes.
 */
SliceStack ObjectAlignedSlices(const double indexToWorld[16], const int dims[3],
  const double viewDirection[3], const std::vector<SliceBrick>& tiles = {});

/**
 * 2D mode: tiles of the planes perpendicular to `axis`, each at most `maxEdge` voxels per side
 * and `maxVoxels` voxels, neighbours sharing a row of voxels; each spans the whole axis.
 */
std::vector<SliceBrick> PartitionPlaneTiles(
  const int dims[3], int axis, int maxEdge, long long maxVoxels);
}

#endif
