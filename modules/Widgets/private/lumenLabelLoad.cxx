#include "lumenLabelLoad.h"

#include "lumenLabelMap.h"
#include "lumenSegmentTransferFunction.h"

#include <vtkMatrix3x3.h>

#include <vector>

std::map<std::uint16_t, std::size_t> lumen::CountLabels(vtkImageData* labels)
{
  std::map<std::uint16_t, std::size_t> counts;
  if (!labels)
  {
    return counts;
  }
  std::vector<std::size_t> bins(65536, 0);
  const vtkIdType n = labels->GetNumberOfPoints();
  if (labels->GetScalarType() == VTK_UNSIGNED_CHAR)
  {
    const auto* p = static_cast<const std::uint8_t*>(labels->GetScalarPointer());
    for (vtkIdType i = 0; i < n; ++i)
    {
      ++bins[p[i]];
    }
  }
  else
  {
    const auto* p = static_cast<const std::uint16_t*>(labels->GetScalarPointer());
    for (vtkIdType i = 0; i < n; ++i)
    {
      ++bins[p[i]];
    }
  }
  for (std::size_t v = 0; v < bins.size(); ++v)
  {
    if (bins[v])
    {
      counts[static_cast<std::uint16_t>(v)] = bins[v];
    }
  }
  return counts;
}

vtkSmartPointer<vtkImageData> lumen::CopyGeometry(vtkImageData* image)
{
  auto geometry = vtkSmartPointer<vtkImageData>::New();
  geometry->SetExtent(image->GetExtent());
  geometry->SetSpacing(image->GetSpacing());
  geometry->SetOrigin(image->GetOrigin());
  geometry->SetDirectionMatrix(image->GetDirectionMatrix()->GetData());
  return geometry;
}

lumen::LabelLoad lumen::ReadLabelLoad(
  const std::string& path, vtkImageData* geometry, bool resample)
{
  LabelLoad load;
  LabelMapOptions options;
  options.Resample = resample;
  load.Labels = ReadLabelMap(path, geometry, options, &load.Warnings);
  for (const auto& entry : CountLabels(load.Labels))
  {
    if (entry.first != 0)
    {
      load.Ids.push_back(entry.first);
    }
  }
  return load;
}

lumen::SegmentTable lumen::AddLabelSegments(
  SegmentTable table, const std::vector<std::uint16_t>& ids, const double range[2])
{
  std::vector<bool> listed(65536, false);
  for (const Segment& s : table.Segments)
  {
    listed[s.Id] = true;
  }
  const bool show = table.Segments.empty();
  int n = static_cast<int>(table.Segments.size());
  for (const std::uint16_t id : ids)
  {
    if (!listed[id])
    {
      Segment s;
      s.Id = id;
      s.Name = "label " + std::to_string(id);
      s.Color = DefaultSegmentColor(++n);
      s.TransferFunction = DefaultSegmentFunction(range[0], range[1], s.Color);
      s.Visible = show;
      table.Segments.push_back(s);
      listed[id] = true;
    }
  }
  return table;
}
