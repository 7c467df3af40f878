#include "lumenSliceLabels.h"

#include "lumenSegmentClasses.h"

#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkSMPTools.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>

#include <algorithm>
#include <cstdint>
#include <sstream>

namespace
{
// Entries per row of a table texture.
int RowWidth(vtkOpenGLRenderWindow* context, int entries)
{
  const int maxSize = vtkTextureObject::GetMaximumTextureSize(context);
  return std::max(1, std::min({ entries, 4096, std::max(maxSize, 64) }));
}

// The label of each voxel's interpolation cell when the cell's voxels share it, else Mixed: the
// cell of voxel (i, j, k) holds voxels i..i+1, j..j+1, k..k+1 (3D), or those of the plane
// across `axis` (2D), clamped to the grid as the shader clamps them. A fragment inside a segment
// then reads one texel instead of eight; a cell of label 65535 reads as mixed and takes the
// general path, which classifies it correctly.
void ComputeCells(
  const std::uint16_t* labels, const int dims[3], int axis, std::vector<std::uint16_t>& cells)
{
  constexpr std::uint16_t Mixed = 0xFFFF;
  const vtkIdType sx = 1, sy = dims[0], sz = static_cast<vtkIdType>(dims[0]) * dims[1];
  cells.resize(static_cast<size_t>(sz) * dims[2]);
  vtkSMPTools::For(0, dims[2],
    [&](vtkIdType k0, vtkIdType k1)
    {
      for (vtkIdType k = k0; k < k1; ++k)
      {
        const vtkIdType dk = (axis != 2 && k + 1 < dims[2]) ? sz : 0;
        for (vtkIdType j = 0; j < dims[1]; ++j)
        {
          const vtkIdType dj = (axis != 1 && j + 1 < dims[1]) ? sy : 0;
          for (vtkIdType i = 0; i < dims[0]; ++i)
          {
            const vtkIdType di = (axis != 0 && i + 1 < dims[0]) ? sx : 0;
            const vtkIdType at = k * sz + j * sy + i;
            const std::uint16_t l = labels[at];
            const bool same = labels[at + di] == l && labels[at + dj] == l &&
              labels[at + dj + di] == l && labels[at + dk] == l && labels[at + dk + di] == l &&
              labels[at + dk + dj] == l && labels[at + dk + dj + di] == l;
            cells[at] = same ? l : Mixed;
          }
        }
      }
    });
}
}

struct lumen::SliceLabels::Internals
{
  // The label and cell textures of the bricks (3D, index 3) or of each stack (2D, the axis).
  struct Set
  {
    TextureList Labels, Cells;
    std::string Key;
  };
  Set Sets[4];

  vtkNew<vtkTextureObject> ClassOf, ClassTable, ClassInfo, ClassGradient;
  int ClassOfWidth = 1, ClassOfSize = 0, ClassTableWidth = 1, ClassInfoWidth = 1, GradientWidth = 1;
  std::string ClassesKey;

  void ReleaseVoxels(vtkWindow* window)
  {
    for (Set& set : this->Sets)
    {
      for (TextureList* list : { &set.Labels, &set.Cells })
      {
        for (auto& t : *list)
        {
          t->ReleaseGraphicsResources(window);
        }
        list->clear();
      }
      set.Key.clear();
    }
  }
};

lumen::SliceLabels::SliceLabels()
  : Impl(new Internals)
{
}

lumen::SliceLabels::~SliceLabels() = default;

std::string lumen::SliceLabels::UploadVoxels(vtkOpenGLRenderWindow* context,
  const SegmentClasses& labels, const int dims[3], bool twoD, int axis,
  const std::vector<SliceBrick>& bricks, const std::string& partition)
{
  Internals& impl = *this->Impl;
  const std::string key = std::to_string(labels.GetVoxelsVersion()) + "|" + partition;
  Internals::Set& set = impl.Sets[twoD ? axis : 3];
  if (set.Key == key && !set.Labels.empty())
  {
    return {};
  }
  set.Key.clear();
  const std::uint16_t* voxels = labels.GetVoxels().data();
  std::vector<std::uint16_t> cells; // only while uploading
  ComputeCells(voxels, dims, twoD ? axis : -1, cells);
  std::string error = twoD ? UploadStack(context, voxels, dims, axis, bricks, set.Labels)
                           : UploadBricks(context, voxels, dims, bricks, set.Labels);
  if (error.empty())
  {
    error = twoD ? UploadStack(context, cells.data(), dims, axis, bricks, set.Cells)
                 : UploadBricks(context, cells.data(), dims, bricks, set.Cells);
  }
  if (error.empty())
  {
    set.Key = key;
  }
  return error;
}

std::string lumen::SliceLabels::UploadClasses(vtkOpenGLRenderWindow* context,
  const SegmentClasses& labels, bool corrected, const std::string& key)
{
  Internals& impl = *this->Impl;
  if (impl.ClassesKey == key && impl.ClassTable->GetHandle())
  {
    return {};
  }
  impl.ClassesKey.clear();
  const std::vector<LabelClass>& classes = labels.GetClasses();
  const std::vector<std::uint32_t>& classOf = labels.GetClassOf();
  if (classes.empty())
  {
    return "the segments are not prepared";
  }

  // Rows for the visible classes in use only: class 0 (the volume's) and the segments some id
  // maps to that have tables (a segment no voxel holds has none, and is never looked up). The
  // shading and gradient-opacity switches count every visible class, as the field's flags do.
  std::vector<int> row(classes.size(), -1);
  row.at(0) = 0;
  for (std::uint32_t c : classOf)
  {
    if (c != LabelField::Hidden && c < classes.size())
    {
      row.at(c) = 0;
    }
  }
  int rows = 0;
  std::vector<size_t> visible;
  this->Shade = false;
  this->GradientOpacity = false;
  for (size_t c = 0; c < classes.size(); ++c)
  {
    if (row[c] != 0)
    {
      continue;
    }
    this->Shade = this->Shade || classes[c].Shade;
    this->GradientOpacity = this->GradientOpacity || classes[c].GradientOpacity;
    row[c] = -1;
    if (classes[c].Tables)
    {
      row[c] = rows++;
      visible.push_back(c);
    }
  }

  // The table texture's size, checked before its texels are gathered.
  const int entries = std::max(classes[0].Tables->GetTableSize(), 2);
  const int maxSize = vtkTextureObject::GetMaximumTextureSize(context);
  const size_t texels = static_cast<size_t>(entries) * rows;
  impl.ClassTableWidth = RowWidth(context, static_cast<int>(std::min<size_t>(texels, 4096)));
  if ((texels + impl.ClassTableWidth - 1) / impl.ClassTableWidth > static_cast<size_t>(maxSize))
  {
    std::ostringstream message;
    message << rows << " visible classes of " << entries
            << " table entries exceed one table texture of this OpenGL context (" << maxSize
            << " rows); hide segments or use lumen-raycast";
    return message.str();
  }

  std::vector<float> table;
  table.reserve(4 * texels);
  std::vector<float> info(4 * static_cast<size_t>(rows), 0.f);
  std::vector<float> gradient;
  for (int r = 0; r < rows; ++r)
  {
    const LabelClass& c = classes[visible[r]];
    const Classifier& tables = *c.Tables;
    if (std::max(tables.GetTableSize(), 2) != entries)
    {
      return "a segment's transfer-function table has " + std::to_string(tables.GetTableSize()) +
        " entries, the volume's " + std::to_string(entries);
    }
    AppendTableTexels(tables, corrected, table);
    float* in = &info[4 * static_cast<size_t>(r)];
    in[1] = -1.f;
    if (tables.UsesGradientOpacity())
    {
      const int n = tables.GetGradientEntries();
      in[0] = static_cast<float>(gradient.size());
      in[1] = static_cast<float>(n - 1);
      in[2] = tables.GetGradientScale();
      for (int i = 0; i < n; ++i)
      {
        gradient.push_back(
          tables.GradientFactor(static_cast<float>(i) / tables.GetGradientScale()));
      }
    }
    in[3] = c.Shade ? 1.f : 0.f;
  }
  if (gradient.empty())
  {
    gradient.push_back(1.f);
  }
  std::vector<float> ids(std::max<size_t>(classOf.size(), 1), 0.f);
  for (size_t id = 0; id < classOf.size(); ++id)
  {
    // A segment without tables is in no voxel: its id reads as hidden, and is never read.
    ids[id] = classOf[id] == LabelField::Hidden || classOf[id] >= classes.size()
      ? -1.f
      : static_cast<float>(row[classOf[id]]);
  }

  impl.ClassOfSize = static_cast<int>(classOf.size());
  impl.ClassOfWidth = RowWidth(context, static_cast<int>(ids.size()));
  impl.ClassInfoWidth = RowWidth(context, rows);
  impl.GradientWidth = RowWidth(context, static_cast<int>(gradient.size()));
  std::string error =
    UploadTable(context, table, 4, static_cast<int>(texels), impl.ClassTableWidth, impl.ClassTable);
  if (error.empty())
  {
    error = UploadTable(context, info, 4, rows, impl.ClassInfoWidth, impl.ClassInfo);
  }
  if (error.empty())
  {
    error =
      UploadTable(context, ids, 1, static_cast<int>(ids.size()), impl.ClassOfWidth, impl.ClassOf);
  }
  if (error.empty())
  {
    error = UploadTable(context, gradient, 1, static_cast<int>(gradient.size()), impl.GradientWidth,
      impl.ClassGradient);
  }
  if (error.empty())
  {
    impl.ClassesKey = key;
  }
  return error;
}

vtkTextureObject* lumen::SliceLabels::Texture(bool twoD, int axis, int index) const
{
  const TextureList& list = this->Impl->Sets[twoD ? axis : 3].Labels;
  return index >= 0 && static_cast<size_t>(index) < list.size() ? list[index].Get() : nullptr;
}

vtkTextureObject* lumen::SliceLabels::CellTexture(bool twoD, int axis, int index) const
{
  const TextureList& list = this->Impl->Sets[twoD ? axis : 3].Cells;
  return index >= 0 && static_cast<size_t>(index) < list.size() ? list[index].Get() : nullptr;
}

void lumen::SliceLabels::Activate(vtkShaderProgram* program, bool nearest)
{
  Internals& impl = *this->Impl;
  impl.ClassOf->Activate();
  program->SetUniformi("classOf", impl.ClassOf->GetTextureUnit());
  program->SetUniformi("classOfWidth", impl.ClassOfWidth);
  program->SetUniformi("classOfSize", impl.ClassOfSize);
  impl.ClassTable->Activate();
  program->SetUniformi("classTable", impl.ClassTable->GetTextureUnit());
  program->SetUniformi("classTableWidth", impl.ClassTableWidth);
  impl.ClassInfo->Activate();
  program->SetUniformi("classInfo", impl.ClassInfo->GetTextureUnit());
  program->SetUniformi("classInfoWidth", impl.ClassInfoWidth);
  impl.ClassGradient->Activate();
  program->SetUniformi("classGradient", impl.ClassGradient->GetTextureUnit());
  program->SetUniformi("classGradientWidth", impl.GradientWidth);
  program->SetUniformi("labelNearest", nearest ? 1 : 0);
}

void lumen::SliceLabels::Deactivate()
{
  Internals& impl = *this->Impl;
  impl.ClassGradient->Deactivate();
  impl.ClassInfo->Deactivate();
  impl.ClassTable->Deactivate();
  impl.ClassOf->Deactivate();
}

void lumen::SliceLabels::ReleaseGraphicsResources(vtkWindow* window)
{
  Internals& impl = *this->Impl;
  impl.ReleaseVoxels(window);
  for (vtkTextureObject* t :
    { impl.ClassOf.Get(), impl.ClassTable.Get(), impl.ClassInfo.Get(), impl.ClassGradient.Get() })
  {
    t->ReleaseGraphicsResources(window);
  }
  impl.ClassesKey.clear();
}
