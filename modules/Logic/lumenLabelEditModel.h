#ifndef lumenLabelEditModel_h
#define lumenLabelEditModel_h

#include "lumenSegmentTable.h"

#include <vtkSmartPointer.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkImageData;

namespace lumen
{
/** How a tool's binary result goes into a segment. */
enum class ApplyMode
{
  Replace, // the segment becomes exactly the result (its other voxels become 0)
  Add,     // the result's voxels join the segment, taken from whatever held them
  Remove   // the result's voxels that the segment holds become 0
};

const char* ToString(ApplyMode mode);

/** A seed picked in an MPR view: a world point (mm, LPS) and the segment it stands for. */
struct EditSeed
{
  std::array<double, 3> World{ { 0, 0, 0 } };
  std::array<int, 3> Voxel{ { 0, 0, 0 } }; // the nearest voxel of the image
  std::uint16_t Segment = 1;
};

/**
 * The label map being edited and its segment table, the state behind the main window's segment
 * panel and segmentation tools, with no Qt: the GUI only drives it (docs/segmentation.md).
 *
 * - The label map lies on the image's grid (lumen::PrepareLabelMap); it is uint8 while every
 *   label fits and becomes uint16 when a segment id above 255 receives voxels. Every edit makes
 *   a new vtkImageData (the previous one is left untouched for whoever still holds it, such as a
 *   renderer or a tool running on a worker thread).
 * - Each edit of the labels or the table is one undo step. A step keeps the table before and
 *   after and the changed voxels only (index, label before, label after: 8 bytes a voxel), so
 *   the history's memory grows with what changed, not with the volume. When the steps together
 *   exceed the budget (SetHistoryBudget, default 256 MiB), the oldest are dropped; the newest
 *   step is always kept, even alone over the budget. Undo restores the exact previous labels
 *   and table; a new edit after an undo drops the steps that Redo would have replayed.
 * - Seeds are world points mapped to the nearest voxel through the image's origin, spacing and
 *   direction; they are not part of the undo history.
 *
 * Observers (AddObserver) are called after every change, on the thread that made it.
 */
class LabelEditModel
{
public:
  enum Change : unsigned
  {
    LabelsChanged = 1u << 0,
    TableChanged = 1u << 1,
    SeedsChanged = 1u << 2,
    HistoryChanged = 1u << 3,
    ImageChanged = 1u << 4
  };

  LabelEditModel();
  ~LabelEditModel();
  LabelEditModel(const LabelEditModel&) = delete;
  LabelEditModel& operator=(const LabelEditModel&) = delete;

  /**
   * Starts editing labels of `image`: `labels` (nullptr: all 0) is checked and converted as
   * lumen::PrepareLabelMap does (throws lumen::Error naming `source`, changing nothing), and
   * copied; `table` is taken as it is. Clears the history and the seeds.
   */
  void Reset(vtkImageData* image, vtkImageData* labels, const SegmentTable& table,
    const std::string& source = "label map");

  vtkImageData* GetImage() const;
  /** The current label map (uint8 or uint16 on the image's grid), or nullptr before Reset. */
  vtkImageData* GetLabels() const;
  const SegmentTable& GetTable() const;
  /** The label of a voxel (0 outside the image). */
  std::uint16_t LabelAt(int i, int j, int k) const;
  /** How many voxels hold this label. */
  std::size_t CountVoxels(std::uint16_t label) const;

  /**
   * Replaces the table (visibility, colour, transfer functions, names) as one undo step named
   * `what`. Voxels of ids the new table drops keep their labels. Throws lumen::Error for
   * duplicate ids or id 0.
   */
  void SetTable(const SegmentTable& table, const std::string& what);

  /**
   * Adds a segment with the next free id (the smallest id above all present in the table or
   * the labels), named and coloured as given, with `transferFunction`; one undo step. Returns
   * its id. Throws lumen::Error when every id up to 65535 is taken.
   */
  std::uint16_t AddSegment(
    const std::string& name, const std::array<double, 3>& color, const Preset& transferFunction);

  /** Removes a segment from the table and sets its voxels to 0; one undo step. */
  void RemoveSegment(std::uint16_t id);

  /**
   * Applies a tool's binary result (non-zero = in) into segment `id` (which must be in the
   * table) by `mode`; one undo step named `what`. The mask must lie on the image's grid
   * (dimensions checked). Returns the number of voxels that changed.
   */
  std::size_t ApplyMask(
    vtkImageData* mask, std::uint16_t id, ApplyMode mode, const std::string& what);

  /**
   * Writes a labelled result (a seeded split): every voxel where `result` is non-zero takes
   * that label, which must be an id of the table; one undo step. Returns the voxels changed.
   */
  std::size_t ApplyLabels(vtkImageData* result, const std::string& what);

  /**
   * The connected components of segment `source`, ranked by size (`ranks`: 0 outside, 1 the
   * largest, as lumen::ConnectedComponents gives them): components 1..count become new
   * segments (next free ids, named "<source name> <rank>", the source's transfer function,
   * colours turned around the hue circle); the smaller ones stay in `source`. One undo step.
   * Returns the new ids.
   */
  std::vector<std::uint16_t> SplitComponents(vtkImageData* ranks, std::uint16_t source, int count);

  bool CanUndo() const;
  bool CanRedo() const;
  /** The name of the step Undo / Redo would revert / replay ("" when none). */
  std::string UndoText() const;
  std::string RedoText() const;
  void Undo();
  void Redo();
  /** Steps that Undo can revert. */
  std::size_t UndoCount() const;
  /** The bytes the history holds. */
  std::size_t HistoryBytes() const;
  void SetHistoryBudget(std::size_t bytes);
  std::size_t GetHistoryBudget() const;

  /**
   * The nearest voxel of a world point (mm, LPS), through the image's origin, spacing and
   * direction. Throws lumen::Error when the point lies outside the image (more than half a
   * voxel beyond the outer voxel centres) or before Reset.
   */
  std::array<int, 3> WorldToVoxel(const std::array<double, 3>& world) const;

  /** Adds a seed for segment `segment` at a world point (WorldToVoxel's errors). */
  void AddSeed(const std::array<double, 3>& world, std::uint16_t segment);
  void ClearSeeds();
  const std::vector<EditSeed>& GetSeeds() const;

  using Observer = std::function<void(unsigned changes)>;
  /** Calls `observer` after each change; returns a handle for RemoveObserver. */
  int AddObserver(Observer observer);
  void RemoveObserver(int handle);

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
}

#endif
