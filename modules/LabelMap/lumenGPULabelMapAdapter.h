#ifndef lumenGPULabelMapAdapter_h
#define lumenGPULabelMapAdapter_h

class vtkGPUVolumeRayCastMapper;
class vtkImageData;
class vtkVolumeProperty;

namespace lumen
{
struct SegmentTable;

/**
 * The reference for Lumen's label rendering: configures vtkGPUVolumeRayCastMapper's label-map
 * API from the same segment table. The uint8 label map becomes the mapper's mask input
 * (SetMaskInput, SetMaskTypeToLabelMap, blend factor 1); each segment's transfer function goes
 * to vtkVolumeProperty::SetLabelColor, SetLabelScalarOpacity and SetLabelGradientOpacity; a
 * hidden segment gets zero opacity; labels present in the map without a segment get the
 * volume's own functions (Lumen treats them as unlabelled, as label 0 is). VTK 9.1 applies label
 * opacities per sample uncorrected, so each is given here corrected for the mapper's
 * SampleDistance against its segment's unit distance (configure the sample distance first; the
 * mapper's automatic adjustment of it is not followed).
 *
 * Limits of VTK 9.1's GPU label maps, refused here with lumen::Error rather than rendered
 * differently: uint8 maps only; one shading switch for every segment (the property's); label 0
 * always uses the volume's functions; and the map
 * must hold label-0 voxels: VTK 9.1 normalises the mask texture by the mask's value range before
 * its row lookup, which finds the right segment only when that range starts at 0
 * (docs/label-maps.md).
 */
void ConfigureGPULabelMap(vtkGPUVolumeRayCastMapper* mapper, vtkVolumeProperty* property,
  vtkImageData* labels, const SegmentTable& table);

/** Removes the mask input and the property's label functions again. */
void ClearGPULabelMap(vtkGPUVolumeRayCastMapper* mapper, vtkVolumeProperty* property);
}

#endif
