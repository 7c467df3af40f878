#ifndef lumenLabelLoad_h
#define lumenLabelLoad_h

#include "lumenSegmentTable.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace lumen
{
/** Voxels per label value of a uint8 or uint16 label map (none for nullptr). */
std::map<std::uint16_t, std::size_t> CountLabels(vtkImageData* labels);

/** What the worker part of a label-map load gives the GUI thread. */
struct LabelLoad
{
  vtkSmartPointer<vtkImageData> Labels; // on the grid of the volume it was read for
  std::vector<std::uint16_t> Ids;       // the label values other than 0 that occur, ascending
  std::vector<std::string> Warnings;    // the geometry policy's repairs
};

/**
 * A geometry-only copy of `image` (extent, spacing, origin, direction; no voxels): what a label
 * map is read for on a worker thread, so that the worker never touches the live volume.
 */
vtkSmartPointer<vtkImageData> CopyGeometry(vtkImageData* image);

/**
 * The worker part of a label-map load: lumen::ReadLabelMap for `geometry` (resampled when
 * `resample`) and the labels that occur. Touches nothing but its arguments, so it may run on any
 * thread. Throws lumen::Error naming the file.
 */
LabelLoad ReadLabelLoad(const std::string& path, vtkImageData* geometry, bool resample);

/**
 * `table` with a segment for each of `ids` it lacks ("label N", the next default colour and the
 * default function over `range`): shown when the table was empty, else hidden (the table says
 * what to show). Linear in the ids and segments (65535 of each stay fast).
 */
SegmentTable AddLabelSegments(
  SegmentTable table, const std::vector<std::uint16_t>& ids, const double range[2]);
}

#endif
