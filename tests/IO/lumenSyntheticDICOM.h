#ifndef lumenSyntheticDICOM_h
#define lumenSyntheticDICOM_h

// DICOM series written by the tests with GDCM: every edge case is generated, none collected.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace lumen
{
namespace test
{
struct SyntheticSeries
{
  std::string Directory;
  std::string Prefix = "slice"; // file names: <Prefix><write index>.dcm
  int Columns = 7;
  int Rows = 5;
  std::vector<std::array<double, 3>> Positions{ { { 0, 0, 0 } }, { { 0, 0, 2 } }, { { 0, 0, 4 } } };
  std::array<double, 6> Orientation{ { 1, 0, 0, 0, 1, 0 } };
  double RowSpacing = 0.5;     // PixelSpacing[0], between rows (y)
  double ColumnSpacing = 0.75; // PixelSpacing[1], between columns (x)
  int BitsAllocated = 16;
  int BitsStored = 16;
  int HighBit = 15;
  bool Signed = true;
  bool JunkHighBits = false; // set the bits above HighBit (they must be ignored)
  std::string Photometric = "MONOCHROME2";
  std::vector<double> Slopes;     // per slice; empty: 1
  std::vector<double> Intercepts; // per slice; empty: 0
  std::string TransferSyntax = "1.2.840.10008.1.2.1";
  std::string SeriesUID; // empty: generated
  std::string StudyUID;  // empty: generated
  std::string FrameOfReferenceUID = "1.2.826.0.1.3680043.2.1125.1.42";
  bool EmptyUIDs = false; // Study, Series and SOP Instance UIDs written empty
  // One enhanced file, geometry in functional groups: Enhanced CT, or Enhanced MR when
  // Modality is "MR" (orientation per frame, no rescale unless Slopes or Intercepts are given).
  bool MultiFrame = false;
  std::string ImageType = "ORIGINAL\\PRIMARY\\AXIAL";
  std::string Modality = "CT";
  int SeriesNumber = 1;
  std::string Description = "synthetic";
  std::vector<int> WriteOrder; // slice written k-th; empty: 0, 1, 2, ...
  double WindowCenter = 0;
  double WindowWidth = 0; // 0: not written
  int ValueSeed = 0;
};

/** The stored value (within BitsStored, signed or not) of slice k at column i, row j. */
std::int64_t SyntheticValue(const SyntheticSeries& s, int k, int i, int j);

/** Writes the series; returns the files in write order. Throws std::runtime_error on failure. */
std::vector<std::string> WriteSyntheticSeries(const SyntheticSeries& s);

/** A DICOM object that is not an image (a Basic Text SR), for the skipped-file list. */
void WriteStructuredReport(const std::string& path);

/** A new, unique DICOM UID. */
std::string NewUID();
}
}

#endif
