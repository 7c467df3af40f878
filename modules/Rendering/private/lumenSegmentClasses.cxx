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
    this->VoxelSource = map;
    this->VoxelTime = labelTime;
    ++this->VoxelsVersion;
    ++this->Version;
  }

  // Each segment's tables over the volume's range, rebuilt when the table or the data change.
  const auto& segments = this->Segments.Segments;
  if (!this->TablesBuilt || this->TablesSegmentsVersion != this->SegmentsVersion ||
    this->TablesDataTime != dataTime || this->SegmentTables.size() != segments.size())
  {
    this->SegmentTables.assign(segments.size(), Classifier());
    for (size_t i = 0; i < segments.size(); ++i)
    {
      vtkNew<vtkVolumeProperty> own;
      ApplyPreset(segments[i].TransferFunction, own);
      this->SegmentTables[i].Build(own, range, integer);
    }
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
  const bool volumeGradient = shade || volume.UsesGradientOpacity();
  if (this->Classes.size() != segments.size() + 1 || this->Classes[0].Tables != &volume ||
    this->Classes[0].Shade != shade || this->Classes[0].Gradient != volumeGradient)
  {
    ++this->Version; // the volume's class changed with the property
  }
  this->Classes.resize(segments.size() + 1);
  this->Classes[0] = { &volume, shade, volumeGradient };
  bool anyGradient = volumeGradient;
  for (size_t i = 0; i < segments.size(); ++i)
  {
    Classifier& tables = this->SegmentTables[i];
    const bool segmentShade = segments[i].TransferFunction.Shade;
    this->Classes[i + 1] = { &tables, segmentShade, segmentShade || tables.UsesGradientOpacity() };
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
  for (Classifier& tables : this->SegmentTables)
  {
    tables.CorrectFor(sampleDistance / tables.GetUnitDistance());
  }
}
