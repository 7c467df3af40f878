#ifndef lumenBenchScenes_h
#define lumenBenchScenes_h

#include "lumenSceneCameras.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkImageData;

namespace lumen
{
/**
 * A camera of the benchmark: the scene library's named views (lumen::scenes::StandardViews():
 * anterior, lateral, axial; --views N takes the first N), applied with lumen::scenes::ApplyView.
 */
using BenchView = scenes::View;

/**
 * A mapper setting: a sample distance as a fraction of the smallest voxel spacing (ray casters,
 * lumen-slice3d never), a slice count (lumen-slice3d), or neither (lumen-slice2d: the voxel
 * planes), each with or without pre-integration and opacity correction.
 */
struct BenchSetting
{
  std::string Label;    // "spacing/2", "slices=256+preint", "voxel-planes"
  std::string FileTag;  // "s2", "n256p", "planes", for file names
  double Divisor = 0.0; // > 0: sample distance = smallest spacing / Divisor; 0: none set
  int Slices = 0;       // > 0: RenderSettings::Slices
  bool PreIntegration = false;
  bool OpacityCorrection = true;
  /** Appended to the mapper's name for its series in the plots: "", " +preint", ... */
  std::string Series;
};

/**
 * spacing*4, spacing*2, spacing/1, spacing/2 (VolumeScene's default) and spacing/4, coarse to fine:
 * the coarsest shows what each mapper gives when speed matters most.
 */
const std::vector<BenchSetting>& BenchSettings();

/**
 * lumen-raycast's sweep: 16, 12, 8, 6, 5, 4, 3, 2, 1, 1/2 and 1/4 times the smallest spacing
 * (spacing*16 ... spacing/4), then the seven powers of two from 16 to 1/4 with pre-integration
 * (spacing*16+preint ...; its own series). Its error per step is lower than vtk-fixed's, so its
 * coarser steps may match vtk-fixed's error at vtk-fixed's coarse settings; the speed-up at equal
 * or lower error considers all of them, and the steps between the powers of two keep the setting
 * it finds close to vtk-fixed's error.
 */
const std::vector<BenchSetting>& LumenRaycastBenchSettings();

/** The default of --slices: 32, 64, 128, 256, 512, 1024. */
const std::vector<int>& DefaultBenchSliceCounts();

/**
 * For a method with a slice count (lumen-slice3d): "slices=N" for each count, then, when
 * preIntegration, "slices=N+preint" for each (series " +preint").
 */
std::vector<BenchSetting> SliceCountSettings(const std::vector<int>& counts, bool preIntegration);

/**
 * For a method with neither sample distance nor slice count (lumen-slice2d): "voxel-planes",
 * then "voxel-planes+preint" when preIntegration, then "voxel-planes+no-opacity-correction"
 * when opacityCorrectionSwitch (each its own series).
 */
std::vector<BenchSetting> VoxelPlaneSettings(bool preIntegration, bool opacityCorrectionSwitch);

/** The reference's sample distance is the smallest spacing over this; its check uses twice it. */
constexpr double ReferenceDivisor = 16.0;

double SmallestSpacing(vtkImageData* image);

/** The scenes --scenes accepts, in the default order (phantom, aneurism, aorta, abdomen). */
const std::vector<std::string>& BenchSceneNames();

struct BenchScene
{
  std::string Name;
  std::string PresetName;
  std::string Source; // where the volume came from
  /** Null when the scene is skipped; Note then says why. */
  vtkSmartPointer<vtkImageData> Volume;
  /** What was done to the volume, or why the scene is skipped. */
  std::string Note;
};

/**
 * Loads a scene's volume: phantom (lumen::scenes::SharedPhantom()), aneurism (DATA/aneurism.vti),
 * aorta (DATA/vessel-aorta-vmtk.tar.xz, extracted with tar into workDir) or abdomen
 * (DATA/ct-abdomen-totalseg.tar.xz extracted likewise, its dicom/ folder loaded with ScanDICOM,
 * SelectDICOMSeries and LoadDICOMSeries). Missing data gives a scene
 * without a volume and a note; a file that exists but cannot be read throws lumen::Error.
 * A volume with a non-identity direction matrix is given the identity (see the .cxx for why).
 */
BenchScene LoadBenchScene(
  const std::string& name, const std::string& dataDirectory, const std::string& workDirectory);
}

#endif
