#ifndef lumenSliceMapper_h
#define lumenSliceMapper_h

#include "lumenVolumeMapperBase.h"

#include <memory>

/**
 * @class lumenSliceMapper
 * @brief Lumen's texture-slicing mapper on OpenGL: the object-order evaluation of the volume
 * rendering integral with proxy geometry, rasterization, texturing and blending.
 *
 * Two modes (SliceMode):
 * - **2D** (the textbook's object-aligned stacks): three stacks of 2D textures, one per index
 *   axis, each texture one voxel plane; the stack whose planes face the view direction most
 *   squarely is drawn (lumenSliceGeometry.h), one quad per plane, back to front, bilinear within
 *   the plane. A ray crosses the stack's slabs obliquely: their length along it is the plane
 *   spacing / |cos θ|; with OpacityCorrection on (the default) the opacity is corrected for that
 *   length, off it is not and the image brightens as the view turns from the stack's axis (the
 *   textbook's artifact). The stacks are built when first drawn and kept.
 * - **3D** (view-aligned slices): one 3D texture (or bricks), trilinear; planes perpendicular to
 *   the view direction, SampleDistance mm apart or NumberOfSlices across the volume's depth,
 *   cut from the box of the voxel centres on the CPU as polygons of 3 to 6 vertices.
 *
 * Both modes share the integral of the shared core: the property's colour and scalar opacity are
 * the tables of lumen::Classifier, corrected for the slab length by α' = 1 − (1 − α)^(Δ/Δs₀)
 * (per entry; with a perspective camera or oblique 2D slabs, further per fragment by 1/cos θ);
 * gradients are the core's lattice differences (central or forward, lumen::ComputeLattice)
 * carried to the world by the inverse transpose of the index-to-world matrix; shading is the
 * core's Blinn-Phong with the renderer's lights (lumen::CollectLights), two-sided as the
 * renderer says. Per fragment: post-classification interpolates the value (trilinear or
 * bilinear, or nearest when the property asks for it) and classifies it; pre-classification
 * classifies the voxels (premultiplied colour, opacity per unit distance) and interpolates
 * those; pre-integration (Engel, Kraus and Ertl 2001; lumenPreIntegration.h) looks the slab's
 * colour and opacity up by the values at its front and back. Fragments are blended into a
 * float (RGBA32F) target, so hundreds of slices do not accumulate 8-bit rounding, then drawn
 * premultiplied over the viewport:
 * - composite: "over", back to front; additive: the sum, clamped to 1;
 * - maximum / minimum intensity: the extreme value by GL_MAX / GL_MIN blending, classified after;
 * - average: the sum of values and their count, divided and classified after.
 * Fragments behind opaque geometry already in the renderer's z-buffer are discarded. The
 * input's spacing, origin, direction matrix and the vtkVolume's matrix place the slices.
 *
 * Textures hold the values as float (R32F; with a gradient, RGBA32F value and differences), so
 * 8- and 16-bit data lose nothing. A 3D texture larger than GL_MAX_3D_TEXTURE_SIZE per axis or
 * than MaximumTextureMemory MiB is split into bricks that share a voxel plane (each plane is
 * cut with every brick); a 2D slice larger than GL_MAX_TEXTURE_SIZE per side or than the budget
 * is split into tiles that share a row of voxels (one quad per tile). All bricks and tiles stay
 * resident: the budget bounds each texture, not the total.
 *
 * Segments (SetLabelMap, SetSegments): the shared core's label field (lumenLabelField.h,
 * lumen::SegmentClasses), evaluated per fragment as the ray caster evaluates it per sample. The
 * labels are uint16 integer textures beside the values (same bricks and tiles); each visible
 * class's tables (colour, opacity corrected for the slab over its own unit distance, gradient
 * opacity, shading on or off) are rows of one table texture, and each label id's class a lookup
 * texture. A fragment blends the classifications of the classes of its eight (3D) or four (2D:
 * its plane's bilinear cell) neighbouring voxels by their interpolation weights; NearestLabels
 * takes the nearest voxel's class alone. Label 0 and ids without a segment use the property's
 * functions; hidden segments have no table and are dropped without a lookup. Labels need the
 * composite or additive blend and post-classification without pre-integration; anything else is
 * an error. They cost 2 bytes per voxel of texture memory.
 *
 * Defaults: 3D mode, SampleDistance 1 mm, NumberOfSlices 0 (use SampleDistance), opacity
 * correction on, post-classification, no pre-integration, central differences,
 * MaximumTextureMemory 1024 MiB, PreIntegrationTableSize 256.
 *
 * Limits (each an error naming it, never a silent fallback): one-component scalars; no
 * isosurface blend, 2D transfer functions or Levoy's iso-contour opacity;
 * pre-classification and pre-integration in the composite and additive blends only, and not
 * together; pre-integration needs opacity correction on and no gradient opacity. The context
 * must offer float textures and float render targets. At most MaximumSlices planes per frame.
 */
class vtkShaderProgram;

class lumenSliceMapper : public lumenVolumeMapperBase
{
public:
  static lumenSliceMapper* New();
  vtkTypeMacro(lumenSliceMapper, lumenVolumeMapperBase)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Every blend but isosurface, nearest/linear, pre/post, pre-integration, uint16 labels. */
  lumen::RenderingCapabilities GetCapabilities() const override;

  enum SliceModes
  {
    SLICES_2D = 2,
    SLICES_3D = 3
  };
  /** 2D (object-aligned stacks) or 3D (view-aligned slices). Default 3D. */
  vtkSetClampMacro(SliceMode, int, SLICES_2D, SLICES_3D);
  vtkGetMacro(SliceMode, int);
  void SetSliceModeTo2D() { this->SetSliceMode(SLICES_2D); }
  void SetSliceModeTo3D() { this->SetSliceMode(SLICES_3D); }

  /** 3D mode: slices across the volume's depth range; 0 (the default) uses SampleDistance. */
  vtkSetClampMacro(NumberOfSlices, int, 0, 16384);
  vtkGetMacro(NumberOfSlices, int);

  /** Correct the opacity for the slab length along each ray. Default on. */
  vtkSetMacro(OpacityCorrection, bool);
  vtkGetMacro(OpacityCorrection, bool);
  vtkBooleanMacro(OpacityCorrection, bool);

  /** The largest one texture may be, in MiB; a larger 3D texture is bricked. Default 1024. */
  vtkSetClampMacro(MaximumTextureMemory, double, 1e-6, 1e7);
  vtkGetMacro(MaximumTextureMemory, double);

  /** The most slices one frame draws. */
  static constexpr int MaximumSlices = 16384;

  /** Planes drawn by the last Render (those that cut the volume), for tests and benchmarks. */
  int GetLastSliceCount() const;
  /** Bricks (3D mode) or plane tiles (2D mode) of the last Render. */
  int GetLastBrickCount() const;
  /** 2D mode: the index axis of the stack drawn by the last Render (-1 in 3D mode). */
  int GetLastStackAxis() const;

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  lumenSliceMapper();
  ~lumenSliceMapper() override;

  void ApplyMapperOptions(const lumen::MapperOptions& options) override;
  const char* CheckMapperRequest(vtkVolumeProperty* property, lumen::BlendMode blend) override;

  int SliceMode = SLICES_3D;
  int NumberOfSlices = 0;
  bool OpacityCorrection = true;
  double MaximumTextureMemory = 1024.0;

private:
  lumenSliceMapper(const lumenSliceMapper&) = delete;
  void operator=(const lumenSliceMapper&) = delete;

  struct Internals;
  struct Frame;
  // The phases of Render, in order; each returns false after an error it reported.
  bool PrepareContext(vtkRenderer* ren);
  bool PrepareClassification(Frame& frame);
  bool PrepareGeometry(vtkRenderer* ren, vtkVolume* vol, Frame& frame);
  void PrepareArrays(Frame& frame);
  bool UploadVolume(Frame& frame);
  bool UploadTables(Frame& frame);
  bool UploadPreIntegration(Frame& frame);
  bool PrepareTarget(vtkRenderer* ren, Frame& frame);
  bool DrawSlices(vtkRenderer* ren, Frame& frame);
  void SetUniforms(vtkRenderer* ren, vtkShaderProgram* program, const Frame& frame);
  void BindVertices(vtkShaderProgram* program, const Frame& frame);
  void DrawPlanes(vtkShaderProgram* program, const Frame& frame);
  bool Resolve(const Frame& frame);
  std::unique_ptr<Internals> Impl;
};

#endif
