#ifndef lumenRayIntegrator_h
#define lumenRayIntegrator_h

#include "lumenClassifier.h"
#include "lumenEmptySpaceMap.h"
#include "lumenLabelField.h"
#include "lumenPreIntegration.h"
#include "lumenPreset.h"
#include "lumenVolumeGrid.h"

#include <vector>

namespace lumen
{
/** A light as the shading sees it: the direction towards it and its coloured intensities. */
struct ShadingLight
{
  double Direction[3];
  double Diffuse[3];
  double Specular[3];
};

/**
 * Everything the shared integration core needs for one frame. The mappers fill it; the
 * integrator only reads it, from many threads at once.
 */
struct IntegrationSetup
{
  const VolumeGrid* Grid = nullptr;
  const Classifier* Tables = nullptr;
  const EmptySpaceMap* EmptySpace = nullptr; // nullptr: no skipping
  /**
   * Per-segment classification (composite and additive blends; post-classification with nearest
   * or linear interpolation): nullptr classifies every sample with Tables.
   */
  const LabelField* Labels = nullptr;
  /**
   * Pre-integrated classification (composite and additive, front to back; 1D tables without
   * gradient opacity, post-classification, no labels): each segment is classified by the table
   * entry of the values at its two ends, built for slabs of SampleDistance; nullptr: midpoint
   * samples classified with Tables.
   */
  const PreIntegrationTable* PreIntegrated = nullptr;
  BlendMode Blend = BlendMode::Composite;
  lumen::Interpolation Interpolation = lumen::Interpolation::Linear;
  bool PreClassification = false;
  bool CentralDifferences = true;
  bool BackToFront = false;
  bool Shade = false;
  double SampleDistance = 1.0;     // world units (mm) along the ray
  double TerminationOpacity = 1.0; // front-to-back stops once the ray's opacity reaches it
  float IsoValue = 0.f;
  double Ambient = 0.1, Diffuse = 0.7, Specular = 0.2, SpecularPower = 10.0;
  bool TwoSidedLighting = true;
  /** The lights that shade, at most MaximumLights (the mappers warn when a scene has more). */
  static constexpr size_t MaximumLights = 16;
  std::vector<ShadingLight> Lights;
  /** World gradient = GradientToWorld · (index-space gradient); the inverse transpose of the
   * index-to-world Jacobian. */
  double GradientToWorld[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };

  /** Whether any sample needs a gradient (shading, gradient opacity, Levoy's contours). */
  bool NeedsGradient() const;
};

/** One ray: origin and direction in index space per world unit of t, and the [t0, t1] to cover. */
template <typename Real>
struct IndexRay
{
  Real Origin[3];
  Real Direction[3];
  Real Enter;
  Real Exit;
  Real Jitter; // in [0, 1): offset of the sample lattice, in sample distances
  /**
   * Where the ray may meet visible blocks (from the empty-space map's visible bounds): samples
   * outside [VisibleEnter, VisibleExit] lie in empty blocks and are not visited. The lattice
   * stays anchored at Enter, so the image is the same. Enter and Exit when unknown.
   */
  Real VisibleEnter;
  Real VisibleExit;
  Real ViewDir[3]; // world direction from the eye along the ray (unit length)
};

/**
 * Evaluates the volume rendering integral along one ray (the seed's discretisation): segments
 * of length Δs (the last one shorter), each sampled at its midpoint, classified, opacity-corrected
 * for its own length, shaded, and composited front to back,
 *   C' = C' + (1 − A')·Cᵢ,  A' = A' + (1 − A')·αᵢ,
 * or back to front, C' = Cᵢ + (1 − αᵢ)·C', for checking. The other blend modes project the
 * sample values (maximum, minimum, average) and classify the result, add the emission of every
 * sample (additive), or stop at the first crossing of the iso-value, refined by bisection to
 * 1/100 voxel and shaded as a surface. Returns premultiplied RGBA in [0, 1].
 */
template <typename Real>
void IntegrateRay(const IntegrationSetup& setup, const IndexRay<Real>& ray, Real rgba[4]);

/** The most rays IntegrateRays takes at once (the mapper's bundles of a tile's rays). */
constexpr int MaximumBundle = 64;
/**
 * IntegrateRay for up to MaximumBundle rays at once, with the same result for each (up to the
 * rounding of fused multiply-adds). Front-to-back composite in float, post-classified, trilinear,
 * with 1D tables and no labels, pre-integration or Levoy contours, walks the rays in SIMD lanes
 * where the core is built with AVX2 and FMA: eight rays a walk, two walks stepped alternately, a
 * lane refilled from the bundle when its ray ends. Other front-to-back composites walk four rays
 * interleaved step by step, which lets the processor overlap their dependent chains of
 * operations; the other modes integrate the rays one after the other.
 */
template <typename Real>
void IntegrateRays(
  const IntegrationSetup& setup, const IndexRay<Real>* rays, int count, Real (*rgba)[4]);

extern template void IntegrateRay<float>(const IntegrationSetup&, const IndexRay<float>&, float[4]);
extern template void IntegrateRay<double>(
  const IntegrationSetup&, const IndexRay<double>&, double[4]);
extern template void IntegrateRays<float>(
  const IntegrationSetup&, const IndexRay<float>*, int, float (*)[4]);
extern template void IntegrateRays<double>(
  const IntegrationSetup&, const IndexRay<double>*, int, double (*)[4]);
}

#endif
