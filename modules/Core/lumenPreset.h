#ifndef lumenPreset_h
#define lumenPreset_h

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
 * Parses a preset from JSON text. `source` names the text in error messages (a file path).
 * Throws lumen::Error on malformed JSON, unknown keys, wrong types and out-of-range values.
 */
Preset ParsePreset(const std::string& json, const std::string& source);

/** Reads and parses a preset file; throws lumen::Error naming the file on any problem. */
Preset ReadPresetFile(const std::string& path);

/** Serialises a preset to JSON that ParsePreset reads back to an equal preset. */
std::string WritePreset(const Preset& preset);
}

#endif
