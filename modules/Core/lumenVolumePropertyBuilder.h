#ifndef lumenVolumePropertyBuilder_h
#define lumenVolumePropertyBuilder_h

#include "lumenPreset.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;
class vtkVolumeProperty;

namespace lumen
{
/**
 * Configures a vtkVolumeProperty from a preset: colour and scalar opacity transfer functions,
 * gradient opacity (disabled when the preset has none), unit distance, shading coefficients and
 * interpolation. A 2D transfer function becomes the property's TransferFunction2D
 * (MakeTransferFunction2D) with TF_2D mode, set after the 1D functions (VTK 9.1's setters of
 * those reset the mode to TF_1D). Cubic interpolation is not expressible in VTK 9.1's property,
 * and a 2D function with gradient opacity is refused (TransferFunction2DWithGradientOpacity):
 * this function throws lumen::Error rather than drop either.
 */
void ApplyPreset(const Preset& preset, vtkVolumeProperty* property);

/**
 * Why a preset cannot have both transfer_function_2d and gradient_opacity, naming it: the 2D
 * function is itself over gradient magnitude, and VTK 9.1's GPU mapper, like Lumen's mappers,
 * applies gradient opacity in TF_1D mode only, so the row would be dropped silently.
 */
std::string TransferFunction2DWithGradientOpacity(const std::string& presetName);

/**
 * Rasterises 2D transfer-function regions into a float RGBA image over (value, gradient
 * magnitude): 256 x 128 texels whose origin and spacing are in value units (x) and value per mm
 * (y), from the regions' lowest value to their highest and from 0 to their highest gradient.
 * Where regions overlap, the more opaque one wins. Lumen's mappers read the axes from the image's
 * origin and spacing; VTK 9.1's GPU mapper normalises them differently, so it is not given this.
 */
vtkSmartPointer<vtkImageData> MakeTransferFunction2D(
  const std::vector<TransferFunction2DRegion>& regions);
}

#endif
