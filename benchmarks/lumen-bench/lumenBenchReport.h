#ifndef lumenBenchReport_h
#define lumenBenchReport_h

#include "lumenBenchMachine.h"
#include "lumenImageMetrics.h"

#include <array>
#include <string>
#include <vector>

namespace lumen
{
/** One measurement: a scene, view, mapper and setting, its time and its error. */
struct BenchRow
{
  std::string Scene, View, Mapper, Setting;
  /** The plots' series: the mapper's name and BenchSetting::Series ("lumen-slice3d +preint"). */
  std::string Series;
  double SampleDistance = 0.0;      // mm; 0 when the setting has none (slices=N)
  double MedianMilliseconds = 0.0;  // of Milliseconds
  std::vector<double> Milliseconds; // every timed frame, of all rounds
  ImageMetrics Error;               // against the reference of the same scene and view
  int SlicesDrawn = 0; // texture slicers: planes that cut the volume in the last render; else 0
};

/** A mapper setting that was not run on a scene, and why (results.md shows it as n/a). */
struct NotApplicableRow
{
  std::string Scene, Mapper, Setting, Why;
};

/** The reference of one scene and view, and how much it changed when the step was halved. */
struct ReferenceRow
{
  std::string Scene, View;
  double SampleDistance = 0.0;
  double Milliseconds = 0.0;
  double CheckSampleDistance = 0.0;
  double CheckMilliseconds = 0.0;
  ImageMetrics Change;
};

/** Render cost with labels against without, on one scene and view at one setting. */
struct LabelRow
{
  std::string Scene, View, Mapper, Setting;
  double SampleDistance = 0.0;
  double WithoutMilliseconds = 0.0;  // no labels
  double SameMilliseconds = 0.0;     // every label with the preset's function: the same image
  double SegmentsMilliseconds = 0.0; // the shipped segment table
  std::string SegmentsTable;         // its file name
  double SameMaxAbsChange = 0.0;     // the same-image render against the one without labels
};

struct SceneInfo
{
  std::string Name, Preset, Source;
  std::string Grid; // dimensions and spacing
  std::string Note; // what was done to the volume, or why the scene was skipped
  bool Skipped = false;
};

/**
 * A mapper at the default step (spacing/2) with the settings the main window's 3D view uses
 * (Interactive: the mapper may coarsen while the camera moves), in its interactive pass (the
 * window's DesiredUpdateRate 15, what vtkRenderWindowInteractor sets while the camera moves) and
 * in its still pass (DesiredUpdateRate 0.0001, after the camera stops).
 */
struct InteractionRow
{
  std::string Scene, View, Mapper;
  double InteractiveMilliseconds = 0.0, StillMilliseconds = 0.0;
  ImageMetrics Interactive, Still; // against the reference of the same scene and view
};

/** What results.md says about the run besides the rows. */
struct BenchRun
{
  std::string CommandLine; // the arguments as given, quoted for a POSIX shell (BenchCommandLine)
  std::string Date;        // when the run started, CurrentDateUTC()
  /** --data-dir and --out, absolute: results.md writes paths below them as DATA/... and OUT/... */
  std::string DataDirectory, OutputDirectory;
  std::array<int, 2> Size{ { 0, 0 } };
  int Frames = 0;
  int Rounds = 1;
  MachineInfo Machine;
  std::vector<SceneInfo> Scenes;
  std::vector<std::string> Mappers;
  double Seconds = 0.0; // wall time of the whole run
  /** Other work on the machine skews the timings: the load when the run started and ended. */
  std::string LoadAtStart, LoadAtEnd;
};

/**
 * results.csv: the columns of BenchRow, PSNR "inf" for identical images; sample_distance_mm and
 * slices_drawn empty where the row has none.
 */
void WriteResultsCSV(const std::string& path, const std::vector<BenchRow>& rows);
/** reference.csv: the reference per scene and view with its convergence check. */
void WriteReferenceCSV(const std::string& path, const std::vector<ReferenceRow>& references);
/**
 * results.md, a page to commit as docs/benchmark-results.md: the command, date, machine and
 * build; the speed-up of lumen-raycast over vtk-fixed at equal or lower error for every scene
 * and vtk-fixed setting; then per scene its summary table, speed-up lines, reference convergence,
 * per-view table, labels and interaction tables, and a link to pareto-<scene>.png when that file
 * lies beside `path` (write the plots first).
 */
void WriteResultsMarkdown(const std::string& path, const BenchRun& run,
  const std::vector<BenchRow>& rows, const std::vector<ReferenceRow>& references,
  const std::vector<LabelRow>& labels = {}, const std::vector<NotApplicableRow>& notApplicable = {},
  const std::vector<InteractionRow>& interaction = {});
/** pareto-<scene>.png: RMSE against median time, log axes, one colour per series. */
void WritePareto(const std::string& path, const BenchRun& run, const std::string& scene,
  const std::vector<BenchRow>& rows, const std::vector<ReferenceRow>& references);
}

#endif
