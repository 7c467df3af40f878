#include "lumenGPULabelMapAdapter.h"

#include "lumenError.h"
#include "lumenSegmentTable.h"
#include "lumenVolumePropertyBuilder.h"

#include <vtkColorTransferFunction.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace
{
// A node of a piecewise function: value, opacity, midpoint, sharpness (GetNodeValue's order).
using Node = std::array<double, 4>;

// The nodes into `out` as AddPoint would leave them added one by one in this order (sorted by
// value, the last node of each value kept), with one sort: AddPoint sorts every node per point,
// quadratic in the 65536 points a preset may have.
void FillNodes(std::vector<Node> nodes, vtkPiecewiseFunction* out)
{
  std::stable_sort(
    nodes.begin(), nodes.end(), [](const Node& a, const Node& b) { return a[0] < b[0]; });
  std::vector<Node> kept;
  kept.reserve(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    if (i + 1 == nodes.size() || nodes[i + 1][0] != nodes[i][0])
    {
      kept.push_back(nodes[i]);
    }
  }
  std::vector<double> xy;
  xy.reserve(2 * kept.size());
  for (const Node& n : kept)
  {
    xy.push_back(n[0]);
    xy.push_back(n[1]);
  }
  out->RemoveAllPoints();
  if (kept.empty())
  {
    return;
  }
  out->FillFromDataPointer(static_cast<int>(kept.size()), xy.data());
  for (size_t i = 0; i < kept.size(); ++i)
  {
    if (kept[i][2] != 0.5 || kept[i][3] != 0.0) // FillFromDataPointer's midpoint and sharpness
    {
      out->SetNodeValue(static_cast<int>(i), kept[i].data()); // same value: no sort
    }
  }
}

// What DeepCopy gives for the nodes and clamping, without its AddPoint per node.
void CopyFunction(vtkPiecewiseFunction* in, vtkPiecewiseFunction* out)
{
  std::vector<Node> nodes(static_cast<size_t>(in->GetSize()));
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    in->GetNodeValue(static_cast<int>(i), nodes[i].data());
  }
  out->SetClamping(in->GetClamping());
  FillNodes(std::move(nodes), out);
}

// VTK 9.1 uses label opacities per sample as they are: the function corrected for the sample
// distance, α' = 1 − (1 − α)^ratio, sampled at 2048 points over its points' range (and at the
// points themselves), as VTK's own opacity table corrects the volume's function.
void CorrectedOpacity(vtkPiecewiseFunction* in, double ratio, vtkPiecewiseFunction* out)
{
  auto correct = [ratio](double alpha)
  {
    alpha = std::clamp(alpha, 0.0, 1.0);
    return alpha >= 1.0 ? 1.0 : -std::expm1(ratio * std::log1p(-alpha));
  };
  double range[2];
  in->GetRange(range);
  const int n = 2048;
  std::vector<Node> nodes;
  nodes.reserve(static_cast<size_t>(n + in->GetSize()));
  for (int i = 0; i < n; ++i)
  {
    const double x = range[0] + (range[1] - range[0]) * i / (n - 1);
    nodes.push_back({ { x, correct(in->GetValue(x)), 0.5, 0.0 } });
  }
  for (int i = 0; i < in->GetSize(); ++i)
  {
    double node[4];
    in->GetNodeValue(i, node);
    nodes.push_back({ { node[0], correct(node[1]), 0.5, 0.0 } });
  }
  FillNodes(std::move(nodes), out);
}

// One label's functions for the mapper.
struct LabelFunctions
{
  vtkSmartPointer<vtkColorTransferFunction> Color;
  vtkSmartPointer<vtkPiecewiseFunction> Opacity;
  vtkSmartPointer<vtkPiecewiseFunction> Gradient; // null: no gradient opacity
};

// The functions of `source` for a label: its colour function (copied unless `owned`, a segment's
// own property made for the label; a copy adds point by point, vtkColorTransferFunction has no
// bulk insertion) and gradient-opacity function (copied), and its opacity corrected for the
// sample distance or, for a hidden segment, transparent.
LabelFunctions FunctionsOf(
  vtkVolumeProperty* source, bool owned, bool hidden, double sampleDistance)
{
  LabelFunctions f;
  if (owned)
  {
    f.Color = source->GetRGBTransferFunction();
  }
  else
  {
    f.Color = vtkSmartPointer<vtkColorTransferFunction>::New();
    f.Color->DeepCopy(source->GetRGBTransferFunction());
  }
  f.Opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  if (hidden)
  {
    f.Opacity->AddPoint(0.0, 0.0);
  }
  else
  {
    CorrectedOpacity(source->GetScalarOpacity(),
      sampleDistance / source->GetScalarOpacityUnitDistance(), f.Opacity);
  }
  if (!source->GetDisableGradientOpacity())
  {
    f.Gradient = vtkSmartPointer<vtkPiecewiseFunction>::New();
    CopyFunction(source->GetGradientOpacity(), f.Gradient);
  }
  return f;
}
}

void lumen::ConfigureGPULabelMap(vtkGPUVolumeRayCastMapper* mapper, vtkVolumeProperty* property,
  vtkImageData* labels, const SegmentTable& table)
{
  if (!labels || labels->GetScalarType() != VTK_UNSIGNED_CHAR ||
    labels->GetNumberOfScalarComponents() != 1)
  {
    throw lumen::Error("mapper vtk-gpu renders uint8 label maps only (VTK 9.1); this one is " +
      std::string(labels ? labels->GetScalarTypeAsString() : "missing"));
  }
  const bool shade = property->GetShade() != 0;
  for (const auto& s : table.Segments)
  {
    if (s.Visible && s.TransferFunction.Shade != shade)
    {
      throw lumen::Error("mapper vtk-gpu shades every segment as the volume (VTK 9.1); segment " +
        std::to_string(s.Id) + " asks for shading " + (s.TransferFunction.Shade ? "on" : "off"));
    }
  }
  // Which labels occur: those without a segment take the volume's own functions.
  std::array<bool, 256> present{};
  const auto* voxels = static_cast<const std::uint8_t*>(labels->GetScalarPointer());
  const vtkIdType n = labels->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    present[voxels[i]] = true;
  }
  if (!present[0])
  {
    throw lumen::Error("mapper vtk-gpu (VTK 9.1) looks labels up through the mask's value range, "
                       "which is right only when the label map holds unlabelled (0) voxels; this "
                       "one has none");
  }
  // The volume's own functions, made once for every label without a segment.
  LabelFunctions volume;
  bool volumeCopied = false;
  ClearGPULabelMap(mapper, property);
  for (int label = 1; label < 256; ++label)
  {
    const Segment* segment = table.Find(static_cast<std::uint16_t>(label));
    if (!segment && !present[label])
    {
      continue;
    }
    LabelFunctions f;
    if (segment)
    {
      vtkNew<vtkVolumeProperty> own;
      ApplyPreset(segment->TransferFunction, own);
      f = FunctionsOf(own, true, !segment->Visible, mapper->GetSampleDistance());
    }
    else
    {
      if (!volumeCopied)
      {
        volume = FunctionsOf(property, false, false, mapper->GetSampleDistance());
        volumeCopied = true;
      }
      f = volume;
    }
    property->SetLabelColor(label, f.Color);
    property->SetLabelScalarOpacity(label, f.Opacity);
    if (f.Gradient)
    {
      property->SetLabelGradientOpacity(label, f.Gradient);
    }
  }
  mapper->SetMaskInput(labels);
  mapper->SetMaskTypeToLabelMap();
  mapper->SetMaskBlendFactor(1.0f);
}

void lumen::ClearGPULabelMap(vtkGPUVolumeRayCastMapper* mapper, vtkVolumeProperty* property)
{
  for (int label : property->GetLabelMapLabels())
  {
    property->SetLabelColor(label, nullptr);
    property->SetLabelScalarOpacity(label, nullptr);
    property->SetLabelGradientOpacity(label, nullptr);
  }
  mapper->SetMaskInput(nullptr);
}
