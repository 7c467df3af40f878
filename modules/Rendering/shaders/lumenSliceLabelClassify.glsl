// lumenSliceMapper: classification by segments, the shared core's label field
// (lumenLabelField.h) as the ray caster evaluates it. Inserted where the fragment shader says
// //LUMEN::Labels, after its CorrectOpacity and Shade; uses the Classify part's table position.
//
// A sample is classified by the classes of the voxels around it: the eight of its trilinear cell
// (3D textures) or the four of its bilinear cell (2D stacks, whose samples lie on voxel planes),
// each voxel's weight its interpolation weight. Voxels of one class add their weights; each class
// present classifies the interpolated value with its own tables (corrected for its own unit
// distance), gradient opacity and shading; the sample is the weighted sum of the premultiplied
// classifications. Hidden segments are dropped without a lookup. With labelNearest the nearest
// voxel's class alone classifies (the staircase the blend avoids).

#ifdef LUMEN_2D
uniform usampler2D labels;
uniform usampler2D labelCells; // the label of the cell from each voxel when all share it, else 65535
#define LABEL_CELL ivec2
#define LABEL_POINT vec2
#define LABEL_CORNERS 4
#else
uniform usampler3D labels;
uniform usampler3D labelCells;
#define LABEL_CELL ivec3
#define LABEL_POINT vec3
#define LABEL_CORNERS 8
#endif
uniform int labelNearest;

uniform sampler2D classOf;       // R32F: the class (row of classTable) of each label id, −1 hidden
uniform int classOfWidth;
uniform int classOfSize;         // ids at or above it are class 0, the volume's own
uniform sampler2D classTable;    // RGBA32F: class c's entry i at c · (tableLast + 1) + i
uniform int classTableWidth;
uniform sampler2D classInfo;     // RGBA32F per class: gradient table offset, its last entry
uniform int classInfoWidth;      //   (−1: no gradient opacity), its scale, shade (1) or not (0)
uniform sampler2D classGradient; // R32F: the classes' gradient-opacity tables, one after another
uniform int classGradientWidth;

vec4 LabelTexel(sampler2D t, int width, int i)
{
  return texelFetch(t, ivec2(i % width, i / width), 0);
}

int ClassOfLabel(uint label)
{
  int id = int(label);
  return id < classOfSize ? int(LabelTexel(classOf, classOfWidth, id).r) : 0;
}

// One class's premultiplied colour and opacity for a slab, as the unlabelled path computes them.
vec4 ClassSample(int c, float value, vec3 g, float magnitude, vec3 ray, float stretch)
{
  float x = clamp((value - tableMinimum) * tableScale, 0.0, float(tableLast));
  int i = int(x);
  int j = min(i + 1, tableLast);
  int base = c * (tableLast + 1);
  vec4 entry = mix(LabelTexel(classTable, classTableWidth, base + i),
    LabelTexel(classTable, classTableWidth, base + j), x - float(i));
  float alpha = clamp(entry.a, 0.0, 1.0);
  vec4 info = LabelTexel(classInfo, classInfoWidth, c);
#ifdef LUMEN_GRADIENT_OPACITY
  if (info.y >= 0.0)
  {
    float last = info.y;
    float y = clamp(magnitude * info.z, 0.0, last);
    int gi = int(y);
    int gj = min(gi + 1, int(last));
    int offset = int(info.x);
    alpha *= mix(LabelTexel(classGradient, classGradientWidth, offset + gi).r,
      LabelTexel(classGradient, classGradientWidth, offset + gj).r, y - float(gi));
  }
#endif
  if (!(alpha > 0.0))
  {
    return vec4(0.0);
  }
#ifdef LUMEN_CORRECT
  alpha = CorrectOpacity(alpha, stretch);
#endif
  vec3 rgb = entry.rgb;
#ifdef LUMEN_SHADE
  if (info.w > 0.5)
  {
    rgb = Shade(rgb, g, ray);
  }
#endif
  return vec4(rgb * alpha, alpha);
}

vec4 ClassifyLabelled(vec3 coord, float value, vec3 g, vec3 ray, float stretch)
{
#ifdef LUMEN_2D
  LABEL_POINT at = coord.xy;
#else
  LABEL_POINT at = coord;
#endif
  LABEL_CELL size = textureSize(labels, 0);
  // Texture coordinates put voxel centres at (n + ½) / size: p is the continuous voxel index.
  LABEL_POINT p = clamp(at * LABEL_POINT(size) - 0.5, LABEL_POINT(0.0), LABEL_POINT(size - 1));
  int classes[LABEL_CORNERS];
  float weights[LABEL_CORNERS];
  int count = 0;
  bool dropped = false;
  if (labelNearest == 1)
  {
    LABEL_CELL nearest = clamp(LABEL_CELL(floor(p + 0.5)), LABEL_CELL(0), size - 1);
    int c = ClassOfLabel(texelFetch(labels, nearest, 0).r);
    if (c < 0)
    {
      return vec4(0.0);
    }
    classes[0] = c;
    weights[0] = 1.0;
    count = 1;
  }
  else
  {
    // The distinct labels of the cell and their weights (usually one or two), then their classes:
    // one class lookup per distinct label, not per voxel.
    LABEL_CELL base = min(LABEL_CELL(p), max(size - 2, LABEL_CELL(0)));
    LABEL_POINT f = p - LABEL_POINT(base);
    // Inside a segment (the common case) the cell holds one label: its class, weight 1.
    uint inside = texelFetch(labelCells, base, 0).r;
    if (inside != 65535u)
    {
      int c = ClassOfLabel(inside);
      return c < 0 ? vec4(0.0) : ClassSample(c, value, g, length(g), ray, stretch);
    }
    uint ids[LABEL_CORNERS];
    float idWeights[LABEL_CORNERS];
    int idCount = 0;
    for (int corner = 0; corner < LABEL_CORNERS; ++corner)
    {
#ifdef LUMEN_2D
      ivec2 d = ivec2(corner & 1, (corner >> 1) & 1);
      vec2 axis = mix(1.0 - f, f, vec2(d));
      float w = axis.x * axis.y;
#else
      ivec3 d = ivec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
      vec3 axis = mix(1.0 - f, f, vec3(d));
      float w = axis.x * axis.y * axis.z;
#endif
      if (w == 0.0)
      {
        continue;
      }
      uint id = texelFetch(labels, min(base + d, size - 1), 0).r;
      int slot = 0;
      while (slot < idCount && ids[slot] != id)
      {
        ++slot;
      }
      if (slot == idCount)
      {
        ids[idCount] = id;
        idWeights[idCount] = 0.0;
        ++idCount;
      }
      idWeights[slot] += w;
    }
    for (int k = 0; k < idCount; ++k)
    {
      int c = ClassOfLabel(ids[k]);
      if (c < 0)
      {
        dropped = true;
        continue;
      }
      int slot = 0;
      while (slot < count && classes[slot] != c)
      {
        ++slot;
      }
      if (slot == count)
      {
        classes[count] = c;
        weights[count] = 0.0;
        ++count;
      }
      weights[slot] += idWeights[k];
    }
    if (count == 0)
    {
      return vec4(0.0);
    }
    // One class over the whole cell: its classification exactly.
    if (count == 1 && !dropped)
    {
      weights[0] = 1.0;
    }
  }
  float magnitude = length(g);
  vec4 sum = vec4(0.0);
  for (int s = 0; s < count; ++s)
  {
    sum += weights[s] * ClassSample(classes[s], value, g, magnitude, ray, stretch);
  }
  return sum;
}
