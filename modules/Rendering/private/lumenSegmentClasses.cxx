#include "lumenSegmentClasses.h"

#include "lumenVolumePropertyBuilder.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <sstream>

namespace
{
template <typename T>
void Widen(const T* in, vtkIdType count, std::vector<std::uint16_t>& out)
{
  out.resize(static_cast<size_t>(count));
  for (vtkIdType i = 0; i < count; ++i)
  {
    out[i] = static_cast<std::uint16_t>(in[i]);
  }
}
}

bool lumen::SegmentClasses::SetLabelMap(vtkImageData* labels)
{
  if (this->LabelMap == labels)
  {
    return false;
  }
  this->LabelMap = labels;
  return true;
}

vtkImageData* lumen::SegmentClasses::GetLabelMap() const
{
  return this->LabelMap;
}

void lumen::SegmentClasses::SetSegments(const SegmentTable& table)
{
  this->Segments = table;
  ++this->SegmentsVersion;
}

std::string lumen::SegmentClasses::Prepare(const int dims[3], const Classifier& volume, bool shade,
  const double range[2], bool integer, vtkMTimeType dataTime, double sampleDistance,
  LabelField::Lookup lookup)
{
  vtkImageData* map = this->LabelMap;
  if (!map)
  {
    return "no label map";
  }
  vtkDataArray* scalars = map->GetPointData()->GetScalars();
  const int type = scalars ? scalars->GetDataType() : VTK_VOID;
  if (!scalars || scalars->GetNumberOfComponents() != 1 ||
    (type != VTK_UNSIGNED_CHAR && type != VTK_UNSIGNED_SHORT))
  {
    return "the label map must have one-component uint8 or uint16 scalars";
  }
  int labelDims[3];
  map->GetDimensions(labelDims);
  if (dims[0] != labelDims[0] || dims[1] != labelDims[1] || dims[2] != labelDims[2])
  {
    std::ostringstream message;
    message << "the label map has " << labelDims[0] << "x" << labelDims[1] << "x" << labelDims[2]
            << " voxels, the volume " << dims[0] << "x" << dims[1] << "x" << dims[2];
    return message.str();
  }

  const vtkMTimeType labelTime = std::max(map->GetMTime(), scalars->GetMTime());
  if (this->VoxelSource != map || this->VoxelTime != labelTime)
  {
    if (type == VTK_UNSIGNED_CHAR)
    {
      Widen(static_cast<const std::uint8_t*>(scalars->GetVoidPointer(0)),
        scalars->GetNumberOfTuples(), this->Voxels);
    }
    else
    {
      Widen(static_cast<const std::uint16_t*>(scalars->GetVoidPointer(0)),
        scalars->GetNumberOfTuples(), this->Voxels);
    }
    this->Present.assign(65536, 0);
    for (const std::uint16_t label : this->Voxels)
    {
      this->Present[label] = 1;
    }
    this->VoxelSource = map;
    this->VoxelTime = labelTime;
    ++this->VoxelsVersion;
    ++this->Version;
  }

  // The segments' tables over the volume's range, dropped when the table or the data change.
  const auto& segments = this->Segments.Segments;
  if (!this->TablesBuilt || this->TablesSegmentsVersion != this->SegmentsVersion ||
    this->TablesDataTime != dataTime || this->SegmentTables.size() != segments.size())
  {
    this->SegmentTables.clear();
    this->SegmentTables.resize(segments.size());
    this->ClassOf.clear();
    for (size_t i = 0; i < segments.size(); ++i)
    {
      const std::uint16_t id = segments[i].Id;
      if (this->ClassOf.size() <= id)
      {
        this->ClassOf.resize(static_cast<size_t>(id) + 1, 0);
      }
      this->ClassOf[id] =
        segments[i].Visible ? static_cast<std::uint32_t>(i + 1) : LabelField::Hidden;
    }
    this->TablesBuilt = true;
    this->TablesSegmentsVersion = this->SegmentsVersion;
    this->TablesDataTime = dataTime;
    ++this->Version;
  }
  const std::string error = this->BuildTablesInUse(volume.GetTableSize(), range, integer);
  if (!error.empty())
  {
    return error;
  }
  const bool volumeGradient = shade || volume.UsesGradientOpacity();
  if (this->Classes.size() != segments.size() + 1 || this->Classes[0].Tables != &volume ||
    this->Classes[0].Shade != shade || this->Classes[0].Gradient != volumeGradient)
  {
    ++this->Version; // the volume's class changed with the property
  }
  this->Classes.resize(segments.size() + 1);
  this->Classes[0] = { &volume, shade, volumeGradient, volume.UsesGradientOpacity() };
  bool anyGradient = volumeGradient;
  for (size_t i = 0; i < segments.size(); ++i)
  {
    // A segment in use says from its tables; one without (never looked up) from its preset, as
    // Classifier reads the property ApplyPreset makes of it, so that the field's flags are the
    // same whichever segments the map holds.
    const Classifier* tables = this->SegmentTables[i].get();
    const Preset& tf = segments[i].TransferFunction;
    const bool gradientOpacity = tables
      ? tables->UsesGradientOpacity()
      : !tf.GradientOpacity.empty() && tf.TransferFunction2D.empty();
    this->Classes[i + 1] = { tables, tf.Shade, tf.Shade || gradientOpacity, gradientOpacity };
    anyGradient = anyGradient || (segments[i].Visible && this->Classes[i + 1].Gradient);
  }
  LabelField& field = this->Field;
  field.Labels = this->Voxels.data();
  field.ClassOf = this->ClassOf.data();
  field.ClassOfSize = this->ClassOf.size();
  field.Classes = this->Classes.data();
  field.ClassCount = static_cast<int>(this->Classes.size());
  field.Mode = lookup;
  field.AnyGradient = anyGradient;
  if (sampleDistance > 0.0)
  {
    this->CorrectFor(sampleDistance);
  }
  return {};
}

void lumen::SegmentClasses::CorrectFor(double sampleDistance)
{
  for (const auto& tables : this->SegmentTables)
  {
    if (tables)
    {
      tables->CorrectFor(sampleDistance / tables->GetUnitDistance());
    }
  }
}

std::size_t lumen::SegmentClasses::TableBytes(int entries, bool gradientOpacity)
{
  // Classifier's 1D tables: RGB (3 floats), opacity, corrected opacity (a float each) and the
  // visible prefix (an int) per entry; its gradient-opacity table has 4096 floats.
  return 24 * static_cast<std::size_t>(std::max(entries, 2)) +
    (gradientOpacity ? 4096 * sizeof(float) : 0);
}

std::string lumen::SegmentClasses::BuildTablesInUse(
  int entries, const double range[2], bool integer)
{
  const auto& segments = this->Segments.Segments;
  std::vector<size_t> missing;
  std::size_t inUse = 0, bytes = 0;
  for (size_t i = 0; i < segments.size(); ++i)
  {
    if (!segments[i].Visible || !this->Present[segments[i].Id])
    {
      continue;
    }
    ++inUse;
    bytes += TableBytes(entries, !segments[i].TransferFunction.GradientOpacity.empty());
    if (!this->SegmentTables[i])
    {
      missing.push_back(i);
    }
  }
  if (bytes > MaximumTableBytes)
  {
    std::ostringstream message;
    message << inUse << " visible segments occur in the label map; their classification tables "
            << "would take " << (bytes >> 20) << " MiB (" << TableBytes(entries, false)
            << " bytes each for " << entries << " table entries, 16 KiB more with gradient "
            << "opacity), over the limit of " << (MaximumTableBytes >> 20)
            << " MiB: hide segments or merge labels";
    return message.str();
  }
  for (size_t i : missing)
  {
    vtkNew<vtkVolumeProperty> own;
    ApplyPreset(segments[i].TransferFunction, own);
    this->SegmentTables[i] = std::make_unique<Classifier>();
    this->SegmentTables[i]->Build(own, range, integer);
  }
  if (!missing.empty())
  {
    ++this->Version;
  }
  return {};
}
