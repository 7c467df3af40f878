// Label map files, the type and grid checks, and nearest-label resampling.
#include "lumenTestSupport.h"

#include "lumenError.h"
#include "lumenLabelMap.h"
#include "lumenVolumeFileWriter.h"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <fstream>
#include <functional>

namespace
{
vtkSmartPointer<vtkImageData> Grid(int type, const int dims[3], const double spacing[3],
  const double origin[3], double angle, const std::function<double(int, int, int)>& value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->SetOrigin(origin[0], origin[1], origin[2]);
  vtkNew<vtkMatrix3x3> d;
  d->SetElement(0, 0, std::cos(angle));
  d->SetElement(0, 1, -std::sin(angle));
  d->SetElement(1, 0, std::sin(angle));
  d->SetElement(1, 1, std::cos(angle));
  image->SetDirectionMatrix(d);
  image->AllocateScalars(type, 1);
  vtkIdType n = 0;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        image->GetPointData()->GetScalars()->SetComponent(n++, 0, value(i, j, k));
  return image;
}

const int Dims[3] = { 12, 10, 7 };
const double Spacing[3] = { 0.7, 0.8, 1.25 };
const double Origin[3] = { -40.5, 12.25, 300.0 };
const double Angle = 0.3;

vtkSmartPointer<vtkImageData> Image()
{
  return Grid(VTK_SHORT, Dims, Spacing, Origin, Angle, [](int i, int, int) { return 10.0 * i; });
}

double LabelValue(int i, int j, int k)
{
  return (i * 7 + j * 3 + k) % 5;
}

std::string Path(const std::string& suffix)
{
  const std::string dir = lumen::test::OutputDirectory() + "/" + lumen::test::CurrentTestName();
  vtksys::SystemTools::MakeDirectory(dir);
  return dir + "/labels" + suffix;
}

std::string ErrorOf(const std::function<void()>& f)
{
  try
  {
    f();
  }
  catch (const lumen::Error& e)
  {
    return e.what();
  }
  return "";
}

void ExpectSameLabels(vtkImageData* a, vtkImageData* b)
{
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    ASSERT_EQ(a->GetPointData()->GetScalars()->GetComponent(i, 0),
      b->GetPointData()->GetScalars()->GetComponent(i, 0))
      << "voxel " << i;
  }
}
}

// Written and read back with the geometry (a rotated direction, an off-centre origin): the same
// labels on the same grid, in each format, for uint8 and uint16 labels.
TEST(LabelMapFile, RoundTripsInEachFormat)
{
  auto image = Image();
  for (int type : { VTK_UNSIGNED_CHAR, VTK_UNSIGNED_SHORT })
  {
    auto labels = Grid(type, Dims, Spacing, Origin, Angle,
      [&](int i, int j, int k)
      { return LabelValue(i, j, k) + (type == VTK_UNSIGNED_SHORT ? 60000.0 : 0.0); });
    for (const char* suffix : { ".mha", ".nii", ".nii.gz" })
    {
      const std::string path = Path(std::to_string(type) + suffix);
      lumen::WriteLabelMap(labels, path);
      vtkSmartPointer<vtkImageData> read;
      ASSERT_NO_THROW(read = lumen::ReadLabelMap(path, image)) << path;
      EXPECT_EQ(read->GetScalarType(), type) << path;
      EXPECT_EQ(lumen::CompareGrids(read, image), "") << path;
      ExpectSameLabels(read, labels);
    }
  }
}

// Integer label files of other types are converted; floats, negative or too large labels and
// several components are errors.
TEST(LabelMapFile, ChecksTheVoxelType)
{
  auto image = Image();
  auto shorts = Grid(VTK_SHORT, Dims, Spacing, Origin, Angle, LabelValue);
  auto prepared = lumen::PrepareLabelMap(shorts, image, {}, "shorts");
  EXPECT_EQ(prepared->GetScalarType(), VTK_UNSIGNED_CHAR);
  ExpectSameLabels(prepared, shorts);
  auto wide =
    Grid(VTK_INT, Dims, Spacing, Origin, Angle, [](int i, int, int) { return 300.0 * i; });
  EXPECT_EQ(lumen::PrepareLabelMap(wide, image, {}, "ints")->GetScalarType(), VTK_UNSIGNED_SHORT);

  auto floats = Grid(VTK_FLOAT, Dims, Spacing, Origin, Angle, LabelValue);
  const std::string path = Path(".mha");
  lumen::WriteVolumeFile(floats, path);
  EXPECT_NE(ErrorOf([&] { lumen::ReadLabelMap(path, image); })
              .find(path + ": voxels are float; labels must be integers"),
    std::string::npos);
  auto negative = Grid(VTK_SHORT, Dims, Spacing, Origin, Angle, [](int i, int, int) { return -i; });
  EXPECT_NE(ErrorOf([&] { lumen::PrepareLabelMap(negative, image, {}, "neg"); })
              .find("labels span [-11, 0]; they must lie in 0..65535"),
    std::string::npos);
  auto huge = Grid(VTK_INT, Dims, Spacing, Origin, Angle, [](int, int, int) { return 70000.0; });
  EXPECT_NE(ErrorOf([&] { lumen::PrepareLabelMap(huge, image, {}, "huge"); }).find("0..65535"),
    std::string::npos);
  vtkNew<vtkImageData> rgb;
  rgb->SetDimensions(Dims[0], Dims[1], Dims[2]);
  rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  EXPECT_NE(ErrorOf([&] { lumen::PrepareLabelMap(rgb, image, {}, "rgb"); }).find("3 components"),
    std::string::npos);
}

TEST(LabelMapFile, MissingAndCorruptFilesAreErrors)
{
  auto image = Image();
  EXPECT_NE(ErrorOf([&] { lumen::ReadLabelMap("/nonexistent/labels.nrrd", image); })
              .find("/nonexistent/labels.nrrd: no such file"),
    std::string::npos);
  const std::string corrupt = Path(".nrrd");
  std::ofstream(corrupt) << "NRRD0004\ntype: what\ndimension: 3\n\ngarbage";
  const std::string e = ErrorOf([&] { lumen::ReadLabelMap(corrupt, image); });
  EXPECT_NE(e.find(corrupt), std::string::npos) << e;
  const std::string truncated = Path(".mha");
  std::ofstream(truncated) << "ObjectType = Image\nNDims = 3\nDimSize = 12 10 7\n"
                              "ElementType = MET_UCHAR\nElementDataFile = LOCAL\nxx";
  const std::string t = ErrorOf([&] { lumen::ReadLabelMap(truncated, image); });
  EXPECT_NE(t.find(truncated), std::string::npos) << t;
  EXPECT_NE(
    ErrorOf([&] { lumen::WriteLabelMap(image, Path("-short.mha")); }).find("uint8 or uint16"),
    std::string::npos);
}

// A grid that differs is an error naming what differs, unless resampling is asked for.
TEST(LabelMapFile, MismatchedGridsAreNamed)
{
  auto image = Image();
  const int otherDims[3] = { 12, 10, 8 };
  const double otherSpacing[3] = { 0.7, 0.9, 1.25 };
  const double otherOrigin[3] = { -40.5, 12.25, 301.0 };
  struct Case
  {
    vtkSmartPointer<vtkImageData> Labels;
    const char* Expected;
  } cases[] = {
    { Grid(VTK_UNSIGNED_CHAR, otherDims, Spacing, Origin, Angle, LabelValue),
      "dimensions 12x10x8 vs the image's 12x10x7" },
    { Grid(VTK_UNSIGNED_CHAR, Dims, otherSpacing, Origin, Angle, LabelValue),
      "spacing 0.7,0.9,1.25 vs 0.7,0.8,1.25" },
    { Grid(VTK_UNSIGNED_CHAR, Dims, Spacing, otherOrigin, Angle, LabelValue), "origin" },
    { Grid(VTK_UNSIGNED_CHAR, Dims, Spacing, Origin, 0.0, LabelValue), "direction" },
  };
  for (const auto& c : cases)
  {
    const std::string e = ErrorOf([&] { lumen::PrepareLabelMap(c.Labels, image, {}, "L"); });
    EXPECT_NE(e.find("label map L: its grid differs from the image's"), std::string::npos) << e;
    EXPECT_NE(e.find(c.Expected), std::string::npos) << e;
  }
  // Within the tolerances: the same grid.
  const double nearOrigin[3] = { -40.5 + 1e-5, 12.25, 300.0 };
  EXPECT_EQ(lumen::CompareGrids(
              Grid(VTK_UNSIGNED_CHAR, Dims, Spacing, nearOrigin, Angle, LabelValue), image),
    "");
}

// Nearest-label resampling: a label map at three times the spacing, on the same origin and
// direction, gives each image voxel the label of the coarse voxel nearest its centre; voxels
// outside the label map get 0.
TEST(LabelMapFile, ResamplesByNearestLabel)
{
  auto image = Image();
  const int coarseDims[3] = { 4, 3, 3 };
  const double coarseSpacing[3] = { 3 * Spacing[0], 3 * Spacing[1], 3 * Spacing[2] };
  auto coarse = Grid(VTK_UNSIGNED_CHAR, coarseDims, coarseSpacing, Origin, Angle,
    [](int i, int j, int k) { return 1 + i + 5 * j + 25 * k; });
  lumen::LabelMapOptions options;
  options.Resample = true;
  auto fine = lumen::PrepareLabelMap(coarse, image, options, "coarse");
  EXPECT_EQ(lumen::CompareGrids(fine, image), "");
  EXPECT_EQ(fine->GetScalarType(), VTK_UNSIGNED_CHAR);
  for (int k = 0; k < Dims[2]; ++k)
  {
    for (int j = 0; j < Dims[1]; ++j)
    {
      for (int i = 0; i < Dims[0]; ++i)
      {
        // Fine index i lies at coarse i/3: nearest (i + 1)/3, never a tie.
        const int ci = (i + 1) / 3, cj = (j + 1) / 3, ck = (k + 1) / 3;
        const bool inside = ci < coarseDims[0] && cj < coarseDims[1] && ck < coarseDims[2];
        const double expected = inside ? 1 + ci + 5 * cj + 25 * ck : 0.0;
        ASSERT_EQ(fine->GetScalarComponentAsDouble(i, j, k, 0), expected)
          << i << "," << j << "," << k;
      }
    }
  }
}

// The reader's errors become the label map's: "label map PATH: reason", so that a bad label file
// is not taken for a bad volume.
TEST(LabelMapFile, ReaderErrorsNameTheLabelMap)
{
  auto image = Image();
  const std::string missing = "/nonexistent/labels.nrrd";
  const std::string m = ErrorOf([&] { lumen::ReadLabelMap(missing, image); });
  EXPECT_EQ(m.rfind("label map " + missing + ": ", 0), 0u) << m;
  const std::string corrupt = Path("-corrupt.nrrd");
  std::ofstream(corrupt) << "NRRD0004\ntype: what\ndimension: 3\n\ngarbage";
  const std::string c = ErrorOf([&] { lumen::ReadLabelMap(corrupt, image); });
  EXPECT_EQ(c.rfind("label map " + corrupt + ": ", 0), 0u) << c;
  EXPECT_EQ(c.find(corrupt + ": " + corrupt), std::string::npos) << "named once: " << c;
  EXPECT_EQ(c.find('\n'), std::string::npos) << c;
}
