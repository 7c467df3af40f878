#include "lumenSliceLabels.h"

#include "lumenSegmentClasses.h"

#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>

#include <algorithm>
#include <sstream>

namespace
{
// Entries per row of a table texture.
int RowWidth(vtkOpenGLRenderWindow* context, int entries)
{
  const int maxSize = vtkTextureObject::GetMaximumTextureSize(context);
  return std::max(1, std::min({ entries, 4096, std::max(maxSize, 64) }));
}
}

struct lumen::SliceLabels::Internals
{
  TextureList Bricks, Stacks[3];
  std::string BricksKey, StacksKey[3];

  vtkNew<vtkTextureObject> ClassOf, ClassTable, ClassInfo, ClassGradient;
  int ClassOfWidth = 1, ClassOfSize = 0, ClassTableWidth = 1, ClassInfoWidth = 1, GradientWidth = 1;
  std::string ClassesKey;

  void ReleaseVoxels(vtkWindow* window)
  {
    for (TextureList* list :
      { &this->Bricks, &this->Stacks[0], &this->Stacks[1], &this->Stacks[2] })
    {
      for (auto& t : *list)
      {
        t->ReleaseGraphicsResources(window);
      }
      list->clear();
    }
    this->BricksKey.clear();
    for (auto& key : this->StacksKey)
    {
      key.clear();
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
  TextureList& list = twoD ? impl.Stacks[axis] : impl.Bricks;
  std::string& listKey = twoD ? impl.StacksKey[axis] : impl.BricksKey;
  if (listKey == key && !list.empty())
  {
    return {};
  }
  const std::uint16_t* voxels = labels.GetVoxels().data();
  const std::string error = twoD ? UploadStack(context, voxels, dims, axis, bricks, list)
                                 : UploadBricks(context, voxels, dims, bricks, list);
  listKey = error.empty() ? key : std::string();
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

  // Rows for the visible classes only: class 0 (the volume's) and the segments some id maps to.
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
  for (size_t c = 0; c < classes.size(); ++c)
  {
    if (row[c] == 0)
    {
      row[c] = rows++;
      visible.push_back(c);
    }
  }

  const int entries = std::max(classes[0].Tables->GetTableSize(), 2);
  const auto range = classes[0].Tables->GetRange();
  std::vector<float> table(4 * static_cast<size_t>(entries) * rows, 0.f);
  std::vector<float> info(4 * static_cast<size_t>(rows), 0.f);
  std::vector<float> gradient;
  this->Shade = false;
  this->GradientOpacity = false;
  for (int r = 0; r < rows; ++r)
  {
    const LabelClass& c = classes[visible[r]];
    const Classifier& tables = *c.Tables;
    if (std::max(tables.GetTableSize(), 2) != entries)
    {
      return "a segment's transfer-function table has " + std::to_string(tables.GetTableSize()) +
        " entries, the volume's " + std::to_string(entries);
    }
    const double span = range[1] - range[0];
    for (int i = 0; i < entries; ++i)
    {
      const float value =
        static_cast<float>(range[0] + (span > 0.0 ? span * i / (entries - 1) : 0.0));
      float* texel = &table[4 * (static_cast<size_t>(r) * entries + i)];
      tables.Color(value, texel);
      texel[3] = corrected ? tables.CorrectedOpacity(value) : tables.Opacity(value);
    }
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
      this->GradientOpacity = true;
    }
    in[3] = c.Shade ? 1.f : 0.f;
    this->Shade = this->Shade || c.Shade;
  }
  if (gradient.empty())
  {
    gradient.push_back(1.f);
  }
  std::vector<float> ids(std::max<size_t>(classOf.size(), 1), 0.f);
  for (size_t id = 0; id < classOf.size(); ++id)
  {
    ids[id] = classOf[id] == LabelField::Hidden || classOf[id] >= classes.size()
      ? -1.f
      : static_cast<float>(row[classOf[id]]);
  }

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
  const TextureList& list = twoD ? this->Impl->Stacks[axis] : this->Impl->Bricks;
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
