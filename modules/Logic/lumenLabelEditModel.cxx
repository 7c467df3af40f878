#include "lumenLabelEditModel.h"

#include "lumenError.h"
#include "lumenLabelMap.h"
#include "lumenSegmentTransferFunction.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkType.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <utility>

namespace
{
// One undo step: the table before and after, and the voxels that changed.
struct Step
{
  std::string What;
  lumen::SegmentTable TableBefore;
  lumen::SegmentTable TableAfter;
  std::vector<std::uint32_t> Index;
  std::vector<std::uint16_t> Before;
  std::vector<std::uint16_t> After;

  std::size_t Bytes() const
  {
    return this->Index.size() * (sizeof(std::uint32_t) + 2 * sizeof(std::uint16_t)) +
      64 * (this->TableBefore.Segments.size() + this->TableAfter.Segments.size()) + 128;
  }
};

// The voxels of a label map, widened.
std::vector<std::uint16_t> Voxels(vtkImageData* labels)
{
  const vtkIdType count = labels->GetNumberOfPoints();
  std::vector<std::uint16_t> out(static_cast<std::size_t>(count));
  vtkDataArray* scalars = labels->GetPointData()->GetScalars();
  if (labels->GetScalarType() == VTK_UNSIGNED_CHAR)
  {
    const auto* in = static_cast<const std::uint8_t*>(scalars->GetVoidPointer(0));
    std::copy(in, in + count, out.begin());
  }
  else
  {
    const auto* in = static_cast<const std::uint16_t*>(scalars->GetVoidPointer(0));
    std::copy(in, in + count, out.begin());
  }
  return out;
}

void CheckTable(const lumen::SegmentTable& table)
{
  std::set<std::uint16_t> ids;
  for (const lumen::Segment& s : table.Segments)
  {
    if (s.Id == 0)
    {
      throw lumen::Error("segment table: id 0 is reserved for unlabelled voxels");
    }
    if (!ids.insert(s.Id).second)
    {
      throw lumen::Error("segment table: duplicate id " + std::to_string(s.Id));
    }
  }
}
}

const char* lumen::ToString(ApplyMode mode)
{
  switch (mode)
  {
    case ApplyMode::Replace:
      return "replace";
    case ApplyMode::Add:
      return "add";
    case ApplyMode::Remove:
      return "remove";
  }
  return "unknown";
}

struct lumen::LabelEditModel::Internals
{
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkImageData> Labels;
  std::vector<std::uint16_t> Voxels; // the current labels, widened
  SegmentTable Table;
  std::deque<Step> Undo;
  std::vector<Step> Redo;
  std::size_t Budget = std::size_t(256) << 20;
  std::vector<EditSeed> Seeds;
  std::map<int, Observer> Observers;
  int NextObserver = 1;

  void Notify(unsigned changes)
  {
    // A copy: an observer may add or remove observers.
    const std::map<int, Observer> observers = this->Observers;
    for (const auto& entry : observers)
    {
      entry.second(changes);
    }
  }

  // A new label image on the image's grid holding Voxels (uint8 while every label fits).
  void RebuildLabels()
  {
    const std::uint16_t highest =
      this->Voxels.empty() ? 0 : *std::max_element(this->Voxels.begin(), this->Voxels.end());
    const int type = highest > 255 ? VTK_UNSIGNED_SHORT : VTK_UNSIGNED_CHAR;
    auto labels = vtkSmartPointer<vtkImageData>::New();
    labels->SetExtent(this->Image->GetExtent());
    labels->SetSpacing(this->Image->GetSpacing());
    labels->SetOrigin(this->Image->GetOrigin());
    labels->SetDirectionMatrix(this->Image->GetDirectionMatrix());
    labels->AllocateScalars(type, 1);
    void* out = labels->GetScalarPointer();
    if (type == VTK_UNSIGNED_CHAR)
    {
      auto* p = static_cast<std::uint8_t*>(out);
      for (std::size_t i = 0; i < this->Voxels.size(); ++i)
      {
        p[i] = static_cast<std::uint8_t>(this->Voxels[i]);
      }
    }
    else
    {
      std::copy(this->Voxels.begin(), this->Voxels.end(), static_cast<std::uint16_t*>(out));
    }
    this->Labels = labels;
  }

  void Trim()
  {
    std::size_t total = 0;
    for (const Step& s : this->Undo)
    {
      total += s.Bytes();
    }
    for (const Step& s : this->Redo)
    {
      total += s.Bytes();
    }
    while (this->Undo.size() > 1 && total > this->Budget)
    {
      total -= this->Undo.front().Bytes();
      this->Undo.pop_front();
    }
  }

  // Commits an edit: `next` holds the new labels of every voxel (moved in), `table` the new
  // table. Returns the number of voxels that changed.
  std::size_t Commit(const std::string& what, std::vector<std::uint16_t> next, SegmentTable table)
  {
    Step step;
    step.What = what;
    step.TableBefore = this->Table;
    step.TableAfter = table;
    for (std::size_t i = 0; i < next.size(); ++i)
    {
      if (next[i] != this->Voxels[i])
      {
        step.Index.push_back(static_cast<std::uint32_t>(i));
        step.Before.push_back(this->Voxels[i]);
        step.After.push_back(next[i]);
      }
    }
    const std::size_t changed = step.Index.size();
    unsigned changes = HistoryChanged;
    if (changed > 0)
    {
      this->Voxels = std::move(next);
      this->RebuildLabels();
      changes |= LabelsChanged;
    }
    this->Table = std::move(table);
    changes |= TableChanged;
    this->Undo.push_back(std::move(step));
    this->Redo.clear();
    this->Trim();
    this->Notify(changes);
    return changed;
  }

  void Replay(const Step& step, bool forward)
  {
    const std::vector<std::uint16_t>& values = forward ? step.After : step.Before;
    for (std::size_t n = 0; n < step.Index.size(); ++n)
    {
      this->Voxels[step.Index[n]] = values[n];
    }
    unsigned changes = HistoryChanged | TableChanged;
    if (!step.Index.empty())
    {
      this->RebuildLabels();
      changes |= LabelsChanged;
    }
    this->Table = forward ? step.TableAfter : step.TableBefore;
    this->Notify(changes);
  }

  void RequireImage(const char* what) const
  {
    if (!this->Image)
    {
      throw lumen::Error(std::string(what) + ": no volume to label");
    }
  }

  std::uint16_t NextFreeId(const SegmentTable& table) const
  {
    unsigned highest = 0;
    for (const Segment& s : table.Segments)
    {
      highest = std::max<unsigned>(highest, s.Id);
    }
    for (std::uint16_t v : this->Voxels)
    {
      highest = std::max<unsigned>(highest, v);
    }
    if (highest >= 65535)
    {
      throw lumen::Error("no free segment id: 65535 is taken");
    }
    return static_cast<std::uint16_t>(highest + 1);
  }

  // The mask's voxels as bytes (non-zero = in), checked against the image's dimensions.
  std::vector<std::uint16_t> ValuesOf(vtkImageData* mask, const std::string& what) const
  {
    this->RequireImage(what.c_str());
    if (!mask || !mask->GetPointData()->GetScalars())
    {
      throw lumen::Error(what + ": no result");
    }
    const int* a = mask->GetDimensions();
    const int* b = this->Image->GetDimensions();
    if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2])
    {
      throw lumen::Error(what + ": the result's dimensions differ from the image's");
    }
    vtkDataArray* scalars = mask->GetPointData()->GetScalars();
    if (scalars->GetNumberOfComponents() != 1)
    {
      throw lumen::Error(what + ": the result has several components");
    }
    std::vector<std::uint16_t> values(this->Voxels.size());
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      const double v = scalars->GetComponent(static_cast<vtkIdType>(i), 0);
      values[i] = static_cast<std::uint16_t>(std::clamp(v, 0.0, 65535.0));
    }
    return values;
  }
};

lumen::LabelEditModel::LabelEditModel()
  : Impl(new Internals)
{
}

lumen::LabelEditModel::~LabelEditModel() = default;

void lumen::LabelEditModel::Reset(
  vtkImageData* image, vtkImageData* labels, const SegmentTable& table, const std::string& source)
{
  if (!image)
  {
    throw lumen::Error(source + ": no volume to label");
  }
  if (static_cast<unsigned long long>(image->GetNumberOfPoints()) > 0xffffffffull)
  {
    throw lumen::Error(source + ": the volume has more than 2^32 voxels");
  }
  CheckTable(table);
  std::vector<std::uint16_t> voxels;
  if (labels)
  {
    const vtkSmartPointer<vtkImageData> prepared =
      PrepareLabelMap(labels, image, LabelMapOptions{}, source);
    voxels = Voxels(prepared);
  }
  else
  {
    voxels.assign(static_cast<std::size_t>(image->GetNumberOfPoints()), 0);
  }
  this->Impl->Image = image;
  this->Impl->Voxels = std::move(voxels);
  this->Impl->RebuildLabels();
  this->Impl->Table = table;
  this->Impl->Undo.clear();
  this->Impl->Redo.clear();
  this->Impl->Seeds.clear();
  this->Impl->Notify(ImageChanged | LabelsChanged | TableChanged | SeedsChanged | HistoryChanged);
}

vtkImageData* lumen::LabelEditModel::GetImage() const
{
  return this->Impl->Image;
}

vtkImageData* lumen::LabelEditModel::GetLabels() const
{
  return this->Impl->Labels;
}

const lumen::SegmentTable& lumen::LabelEditModel::GetTable() const
{
  return this->Impl->Table;
}

std::uint16_t lumen::LabelEditModel::LabelAt(int i, int j, int k) const
{
  if (!this->Impl->Image)
  {
    return 0;
  }
  const int* d = this->Impl->Image->GetDimensions();
  if (i < 0 || j < 0 || k < 0 || i >= d[0] || j >= d[1] || k >= d[2])
  {
    return 0;
  }
  return this->Impl->Voxels[static_cast<std::size_t>(i) +
    static_cast<std::size_t>(d[0]) *
      (static_cast<std::size_t>(j) + static_cast<std::size_t>(d[1]) * k)];
}

std::size_t lumen::LabelEditModel::CountVoxels(std::uint16_t label) const
{
  return static_cast<std::size_t>(
    std::count(this->Impl->Voxels.begin(), this->Impl->Voxels.end(), label));
}

void lumen::LabelEditModel::SetTable(const SegmentTable& table, const std::string& what)
{
  this->Impl->RequireImage(what.c_str());
  CheckTable(table);
  this->Impl->Commit(what, this->Impl->Voxels, table);
}

std::uint16_t lumen::LabelEditModel::AddSegment(
  const std::string& name, const std::array<double, 3>& color, const Preset& transferFunction)
{
  this->Impl->RequireImage("add segment");
  SegmentTable table = this->Impl->Table;
  Segment segment;
  segment.Id = this->Impl->NextFreeId(table);
  segment.Name = name;
  segment.Color = color;
  segment.TransferFunction = transferFunction;
  table.Segments.push_back(segment);
  this->Impl->Commit("add segment " + name, this->Impl->Voxels, std::move(table));
  return segment.Id;
}

void lumen::LabelEditModel::RemoveSegment(std::uint16_t id)
{
  this->Impl->RequireImage("remove segment");
  SegmentTable table = this->Impl->Table;
  const auto it = std::find_if(
    table.Segments.begin(), table.Segments.end(), [id](const Segment& s) { return s.Id == id; });
  if (it == table.Segments.end())
  {
    throw lumen::Error("remove segment: no segment " + std::to_string(id));
  }
  const std::string what = "remove segment " + it->Name;
  table.Segments.erase(it);
  std::vector<std::uint16_t> next = this->Impl->Voxels;
  std::replace(next.begin(), next.end(), id, std::uint16_t(0));
  this->Impl->Commit(what, std::move(next), std::move(table));
}

std::size_t lumen::LabelEditModel::ApplyMask(
  vtkImageData* mask, std::uint16_t id, ApplyMode mode, const std::string& what)
{
  const std::vector<std::uint16_t> in = this->Impl->ValuesOf(mask, what);
  if (!this->Impl->Table.Find(id))
  {
    throw lumen::Error(what + ": no segment " + std::to_string(id) + " in the table");
  }
  std::vector<std::uint16_t> next = this->Impl->Voxels;
  for (std::size_t i = 0; i < next.size(); ++i)
  {
    const bool inside = in[i] != 0;
    switch (mode)
    {
      case ApplyMode::Replace:
        if (inside)
        {
          next[i] = id;
        }
        else if (next[i] == id)
        {
          next[i] = 0;
        }
        break;
      case ApplyMode::Add:
        if (inside)
        {
          next[i] = id;
        }
        break;
      case ApplyMode::Remove:
        if (inside && next[i] == id)
        {
          next[i] = 0;
        }
        break;
    }
  }
  return this->Impl->Commit(what, std::move(next), this->Impl->Table);
}

std::size_t lumen::LabelEditModel::ApplyLabels(vtkImageData* result, const std::string& what)
{
  const std::vector<std::uint16_t> in = this->Impl->ValuesOf(result, what);
  std::vector<std::uint16_t> next = this->Impl->Voxels;
  std::set<std::uint16_t> checked;
  for (std::size_t i = 0; i < next.size(); ++i)
  {
    if (in[i] == 0)
    {
      continue;
    }
    if (checked.insert(in[i]).second && !this->Impl->Table.Find(in[i]))
    {
      throw lumen::Error(what + ": label " + std::to_string(in[i]) + " is not in the table");
    }
    next[i] = in[i];
  }
  return this->Impl->Commit(what, std::move(next), this->Impl->Table);
}

std::vector<std::uint16_t> lumen::LabelEditModel::SplitComponents(
  vtkImageData* ranks, std::uint16_t source, int count)
{
  const std::string what = "components of segment " + std::to_string(source);
  const std::vector<std::uint16_t> in = this->Impl->ValuesOf(ranks, what);
  const Segment* original = this->Impl->Table.Find(source);
  if (!original)
  {
    throw lumen::Error(what + ": no such segment in the table");
  }
  if (count < 1)
  {
    throw lumen::Error(what + ": the number of components must be at least 1");
  }
  SegmentTable table = this->Impl->Table;
  const Segment base = *original;
  std::uint16_t highest = 0;
  for (std::uint16_t r : in)
  {
    highest = std::max(highest, r);
  }
  const int made = std::min<int>(count, highest);
  std::vector<std::uint16_t> ids;
  for (int rank = 1; rank <= made; ++rank)
  {
    Segment segment = base;
    segment.Id = this->Impl->NextFreeId(table);
    segment.Name = base.Name + " " + std::to_string(rank);
    segment.Color = DefaultSegmentColor(segment.Id);
    table.Segments.push_back(segment);
    ids.push_back(segment.Id);
  }
  std::vector<std::uint16_t> next = this->Impl->Voxels;
  for (std::size_t i = 0; i < next.size(); ++i)
  {
    if (next[i] == source && in[i] >= 1 && in[i] <= made)
    {
      next[i] = ids[in[i] - 1u];
    }
  }
  this->Impl->Commit(what, std::move(next), std::move(table));
  return ids;
}

bool lumen::LabelEditModel::CanUndo() const
{
  return !this->Impl->Undo.empty();
}

bool lumen::LabelEditModel::CanRedo() const
{
  return !this->Impl->Redo.empty();
}

std::string lumen::LabelEditModel::UndoText() const
{
  return this->Impl->Undo.empty() ? std::string() : this->Impl->Undo.back().What;
}

std::string lumen::LabelEditModel::RedoText() const
{
  return this->Impl->Redo.empty() ? std::string() : this->Impl->Redo.back().What;
}

void lumen::LabelEditModel::Undo()
{
  if (this->Impl->Undo.empty())
  {
    return;
  }
  Step step = std::move(this->Impl->Undo.back());
  this->Impl->Undo.pop_back();
  this->Impl->Redo.push_back(std::move(step));
  this->Impl->Replay(this->Impl->Redo.back(), false);
}

void lumen::LabelEditModel::Redo()
{
  if (this->Impl->Redo.empty())
  {
    return;
  }
  Step step = std::move(this->Impl->Redo.back());
  this->Impl->Redo.pop_back();
  this->Impl->Undo.push_back(std::move(step));
  this->Impl->Replay(this->Impl->Undo.back(), true);
}

std::size_t lumen::LabelEditModel::UndoCount() const
{
  return this->Impl->Undo.size();
}

std::size_t lumen::LabelEditModel::HistoryBytes() const
{
  std::size_t total = 0;
  for (const Step& s : this->Impl->Undo)
  {
    total += s.Bytes();
  }
  for (const Step& s : this->Impl->Redo)
  {
    total += s.Bytes();
  }
  return total;
}

void lumen::LabelEditModel::SetHistoryBudget(std::size_t bytes)
{
  this->Impl->Budget = bytes;
  this->Impl->Trim();
  this->Impl->Notify(HistoryChanged);
}

std::size_t lumen::LabelEditModel::GetHistoryBudget() const
{
  return this->Impl->Budget;
}

std::array<int, 3> lumen::LabelEditModel::WorldToVoxel(const std::array<double, 3>& world) const
{
  this->Impl->RequireImage("seed");
  vtkImageData* image = this->Impl->Image;
  double index[3];
  image->TransformPhysicalPointToContinuousIndex(world.data(), index);
  const int* extent = image->GetExtent();
  std::array<int, 3> voxel{};
  for (int a = 0; a < 3; ++a)
  {
    const long rounded = std::lround(index[a]);
    if (!std::isfinite(index[a]) || rounded < extent[2 * a] || rounded > extent[2 * a + 1])
    {
      throw lumen::Error("seed (" + std::to_string(world[0]) + ", " + std::to_string(world[1]) +
        ", " + std::to_string(world[2]) + ") mm lies outside the image");
    }
    voxel[a] = static_cast<int>(rounded) - extent[2 * a];
  }
  return voxel;
}

void lumen::LabelEditModel::AddSeed(const std::array<double, 3>& world, std::uint16_t segment)
{
  EditSeed seed;
  seed.World = world;
  seed.Voxel = this->WorldToVoxel(world);
  seed.Segment = segment;
  this->Impl->Seeds.push_back(seed);
  this->Impl->Notify(SeedsChanged);
}

void lumen::LabelEditModel::ClearSeeds()
{
  this->Impl->Seeds.clear();
  this->Impl->Notify(SeedsChanged);
}

const std::vector<lumen::EditSeed>& lumen::LabelEditModel::GetSeeds() const
{
  return this->Impl->Seeds;
}

int lumen::LabelEditModel::AddObserver(Observer observer)
{
  const int handle = this->Impl->NextObserver++;
  this->Impl->Observers[handle] = std::move(observer);
  return handle;
}

void lumen::LabelEditModel::RemoveObserver(int handle)
{
  this->Impl->Observers.erase(handle);
}
