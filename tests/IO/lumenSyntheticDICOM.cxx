#include "lumenSyntheticDICOM.h"

#include <gdcmAttribute.h>
#include <gdcmImage.h>
#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmImageWriter.h>
#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmUIDGenerator.h>
#include <gdcmWriter.h>

#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace
{
using lumen::test::SyntheticSeries;

std::string DS(double v)
{
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

gdcm::DataElement Text(const gdcm::Tag& tag, const gdcm::VR& vr, std::string value)
{
  if (value.size() % 2)
    value += vr == gdcm::VR::UI ? '\0' : ' ';
  gdcm::DataElement de(tag);
  de.SetVR(vr);
  de.SetByteValue(value.data(), static_cast<uint32_t>(value.size()));
  return de;
}

std::string Join(const double* v, int n)
{
  std::string t;
  for (int i = 0; i < n; ++i)
    t += (i ? "\\" : "") + DS(v[i]);
  return t;
}

gdcm::DataElement Sequence(const gdcm::Tag& tag, const std::vector<gdcm::DataSet>& items)
{
  gdcm::SmartPointer<gdcm::SequenceOfItems> sq = new gdcm::SequenceOfItems;
  sq->SetLengthToUndefined();
  for (const auto& ds : items)
  {
    gdcm::Item item;
    item.SetVLToUndefined();
    item.SetNestedDataSet(ds);
    sq->AddItem(item);
  }
  gdcm::DataElement de(tag);
  de.SetVR(gdcm::VR::SQ);
  de.SetValue(*sq);
  de.SetVLToUndefined();
  return de;
}

gdcm::DataSet One(const gdcm::DataElement& de)
{
  gdcm::DataSet ds;
  ds.Insert(de);
  return ds;
}

double Slope(const SyntheticSeries& s, size_t k)
{
  return k < s.Slopes.size() ? s.Slopes[k] : 1.0;
}

double Intercept(const SyntheticSeries& s, size_t k)
{
  return k < s.Intercepts.size() ? s.Intercepts[k] : 0.0;
}

// The raw sample as the file holds it: the stored value at HighBit, junk above if asked.
uint32_t RawSample(const SyntheticSeries& s, std::int64_t v)
{
  const int shift = s.HighBit + 1 - s.BitsStored;
  const uint64_t mask = (uint64_t(1) << s.BitsStored) - 1;
  uint64_t raw = (static_cast<uint64_t>(v) & mask) << shift;
  if (s.JunkHighBits && s.HighBit + 1 < s.BitsAllocated)
    raw |= (~uint64_t(0) << (s.HighBit + 1)) & ((uint64_t(1) << s.BitsAllocated) - 1) & 0xA5A5A5A5u;
  return static_cast<uint32_t>(raw);
}

std::vector<char> Pixels(const SyntheticSeries& s, const std::vector<int>& slices)
{
  const int bytes = s.BitsAllocated / 8;
  std::vector<char> buffer(static_cast<size_t>(s.Columns) * s.Rows * slices.size() * bytes);
  char* p = buffer.data();
  for (int k : slices)
    for (int j = 0; j < s.Rows; ++j)
      for (int i = 0; i < s.Columns; ++i)
      {
        const uint32_t raw = RawSample(s, lumen::test::SyntheticValue(s, k, i, j));
        std::memcpy(p, &raw, bytes); // little endian host
        p += bytes;
      }
  return buffer;
}

void SetCommon(gdcm::DataSet& ds, const SyntheticSeries& s, const std::string& series,
  const std::string& study, int instance, const char* sopClass)
{
  ds.Replace(Text(gdcm::Tag(0x0008, 0x0016), gdcm::VR::UI, sopClass));
  ds.Replace(Text(gdcm::Tag(0x0008, 0x0018), gdcm::VR::UI, lumen::test::NewUID()));
  ds.Replace(Text(gdcm::Tag(0x0008, 0x0008), gdcm::VR::CS, s.ImageType));
  ds.Replace(Text(gdcm::Tag(0x0008, 0x0020), gdcm::VR::DA, "20240102"));
  ds.Replace(Text(gdcm::Tag(0x0008, 0x0060), gdcm::VR::CS, s.Modality));
  ds.Replace(Text(gdcm::Tag(0x0008, 0x1030), gdcm::VR::LO, "synthetic study"));
  ds.Replace(Text(gdcm::Tag(0x0008, 0x103e), gdcm::VR::LO, s.Description));
  ds.Replace(Text(gdcm::Tag(0x0010, 0x0010), gdcm::VR::PN, "Synthetic^Patient"));
  ds.Replace(Text(gdcm::Tag(0x0010, 0x0020), gdcm::VR::LO, "LUMEN-TEST"));
  ds.Replace(Text(gdcm::Tag(0x0020, 0x000d), gdcm::VR::UI, study));
  ds.Replace(Text(gdcm::Tag(0x0020, 0x000e), gdcm::VR::UI, series));
  ds.Replace(Text(gdcm::Tag(0x0020, 0x0011), gdcm::VR::IS, std::to_string(s.SeriesNumber)));
  ds.Replace(Text(gdcm::Tag(0x0020, 0x0013), gdcm::VR::IS, std::to_string(instance)));
  ds.Replace(Text(gdcm::Tag(0x0020, 0x0052), gdcm::VR::UI, s.FrameOfReferenceUID));
  if (s.WindowWidth > 0)
  {
    ds.Replace(Text(gdcm::Tag(0x0028, 0x1050), gdcm::VR::DS, DS(s.WindowCenter)));
    ds.Replace(Text(gdcm::Tag(0x0028, 0x1051), gdcm::VR::DS, DS(s.WindowWidth)));
  }
}

// Geometry and rescale of a multi-frame object, only in its functional groups.
// Enhanced CT: orientation and pixel measures shared, position and rescale (Pixel Value
// Transformation) per frame. Enhanced MR: pixel measures shared, orientation and position per
// frame, an MR echo per frame, and a Pixel Value Transformation only when Slopes or Intercepts
// are given (MR has no rescale by default).
void SetFunctionalGroups(
  gdcm::DataSet& ds, const SyntheticSeries& s, const std::vector<int>& slices)
{
  const bool mr = s.Modality == "MR";
  // Geometry and rescale only in functional groups; GDCM must not write its own.
  gdcm::DataSet measures;
  const double spacing[2] = { s.RowSpacing, s.ColumnSpacing };
  measures.Insert(Text(gdcm::Tag(0x0028, 0x0030), gdcm::VR::DS, Join(spacing, 2)));
  measures.Insert(Text(gdcm::Tag(0x0018, 0x0050), gdcm::VR::DS, "1"));
  const gdcm::DataElement orientation = Sequence(gdcm::Tag(0x0020, 0x9116),
    { One(Text(gdcm::Tag(0x0020, 0x0037), gdcm::VR::DS, Join(s.Orientation.data(), 6))) });
  gdcm::DataSet shared;
  shared.Insert(Sequence(gdcm::Tag(0x0028, 0x9110), { measures }));
  if (!mr)
    shared.Insert(orientation);
  const bool rescale = !mr || !s.Slopes.empty() || !s.Intercepts.empty();
  std::vector<gdcm::DataSet> perFrame;
  for (size_t f = 0; f < slices.size(); ++f)
  {
    const int k = slices[f];
    gdcm::DataSet frame;
    frame.Insert(Sequence(gdcm::Tag(0x0020, 0x9113),
      { One(Text(gdcm::Tag(0x0020, 0x0032), gdcm::VR::DS, Join(s.Positions[k].data(), 3))) }));
    if (mr)
    {
      frame.Insert(orientation);
      gdcm::DataElement echo(gdcm::Tag(0x0018, 0x9082)); // EffectiveEchoTime, the same for all
      const double echoTime = 12.5;
      echo.SetVR(gdcm::VR::FD);
      echo.SetByteValue(reinterpret_cast<const char*>(&echoTime), sizeof echoTime); // LE host
      frame.Insert(Sequence(gdcm::Tag(0x0018, 0x9114), { One(echo) }));
      gdcm::DataSet frameType;
      frameType.Insert(Text(gdcm::Tag(0x0008, 0x9007), gdcm::VR::CS, "ORIGINAL\\PRIMARY\\M\\NONE"));
      frame.Insert(Sequence(gdcm::Tag(0x0018, 0x9226), { frameType }));
    }
    if (rescale)
    {
      gdcm::DataSet values;
      values.Insert(Text(gdcm::Tag(0x0028, 0x1052), gdcm::VR::DS, DS(Intercept(s, k))));
      values.Insert(Text(gdcm::Tag(0x0028, 0x1053), gdcm::VR::DS, DS(Slope(s, k))));
      values.Insert(Text(gdcm::Tag(0x0028, 0x1054), gdcm::VR::LO, mr ? "US" : "HU"));
      frame.Insert(Sequence(gdcm::Tag(0x0028, 0x9145), { values }));
    }
    gdcm::DataSet content;
    content.Insert(Text(gdcm::Tag(0x0020, 0x9056), gdcm::VR::SH, "1"));
    frame.Insert(Sequence(gdcm::Tag(0x0020, 0x9111), { content }));
    perFrame.push_back(frame);
  }
  ds.Replace(Sequence(gdcm::Tag(0x5200, 0x9229), { shared }));
  ds.Replace(Sequence(gdcm::Tag(0x5200, 0x9230), perFrame));
}

void WriteImage(const SyntheticSeries& s, const std::vector<int>& slices, const std::string& path,
  const std::string& series, const std::string& study, int instance)
{
  gdcm::ImageWriter writer;
  gdcm::Image& image = writer.GetImage();
  const bool multi = slices.size() > 1;
  image.SetNumberOfDimensions(multi ? 3 : 2);
  image.SetDimension(0, s.Columns);
  image.SetDimension(1, s.Rows);
  if (multi)
    image.SetDimension(2, static_cast<unsigned int>(slices.size()));
  gdcm::PixelFormat pf(1, static_cast<unsigned short>(s.BitsAllocated),
    static_cast<unsigned short>(s.BitsStored), static_cast<unsigned short>(s.HighBit),
    s.Signed ? 1 : 0);
  image.SetPixelFormat(pf);
  image.SetPhotometricInterpretation(
    gdcm::PhotometricInterpretation::GetPIType(s.Photometric.c_str()));
  image.SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
  const std::vector<char> pixels = Pixels(s, slices);
  gdcm::DataElement pixelData(gdcm::Tag(0x7fe0, 0x0010));
  pixelData.SetByteValue(pixels.data(), static_cast<uint32_t>(pixels.size()));
  image.SetDataElement(pixelData);

  gdcm::DataSet& ds = writer.GetFile().GetDataSet();
  SetCommon(ds, s, series, study, instance,
    s.Modality == "MR" ? (multi ? "1.2.840.10008.5.1.4.1.1.4.1" : "1.2.840.10008.5.1.4.1.1.4")
                       : (multi ? "1.2.840.10008.5.1.4.1.1.2.1" : "1.2.840.10008.5.1.4.1.1.2"));
  if (!multi)
  {
    const int k = slices.front();
    image.SetOrigin(s.Positions[k].data());
    image.SetDirectionCosines(s.Orientation.data());
    image.SetSpacing(0, s.ColumnSpacing);
    image.SetSpacing(1, s.RowSpacing);
    image.SetIntercept(Intercept(s, k));
    image.SetSlope(Slope(s, k));
  }

  if (s.TransferSyntax != "1.2.840.10008.1.2.1")
  {
    gdcm::ImageChangeTransferSyntax change;
    change.SetTransferSyntax(gdcm::TransferSyntax::GetTSType(s.TransferSyntax.c_str()));
    change.SetInput(image);
    if (!change.Change())
      throw std::runtime_error(path + ": GDCM cannot change the syntax to " + s.TransferSyntax);
    writer.SetImage(change.GetOutput());
  }
  writer.SetFileName(path.c_str());
  if (!writer.Write())
    throw std::runtime_error(path + ": GDCM cannot write it");

  {
    // ImageWriter adds what it thinks is missing (UIDs, top-level geometry) and keeps only two
    // coordinates of a 2D image's origin: put the intended values back.
    gdcm::Reader reader;
    reader.SetFileName(path.c_str());
    if (!reader.Read())
      throw std::runtime_error(path + ": cannot be read back");
    gdcm::DataSet& out = reader.GetFile().GetDataSet();
    if (multi)
    {
      for (const gdcm::Tag& t : { gdcm::Tag(0x0020, 0x0032), gdcm::Tag(0x0020, 0x0037),
             gdcm::Tag(0x0028, 0x0030), gdcm::Tag(0x0028, 0x1052), gdcm::Tag(0x0028, 0x1053) })
        out.Remove(t);
      SetFunctionalGroups(out, s, slices);
    }
    else
    {
      out.Replace(
        Text(gdcm::Tag(0x0020, 0x0032), gdcm::VR::DS, Join(s.Positions[slices.front()].data(), 3)));
    }
    if (s.EmptyUIDs)
    {
      for (const gdcm::Tag& t :
        { gdcm::Tag(0x0020, 0x000d), gdcm::Tag(0x0020, 0x000e), gdcm::Tag(0x0008, 0x0018) })
      {
        gdcm::DataElement empty(t);
        empty.SetVR(gdcm::VR::UI);
        out.Replace(empty);
      }
    }
    gdcm::Writer rewrite;
    rewrite.SetFile(reader.GetFile());
    rewrite.SetCheckFileMetaInformation(false); // keep the header as written, UIDs included
    rewrite.SetFileName(path.c_str());
    if (!rewrite.Write())
      throw std::runtime_error(path + ": cannot be rewritten");
  }
}
}

std::string lumen::test::NewUID()
{
  gdcm::UIDGenerator generator;
  return generator.Generate();
}

std::int64_t lumen::test::SyntheticValue(const SyntheticSeries& s, int k, int i, int j)
{
  const std::int64_t low = s.Signed ? -(std::int64_t(1) << (s.BitsStored - 1)) : 0;
  const std::int64_t count = std::int64_t(1) << s.BitsStored;
  // Spread over the whole range, with neighbours far apart so that a wrong order shows.
  const std::int64_t h =
    (static_cast<std::int64_t>(k) * 7919 + i * 104729 + j * 1299709 + s.ValueSeed * 15485863) %
    count;
  return low + h;
}

std::vector<std::string> lumen::test::WriteSyntheticSeries(const SyntheticSeries& s)
{
  std::filesystem::create_directories(s.Directory);
  const std::string series = s.SeriesUID.empty() ? NewUID() : s.SeriesUID;
  const std::string study = s.StudyUID.empty() ? NewUID() : s.StudyUID;
  std::vector<int> order = s.WriteOrder;
  if (order.empty())
    for (size_t k = 0; k < s.Positions.size(); ++k)
      order.push_back(static_cast<int>(k));
  std::vector<std::string> files;
  if (s.MultiFrame)
  {
    files.push_back(s.Directory + "/" + s.Prefix + "0.dcm");
    WriteImage(s, order, files.back(), series, study, 1);
    return files;
  }
  for (size_t w = 0; w < order.size(); ++w)
  {
    files.push_back(s.Directory + "/" + s.Prefix + std::to_string(w) + ".dcm");
    WriteImage(s, { order[w] }, files.back(), series, study, static_cast<int>(w) + 1);
  }
  return files;
}

void lumen::test::WriteStructuredReport(const std::string& path)
{
  gdcm::Writer writer;
  gdcm::DataSet& ds = writer.GetFile().GetDataSet();
  ds.Insert(Text(gdcm::Tag(0x0008, 0x0016), gdcm::VR::UI, "1.2.840.10008.5.1.4.1.1.88.11"));
  ds.Insert(Text(gdcm::Tag(0x0008, 0x0018), gdcm::VR::UI, NewUID()));
  ds.Insert(Text(gdcm::Tag(0x0008, 0x0060), gdcm::VR::CS, "SR"));
  ds.Insert(Text(gdcm::Tag(0x0020, 0x000d), gdcm::VR::UI, NewUID()));
  ds.Insert(Text(gdcm::Tag(0x0020, 0x000e), gdcm::VR::UI, NewUID()));
  writer.GetFile().GetHeader().SetDataSetTransferSyntax(
    gdcm::TransferSyntax::ExplicitVRLittleEndian);
  writer.SetCheckFileMetaInformation(true);
  writer.SetFileName(path.c_str());
  if (!writer.Write())
    throw std::runtime_error(path + ": GDCM cannot write the SR");
}
