// Volume files through VTK's readers, with the geometry those readers drop restored.
#include "lumenError.h"
#include "lumenTestSupport.h"
#include "lumenVolumeFileReader.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>
#include <vtkXMLImageDataWriter.h>

#include <cmath>
#include <fstream>

namespace
{
// An 11 x 3 x 2 int16 ramp: voxel (i, j, k) holds 100 k + 20 j + i - 50. (vtkNrrdReader takes a
// first axis of 9 or fewer voxels for vector components, so x has 11.)
vtkSmartPointer<vtkImageData> Ramp()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(11, 3, 2);
  image->SetSpacing(0.5, 1.5, 2.5);
  image->SetOrigin(-10, 20, 300);
  image->AllocateScalars(VTK_SHORT, 1);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 11; ++i)
        *static_cast<short*>(image->GetScalarPointer(i, j, k)) =
          static_cast<short>(100 * k + 20 * j + i - 50);
  return image;
}

std::string Path(const std::string& name)
{
  return lumen::test::OutputDirectory() + "/" + name;
}

void WriteRaw(std::ofstream& out, vtkImageData* image)
{
  out.write(static_cast<const char*>(image->GetScalarPointer()),
    image->GetNumberOfPoints() * sizeof(short));
}

void ExpectRampVoxels(vtkImageData* image, double scale = 1.0, double shift = 0.0)
{
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], 11);
  ASSERT_EQ(dims[1], 3);
  ASSERT_EQ(dims[2], 2);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 11; ++i)
        EXPECT_DOUBLE_EQ(image->GetScalarComponentAsDouble(i, j, k, 0),
          (100 * k + 20 * j + i - 50) * scale + shift);
}

void ExpectDirection(vtkImageData* image, const double expected[9])
{
  vtkMatrix3x3* d = image->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(d->GetElement(r, c), expected[3 * r + c], 1e-9) << "row " << r << " col " << c;
}

std::string ErrorOf(const std::string& path)
{
  try
  {
    lumen::ReadVolumeFile(path);
  }
  catch (const lumen::Error& e)
  {
    return e.what();
  }
  return "";
}
}

TEST(VolumeFileReader, VTIKeepsVoxelsSpacingOriginAndDirection)
{
  auto ramp = Ramp();
  const double rotation[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 };
  ramp->SetDirectionMatrix(rotation);
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetFileName(Path("ramp.vti").c_str());
  writer->SetInputData(ramp);
  ASSERT_EQ(writer->Write(), 1);

  auto image = lumen::ReadVolumeFile(Path("ramp.vti"));
  ExpectRampVoxels(image);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[1], 1.5);
  EXPECT_DOUBLE_EQ(image->GetOrigin()[2], 300);
  ExpectDirection(image, rotation);
}

TEST(VolumeFileReader, MetaImageTransformMatrixBecomesTheDirection)
{
  auto ramp = Ramp();
  {
    std::ofstream out(Path("ramp.mha"), std::ios::binary);
    // Columns of the direction, as MetaImage stores them: i -> (0, 1, 0), j -> (-1, 0, 0).
    out << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
           "TransformMatrix = 0 1 0 -1 0 0 0 0 1\nOffset = -10 20 300\n"
           "ElementSpacing = 0.5 1.5 2.5\nDimSize = 11 3 2\nElementType = MET_SHORT\n"
           "ElementDataFile = LOCAL\n";
    WriteRaw(out, ramp);
  }
  auto image = lumen::ReadVolumeFile(Path("ramp.mha"));
  ExpectRampVoxels(image);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[2], 2.5);
  EXPECT_DOUBLE_EQ(image->GetOrigin()[0], -10);
  const double expected[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 };
  ExpectDirection(image, expected);
}

TEST(VolumeFileReader, NrrdSpaceDirectionsInRASBecomeLPS)
{
  auto ramp = Ramp();
  {
    std::ofstream out(Path("ramp.nrrd"), std::ios::binary);
    out << "NRRD0004\ntype: short\ndimension: 3\nspace: right-anterior-superior\n"
           "sizes: 11 3 2\nspace directions: (0,0.5,0) (-1.5,0,0) (0,0,2.5)\n"
           "kinds: domain domain domain\nendian: little\nencoding: raw\n"
           "space origin: (10,20,30)\n\n";
    WriteRaw(out, ramp);
  }
  auto image = lumen::ReadVolumeFile(Path("ramp.nrrd"));
  ExpectRampVoxels(image);
  EXPECT_NEAR(image->GetSpacing()[0], 0.5, 1e-12);
  EXPECT_NEAR(image->GetSpacing()[1], 1.5, 1e-12);
  EXPECT_NEAR(image->GetSpacing()[2], 2.5, 1e-12);
  // RAS (x, y) -> LPS (-x, -y): i -> (0, -1, 0), j -> (1, 0, 0).
  const double expected[9] = { 0, 1, 0, -1, 0, 0, 0, 0, 1 };
  ExpectDirection(image, expected);
  EXPECT_NEAR(image->GetOrigin()[0], -10, 1e-12);
  EXPECT_NEAR(image->GetOrigin()[1], -20, 1e-12);
  EXPECT_NEAR(image->GetOrigin()[2], 30, 1e-12);
}

TEST(VolumeFileReader, NiftiQFormInRASBecomesLPSAndScalingIsApplied)
{
  auto ramp = Ramp();
  ramp->SetOrigin(0, 0, 0);
  vtkNew<vtkMatrix4x4> qform; // identity rotation, translated
  qform->SetElement(0, 3, 5);
  qform->SetElement(1, 3, 6);
  qform->SetElement(2, 3, 7);
  vtkNew<vtkNIFTIImageWriter> writer;
  writer->SetFileName(Path("ramp.nii.gz").c_str());
  writer->SetInputData(ramp);
  writer->SetQFormMatrix(qform);
  writer->SetRescaleSlope(0.5);
  writer->SetRescaleIntercept(-3);
  writer->Write();

  auto image = lumen::ReadVolumeFile(Path("ramp.nii.gz"));
  EXPECT_EQ(image->GetScalarType(), VTK_FLOAT);
  ExpectRampVoxels(image, 0.5, -3);
  const double expected[9] = { -1, 0, 0, 0, -1, 0, 0, 0, 1 };
  ExpectDirection(image, expected);
  EXPECT_NEAR(image->GetOrigin()[0], -5, 1e-9);
  EXPECT_NEAR(image->GetOrigin()[1], -6, 1e-9);
  EXPECT_NEAR(image->GetOrigin()[2], 7, 1e-9);
}

TEST(VolumeFileReader, ErrorsNameTheFileAndTheProblem)
{
  EXPECT_NE(ErrorOf(Path("missing.vti")).find("missing.vti: no such file"), std::string::npos);
  EXPECT_NE(ErrorOf(Path("volume.xyz")).find("unknown volume format"), std::string::npos);

  {
    std::ofstream garbage(Path("garbage.vti"));
    garbage << "this is not XML image data\n";
  }
  const std::string corrupt = ErrorOf(Path("garbage.vti"));
  EXPECT_NE(corrupt.find("garbage.vti"), std::string::npos) << corrupt;
  EXPECT_EQ(corrupt.find('\n'), std::string::npos) << corrupt;

  {
    std::ofstream truncated(Path("truncated.mha"), std::ios::binary);
    truncated << "ObjectType = Image\nNDims = 3\nDimSize = 64 64 64\nElementType = MET_SHORT\n"
                 "ElementDataFile = LOCAL\n0123";
  }
  EXPECT_NE(ErrorOf(Path("truncated.mha")).find("truncated"), std::string::npos);

  {
    std::ofstream narrow(Path("narrow.nrrd"), std::ios::binary);
    narrow << "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 8 8\nencoding: raw\n"
              "endian: little\n\n";
    narrow << std::string(4 * 8 * 8 * 2, '\0');
  }
  EXPECT_NE(ErrorOf(Path("narrow.nrrd")).find("narrow.nrrd"), std::string::npos);

  auto rgb = vtkSmartPointer<vtkImageData>::New();
  rgb->SetDimensions(2, 2, 2);
  rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetFileName(Path("rgb.vti").c_str());
  writer->SetInputData(rgb);
  writer->Write();
  EXPECT_NE(ErrorOf(Path("rgb.vti")).find("3-component"), std::string::npos);
}

TEST(VolumeFileReader, RealAneurismVTI)
{
  const std::string file = lumen::test::DataFile("aneurism.vti");
  if (file.empty())
  {
    GTEST_SKIP() << "aneurism.vti not found in " << lumen::test::DataDirectory()
                 << " (set LUMEN_DATA_DIR)";
  }
  auto image = lumen::ReadVolumeFile(file);
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 256);
  EXPECT_EQ(dims[1], 256);
  EXPECT_EQ(dims[2], 256);
  EXPECT_EQ(image->GetScalarType(), VTK_UNSIGNED_CHAR);
}

TEST(VolumeFileReader, RealScaledNifti)
{
  const std::string file = lumen::test::DataFile("cta-brain-avm.nii.gz");
  if (file.empty())
  {
    GTEST_SKIP() << "cta-brain-avm.nii.gz not found in " << lumen::test::DataDirectory()
                 << " (set LUMEN_DATA_DIR)";
  }
  auto image = lumen::ReadVolumeFile(file);
  int dims[3];
  image->GetDimensions(dims);
  // MANIFEST.md: 256 x 242 x 154, 0.72 x 0.72 x 1.0 mm, uint8 with scale 2.21.
  EXPECT_EQ(dims[0], 256);
  EXPECT_EQ(dims[1], 242);
  EXPECT_EQ(dims[2], 154);
  EXPECT_NEAR(image->GetSpacing()[0], 0.72, 0.01);
  EXPECT_NEAR(image->GetSpacing()[2], 1.0, 0.01);
  EXPECT_EQ(image->GetScalarType(), VTK_FLOAT);
  double range[2];
  image->GetScalarRange(range);
  EXPECT_NEAR(range[1], 255 * 2.21, 255 * 0.05);
}
