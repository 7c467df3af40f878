//VTK::System::Dec
// lumenSliceMapper: one fragment of a slice. Compiled with some of these defines:
//   LUMEN_2D            the volume is a stack of 2D textures (this slice, and the next one
//                       along the ray for pre-integration); else one 3D texture per brick
//   LUMEN_PROJECTION    maximum/minimum projection: write the value (blending keeps the extreme)
//   LUMEN_AVERAGE       average projection: write (value, 1) (blending sums them)
//   LUMEN_LATTICE       the texture holds (value, ∂f/∂i, ∂f/∂j, ∂f/∂k) per voxel (a gradient is
//                       needed); else the value alone (R)
//   LUMEN_PRE           pre-classification: `classified` holds premultiplied (α·c, α) per voxel,
//                       classified with the opacity per unit distance
//   LUMEN_PREINTEGRATE  pre-integrated classification: the slab table over (front, back)
//   LUMEN_SHADE         Blinn-Phong with the renderer's lights
//   LUMEN_GRADIENT_OPACITY  the property's gradient-magnitude opacity
//   LUMEN_CORRECT       opacity correction for the slab's length along each ray
//   LUMEN_LABELS        classification by the segments of a label map (lumenSliceLabelClassify.glsl);
//                       LUMEN_SHADE and LUMEN_GRADIENT_OPACITY then say that some class uses them
//LUMEN::Defines

in vec3 texCoord;
in vec3 positionWC;

#ifdef LUMEN_2D
uniform sampler2D volume;
uniform sampler2D volumeBack;
uniform sampler2D classified;
#define SAMPLE(t, c) texture(t, (c).xy)
#else
uniform sampler3D volume;
uniform sampler3D classified;
#define SAMPLE(t, c) texture(t, c)
#endif

uniform sampler2D sceneDepth; // R32F: window depth of the opaque geometry, per viewport pixel
//LUMEN::Classify

uniform sampler2D gradientTable; // R32F: gradient-opacity factor, entry i at |∇f| = i / scale
uniform int gradientWidth;
uniform int gradientLast;
uniform float gradientScale;

uniform sampler2D preintegrated; // RGBA32F: premultiplied slab colour and opacity
uniform float preintegratedSize;
uniform mat3 worldToTexture;     // world direction -> texture-coordinate step

uniform int perspective;       // 1: each fragment's ray runs from the eye
uniform vec3 eyeWC;
uniform vec3 viewDirectionWC;  // parallel rays' direction
uniform vec3 slabNormalWC;     // the slices' unit normal, away from the eye
uniform float slabCosine;      // |cos| between parallel rays and the normal
uniform float slabSpacing;     // distance between slices along their normal (mm)
uniform float extraRatio;      // pre-classification: slab spacing / unit distance; else 1

uniform mat3 gradientToWorld;  // index-space differences -> world gradient (value per mm)
uniform float ambient;
uniform float diffuse;
uniform float specular;
uniform float specularPower;
uniform int twoSided;
uniform int lightCount;
uniform vec3 lightDirection[16];
uniform vec3 lightDiffuse[16];
uniform vec3 lightSpecular[16];

//VTK::Output::Dec

float GradientFactor(float magnitude)
{
  float x = clamp(magnitude * gradientScale, 0.0, float(gradientLast));
  int i = int(x);
  int j = min(i + 1, gradientLast);
  float a = texelFetch(gradientTable, ivec2(i % gradientWidth, i / gradientWidth), 0).r;
  float b = texelFetch(gradientTable, ivec2(j % gradientWidth, j / gradientWidth), 0).r;
  return mix(a, b, x - float(i));
}

// 1 − (1 − α)^r, stable for small α (its series) and for α = 1.
float CorrectOpacity(float alpha, float r)
{
  if (alpha >= 1.0)
  {
    return 1.0;
  }
  if (alpha < 1e-3)
  {
    return r * alpha - 0.5 * r * (r - 1.0) * alpha * alpha;
  }
  return 1.0 - exp2(r * log2(1.0 - alpha));
}

vec3 Shade(vec3 rgb, vec3 g, vec3 view)
{
  vec3 result = ambient * rgb;
  float magnitude = length(g);
  if (magnitude > 1e-30)
  {
    vec3 n = -g / magnitude;
    vec3 v = -view;
    if (twoSided == 1 && dot(n, v) < 0.0)
    {
      n = -n;
    }
    for (int i = 0; i < lightCount; ++i)
    {
      vec3 l = lightDirection[i];
      float ndl = max(0.0, dot(n, l));
      float spec = 0.0;
      vec3 h = l + v;
      if (specular > 0.0 && dot(h, h) > 0.0)
      {
        spec = specular * pow(min(max(0.0, dot(n, normalize(h))), 1.0), specularPower);
      }
      result += diffuse * ndl * rgb * lightDiffuse[i] + spec * lightSpecular[i];
    }
  }
  return clamp(result, 0.0, 1.0);
}

#ifdef LUMEN_LABELS
//LUMEN::Labels
#endif

void main()
{
  // Opaque geometry in front of this sample hides it.
  if (gl_FragCoord.z > texelFetch(sceneDepth, ivec2(gl_FragCoord.xy), 0).r)
  {
    discard;
  }
  vec3 ray = perspective == 1 ? normalize(positionWC - eyeWC) : viewDirectionWC;
  vec4 voxel = SAMPLE(volume, texCoord);

#if defined(LUMEN_PROJECTION)
  gl_FragData[0] = vec4(voxel.r);
#elif defined(LUMEN_AVERAGE)
  gl_FragData[0] = vec4(voxel.r, 1.0, 0.0, 0.0);
#else
  // The ray's path through the slab, over the path the tables are corrected for (the slice
  // spacing along the normal).
  float cosine = perspective == 1 ? abs(dot(ray, slabNormalWC)) : slabCosine;
  float stretch = 1.0 / max(cosine, 1e-3);

#if defined(LUMEN_PREINTEGRATE)
  // The slab's back: where this fragment's ray meets the next plane away from the eye.
  vec3 back = texCoord + worldToTexture * (ray * (slabSpacing * stretch));
#ifdef LUMEN_2D
  vec4 backVoxel = texture(volumeBack, back.xy);
#else
  vec4 backVoxel = texture(volume, back);
#endif
  float backValue = backVoxel.r;
  // Table positions of the front and back values, at texel centres of the N x N table.
  vec2 at = clamp((vec2(voxel.r, backValue) - tableMinimum) * tableScale / float(tableLast), 0.0,
    1.0);
  at = at * (preintegratedSize - 1.0) / preintegratedSize + 0.5 / preintegratedSize;
  vec4 slab = texture(preintegrated, at);
  float alpha = slab.a;
  vec3 rgb = alpha > 0.0 ? slab.rgb / alpha : vec3(0.0);
#elif defined(LUMEN_PRE)
  vec4 pre = SAMPLE(classified, texCoord);
  float alpha = pre.a;
  vec3 rgb = alpha > 0.0 ? pre.rgb / alpha : vec3(0.0);
#elif !defined(LUMEN_LABELS)
  vec4 entry = Classify(voxel.r);
  float alpha = clamp(entry.a, 0.0, 1.0);
  vec3 rgb = entry.rgb;
#endif

#ifdef LUMEN_LATTICE
#ifdef LUMEN_PREINTEGRATE
  // A slab is shaded with the mean of the gradients at its front and back: its opacity may come
  // from its back alone (a surface inside the slab), where the front's gradient is that of the
  // empty space before it.
  vec3 g = gradientToWorld * (0.5 * (voxel.gba + backVoxel.gba));
#else
  vec3 g = gradientToWorld * voxel.gba;
#endif
#else
  vec3 g = vec3(0.0);
#endif
#ifdef LUMEN_LABELS
  vec4 labelled = ClassifyLabelled(texCoord, voxel.r, g, ray, stretch);
  if (!(labelled.a > 0.0))
  {
    discard;
  }
  gl_FragData[0] = labelled;
#else
#ifdef LUMEN_GRADIENT_OPACITY
  alpha *= GradientFactor(length(g));
#endif
  if (!(alpha > 0.0))
  {
    discard;
  }
#ifdef LUMEN_CORRECT
  alpha = CorrectOpacity(alpha, extraRatio * stretch);
#endif
#ifdef LUMEN_SHADE
  rgb = Shade(rgb, g, ray);
#endif
  gl_FragData[0] = vec4(rgb * alpha, alpha);
#endif
#endif
}
