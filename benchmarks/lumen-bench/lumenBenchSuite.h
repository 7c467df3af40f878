#ifndef lumenBenchSuite_h
#define lumenBenchSuite_h

#include "lumenBenchOptions.h"
#include "lumenBenchReport.h"
#include "lumenBenchScenes.h"

#include <vtkSmartPointer.h>

#include <map>
#include <string>
#include <vector>

class vtkImageData;

namespace lumen
{
struct Preset;
class RenderingMethodRegistry;

/**
 * The benchmark's loop: for each scene the reference images of every view, then every mapper
 * at every setting (SettingsFor), timed in rounds and compared with them. Progress lines go to
 * stdout, failures to stderr; a failed scene or mapper does not stop the others. Needs an X
 * display.
 */
class BenchSuite
{
public:
  explicit BenchSuite(const BenchOptions& options);

  /** Loads the scene, renders its references and every mapper and setting; never throws. */
  void RunScene(const std::string& name);

  /** Writes results.csv, reference.csv, pareto-<scene>.png and results.md into --out, and the
   * page again to --markdown FILE when given. */
  void WriteOutputs() const;

  BenchRun Run;
  std::vector<BenchRow> Rows;
  std::vector<ReferenceRow> References;
  std::vector<LabelRow> Labels;
  std::vector<InteractionRow> Interaction;
  /** Settings a scene's preset rules out (pre-integration with gradient opacity). */
  std::vector<NotApplicableRow> NotApplicable;
  /** True once a scene or rendering failed (missing data is a skip, not a failure). */
  bool Failed = false;

private:
  void RenderReferences(const BenchScene& scene, const Preset& preset);
  /**
   * The phantom with and without its labels through one of Lumen's mappers (spacing/2; the 2D
   * slicer's voxel planes), interleaved per view.
   */
  void RenderLabels(const BenchScene& scene, const Preset& preset, const std::string& mapper);
  /** Interaction rows of a mapper that adapts to the update rate (see InteractionRow). */
  void RenderInteraction(const BenchScene& scene, const Preset& preset, const std::string& mapper);
  /**
   * For a preset with gradient opacity, which pre-integration refuses: the scene again as
   * SCENE-no-gradient-opacity with the preset's gradient opacity removed, its own references,
   * and the methods with pre-integration (and lumen-raycast when listed) at all their settings.
   */
  void RunWithoutGradientOpacity(const BenchScene& scene, const Preset& preset);
  /** Sample distances, slice counts or voxel planes, by the method's capabilities. */
  std::vector<BenchSetting> SettingsFor(const std::string& mapper) const;
  /** A mapper and setting to time, with its rows (one per view) once the first round made them. */
  struct Timing
  {
    std::string Mapper;
    BenchSetting Setting;
    std::vector<size_t> Rows;
  };
  /**
   * Times every entry in Options.Rounds rounds, every other one in reverse order (see
   * BenchUsage, "Timing"); the first round makes the rows, later ones add their frames.
   */
  void RenderRounds(const BenchScene& scene, const Preset& preset, std::vector<Timing>& timings);
  /** One round of a mapper and setting: every view timed, with a new scene and window. */
  void RenderMapper(const BenchScene& scene, const Preset& preset, Timing& timing, int round);
  std::string ImagePath(
    const std::string& scene, const std::string& view, const std::string& what) const;

  const BenchOptions& Options;
  const RenderingMethodRegistry& Registry;
  std::vector<BenchView> Views;
  std::map<std::string, vtkSmartPointer<vtkImageData>> ReferenceImages; // by view name
};
}

#endif
