#ifndef lumenVolumePropertyBuilder_h
#define lumenVolumePropertyBuilder_h

#include "lumenPreset.h"

#include <vtkSmartPointer.h>

class vtkImageData;
class vtkVolumeProperty;

namespace lumen
{
/**
 * Configures a vtkVolumeProperty from a preset: colour and scalar opacity transfer functions,
 * gradient opacity (disabled when the preset has none), unit distance, shading coefficients and
 * interpolation. A 2D transfer function becomes the property's TransferFunction2D
 * (MakeTransferFunction2D) with TF_2D mode. Cubic interpolation is not expressible in VTK 9.1's
 * property: this function throws lumen::Error rather than drop it (the mapper takes it).
 */
void ApplyPreset(const Preset& preset, vtkVolumeProperty* property);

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
