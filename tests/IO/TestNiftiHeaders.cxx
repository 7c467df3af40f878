// NIfTI-1 and NIfTI-2 headers that VTK 9.1's vtkNIFTIImageReader crashes on, loops on or reads
// wrongly, written by the test; and slope 0, which the standard says means no scaling.
#include "lumenError.h"
#include "lumenVolumeFileReader.h"
#include "lumenVolumeFileWriters.h"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <cmath>

using lumen::test::Gzip;
using lumen::test::Int16Ramp;
using lumen::test::Nifti1;
using lumen::test::Nifti2;
using lumen::test::ReadError;
using lumen::test::VolumePath;
using lumen::test::WriteBytes;

TEST(NiftiHeaders, ValidFilesLoadBothVersions)
{
  Nifti1 one;
  const std::string path = VolumePath("ramp.nii");
  WriteBytes(path, one.Bytes() + Int16Ramp(24));
  auto image = lumen::ReadVolumeFile(path);
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0] * 100 + dims[1] * 10 + dims[2], 432);
  EXPECT_EQ(image->GetPointData()->GetScalars()->GetComponent(23, 0), 23);

  Nifti2 two;
  const std::string gz = VolumePath("ramp2.nii.gz");
  WriteBytes(gz, Gzip(two.Bytes() + Int16Ramp(24)));
  auto image2 = lumen::ReadVolumeFile(gz);
  EXPECT_EQ(image2->GetPointData()->GetScalars()->GetComponent(17, 0), 17);
}

TEST(NiftiHeaders, SlopeZeroMeansNoScaling)
{
  // VTK 9.1 gave an all-NaN volume (intercept / slope).
  Nifti1 h;
  h.Slope = 0;
  h.Intercept = 100;
  const std::string path = VolumePath("slope0.nii");
  WriteBytes(path, h.Bytes() + Int16Ramp(24));
  auto image = lumen::ReadVolumeFile(path);
  EXPECT_EQ(image->GetScalarType(), VTK_SHORT);
  for (int i = 0; i < 24; ++i)
    EXPECT_EQ(image->GetPointData()->GetScalars()->GetComponent(i, 0), i) << i;

  h.Slope = 2;
  h.Intercept = -1;
  const std::string scaled = VolumePath("slope2.nii");
  WriteBytes(scaled, h.Bytes() + Int16Ramp(24));
  auto scaledImage = lumen::ReadVolumeFile(scaled);
  EXPECT_FLOAT_EQ(scaledImage->GetPointData()->GetScalars()->GetComponent(5, 0), 9);
}

TEST(NiftiHeaders, CrashesAndHangsAreRefused)
{
  Nifti1 unknown;
  unknown.DataType = 1536; // FLOAT128: VTK 9.1 segfaulted on unknown datatypes
  const std::string u = VolumePath("unknown-datatype.nii");
  WriteBytes(u, unknown.Bytes() + std::string(24 * 16, '\0'));
  EXPECT_NE(ReadError(u).find("datatype 1536 is not supported"), std::string::npos);

  Nifti1 zero;
  zero.Dim[2] = 0;
  const std::string z = VolumePath("zero-dim.nii.gz");
  WriteBytes(z, Gzip(zero.Bytes()));
  EXPECT_NE(ReadError(z).find("dim[2] = 0"), std::string::npos);
  Nifti1 empty;
  empty.Dim[1] = empty.Dim[2] = empty.Dim[3] = 0; // the hang; dim[3] = 0 alone segfaulted
  const std::string e = VolumePath("zero-dims.nii.gz");
  WriteBytes(e, Gzip(empty.Bytes()));
  EXPECT_NE(ReadError(e).find("dim[1] = 0"), std::string::npos);

  Nifti1 none;
  none.Dim[0] = 0; // read as 1 x 1 x 1
  const std::string n = VolumePath("dim0.nii");
  WriteBytes(n, none.Bytes() + Int16Ramp(24));
  EXPECT_NE(ReadError(n).find("dim[0] = 0"), std::string::npos);

  Nifti1 rgb;
  rgb.DataType = 128;
  const std::string r = VolumePath("rgb.nii");
  WriteBytes(r, rgb.Bytes() + std::string(72, '\0'));
  EXPECT_NE(ReadError(r).find("3-component"), std::string::npos);

  Nifti1 offset;
  offset.VoxOffset = NAN;
  const std::string o = VolumePath("nan-offset.nii");
  WriteBytes(o, offset.Bytes() + Int16Ramp(24));
  EXPECT_NE(ReadError(o).find("vox_offset"), std::string::npos);

  const std::string junk = VolumePath("junk.nii");
  WriteBytes(junk, std::string(400, 'x'));
  EXPECT_NE(ReadError(junk).find("not a NIfTI-1 or NIfTI-2 header"), std::string::npos);
}

TEST(NiftiHeaders, DataSizeIsCheckedAndGzipIsCapped)
{
  lumen::test::ScopedMemoryLimit limit("1G");
  Nifti2 huge;
  huge.Dim[1] = huge.Dim[2] = huge.Dim[3] = 100000;
  const std::string h = VolumePath("huge.nii");
  WriteBytes(h, huge.Bytes());
  EXPECT_NE(ReadError(h).find("the header claims 1000000000000000 voxels"), std::string::npos);

  Nifti2 negative;
  negative.Dim[1] = -5;
  const std::string neg = VolumePath("negative.nii");
  WriteBytes(neg, negative.Bytes());
  EXPECT_NE(ReadError(neg).find("dim[1] = -5"), std::string::npos);

  Nifti1 shortData;
  const std::string s = VolumePath("short.nii");
  WriteBytes(s, shortData.Bytes() + Int16Ramp(10));
  EXPECT_NE(ReadError(s).find("truncated: 20 bytes of voxel data where the header promises 48"),
    std::string::npos);

  const std::string sgz = VolumePath("short.nii.gz");
  WriteBytes(sgz, Gzip(shortData.Bytes() + Int16Ramp(10)));
  EXPECT_NE(ReadError(sgz).find("ends after 372 of the 400 bytes"), std::string::npos);

  // A bomb: 4 x 3 x 2 voxels promised, 64 MiB of zeros in the stream.
  const std::string bomb = VolumePath("bomb.nii.gz");
  lumen::test::WriteGzipWithZeros(bomb, shortData.Bytes(), 64 << 20);
  EXPECT_NE(ReadError(bomb).find("decompresses to more than the 400 bytes"), std::string::npos);
}
