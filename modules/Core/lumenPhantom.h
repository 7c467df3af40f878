#ifndef lumenPhantom_h
#define lumenPhantom_h

#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <vector>

class vtkImageData;

namespace lumen
{
/** Ground-truth labels of the CT-angiography phantom. */
enum PhantomLabel : std::uint8_t
{
  LabelAir = 0,
  LabelSoftTissue = 1,
  LabelBone = 2,
  LabelVessel = 3,
  LabelAneurysm = 4
};

/** Nominal Hounsfield units of the phantom's materials, before noise and partial volume. */
struct PhantomMaterials
{
  double Air = -1000.0;
  double SoftTissue = 40.0;
  double Kidney = 160.0; // enhancing renal parenchyma, labelled soft tissue
  double CorticalBone = 1100.0;
  double CancellousBone = 330.0; // inside the vertebrae: the HU range of contrast-filled vessels
  double Contrast = 360.0;       // contrast-filled lumen (vessels and aneurysm)
};

struct PhantomParameters
{
  /** Voxels along x, y, z. Each at least 8. */
  std::array<int, 3> Dimensions{ { 256, 256, 200 } };
  /** Physical size of the grid in mm; spacing = Extent / Dimensions (default 0.7, 0.7, 1.25). */
  std::array<double, 3> Extent{ { 179.2, 179.2, 250.0 } };
  /** World position of voxel (0,0,0) in mm; the default is off-centre like a real scan. */
  std::array<double, 3> Origin{ { -89.25, -110.65, 412.625 } };
  /** Standard deviation of the additive Gaussian noise in HU; 0 gives a noiseless phantom. */
  double NoiseSigma = 12.0;
  /** Seed of the noise; the same seed gives the same voxels on every machine and thread count. */
  std::uint64_t Seed = 20261212;
  PhantomMaterials Materials;
};

/** A tapered tube between two points (mm, relative to the volume centre) with a stenosis. */
struct PhantomVesselSegment
{
  std::array<double, 3> Start;
  std::array<double, 3> End;
  double StartRadius;
  double EndRadius;
  /** Fraction of the radius removed at the narrowest point (0: no stenosis). */
  double StenosisDepth = 0.0;
  /** Where along the segment the stenosis is narrowest, 0..1. */
  double StenosisPosition = 0.5;
  /** Half-width of the stenosis along the segment, as a fraction of its length. */
  double StenosisWidth = 0.08;
};

/**
 * The analytic description of the phantom: every shape in mm relative to the volume centre,
 * scaled with Extent. Tests compute expected volumes from it; the generator samples it.
 */
struct PhantomGeometry
{
  /** Body: elliptic cylinder along z with these semi-axes (x, y). */
  double BodySemiAxisX, BodySemiAxisY;
  /** Kidneys: two ellipsoids (centres and semi-axes). */
  std::array<std::array<double, 3>, 2> KidneyCentre;
  std::array<double, 3> KidneySemiAxes;
  /** Spine: vertebral bodies, cylinders along z at (SpineX, SpineY). */
  double SpineX, SpineY, VertebraRadius, VertebraHeight, DiscHeight, CorticalThickness;
  std::vector<double> VertebraCentresZ;
  /** Vessel tree: aorta, iliac bifurcation, renal arteries (one stenosed), mesenteric branch. */
  std::vector<PhantomVesselSegment> Vessels;
  /** Saccular aneurysm: a sphere beside the infrarenal aorta. */
  std::array<double, 3> AneurysmCentre;
  double AneurysmRadius;
};

/** The phantom's analytic geometry for the given parameters. */
PhantomGeometry MakePhantomGeometry(const PhantomParameters& parameters);

struct Phantom
{
  /** int16 Hounsfield units on the phantom grid. */
  vtkSmartPointer<vtkImageData> Image;
  /** uint8 PhantomLabel per voxel, on the same grid, labelled at voxel centres. */
  vtkSmartPointer<vtkImageData> Labels;
  PhantomGeometry Geometry;
};

/**
 * Generates the deterministic CT-angiography phantom.
 *
 * Each material is an analytic shape; a voxel takes the fraction of each shape that a
 * voxel-wide linear ramp across the shape's signed distance gives (partial-volume edges), then
 * Gaussian noise from a counter-based generator keyed by (seed, voxel index), so the result does
 * not depend on the number of threads. Vessels and cancellous bone share an HU range on purpose:
 * no 1D transfer function separates them, the label map does.
 * Throws lumen::Error for dimensions below 8 or a non-positive extent.
 */
Phantom MakePhantom(const PhantomParameters& parameters = PhantomParameters());
}

#endif
