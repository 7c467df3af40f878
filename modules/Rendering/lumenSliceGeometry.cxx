#include "lumenSliceGeometry.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace
{
using Point = std::array<double, 6>; // world xyz, texture str

double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void Transform(const double m[16], const double index[3], double world[3])
{
  for (int r = 0; r < 3; ++r)
  {
    world[r] =
      m[4 * r] * index[0] + m[4 * r + 1] * index[1] + m[4 * r + 2] * index[2] + m[4 * r + 3];
  }
}

// The box of voxel centres in index space; an axis of one voxel is one voxel thick.
void CentreBox(const int dims[3], const lumen::SliceBrick& brick, double box[3][2])
{
  for (int a = 0; a < 3; ++a)
  {
    box[a][0] = dims[a] > 1 ? brick.Lo[a] : -0.5;
    box[a][1] = dims[a] > 1 ? brick.Hi[a] : 0.5;
  }
}

// The world normal of the planes of constant index along `axis` (the gradient of that index),
// and the distance between neighbouring planes, from the inverse of the 3x3 part.
bool PlaneNormal(const double m[16], int axis, double normal[3], double& distance)
{
  const double a[3][3] = { { m[0], m[1], m[2] }, { m[4], m[5], m[6] }, { m[8], m[9], m[10] } };
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
    a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
    a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  if (!(std::abs(det) > 0.0))
  {
    return false;
  }
  // Row `axis` of the inverse: the cross product of the other two columns over det.
  const int p = (axis + 1) % 3, q = (axis + 2) % 3;
  const double cp[3] = { a[0][p], a[1][p], a[2][p] }, cq[3] = { a[0][q], a[1][q], a[2][q] };
  double g[3] = { (cp[1] * cq[2] - cp[2] * cq[1]) / det, (cp[2] * cq[0] - cp[0] * cq[2]) / det,
    (cp[0] * cq[1] - cp[1] * cq[0]) / det };
  const double length = std::sqrt(Dot(g, g));
  if (!(length > 0.0))
  {
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    normal[i] = g[i] / length;
  }
  distance = 1.0 / length;
  return true;
}

// The nearest and farthest depth along `dir` of the corners of the whole volume's box.
void VolumeDepthRange(const double indexToWorld[16], const int dims[3], const double dir[3],
  double& nearest, double& farthest)
{
  lumen::SliceBrick whole;
  for (int a = 0; a < 3; ++a)
  {
    whole.Hi[a] = std::max(dims[a] - 1, 0);
  }
  double box[3][2];
  CentreBox(dims, whole, box);
  nearest = 0.0;
  farthest = 0.0;
  for (int c = 0; c < 8; ++c)
  {
    const double index[3] = { box[0][c & 1], box[1][(c >> 1) & 1], box[2][(c >> 2) & 1] };
    double world[3];
    Transform(indexToWorld, index, world);
    const double d = Dot(world, dir);
    nearest = c == 0 ? d : std::min(nearest, d);
    farthest = c == 0 ? d : std::max(farthest, d);
  }
}

// Sets the stack's Slices and Spacing over the depth range [nearest, farthest] and returns the
// depth of plane 0; plane k lies at depth first − k·Spacing (back to front).
double PlaceLattice(
  double nearest, double farthest, double spacing, int count, lumen::SliceStack& stack)
{
  const double range = farthest - nearest;
  const double centre = 0.5 * (nearest + farthest);
  double first = 0.0;
  if (count > 0)
  {
    stack.Slices = count;
    stack.Spacing = range / count;
    first = centre + 0.5 * (count - 1) * stack.Spacing;
  }
  else
  {
    // A lattice through the box's centre: the planes stay put as the view turns (a lattice
    // centred on the depth range would shift by half a spacing whenever the count changes).
    // Planes at centre ± (m + ½)·spacing, m = 0 .. n − 1, with n = round(range / 2 / spacing):
    // their slabs add up to the depth range within one spacing (exactly when it is a multiple).
    stack.Spacing = spacing;
    const long long n = static_cast<long long>(std::floor(0.5 * range / spacing + 0.5 - 1e-9));
    stack.Slices = n > 0 ? static_cast<int>(2 * n) : 1;
    first = n > 0 ? centre + (static_cast<double>(n) - 0.5) * spacing : centre;
  }
  if (!(stack.Spacing > 0.0))
  {
    // A flat volume seen edge-on: one plane through it.
    stack.Slices = 1;
    stack.Spacing = count > 0 || !(spacing > 0.0) ? 1.0 : spacing;
    first = centre;
  }
  return first;
}

// An orthonormal basis u, v of the planes perpendicular to the unit vector `dir`, to order each
// polygon's vertices by angle.
void PlaneBasis(const double dir[3], double u[3], double v[3])
{
  const double helper[3] = { std::abs(dir[0]) < 0.9 ? 1.0 : 0.0, std::abs(dir[0]) < 0.9 ? 0.0 : 1.0,
    0.0 };
  u[0] = dir[1] * helper[2] - dir[2] * helper[1];
  u[1] = dir[2] * helper[0] - dir[0] * helper[2];
  u[2] = dir[0] * helper[1] - dir[1] * helper[0];
  const double ul = std::sqrt(Dot(u, u));
  for (int i = 0; i < 3; ++i)
  {
    u[i] /= ul;
  }
  v[0] = dir[1] * u[2] - dir[2] * u[1];
  v[1] = dir[2] * u[0] - dir[0] * u[2];
  v[2] = dir[0] * u[1] - dir[1] * u[0];
}

// The box's 12 edges: corner pairs that differ in one index bit.
std::vector<std::array<int, 2>> BoxEdges()
{
  std::vector<std::array<int, 2>> edges;
  for (int c = 0; c < 8; ++c)
  {
    for (int bit = 1; bit < 8; bit <<= 1)
    {
      if (!(c & bit))
      {
        edges.push_back({ { c, c | bit } });
      }
    }
  }
  return edges;
}

// One brick's corners in the world (with their texture coordinates) and their depths.
struct BrickCorners
{
  Point Corner[8];
  double Depth[8];
};

// The corners of each brick's box of voxel centres, with depths along `dir`.
std::vector<BrickCorners> CornersOfBricks(const double indexToWorld[16], const int dims[3],
  const std::vector<lumen::SliceBrick>& bricks, const double dir[3])
{
  std::vector<BrickCorners> corners(bricks.size());
  for (size_t b = 0; b < bricks.size(); ++b)
  {
    double bbox[3][2];
    CentreBox(dims, bricks[b], bbox);
    for (int c = 0; c < 8; ++c)
    {
      const double index[3] = { bbox[0][c & 1], bbox[1][(c >> 1) & 1], bbox[2][(c >> 2) & 1] };
      Point& p = corners[b].Corner[c];
      Transform(indexToWorld, index, p.data());
      for (int a = 0; a < 3; ++a)
      {
        p[3 + a] = (index[a] - bricks[b].Lo[a] + 0.5) / bricks[b].Size(a);
      }
      corners[b].Depth[c] = Dot(p.data(), dir);
    }
  }
  return corners;
}

// The distinct points where the plane at depth d crosses the brick's edges, in edge order.
void CutBrick(const BrickCorners& bc, const std::vector<std::array<int, 2>>& edges, double d,
  double tolerance, std::vector<Point>& polygon)
{
  polygon.clear();
  for (const auto& e : edges)
  {
    const double da = bc.Depth[e[0]] - d, db = bc.Depth[e[1]] - d;
    if ((da > 0.0 && db > 0.0) || (da < 0.0 && db < 0.0) || std::abs(da - db) <= tolerance)
    {
      continue; // the edge does not cross the plane, or lies in it (its ends are found)
    }
    const double s = da / (da - db);
    Point p;
    for (int i = 0; i < 6; ++i)
    {
      p[i] = bc.Corner[e[0]][i] + s * (bc.Corner[e[1]][i] - bc.Corner[e[0]][i]);
    }
    const bool seen = std::any_of(polygon.begin(), polygon.end(),
      [&](const Point& q)
      {
        return std::abs(q[0] - p[0]) + std::abs(q[1] - p[1]) + std::abs(q[2] - p[2]) <=
          16 * tolerance;
      });
    if (!seen)
    {
      polygon.push_back(p);
    }
  }
}

// Sorts the convex polygon's vertices by angle in the plane basis u, v and appends it to the
// stack as a triangle fan, one draw with brick texture `texture`.
void AppendFan(const std::vector<Point>& polygon, const double u[3], const double v[3], int texture,
  std::vector<std::pair<double, Point>>& ordered, lumen::SliceStack& stack)
{
  double mid[3] = { 0, 0, 0 };
  for (const Point& p : polygon)
  {
    for (int i = 0; i < 3; ++i)
    {
      mid[i] += p[i] / static_cast<double>(polygon.size());
    }
  }
  ordered.clear();
  for (const Point& p : polygon)
  {
    const double r[3] = { p[0] - mid[0], p[1] - mid[1], p[2] - mid[2] };
    ordered.emplace_back(std::atan2(Dot(r, v), Dot(r, u)), p);
  }
  std::sort(ordered.begin(), ordered.end(),
    [](const std::pair<double, Point>& a, const std::pair<double, Point>& c)
    { return a.first < c.first; });
  lumen::SliceDraw draw;
  draw.Texture = texture;
  draw.First = static_cast<int>(stack.Vertices.size() / 6);
  for (size_t t = 1; t + 1 < ordered.size(); ++t)
  {
    for (const Point* p : { &ordered[0].second, &ordered[t].second, &ordered[t + 1].second })
    {
      for (double x : *p)
      {
        stack.Vertices.push_back(static_cast<float>(x));
      }
    }
  }
  draw.Count = static_cast<int>(stack.Vertices.size() / 6) - draw.First;
  stack.Draws.push_back(draw);
}
}

std::vector<lumen::SliceBrick> lumen::PartitionBricks(
  const int dims[3], int maxEdge, long long maxVoxels)
{
  int parts[3] = { 1, 1, 1 };
  auto size = [&](int a) { return (dims[a] - 1 + parts[a] - 1) / parts[a] + 1; };
  auto voxels = [&]() { return static_cast<long long>(size(0)) * size(1) * size(2); };
  for (;;)
  {
    int worst = -1;
    for (int a = 0; a < 3; ++a)
    {
      if (size(a) > maxEdge && size(a) > 2 && (worst < 0 || size(a) > size(worst)))
      {
        worst = a;
      }
    }
    if (worst < 0 && voxels() > maxVoxels)
    {
      for (int a = 0; a < 3; ++a)
      {
        if (size(a) > 2 && (worst < 0 || size(a) > size(worst)))
        {
          worst = a;
        }
      }
    }
    if (worst < 0)
    {
      break;
    }
    ++parts[worst];
  }
  if (voxels() > maxVoxels || size(0) > maxEdge || size(1) > maxEdge || size(2) > maxEdge)
  {
    return {};
  }
  std::vector<SliceBrick> bricks;
  for (int k = 0; k < parts[2]; ++k)
  {
    for (int j = 0; j < parts[1]; ++j)
    {
      for (int i = 0; i < parts[0]; ++i)
      {
        const int part[3] = { i, j, k };
        SliceBrick b;
        for (int a = 0; a < 3; ++a)
        {
          // Cells [0, dims − 1) split evenly; each brick holds the voxels at both ends.
          const int cells = std::max(dims[a] - 1, 0);
          b.Lo[a] = static_cast<int>(static_cast<long long>(cells) * part[a] / parts[a]);
          b.Hi[a] = std::max(
            static_cast<int>(static_cast<long long>(cells) * (part[a] + 1) / parts[a]), b.Lo[a]);
        }
        bricks.push_back(b);
      }
    }
  }
  return bricks;
}

lumen::SliceStack lumen::CutViewAlignedSlices(const double indexToWorld[16], const int dims[3],
  const std::vector<SliceBrick>& bricks, const double viewDirection[3], double spacing, int count)
{
  SliceStack stack;
  const double length = std::sqrt(Dot(viewDirection, viewDirection));
  if (!(length > 0.0) || (count <= 0 && !(spacing > 0.0)) || bricks.empty())
  {
    return stack;
  }
  const double dir[3] = { viewDirection[0] / length, viewDirection[1] / length,
    viewDirection[2] / length };
  std::copy(dir, dir + 3, stack.Normal);

  // The plane lattice spans the whole volume's depth range.
  double nearest, farthest;
  VolumeDepthRange(indexToWorld, dims, dir, nearest, farthest);
  const double first = PlaceLattice(nearest, farthest, spacing, count, stack);
  double u[3], v[3];
  PlaneBasis(dir, u, v);
  const std::vector<std::array<int, 2>> edges = BoxEdges();
  const std::vector<BrickCorners> corners = CornersOfBricks(indexToWorld, dims, bricks, dir);

  const double tolerance = 1e-12 * std::max(1.0, std::abs(farthest) + std::abs(nearest));
  stack.Vertices.reserve(static_cast<size_t>(stack.Slices) * bricks.size() * 4 * 3 * 6);
  std::vector<Point> polygon;
  std::vector<std::pair<double, Point>> ordered;
  for (int k = 0; k < stack.Slices; ++k)
  {
    // Back to front: the farthest plane first.
    const double d = first - k * stack.Spacing;
    bool cut = false;
    for (size_t b = 0; b < bricks.size(); ++b)
    {
      CutBrick(corners[b], edges, d, tolerance, polygon);
      if (polygon.size() < 3)
      {
        continue;
      }
      AppendFan(polygon, u, v, static_cast<int>(b), ordered, stack);
      cut = true;
    }
    stack.Polygons += cut ? 1 : 0;
  }
  return stack;
}

int lumen::FacingStackAxis(const double indexToWorld[16], const double viewDirection[3])
{
  const double length = std::sqrt(Dot(viewDirection, viewDirection));
  if (!(length > 0.0))
  {
    return -1;
  }
  const double dir[3] = { viewDirection[0] / length, viewDirection[1] / length,
    viewDirection[2] / length };
  double best = -1.0;
  int axis = -1;
  for (int a = 0; a < 3; ++a)
  {
    double n[3], spacing;
    if (PlaneNormal(indexToWorld, a, n, spacing) && std::abs(Dot(n, dir)) > best + 1e-12)
    {
      best = std::abs(Dot(n, dir));
      axis = a;
    }
  }
  return axis;
}

std::vector<lumen::SliceBrick> lumen::PartitionPlaneTiles(
  const int dims[3], int axis, int maxEdge, long long maxVoxels)
{
  int flat[3] = { dims[0], dims[1], dims[2] };
  flat[axis] = 1;
  std::vector<SliceBrick> tiles = PartitionBricks(flat, maxEdge, maxVoxels);
  for (SliceBrick& t : tiles)
  {
    t.Lo[axis] = 0;
    t.Hi[axis] = std::max(dims[axis] - 1, 0);
  }
  return tiles;
}

lumen::SliceStack lumen::ObjectAlignedSlices(const double indexToWorld[16], const int dims[3],
  const double viewDirection[3], const std::vector<SliceBrick>& tiles)
{
  SliceStack stack;
  const int axis = FacingStackAxis(indexToWorld, viewDirection);
  if (axis < 0)
  {
    return stack;
  }
  const double length = std::sqrt(Dot(viewDirection, viewDirection));
  const double dir[3] = { viewDirection[0] / length, viewDirection[1] / length,
    viewDirection[2] / length };
  double normal[3], distance;
  PlaneNormal(indexToWorld, axis, normal, distance);
  stack.Axis = axis;
  // The normal points along increasing index; the slices go back to front along dir.
  const bool increasing = Dot(normal, dir) < 0.0; // index grows towards the eye: start at 0
  const double sign = increasing ? -1.0 : 1.0;
  for (int i = 0; i < 3; ++i)
  {
    stack.Normal[i] = sign * normal[i];
  }
  stack.Spacing = distance;
  stack.Slices = dims[axis];
  stack.Polygons = dims[axis];
  const int p = axis == 0 ? 1 : 0, q = axis == 2 ? 1 : 2; // the in-plane axes, increasing
  std::vector<SliceBrick> all = tiles;
  if (all.empty())
  {
    SliceBrick whole;
    for (int a = 0; a < 3; ++a)
    {
      whole.Hi[a] = std::max(dims[a] - 1, 0);
    }
    all.push_back(whole);
  }
  stack.Vertices.reserve(static_cast<size_t>(dims[axis]) * all.size() * 6 * 6);
  for (int n = 0; n < dims[axis]; ++n)
  {
    const int k = increasing ? n : dims[axis] - 1 - n;
    const int behind = increasing ? k - 1 : k + 1;
    for (size_t t = 0; t < all.size(); ++t)
    {
      const SliceBrick& tile = all[t];
      double box[3][2];
      CentreBox(dims, tile, box);
      SliceDraw draw;
      draw.Texture = static_cast<int>(t) * dims[axis] + k;
      draw.Back =
        behind >= 0 && behind < dims[axis] ? static_cast<int>(t) * dims[axis] + behind : -1;
      draw.First = static_cast<int>(stack.Vertices.size() / 6);
      // Quad corners (0,0), (1,0), (1,1), (0,1) over the tile's in-plane box, two triangles.
      const int corner[6][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 0 }, { 1, 1 }, { 0, 1 } };
      for (const auto& c : corner)
      {
        double index[3];
        index[axis] = k;
        index[p] = box[p][c[0]];
        index[q] = box[q][c[1]];
        double world[3];
        Transform(indexToWorld, index, world);
        for (double x : world)
        {
          stack.Vertices.push_back(static_cast<float>(x));
        }
        stack.Vertices.push_back(static_cast<float>((index[p] - tile.Lo[p] + 0.5) / tile.Size(p)));
        stack.Vertices.push_back(static_cast<float>((index[q] - tile.Lo[q] + 0.5) / tile.Size(q)));
        stack.Vertices.push_back(static_cast<float>(k));
      }
      draw.Count = 6;
      stack.Draws.push_back(draw);
    }
  }
  return stack;
}
