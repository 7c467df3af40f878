// The real data of LUMEN_DATA_DIR (MANIFEST.md): values against GDCM's command-line tools
// (gdcmconv --raw, then gdcmraw), geometry against the facts MANIFEST.md lists.
#include "lumenDICOMGeometry.h"
#include "lumenDICOMScanner.h"
#include "lumenDICOMSeriesLoader.h"
#include "lumenDICOMTestSupport.h"
#include "lumenTestSupport.h"

#include <gdcmAttribute.h>
#include <gdcmReader.h>
#include <gdcmWriter.h>
#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include <unistd.h>

using namespace lumen;
using namespace lumen::test;
namespace fs = std::filesystem;

namespace
{
// Extracts a data archive into the build tree once; "" when the archive is absent.
std::string Extracted(const std::string& archive)
{
  const std::string source = DataFile(archive);
  if (source.empty())
    return "";
  const std::string dir = OutputDirectory() + "/data/" + archive;
  if (!fs::exists(dir + "/.extracted"))
  {
    // Extracted beside it and renamed into place: tests of this executable run in parallel
    // processes, and the first rename wins; a later one finds the folder there.
    const std::string scratch = dir + ".part-" + std::to_string(::getpid());
    fs::remove_all(scratch);
    fs::create_directories(scratch);
    const std::string command =
      "cd '" + scratch + "' && '" LUMEN_CMAKE_COMMAND "' -E tar xf '" + source + "'";
    if (std::system(command.c_str()) != 0)
    {
      fs::remove_all(scratch);
      return "";
    }
    std::ofstream(scratch + "/.extracted") << "ok\n";
    std::error_code error;
    fs::rename(scratch, dir, error);
    if (error && !fs::exists(dir + "/.extracted"))
    {
      // A folder left half-extracted by an interrupted run.
      fs::remove_all(dir);
      fs::rename(scratch, dir, error);
    }
    if (error)
    {
      fs::remove_all(scratch);
    }
    if (!fs::exists(dir + "/.extracted"))
    {
      return "";
    }
  }
  return dir;
}

#define REQUIRE_DATA(var, archive)                                                                 \
  const std::string var = Extracted(archive);                                                      \
  if (var.empty())                                                                                 \
  GTEST_SKIP() << archive << " is not in " << DataDirectory()

bool HaveTools()
{
  return std::system("gdcmconv --version > /dev/null 2>&1") == 0 &&
    std::system("gdcmraw --version > /dev/null 2>&1") == 0;
}

std::string Attribute(const gdcm::DataSet& ds, uint16_t g, uint16_t e)
{
  const gdcm::Tag t(g, e);
  if (!ds.FindDataElement(t) || ds.GetDataElement(t).IsEmpty())
    return "";
  const gdcm::ByteValue* bv = ds.GetDataElement(t).GetByteValue();
  return bv ? std::string(bv->GetPointer(), bv->GetLength()) : "";
}

// Every frame's values, decoded by GDCM's tools and rescaled here from the header's attributes.
// gdcmconv refuses to write objects with an empty SOP Instance UID (the abdominal CT): a copy
// with the UIDs filled in goes to the tools instead; the pixel data is untouched.
std::string WithInstanceUIDs(const std::string& file, const std::string& copy)
{
  gdcm::Reader reader;
  reader.SetFileName(file.c_str());
  if (!reader.Read())
    return file;
  gdcm::File& f = reader.GetFile();
  const std::string uid = NewUID();
  bool changed = false;
  for (gdcm::DataSet* ds : std::vector<gdcm::DataSet*>{ &f.GetDataSet(), &f.GetHeader() })
    for (const gdcm::Tag& t : { gdcm::Tag(0x0008, 0x0018), gdcm::Tag(0x0002, 0x0003),
           gdcm::Tag(0x0020, 0x000d), gdcm::Tag(0x0020, 0x000e) })
      if (ds->FindDataElement(t) && ds->GetDataElement(t).IsEmpty())
      {
        gdcm::DataElement de(t);
        de.SetVR(gdcm::VR::UI);
        de.SetByteValue(uid.c_str(), static_cast<uint32_t>(uid.size() + uid.size() % 2));
        ds->Replace(de);
        changed = true;
      }
  const gdcm::Tag sopClass(0x0008, 0x0016), mediaClass(0x0002, 0x0002);
  if (f.GetDataSet().FindDataElement(sopClass) &&
    f.GetDataSet().GetDataElement(sopClass).IsEmpty() && f.GetHeader().FindDataElement(mediaClass))
  {
    gdcm::DataElement de = f.GetHeader().GetDataElement(mediaClass);
    de.SetTag(sopClass);
    f.GetDataSet().Replace(de);
    changed = true;
  }
  if (!changed)
    return file;
  gdcm::Writer writer;
  writer.SetFile(f);
  writer.SetCheckFileMetaInformation(false);
  writer.SetFileName(copy.c_str());
  return writer.Write() ? copy : file;
}

std::vector<double> IndependentValues(const std::string& original)
{
  const std::string tmp = OutputDirectory() + "/dicom/independent-" + CurrentTestName();
  fs::create_directories(tmp);
  const std::string file = WithInstanceUIDs(original, tmp + "/uids.dcm");
  const std::string dcm = tmp + "/raw.dcm", raw = tmp + "/pixels.raw";
  fs::remove(raw);
  const std::string command = "gdcmconv --raw '" + file + "' '" + dcm + "' && gdcmraw -i '" + dcm +
    "' -o '" + raw + "' > /dev/null 2>&1";
  if (std::system(command.c_str()) != 0)
    throw std::runtime_error(file + ": GDCM's tools failed");
  gdcm::Reader reader;
  reader.SetFileName(dcm.c_str());
  if (!reader.ReadUpToTag(gdcm::Tag(0x7fe0, 0x0010), { gdcm::Tag(0x7fe0, 0x0010) }))
    throw std::runtime_error(dcm + ": unreadable");
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  gdcm::Attribute<0x0028, 0x0100> allocated;
  gdcm::Attribute<0x0028, 0x0101> stored;
  gdcm::Attribute<0x0028, 0x0103> representation;
  allocated.SetFromDataSet(ds);
  stored.SetFromDataSet(ds);
  representation.SetFromDataSet(ds);
  const double slopeValue = std::atof(Attribute(ds, 0x0028, 0x1053).c_str());
  const double slope = slopeValue == 0 ? 1.0 : slopeValue;
  const double intercept = std::atof(Attribute(ds, 0x0028, 0x1052).c_str());
  std::ifstream in(raw, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const int size = allocated.GetValue() / 8;
  const int bits = stored.GetValue();
  std::vector<double> values(bytes.size() / size);
  for (size_t p = 0; p < values.size(); ++p)
  {
    uint32_t sample = 0;
    std::memcpy(&sample, bytes.data() + p * size, size);
    int64_t v = sample & ((uint64_t(1) << bits) - 1);
    if (representation.GetValue() == 1 && (v >> (bits - 1)) & 1)
      v -= int64_t(1) << bits;
    values[p] = slope * static_cast<double>(v) + intercept;
  }
  return values;
}

std::array<double, 3> Position(const std::string& file)
{
  gdcm::Reader reader;
  reader.SetFileName(file.c_str());
  reader.ReadUpToTag(gdcm::Tag(0x7fe0, 0x0010), { gdcm::Tag(0x7fe0, 0x0010) });
  gdcm::Attribute<0x0020, 0x0032> ipp;
  ipp.SetFromDataSet(reader.GetFile().GetDataSet());
  return { { ipp[0], ipp[1], ipp[2] } };
}

std::vector<std::string> Files(const std::string& dir)
{
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file())
      files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// Slice k of the volume against a file's independently decoded values.
void ExpectSliceEquals(
  vtkImageData* image, int k, const std::vector<double>& values, int frame, const std::string& what)
{
  const int nx = image->GetDimensions()[0], ny = image->GetDimensions()[1];
  ASSERT_GE(values.size(), static_cast<size_t>((frame + 1) * nx * ny)) << what;
  int differences = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      differences +=
        Voxel(image, i, j, k) != values[static_cast<size_t>(frame) * nx * ny + j * nx + i];
  EXPECT_EQ(differences, 0) << what << " slice " << k;
}

// A folder of single-frame files: ordered by IPP along the normal (computed here), each
// output slice equals its file.
void ExpectFilesInPositionOrder(
  vtkImageData* image, const std::string& dir, const std::array<double, 3>& normal)
{
  std::vector<std::pair<double, std::string>> order;
  for (const auto& f : Files(dir))
  {
    if (f.find("DIRFILE") != std::string::npos)
      continue;
    const auto p = Position(f);
    order.emplace_back(p[0] * normal[0] + p[1] * normal[1] + p[2] * normal[2], f);
  }
  std::sort(order.begin(), order.end());
  ASSERT_EQ(image->GetDimensions()[2], static_cast<int>(order.size()));
  for (size_t k = 0; k < order.size(); ++k)
    ExpectSliceEquals(
      image, static_cast<int>(k), IndependentValues(order[k].second), 0, order[k].second);
}
}

TEST(DICOMRealData, GantryTiltedGEHead)
{
  REQUIRE_DATA(root, "ct-head-ge-tilt.tar.xz");
  if (!HaveTools())
    GTEST_SKIP() << "gdcmconv/gdcmraw (libgdcm-tools) not installed";
  const DICOMSeries series = OnlySeries(root + "/GE");
  EXPECT_EQ(series.Frames.size(), 28u);
  EXPECT_EQ(series.Columns, 512);
  const double iop[6] = { 1, 0, 0, 0, 0.948, -0.317 };
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(series.Frames[0].Orientation[i], iop[i], 1e-3);
  const DICOMStackGeometry g = AnalyzeDICOMStack(series);
  EXPECT_TRUE(g.Tilted);
  EXPECT_TRUE(g.Uneven);
  EXPECT_NEAR(g.TiltDegrees, 18.5, 0.05);
  EXPECT_NEAR(*std::min_element(g.Distances.begin(), g.Distances.end()), 1.081, 5e-4);
  EXPECT_NEAR(*std::max_element(g.Distances.begin(), g.Distances.end()), 6.999, 5e-4);

  const DICOMVolume v = LoadDICOMSeries(series);
  EXPECT_TRUE(AnyContains(v.Warnings, "gantry tilt 18.5"));
  EXPECT_TRUE(AnyContains(v.Warnings, "uneven slice spacing"));
  // The resampled grid is orthogonal: the third axis is the slice normal.
  vtkMatrix3x3* d = v.Image->GetDirectionMatrix();
  EXPECT_NEAR(d->GetElement(1, 2), g.Normal[1], 1e-9);
  EXPECT_NEAR(d->GetElement(2, 2), g.Normal[2], 1e-9);
  EXPECT_NEAR(v.Image->GetSpacing()[2], 1.081, 0.01);

  // Kept as it is, every slice is its file, in position order.
  DICOMLoadOptions keep;
  keep.ResampleTilt = false;
  keep.UnevenSpacing = UnevenSpacingPolicy::Keep;
  const DICOMVolume kept = LoadDICOMSeries(series, keep);
  ExpectFilesInPositionOrder(kept.Image, root + "/GE", g.Normal);
}

TEST(DICOMRealData, PhilipsHeadPhantom)
{
  REQUIRE_DATA(root, "ct-head-phantom-philips.tar.xz");
  if (!HaveTools())
    GTEST_SKIP() << "gdcmconv/gdcmraw (libgdcm-tools) not installed";
  const DICOMScanResult scan = ScanDICOM(root + "/S2010");
  ASSERT_EQ(scan.Series.size(), 1u);
  ASSERT_EQ(scan.Skipped.size(), 1u); // DIRFILE, a DICOMDIR
  EXPECT_NE(scan.Skipped[0].Reason.find("DICOMDIR"), std::string::npos);
  const DICOMSeries& series = scan.Series[0];
  EXPECT_EQ(series.Frames.size(), 28u);
  for (const auto& f : series.Frames)
  {
    EXPECT_EQ(f.RescaleIntercept, -1024);
    EXPECT_EQ(f.RescaleSlope, 1);
  }
  const DICOMVolume v = LoadDICOMSeries(series);
  EXPECT_TRUE(v.Warnings.empty());
  EXPECT_NEAR(v.Image->GetSpacing()[2], 5.0, 1e-4);
  EXPECT_NEAR(v.Image->GetSpacing()[0], 0.451, 1e-3);
  for (int i = 0; i < 9; ++i)
    EXPECT_NEAR(v.Image->GetDirectionMatrix()->GetData()[i], i % 4 == 0 ? 1 : 0, 1e-9);
  ExpectFilesInPositionOrder(v.Image, root + "/S2010", { { 0, 0, 1 } });

  // The DICOMDIR lists the same images, under a root it was moved from.
  const DICOMScanResult viaDirectory = ScanDICOM(root + "/S2010/DIRFILE");
  ASSERT_EQ(viaDirectory.Series.size(), 1u);
  EXPECT_EQ(viaDirectory.Series[0].NumberOfFiles, 28);
  EXPECT_TRUE(AnyContains(viaDirectory.Notes, "the DICOMDIR was moved"));
}

TEST(DICOMRealData, AbdomenJPEG2000WithEmptyUIDs)
{
  REQUIRE_DATA(root, "ct-abdomen-totalseg.tar.xz");
  if (!HaveTools())
    GTEST_SKIP() << "gdcmconv/gdcmraw (libgdcm-tools) not installed";
  const std::string dir = root + "/ct-abdomen-totalseg/dicom";
  const DICOMSeries series = OnlySeries(dir);
  EXPECT_EQ(series.SeriesUID, "");
  EXPECT_EQ(series.TransferSyntax, "1.2.840.10008.1.2.4.90");
  EXPECT_EQ(series.Frames.size(), 20u);
  const DICOMVolume v = LoadDICOMSeries(series);
  EXPECT_NEAR(v.Image->GetSpacing()[2], 2.0, 1e-4);
  EXPECT_FALSE(AnyContains(v.Warnings, "uneven"));
  ExpectFilesInPositionOrder(v.Image, dir, { { 0, 0, 1 } });
}

TEST(DICOMRealData, NineTransferSyntaxesDecodeToTheSamePixels)
{
  REQUIRE_DATA(root, "dicom-edge-cases.tar.xz");
  if (!HaveTools())
    GTEST_SKIP() << "gdcmconv/gdcmraw (libgdcm-tools) not installed";
  const std::string dir = root + "/dicom-edge-cases/transfer-syntaxes";
  const std::vector<double> reference = IndependentValues(dir + "/1.dcm");
  std::set<std::string> syntaxes;
  for (int n = 1; n <= 9; ++n)
  {
    const std::string file = dir + "/" + std::to_string(n) + ".dcm";
    const DICOMSeries series = OnlySeries(file);
    syntaxes.insert(series.TransferSyntax);
    const DICOMVolume v = LoadDICOMSeries(series);
    ASSERT_EQ(v.Image->GetDimensions()[0], 384);
    ExpectSliceEquals(v.Image, 0, reference, 0, file);
  }
  EXPECT_EQ(syntaxes.size(), 7u); // two JPEG lossless and two JPEG-LS files share a UID
}

TEST(DICOMRealData, TwelveBitSignedAndUnsigned)
{
  REQUIRE_DATA(root, "dicom-edge-cases.tar.xz");
  if (!HaveTools())
    GTEST_SKIP() << "gdcmconv/gdcmraw (libgdcm-tools) not installed";
  for (const char* name :
    { "12bitUnsigned.dcm", "12bitUnsigned_0x0F0F.dcm", "12bitSigned_0x0F0F.dcm" })
  {
    const std::string file = root + "/dicom-edge-cases/12bit/" + name;
    const DICOMSeries series = OnlySeries(file);
    EXPECT_EQ(series.Format.BitsStored, 12);
    const DICOMVolume v = LoadDICOMSeries(series);
    ExpectSliceEquals(v.Image, 0, IndependentValues(file), 0, file);
    double range[2];
    v.Image->GetScalarRange(range);
    EXPECT_GE(range[0], series.Format.Signed ? -2048 : 0) << name;
    EXPECT_LE(range[1], series.Format.Signed ? 2047 : 4095) << name;
  }
}

TEST(DICOMRealData, MultiFrameAndEnhancedCT)
{
  REQUIRE_DATA(root, "dicom-edge-cases.tar.xz");
  if (!HaveTools())
    GTEST_SKIP() << "gdcmconv/gdcmraw (libgdcm-tools) not installed";
  const std::string dir = root + "/dicom-edge-cases/multiframe";
  const std::vector<double> reference = IndependentValues(dir + "/emri_small.dcm");
  for (const char* name : { "emri_small.dcm", "emri_small_RLE.dcm", "emri_small_big_endian.dcm",
         "emri_small_jpeg_ls_lossless.dcm", "emri_small_jpeg_2k_lossless.dcm" })
  {
    const DICOMVolume v = LoadDICOMSeries(OnlySeries(dir + "/" + name));
    ASSERT_EQ(v.Image->GetDimensions()[2], 10) << name;
    EXPECT_TRUE(AnyContains(v.Warnings, "no ImagePositionPatient")) << name;
    for (int k = 0; k < 10; ++k)
      ExpectSliceEquals(v.Image, k, reference, k, name);
  }

  const std::string ct = dir + "/eCT_Supplemental.dcm";
  const DICOMSeries series = OnlySeries(ct);
  ASSERT_EQ(series.Frames.size(), 2u);
  EXPECT_EQ(series.Frames[0].RescaleIntercept, -1024);
  const DICOMVolume v = LoadDICOMSeries(series);
  EXPECT_NEAR(v.Image->GetSpacing()[2], 10.0, 1e-4);
  EXPECT_NEAR(v.Image->GetSpacing()[0], 0.388672, 1e-6);
  // IOP (-1,0,0,0,1,0): the normal is -z, so the slice at z = -149 comes first.
  EXPECT_NEAR(v.Image->GetOrigin()[2], -149.0, 1e-4);
  EXPECT_NEAR(v.Image->GetDirectionMatrix()->GetElement(2, 2), -1.0, 1e-9);
  // The rescale is in the functional groups (-1024, slope 1 for both frames, as gdcmdump shows),
  // which the plain decoding here does not read.
  std::vector<double> values = IndependentValues(ct);
  for (double& value : values)
    value -= 1024;
  // The frames are stored at -159 then -149 (per-frame PlanePositionSequence).
  ExpectSliceEquals(v.Image, 0, values, 1, ct);
  ExpectSliceEquals(v.Image, 1, values, 0, ct);
}

TEST(DICOMRealData, TruncatedFileIsAClearError)
{
  REQUIRE_DATA(root, "dicom-edge-cases.tar.xz");
  const std::string file =
    root + "/dicom-edge-cases/multiframe/emri_small_jpeg_2k_lossless_too_short.dcm";
  const DICOMSeries series = OnlySeries(file);
  try
  {
    LoadDICOMSeries(series);
    FAIL() << "the truncated file loaded";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    // The file ends inside its encapsulated pixel data: the structure check says so, naming
    // the element, before GDCM decodes anything.
    EXPECT_NE(std::string(e.what()).find("pixel data (7FE0,0010) is cut"), std::string::npos)
      << e.what();
  }
}
