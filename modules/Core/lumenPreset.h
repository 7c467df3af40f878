#ifndef lumenPreset_h
#define lumenPreset_h

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace lumen
{
/** How samples along a ray are combined; names are those of lumen-render's --blend. */
enum class BlendMode
{
  Composite,
  MaximumIntensity,
  MinimumIntensity,
  AverageIntensity,
  Additive,
  IsoSurface
};

/** How the volume is sampled between voxel centres; names are those of --interpolation. */
enum class Interpolation
{
  Nearest,
  Linear,
  Cubic
};

const char* ToString(BlendMode mode);
const char* ToString(Interpolation mode);
/** Parses "composite", "mip", ...; returns false on an unknown name. */
bool FromString(const std::string& text, BlendMode& mode);
/** Parses "nearest", "linear", "cubic"; returns false on an unknown name. */
bool FromString(const std::string& text, Interpolation& mode);

struct ColorPoint
{
  double Value;
  double R, G, B;
};

struct OpacityPoint
{
  double Value;
  double Alpha;
};

/** One region of a 2D transfer function over (value, gradient magnitude). */
struct TransferFunction2DRegion
{
  double ValueMin, ValueMax;
  double GradientMin, GradientMax;
  double R, G, B, Alpha;
};

/** Levoy's iso-value contour opacity: α_v at the iso-value f_v, falling off over r·|∇f|. */
struct IsoContourSettings
{
  double Value;   // f_v
  double Opacity; // α_v in [0, 1]
  double Radius;  // r in mm (the transition's thickness at unit gradient)
};

/**
 * A transfer function with its shading: the preset format of ARCHITECTURE.md.
 *
 * Members that the JSON may omit are std::optional or carry VTK's defaults, so an omitted key
 * leaves VTK's own default in force (vtkVolumeProperty: ambient 0.1, diffuse 0.7, specular 0.2,
 * specular power 10, shading off, nearest interpolation, unit distance 1 mm).
 */
struct Preset
{
  std::string Name;
  std::string Description;
  std::vector<ColorPoint> Color;
  std::vector<OpacityPoint> Opacity;
  std::vector<OpacityPoint> GradientOpacity; // empty: no gradient-magnitude modulation
  std::vector<TransferFunction2DRegion> TransferFunction2D; // empty: 1D classification
  std::optional<IsoContourSettings> IsoContour;             // replaces the scalar opacity
  double ScalarOpacityUnitDistance = 1.0;
  bool Shade = false;
  double Ambient = 0.1;
  double Diffuse = 0.7;
  double Specular = 0.2;
  double SpecularPower = 10.0;
  std::optional<Interpolation> InterpolationMode;
  std::optional<BlendMode> Blend;
};

/**
 * The limits ParsePreset enforces on the text (docs/presets.md):
 * - the text itself: MaximumPresetBytes (lumenTextFile.h's 16 MiB);
 * - scalar opacity and gradient opacity: at most MaximumOpacityPoints control points each (one
 *   per value of 16-bit data); ApplyPreset builds them with one sort;
 * - colour: at most MaximumColorPoints. VTK 9.1's vtkColorTransferFunction has no bulk insertion
 *   (FillFromDataPointer, DeepCopy and ShallowCopy add point by point, and every AddRGBPoint
 *   sorts all nodes), so its build costs O(n² log n) whatever Lumen does; 4096 points (one per
 *   value of 12-bit data, 16 times the largest colour maps in use) build in well under a second;
 * - the 2D transfer function: at most MaximumTransferFunction2DRegions regions (each is drawn
 *   into every texel of the 256×128 table);
 * - nesting: jsoncpp's strict mode stops at 1000 levels.
 */
constexpr std::size_t MaximumPresetBytes = std::size_t(16) << 20;
constexpr std::size_t MaximumOpacityPoints = 65536;
constexpr std::size_t MaximumColorPoints = 4096;
constexpr std::size_t MaximumTransferFunction2DRegions = 1024;

/**
 * Parses a preset from JSON text. `source` names the text in error messages (a file path).
 * Throws lumen::Error on malformed JSON (including nesting deeper than 1000 levels), unknown
 * keys, wrong types, out-of-range values and text beyond the limits above, always naming
 * `source`.
 */
Preset ParsePreset(const std::string& json, const std::string& source);

/**
 * Reads and parses a preset file (lumen::ReadTextFile: a regular file of at most
 * MaximumPresetBytes); throws lumen::Error naming the file on any problem.
 */
Preset ReadPresetFile(const std::string& path);

/** Serialises a preset to JSON that ParsePreset reads back to an equal preset. */
std::string WritePreset(const Preset& preset);
}

#endif
