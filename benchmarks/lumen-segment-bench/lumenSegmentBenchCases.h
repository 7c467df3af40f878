#ifndef lumenSegmentBenchCases_h
#define lumenSegmentBenchCases_h

#include "lumenVoxelGrid.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lumen
{
/** One segmentation scored against its reference. */
struct SegmentBenchCase
{
  std::string Name;
  std::string Reference;          // what the reference is
  std::string Pipeline;           // the operations, in words
  std::vector<std::string> Notes; // grid checks, seeds, what the case had to say
  VoxelGrid Grid;
  std::vector<std::uint8_t> Segmentation;
  std::vector<std::uint8_t> ReferenceMask;
  double Seconds = 0.0; // the pipeline's time (loading and extraction excluded)
};

/** The phantom's vessels (labels 3 and 4) from its HU image. */
SegmentBenchCase PhantomVesselsCase();

/**
 * The phantom's vessels again, without seeds: vesselness, its response thresholded within the
 * vessels' HU range, the largest component.
 */
SegmentBenchCase PhantomVesselnessCase();

/** The vmtk aorta (level set < 0) from aorta.mha, extracted from the archive into `work`. */
SegmentBenchCase VmtkAortaCase(const std::string& dataDirectory, const std::string& work);

/** TotalSegmentator's aorta (label 52) from the DICOM series, extracted into `work`. */
SegmentBenchCase TotalSegAortaCase(const std::string& dataDirectory, const std::string& work);
}

#endif
