// Synthetic DICOM series written with GDCM, loaded voxel-exact with geometry within 1e-4 mm.
#include "lumenDICOMGeometry.h"
#include "lumenDICOMScanner.h"
#include "lumenDICOMSeriesLoader.h"
#include "lumenDICOMTestSupport.h"
#include "lumenVolumeFileReader.h"
#include "lumenVolumeFileWriter.h"

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace lumen;
using namespace lumen::test;

namespace
{
constexpr double Tolerance = 1e-4; // mm

std::array<double, 3> Add(std::array<double, 3> a, const std::array<double, 3>& b, double t)
{
  for (int i = 0; i < 3; ++i)
    a[i] += t * b[i];
  return a;
}

std::array<double, 3> Cross(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return { { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] } };
}

// An oblique orientation: the axial one turned 30 degrees about x, then 20 about z.
std::array<double, 6> Oblique()
{
  const double a = 30 * M_PI / 180, b = 20 * M_PI / 180;
  const std::array<double, 3> row{ { std::cos(b), std::sin(b), 0 } };
  const std::array<double, 3> column{ { -std::sin(b) * std::cos(a), std::cos(b) * std::cos(a),
    std::sin(a) } };
  return { { row[0], row[1], row[2], column[0], column[1], column[2] } };
}

void ExpectGeometry(vtkImageData* image, const std::array<double, 3>& origin,
  const std::array<double, 3>& spacing, const std::array<double, 9>& direction)
{
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_NEAR(image->GetOrigin()[i], origin[i], Tolerance) << "origin " << i;
    EXPECT_NEAR(image->GetSpacing()[i], spacing[i], Tolerance) << "spacing " << i;
  }
  for (int i = 0; i < 9; ++i)
    EXPECT_NEAR(image->GetDirectionMatrix()->GetData()[i], direction[i], 1e-6) << "direction " << i;
}

std::array<double, 9> DirectionOf(const std::array<double, 6>& iop)
{
  const std::array<double, 3> r{ { iop[0], iop[1], iop[2] } }, c{ { iop[3], iop[4], iop[5] } };
  const auto n = Cross(r, c);
  return { { r[0], c[0], n[0], r[1], c[1], n[1], r[2], c[2], n[2] } };
}

void ExpectSlices(const DICOMVolume& v, const SyntheticSeries& s, const std::vector<int>& slices)
{
  ASSERT_EQ(v.Image->GetDimensions()[2], static_cast<int>(slices.size()));
  for (size_t k = 0; k < slices.size(); ++k)
    EXPECT_EQ(CompareSlice(v.Image, static_cast<int>(k), s, slices[k]), "");
}
}

TEST(DICOMSynthetic, ShuffledFilesSortByPosition)
{
  SyntheticSeries s;
  s.Directory = FreshDirectory("shuffled");
  s.Positions.clear();
  for (int k = 0; k < 6; ++k)
    s.Positions.push_back({ { -10.5, 20.25, 100.0 + 2.5 * k } });
  s.WriteOrder = { 3, 0, 5, 1, 4, 2 };
  WriteSyntheticSeries(s);
  const DICOMSeries series = OnlySeries(s.Directory);
  EXPECT_EQ(series.NumberOfFiles, 6);
  EXPECT_EQ(series.Modality, "CT");
  EXPECT_EQ(series.PatientName, "Synthetic^Patient");
  const DICOMVolume v = LoadDICOMSeries(series);
  EXPECT_TRUE(v.Warnings.empty());
  EXPECT_EQ(v.Image->GetScalarType(), VTK_SHORT);
  ExpectSlices(v, s, { 0, 1, 2, 3, 4, 5 });
  ExpectGeometry(v.Image, { { -10.5, 20.25, 100.0 } }, { { 0.75, 0.5, 2.5 } },
    { { 1, 0, 0, 0, 1, 0, 0, 0, 1 } });
}

TEST(DICOMSynthetic, ObliqueOrientation)
{
  SyntheticSeries s;
  s.Directory = FreshDirectory("oblique");
  s.Orientation = Oblique();
  const auto direction = DirectionOf(s.Orientation);
  const std::array<double, 3> normal{ { direction[2], direction[5], direction[8] } };
  const std::array<double, 3> start{ { 12.0, -7.0, 33.0 } };
  s.Positions.clear();
  // Written from the top down: the loader must still go along the normal.
  for (int k = 0; k < 5; ++k)
    s.Positions.push_back(Add(start, normal, 1.5 * (4 - k)));
  WriteSyntheticSeries(s);
  const DICOMVolume v = LoadDICOMSeries(OnlySeries(s.Directory));
  ExpectSlices(v, s, { 4, 3, 2, 1, 0 });
  ExpectGeometry(v.Image, start, { { 0.75, 0.5, 1.5 } }, direction);
}

TEST(DICOMSynthetic, GantryTiltIsResampledOntoAnOrthogonalGrid)
{
  SyntheticSeries s;
  s.Directory = FreshDirectory("tilt");
  s.Positions.clear();
  // Each slice 2 mm up and one row (0.5 mm) along the column axis: a 14.04 degree shear.
  for (int k = 0; k < 4; ++k)
    s.Positions.push_back({ { 0.0, 0.5 * k, 2.0 * k } });
  WriteSyntheticSeries(s);
  const DICOMSeries series = OnlySeries(s.Directory);
  const DICOMStackGeometry g = AnalyzeDICOMStack(series);
  EXPECT_TRUE(g.Tilted);
  EXPECT_NEAR(g.TiltDegrees, std::atan2(1.5, 6.0) * 180 / M_PI, 1e-6);

  const DICOMVolume v = LoadDICOMSeries(series);
  EXPECT_TRUE(AnyContains(v.Warnings, "gantry tilt"));
  ASSERT_EQ(v.Image->GetDimensions()[0], s.Columns);
  ASSERT_EQ(v.Image->GetDimensions()[1], s.Rows + 3);
  ASSERT_EQ(v.Image->GetDimensions()[2], 4);
  ExpectGeometry(
    v.Image, { { 0, 0, 0 } }, { { 0.75, 0.5, 2.0 } }, { { 1, 0, 0, 0, 1, 0, 0, 0, 1 } });
  double range[2];
  v.Image->GetPointData()->GetScalars()->GetRange(range);
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < s.Rows + 3; ++j)
      for (int i = 0; i < s.Columns; ++i)
      {
        const int row = j - k; // slice k starts k rows further along y
        const double expected =
          row >= 0 && row < s.Rows ? ExpectedValue(s, k, SyntheticValue(s, k, i, row)) : range[0];
        ASSERT_EQ(Voxel(v.Image, i, j, k), expected) << i << " " << j << " " << k;
      }

  // Kept sheared: the stack as it is, with the third axis along the shear.
  DICOMLoadOptions keep;
  keep.ResampleTilt = false;
  const DICOMVolume sheared = LoadDICOMSeries(series, keep);
  EXPECT_TRUE(AnyContains(sheared.Warnings, "sheared grid kept"));
  ExpectSlices(sheared, s, { 0, 1, 2, 3 });
  const double length = std::sqrt(0.25 + 4.0);
  ExpectGeometry(sheared.Image, { { 0, 0, 0 } }, { { 0.75, 0.5, length } },
    { { 1, 0, 0, 0, 1, 0.5 / length, 0, 0, 2.0 / length } });
}

TEST(DICOMSynthetic, UnevenSpacingIsResampledOrKept)
{
  SyntheticSeries s;
  s.Directory = FreshDirectory("uneven");
  s.Positions.clear();
  for (double z : { 0.0, 1.0, 2.0, 4.0, 5.0, 8.0 })
    s.Positions.push_back({ { 0.0, 0.0, z } });
  WriteSyntheticSeries(s);
  const DICOMSeries series = OnlySeries(s.Directory);
  const DICOMVolume v = LoadDICOMSeries(series);
  EXPECT_TRUE(AnyContains(v.Warnings, "uneven slice spacing"));
  ASSERT_EQ(v.Image->GetDimensions()[2], 9);
  ExpectGeometry(
    v.Image, { { 0, 0, 0 } }, { { 0.75, 0.5, 1.0 } }, { { 1, 0, 0, 0, 1, 0, 0, 0, 1 } });
  // Planes on a slice are that slice; the others are linear between the two around them.
  const double at[9][3] = { { 0, 0, 0 }, { 1, 1, 0 }, { 2, 2, 0 }, { 2, 3, 0.5 }, { 3, 3, 0 },
    { 4, 4, 0 }, { 4, 5, 1.0 / 3 }, { 4, 5, 2.0 / 3 }, { 5, 5, 0 } };
  for (int k = 0; k < 9; ++k)
    for (int j = 0; j < s.Rows; ++j)
      for (int i = 0; i < s.Columns; ++i)
      {
        const int a = static_cast<int>(at[k][0]), b = static_cast<int>(at[k][1]);
        const double t = at[k][2];
        const double va = static_cast<double>(SyntheticValue(s, a, i, j));
        const double vb = static_cast<double>(SyntheticValue(s, b, i, j));
        ASSERT_EQ(Voxel(v.Image, i, j, k), std::round((1 - t) * va + t * vb)) << i << j << k;
      }

  DICOMLoadOptions keep;
  keep.UnevenSpacing = UnevenSpacingPolicy::Keep;
  const DICOMVolume kept = LoadDICOMSeries(series, keep);
  EXPECT_TRUE(AnyContains(kept.Warnings, "uneven spacing kept"));
  ExpectSlices(kept, s, { 0, 1, 2, 3, 4, 5 });
  EXPECT_NEAR(kept.Image->GetSpacing()[2], 8.0 / 5, Tolerance);
}

TEST(DICOMSynthetic, MissingSliceIsReportedAndFilled)
{
  SyntheticSeries s;
  s.Directory = FreshDirectory("missing");
  s.Positions.clear();
  for (double z : { 0.0, 3.0, 6.0, 12.0, 15.0 })
    s.Positions.push_back({ { 5.0, 5.0, z } });
  WriteSyntheticSeries(s);
  const DICOMSeries series = OnlySeries(s.Directory);
  const DICOMStackGeometry g = AnalyzeDICOMStack(series);
  EXPECT_EQ(g.MissingSlices, 1);
  const DICOMVolume v = LoadDICOMSeries(series);
  EXPECT_TRUE(AnyContains(v.Warnings, "missing slice"));
  ASSERT_EQ(v.Image->GetDimensions()[2], 6);
  EXPECT_NEAR(v.Image->GetSpacing()[2], 3.0, Tolerance);
  for (int k : { 0, 1, 2, 4, 5 })
    EXPECT_EQ(CompareSlice(v.Image, k, s, k < 3 ? k : k - 1), "") << k;
}

TEST(DICOMSynthetic, DuplicatePositionIsReportedAndDropped)
{
  SyntheticSeries s;
  s.Directory = FreshDirectory("duplicate");
  s.Positions = { { { 0, 0, 0 } }, { { 0, 0, 2 } }, { { 0, 0, 2 } }, { { 0, 0, 4 } } };
  WriteSyntheticSeries(s);
  const DICOMVolume v = LoadDICOMSeries(OnlySeries(s.Directory));
  EXPECT_TRUE(AnyContains(v.Warnings, "duplicate slice position"));
  // InstanceNumber breaks the tie: slice 1 (instance 2) is kept, slice 2 dropped.
  ExpectSlices(v, s, { 0, 1, 3 });
}

class DICOMTransferSyntax : public ::testing::TestWithParam<const char*>
{
};

TEST_P(DICOMTransferSyntax, DecodesLosslessly)
{
  for (const bool isSigned : { false, true })
  {
    SyntheticSeries s;
    s.Directory = FreshDirectory(std::string("ts-") + GetParam() + (isSigned ? "-s" : "-u"));
    s.TransferSyntax = GetParam();
    s.Columns = 40; // OpenJPEG's default resolution levels need more than a few pixels
    s.Rows = 33;
    s.BitsStored = 12;
    s.HighBit = 11;
    s.Signed = isSigned;
    WriteSyntheticSeries(s);
    const DICOMSeries series = OnlySeries(s.Directory);
    EXPECT_EQ(series.TransferSyntax, GetParam());
    const DICOMVolume v = LoadDICOMSeries(series);
    ExpectSlices(v, s, { 0, 1, 2 });
  }
}

INSTANTIATE_TEST_SUITE_P(Lossless, DICOMTransferSyntax,
  ::testing::Values("1.2.840.10008.1.2", "1.2.840.10008.1.2.2", "1.2.840.10008.1.2.5",
    "1.2.840.10008.1.2.4.57", "1.2.840.10008.1.2.4.70", "1.2.840.10008.1.2.4.80",
    "1.2.840.10008.1.2.4.90"),
  [](const ::testing::TestParamInfo<const char*>& param)
  {
    std::string name = param.param;
    for (char& c : name)
      if (c == '.')
        c = '_';
    return name;
  });

TEST(DICOMSynthetic, LossySyntaxesDecodeWithinTolerance)
{
  // 8-bit data for JPEG baseline; smooth data so that lossy coders stay close.
  for (const char* syntax :
    { "1.2.840.10008.1.2.4.50", "1.2.840.10008.1.2.4.81", "1.2.840.10008.1.2.4.91" })
  {
    SyntheticSeries s;
    s.Directory = FreshDirectory(std::string("lossy-") + syntax);
    s.TransferSyntax = syntax;
    s.BitsAllocated = 8;
    s.BitsStored = 8;
    s.HighBit = 7;
    s.Signed = false;
    s.Columns = 16;
    s.Rows = 16;
    WriteSyntheticSeries(s);
    const DICOMSeries series = OnlySeries(s.Directory);
    EXPECT_EQ(series.TransferSyntax, syntax);
    const DICOMVolume v = LoadDICOMSeries(series);
    ASSERT_EQ(v.Image->GetDimensions()[2], 3);
    double error = 0;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < s.Rows; ++j)
        for (int i = 0; i < s.Columns; ++i)
          error = std::max(error,
            std::abs(Voxel(v.Image, i, j, k) - static_cast<double>(SyntheticValue(s, k, i, j))));
    // The values are pseudo-random over 0..255, the worst case for a lossy coder: require only
    // that the decoded image is the written one, not noise or another slice.
    double mean = 0;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < s.Rows; ++j)
        for (int i = 0; i < s.Columns; ++i)
          mean +=
            std::abs(Voxel(v.Image, i, j, k) - static_cast<double>(SyntheticValue(s, k, i, j)));
    mean /= 3.0 * s.Rows * s.Columns;
    EXPECT_LT(mean, 20.0) << syntax << " max error " << error;
  }
}

TEST(DICOMSynthetic, EnhancedMultiFrameUsesPerFrameGroups)
{
  SyntheticSeries s;
  s.Directory = FreshDirectory("multiframe");
  s.MultiFrame = true;
  s.Orientation = Oblique();
  const auto direction = DirectionOf(s.Orientation);
  const std::array<double, 3> normal{ { direction[2], direction[5], direction[8] } };
  s.Positions.clear();
  for (int k = 0; k < 5; ++k)
    s.Positions.push_back(Add({ { 1, 2, 3 } }, normal, 1.25 * k));
  s.Slopes = { 1, 2, 1, 3, 1 };
  s.Intercepts = { -1024, -1000, 0, 5, -1 };
  s.WriteOrder = { 2, 4, 0, 3, 1 }; // frames out of position order
  WriteSyntheticSeries(s);
  const DICOMSeries series = OnlySeries(s.Directory);
  EXPECT_EQ(series.NumberOfFiles, 1);
  EXPECT_EQ(series.Frames.size(), 5u);
  const DICOMVolume v = LoadDICOMSeries(series);
  EXPECT_TRUE(v.Warnings.empty());
  EXPECT_EQ(v.Image->GetScalarType(), VTK_INT); // 3 * 32767 + 5 does not fit int16
  ExpectSlices(v, s, { 0, 1, 2, 3, 4 });
  ExpectGeometry(v.Image, { { 1, 2, 3 } }, { { 0.75, 0.5, 1.25 } }, direction);
}

TEST(DICOMSynthetic, EnhancedMRUsesPerFrameGroups)
{
  // Enhanced MR Image Storage: orientation and position per frame, no Pixel Value
  // Transformation (stored values are the output), unsigned 12-bit, frames shuffled.
  SyntheticSeries s;
  s.Directory = FreshDirectory("enhanced-mr");
  s.MultiFrame = true;
  s.Modality = "MR";
  s.ImageType = "ORIGINAL\\PRIMARY\\M\\NONE";
  s.BitsStored = 12;
  s.HighBit = 11;
  s.Signed = false;
  s.Columns = 6;
  s.Rows = 9;
  s.RowSpacing = 0.9;
  s.ColumnSpacing = 1.1;
  s.Orientation = Oblique();
  const auto direction = DirectionOf(s.Orientation);
  const std::array<double, 3> normal{ { direction[2], direction[5], direction[8] } };
  s.Positions.clear();
  for (int k = 0; k < 6; ++k)
    s.Positions.push_back(Add({ { -40.5, 12.25, 7 } }, normal, 3.3 * k));
  s.WriteOrder = { 4, 1, 5, 0, 3, 2 };
  WriteSyntheticSeries(s);
  const DICOMSeries series = OnlySeries(s.Directory);
  EXPECT_EQ(series.Modality, "MR");
  EXPECT_NE(series.SOPClass.find("Enhanced MR"), std::string::npos) << series.SOPClass;
  EXPECT_EQ(series.NumberOfFiles, 1);
  EXPECT_EQ(series.Frames.size(), 6u);
  const DICOMVolume v = LoadDICOMSeries(series);
  EXPECT_TRUE(v.Warnings.empty());
  EXPECT_EQ(v.Image->GetScalarType(), VTK_UNSIGNED_SHORT);
  ExpectSlices(v, s, { 0, 1, 2, 3, 4, 5 });
  ExpectGeometry(v.Image, { { -40.5, 12.25, 7 } }, { { 1.1, 0.9, 3.3 } }, direction);
}

TEST(DICOMSynthetic, Monochrome1IsInverted)
{
  SyntheticSeries s;
  s.Directory = FreshDirectory("monochrome1");
  s.Photometric = "MONOCHROME1";
  s.BitsStored = 12;
  s.HighBit = 11;
  s.Signed = false;
  s.WindowCenter = 1000;
  s.WindowWidth = 400;
  WriteSyntheticSeries(s);
  const DICOMVolume v = LoadDICOMSeries(OnlySeries(s.Directory));
  ExpectSlices(v, s, { 0, 1, 2 });
  EXPECT_EQ(Voxel(v.Image, 0, 0, 0), 4095.0 - static_cast<double>(SyntheticValue(s, 0, 0, 0)));
  ASSERT_TRUE(v.HasWindow);
  EXPECT_DOUBLE_EQ(v.WindowCenter, 4095 - 1000);
  EXPECT_DOUBLE_EQ(v.WindowWidth, 400);
}

TEST(DICOMSynthetic, Signed12BitIsMaskedAndSignExtended)
{
  {
    SyntheticSeries s;
    s.Directory = FreshDirectory("signed12");
    s.BitsStored = 12;
    s.HighBit = 11;
    s.Signed = true;
    s.JunkHighBits = true;
    WriteSyntheticSeries(s);
    const DICOMVolume v = LoadDICOMSeries(OnlySeries(s.Directory));
    ExpectSlices(v, s, { 0, 1, 2 });
    double range[2];
    v.Image->GetPointData()->GetScalars()->GetRange(range);
    EXPECT_GE(range[0], -2048);
    EXPECT_LE(range[1], 2047);
    EXPECT_LT(range[0], 0); // negative values exist, so the sign extension was exercised
  }
}

TEST(DICOMSynthetic, BitDepths)
{
  for (const int bits : { 8, 16, 32 })
    for (const bool isSigned : { false, true })
    {
      SyntheticSeries s;
      s.Directory = FreshDirectory("bits-" + std::to_string(bits) + (isSigned ? "s" : "u"));
      s.BitsAllocated = s.BitsStored = bits;
      s.HighBit = bits - 1;
      s.Signed = isSigned;
      WriteSyntheticSeries(s);
      const DICOMVolume v = LoadDICOMSeries(OnlySeries(s.Directory));
      EXPECT_EQ(v.Image->GetScalarSize(), bits / 8);
      ExpectSlices(v, s, { 0, 1, 2 });
    }
}

TEST(DICOMSynthetic, NonIntegralRescaleGivesFloat)
{
  SyntheticSeries s;
  s.Directory = FreshDirectory("rescale");
  s.Slopes = { 0.5, 0.5, 0.25 };
  s.Intercepts = { -10.25, -10.25, 3.5 };
  WriteSyntheticSeries(s);
  const DICOMVolume v = LoadDICOMSeries(OnlySeries(s.Directory));
  EXPECT_EQ(v.Image->GetScalarType(), VTK_FLOAT);
  ExpectSlices(v, s, { 0, 1, 2 });
}

TEST(DICOMSynthetic, IntegralRescaleStaysInteger)
{
  SyntheticSeries s;
  s.Directory = FreshDirectory("rescale-int");
  s.BitsStored = 12;
  s.HighBit = 11;
  s.Signed = false;
  s.Intercepts = { -1024, -1024, -1024 };
  WriteSyntheticSeries(s);
  const DICOMVolume v = LoadDICOMSeries(OnlySeries(s.Directory));
  EXPECT_EQ(v.Image->GetScalarType(), VTK_SHORT);
  ExpectSlices(v, s, { 0, 1, 2 });
}

TEST(DICOMSynthetic, EmptyUIDsStillGroupAndLoad)
{
  const std::string dir = FreshDirectory("empty-uids");
  SyntheticSeries a;
  a.Directory = dir;
  a.EmptyUIDs = true;
  a.Prefix = "a";
  a.SeriesNumber = 3;
  a.Description = "first";
  SyntheticSeries b = a;
  b.Prefix = "b";
  b.SeriesNumber = 4;
  b.Description = "second";
  b.ValueSeed = 1;
  WriteSyntheticSeries(a);
  WriteSyntheticSeries(b);
  const DICOMScanResult scan = ScanDICOM(dir);
  ASSERT_EQ(scan.Series.size(), 2u);
  EXPECT_EQ(scan.Series[0].SeriesUID, "");
  EXPECT_EQ(scan.Series[0].SeriesDescription, "first");
  EXPECT_EQ(scan.Series[1].SeriesDescription, "second");
  ExpectSlices(LoadDICOMSeries(scan.Series[0]), a, { 0, 1, 2 });
  ExpectSlices(LoadDICOMSeries(scan.Series[1]), b, { 0, 1, 2 });
  EXPECT_EQ(&SelectDICOMSeries(scan, "1", dir), &scan.Series[1]);
}

TEST(DICOMSynthetic, MixedFolderIsSplitAndNonImagesAreSkipped)
{
  const std::string dir = FreshDirectory("mixed");
  SyntheticSeries axial;
  axial.Directory = dir + "/sub/deeper";
  axial.Prefix = "ax";
  axial.SeriesUID = NewUID();
  axial.SeriesNumber = 2;
  SyntheticSeries oblique = axial; // the same UID, another orientation: a second volume
  oblique.Prefix = "ob";
  oblique.Orientation = Oblique();
  oblique.ValueSeed = 2;
  SyntheticSeries localizer = axial; // the same UID again, a localizer
  localizer.Directory = dir;
  localizer.Prefix = "loc";
  localizer.ImageType = "ORIGINAL\\PRIMARY\\LOCALIZER";
  localizer.Positions = { { { 0, 0, 50 } } };
  SyntheticSeries other; // another series
  other.Directory = dir;
  other.Prefix = "other";
  other.SeriesNumber = 7;
  other.Columns = 9;
  WriteSyntheticSeries(axial);
  WriteSyntheticSeries(oblique);
  WriteSyntheticSeries(localizer);
  WriteSyntheticSeries(other);
  WriteStructuredReport(dir + "/report.dcm");
  std::ofstream(dir + "/notes.txt") << "not a DICOM file\n";

  const DICOMScanResult scan = ScanDICOM(dir);
  ASSERT_EQ(scan.Series.size(), 4u);
  int split = 0;
  for (const auto& series : scan.Series)
  {
    split += AnyContains(series.Notes, "split from a series");
    if (series.SeriesNumber == "7")
    {
      EXPECT_EQ(series.Columns, 9);
      ExpectSlices(LoadDICOMSeries(series), other, { 0, 1, 2 });
    }
  }
  EXPECT_EQ(split, 3);
  ASSERT_EQ(scan.Skipped.size(), 2u);
  for (const auto& skipped : scan.Skipped)
  {
    if (skipped.File.find("notes.txt") != std::string::npos)
      EXPECT_NE(skipped.Reason.find("not a DICOM file"), std::string::npos) << skipped.Reason;
    else
      EXPECT_NE(skipped.Reason.find("not an image"), std::string::npos) << skipped.Reason;
  }
  EXPECT_THROW(SelectDICOMSeries(scan, "", dir), Error);
  EXPECT_THROW(SelectDICOMSeries(scan, "9", dir), Error);
}

TEST(DICOMSynthetic, NonDICOMFileAloneIsAClearError)
{
  const std::string dir = FreshDirectory("nondicom");
  std::ofstream(dir + "/image.png") << "\x89PNG\r\n\x1a\n not really";
  const DICOMScanResult scan = ScanDICOM(dir);
  EXPECT_TRUE(scan.Series.empty());
  ASSERT_EQ(scan.Skipped.size(), 1u);
  try
  {
    SelectDICOMSeries(scan, "", dir);
    FAIL();
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("not a DICOM file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ScanDICOM(dir + "/absent"), Error);
}

TEST(DICOMSynthetic, ProgressAndCancel)
{
  SyntheticSeries s;
  s.Directory = FreshDirectory("progress");
  s.Positions.clear();
  for (int k = 0; k < 20; ++k)
    s.Positions.push_back({ { 0, 0, 1.0 * k } });
  WriteSyntheticSeries(s);
  const DICOMSeries series = OnlySeries(s.Directory);
  std::vector<double> seen;
  LoadDICOMSeries(series, {},
    [&](double f)
    {
      seen.push_back(f);
      return true;
    });
  ASSERT_FALSE(seen.empty());
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_THROW(LoadDICOMSeries(series, {}, [](double) { return false; }), Cancelled);
}

TEST(DICOMSynthetic, ThreadCountDoesNotChangeTheVolume)
{
  SyntheticSeries s;
  s.Directory = FreshDirectory("threads");
  s.Positions.clear();
  for (int k = 0; k < 9; ++k)
    s.Positions.push_back({ { 0, 0, 0.7 * k } });
  WriteSyntheticSeries(s);
  const DICOMSeries series = OnlySeries(s.Directory);
  DICOMLoadOptions one, four;
  one.Threads = 1;
  four.Threads = 4;
  const DICOMVolume a = LoadDICOMSeries(series, one);
  const DICOMVolume b = LoadDICOMSeries(series, four);
  ExpectSlices(a, s, { 0, 1, 2, 3, 4, 5, 6, 7, 8 });
  ExpectSlices(b, s, { 0, 1, 2, 3, 4, 5, 6, 7, 8 });
}

TEST(DICOMSynthetic, ConvertedFilesKeepVoxelsAndGeometry)
{
  SyntheticSeries s;
  s.Directory = FreshDirectory("convert");
  s.Orientation = Oblique();
  const auto direction = DirectionOf(s.Orientation);
  const std::array<double, 3> normal{ { direction[2], direction[5], direction[8] } };
  s.Positions.clear();
  for (int k = 0; k < 3; ++k)
    s.Positions.push_back(Add({ { -3, 4, 5 } }, normal, 2.0 * k));
  WriteSyntheticSeries(s);
  const DICOMVolume v = LoadDICOMSeries(OnlySeries(s.Directory));
  for (const char* ext : { ".mha", ".vti" })
  {
    const std::string out = s.Directory + "/volume" + ext;
    WriteVolumeFile(v.Image, out);
    auto back = ReadVolumeFile(out);
    EXPECT_EQ(back->GetScalarType(), v.Image->GetScalarType()) << ext;
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(CompareSlice(back, k, s, k), "") << ext;
    ExpectGeometry(back, { { -3, 4, 5 } }, { { 0.75, 0.5, 2.0 } }, direction);
  }
  EXPECT_THROW(WriteVolumeFile(v.Image, s.Directory + "/volume.png"), Error);
}

// The geometry policy's rule in DICOM (docs/geometry-policy.md): a PixelSpacing that is written
// but is not two positive sizes (zero, negative) is refused in one line naming the file, as a
// volume file's zero spacing is; it is not taken for a missing one (1 mm assumed).
TEST(DICOMSynthetic, NonPositivePixelSpacingIsRefused)
{
  for (const double rowSpacing : { 0.0, -0.5 })
  {
    SyntheticSeries s;
    s.Directory = FreshDirectory(rowSpacing == 0 ? "zero-pixel-spacing" : "negative-pixel-spacing");
    s.RowSpacing = rowSpacing;
    WriteSyntheticSeries(s);
    try
    {
      LoadDICOMSeries(OnlySeries(s.Directory));
      FAIL() << "PixelSpacing row " << rowSpacing << " was accepted";
    }
    catch (const Error& e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find("PixelSpacing"), std::string::npos) << what;
      EXPECT_NE(what.find("is not two positive sizes"), std::string::npos) << what;
      EXPECT_NE(what.find(".dcm"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}
