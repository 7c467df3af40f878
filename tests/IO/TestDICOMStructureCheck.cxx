// The structural check that runs before GDCM: hand-made encodings, each sound or broken in one
// known way, and GDCM-written files with one field patched where GDCM itself would abort.
#include "lumenDICOMScanner.h"
#include "lumenDICOMSeriesLoader.h"
#include "lumenDICOMStructureCheck.h"
#include "lumenDICOMTestSupport.h"
#include "lumenError.h"
#include "lumenSyntheticDICOM.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using Bytes = std::vector<std::uint8_t>;
using lumen::CheckDICOMStructure;

/** Element writer for one syntax. */
struct Encoder
{
  bool Explicit = true;
  bool BigEndian = false;
  Bytes Out;

  void U16(unsigned v)
  {
    if (this->BigEndian)
      this->Out.insert(this->Out.end(), { std::uint8_t(v >> 8), std::uint8_t(v) });
    else
      this->Out.insert(this->Out.end(), { std::uint8_t(v), std::uint8_t(v >> 8) });
  }
  void U32(std::uint32_t v)
  {
    if (this->BigEndian)
    {
      this->U16(v >> 16);
      this->U16(v & 0xFFFF);
    }
    else
    {
      this->U16(v & 0xFFFF);
      this->U16(v >> 16);
    }
  }
  void Tag(unsigned group, unsigned element)
  {
    this->U16(group);
    this->U16(element);
  }
  /** An element header; `length` 0xFFFFFFFF is undefined. */
  void Header(unsigned group, unsigned element, const char* vr, std::uint32_t length)
  {
    this->Tag(group, element);
    if (!this->Explicit)
    {
      this->U32(length);
      return;
    }
    this->Out.insert(this->Out.end(), { std::uint8_t(vr[0]), std::uint8_t(vr[1]) });
    const std::string v = vr;
    if (v == "OB" || v == "OW" || v == "SQ" || v == "UN" || v == "UT" || v == "SV" || v == "UV" ||
      v == "OV")
    {
      this->U16(0);
      this->U32(length);
    }
    else
      this->U16(length);
  }
  void Text(unsigned group, unsigned element, const char* vr, std::string text)
  {
    if (text.size() % 2)
      text += ' ';
    this->Header(group, element, vr, static_cast<std::uint32_t>(text.size()));
    this->Out.insert(this->Out.end(), text.begin(), text.end());
  }
  void Item(std::uint32_t length) { this->Tag(0xFFFE, 0xE000), this->U32(length); }
  void ItemEnd() { this->Tag(0xFFFE, 0xE00D), this->U32(0); }
  void SequenceEnd() { this->Tag(0xFFFE, 0xE0DD), this->U32(0); }
};

/** Preamble, DICM and a file meta group naming `syntax`. */
Bytes Meta(const std::string& syntax)
{
  Encoder meta;
  meta.Text(0x0002, 0x0010, "UI", syntax);
  Encoder e;
  e.Out.assign(128, 0);
  e.Out.insert(e.Out.end(), { 'D', 'I', 'C', 'M' });
  e.Header(0x0002, 0x0000, "UL", 4);
  e.U32(static_cast<std::uint32_t>(meta.Out.size()));
  e.Out.insert(e.Out.end(), meta.Out.begin(), meta.Out.end());
  return e.Out;
}

Bytes Join(Bytes a, const Bytes& b)
{
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/** A small sound data set: patient, a nested sequence of both length kinds, pixel data. */
Bytes SoundDataSet(bool explicitVR, bool bigEndian)
{
  Encoder e{ explicitVR, bigEndian, {} };
  e.Text(0x0008, 0x0060, "CS", "CT");
  e.Text(0x0010, 0x0010, "PN", "Doe^Jane");
  // (0040,0275) with one undefined-length item holding a defined-length sequence.
  e.Header(0x0040, 0x0275, "SQ", 0xFFFFFFFFu);
  e.Item(0xFFFFFFFFu);
  e.Text(0x0040, 0x0007, "LO", "step");
  Encoder inner{ explicitVR, bigEndian, {} };
  inner.Item(static_cast<std::uint32_t>(explicitVR ? 12 : 12));
  inner.Text(0x0008, 0x0100, "SH", "CODE");
  e.Header(0x0040, 0x0008, "SQ", static_cast<std::uint32_t>(inner.Out.size()));
  e.Out.insert(e.Out.end(), inner.Out.begin(), inner.Out.end());
  e.ItemEnd();
  e.SequenceEnd();
  e.Header(0x7FE0, 0x0010, "OW", 8);
  e.Out.insert(e.Out.end(), 8, 0x11);
  return e.Out;
}

std::string Check(const Bytes& b)
{
  return CheckDICOMStructure(b.data(), b.size());
}

Bytes ReadFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void WriteFile(const std::string& path, const Bytes& b)
{
  std::ofstream(path, std::ios::binary)
    .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

std::size_t Find(const Bytes& b, const Bytes& what)
{
  const auto it = std::search(b.begin(), b.end(), what.begin(), what.end());
  return it == b.end() ? std::string::npos : static_cast<std::size_t>(it - b.begin());
}

/** Whether the check finds a problem that says `text`. */
testing::AssertionResult HasProblem(const Bytes& bytes, const std::string& text)
{
  const std::string problem = Check(bytes);
  if (problem.find(text) != std::string::npos)
    return testing::AssertionSuccess();
  return testing::AssertionFailure() << "problem: '" << problem << "', expected: '" << text << "'";
}
}

TEST(DICOMStructureCheck, SoundEncodingsPass)
{
  EXPECT_EQ(Check(Join(Meta("1.2.840.10008.1.2.1"), SoundDataSet(true, false))), "");
  EXPECT_EQ(Check(Join(Meta("1.2.840.10008.1.2"), SoundDataSet(false, false))), "");
  EXPECT_EQ(Check(Join(Meta("1.2.840.10008.1.2.2"), SoundDataSet(true, true))), "");
  // No preamble and no meta group: the syntax is guessed from the first element, as GDCM does.
  EXPECT_EQ(Check(SoundDataSet(false, false)), "");
  EXPECT_EQ(Check(SoundDataSet(true, false)), "");
}

TEST(DICOMStructureCheck, WrongByteOrderIsCaught)
{
  // Little-endian lengths in a file whose meta group says big endian.
  EXPECT_NE(Check(Join(Meta("1.2.840.10008.1.2.2"), SoundDataSet(true, false))), "");
}

TEST(DICOMStructureCheck, LengthPastTheEnd)
{
  Bytes b = Join(Meta("1.2.840.10008.1.2.1"), SoundDataSet(true, false));
  const std::size_t pn = Find(b, { 0x10, 0x00, 0x10, 0x00, 'P', 'N' });
  ASSERT_NE(pn, std::string::npos);
  b[pn + 6] = 0x00; // length 0x4000: far past the end of the file
  b[pn + 7] = 0x40;
  EXPECT_TRUE(HasProblem(b,
    "element (0010,0010) length 16384 runs past the end of the file at offset " +
      std::to_string(pn + 8)));
}

TEST(DICOMStructureCheck, TruncatedAnywhere)
{
  const Bytes b = Join(Meta("1.2.840.10008.1.2.1"), SoundDataSet(true, false));
  // Every cut after the meta group is found, except those between two outermost elements,
  // which leave a shorter, sound data set (GDCM reads it too): after CT (10 bytes), after the
  // name (16 bytes) and before the pixel data (20 bytes).
  const std::size_t m = Meta("1.2.840.10008.1.2.1").size();
  const std::vector<std::size_t> boundaries{ m + 10, m + 26, b.size() - 20 };
  std::vector<std::size_t> sound;
  for (std::size_t keep = m + 1; keep < b.size(); ++keep)
    if (Check(Bytes(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(keep))).empty())
      sound.push_back(keep);
  EXPECT_EQ(sound, boundaries);
  // A cut inside the meta group, too.
  const Bytes meta = Meta("1.2.840.10008.1.2.1");
  EXPECT_TRUE(HasProblem(Bytes(meta.begin(), meta.end() - 4), "file meta information"));
}

TEST(DICOMStructureCheck, OrderVRAndDelimiters)
{
  const Bytes meta = Meta("1.2.840.10008.1.2.1");
  {
    Encoder e;
    e.Text(0x0010, 0x0010, "PN", "Doe");
    e.Text(0x0008, 0x0060, "CS", "CT");
    EXPECT_TRUE(HasProblem(Join(meta, e.Out), "element (0008,0060) at offset"));
    EXPECT_TRUE(HasProblem(Join(meta, e.Out), "is out of order (after (0010,0010))"));
  }
  {
    Encoder e;
    e.Text(0x0008, 0x0060, "CS", "CT");
    e.Text(0x0010, 0x0010, "Q7", "Doe");
    EXPECT_TRUE(HasProblem(Join(meta, e.Out),
      "element (0010,0010) at offset " + std::to_string(meta.size() + 10) + " has no valid VR"));
  }
  {
    // An undefined-length sequence whose item is never closed.
    Encoder e;
    e.Header(0x0040, 0x0275, "SQ", 0xFFFFFFFFu);
    e.Item(0xFFFFFFFFu);
    e.Text(0x0040, 0x0007, "LO", "step");
    EXPECT_TRUE(HasProblem(Join(meta, e.Out), "no item delimiter"));
    e.ItemEnd();
    EXPECT_TRUE(HasProblem(Join(meta, e.Out), "the sequence (0040,0275) is cut"));
    e.SequenceEnd();
    EXPECT_EQ(Check(Join(meta, e.Out)), "");
  }
  {
    // An element where an item belongs, and an undefined length on a VR that cannot have one.
    Encoder e;
    e.Header(0x0040, 0x0275, "SQ", 0xFFFFFFFFu);
    e.Text(0x0040, 0x0007, "LO", "step");
    EXPECT_TRUE(HasProblem(Join(meta, e.Out),
      "(0040,0007) at offset " + std::to_string(meta.size() + 12) +
        " inside the sequence (0040,0275)"));
    Encoder f;
    f.Tag(0x0010, 0x0010);
    f.Out.insert(f.Out.end(), { 'O', 'W', 0, 0, 0xFF, 0xFF, 0xFF, 0xFF });
    EXPECT_TRUE(HasProblem(Join(meta, f.Out),
      "(VR OW) at offset " + std::to_string(meta.size()) + " has an undefined length"));
  }
  {
    // A defined-length item longer than its sequence.
    Encoder e;
    e.Header(0x0040, 0x0275, "SQ", 16);
    e.Item(100);
    e.Text(0x0040, 0x0007, "LO", "st");
    e.Text(0x0040, 0x0009, "SH", "x");
    EXPECT_TRUE(HasProblem(
      Join(meta, e.Out), "element (FFFE,E000) length 100 runs past the end of its item"));
  }
}

TEST(DICOMStructureCheck, NestingIsBounded)
{
  Encoder e;
  for (int d = 0; d < 40; ++d)
  {
    e.Header(0x0040, 0x0275, "SQ", 0xFFFFFFFFu);
    e.Item(0xFFFFFFFFu);
  }
  EXPECT_TRUE(
    HasProblem(Join(Meta("1.2.840.10008.1.2.1"), e.Out), "sequences nested deeper than 32"));
}

TEST(DICOMStructureCheck, EncapsulatedFragments)
{
  const Bytes meta = Meta("1.2.840.10008.1.2.4.70");
  Encoder e;
  e.Header(0x7FE0, 0x0010, "OB", 0xFFFFFFFFu);
  e.Item(0); // the basic offset table
  EXPECT_TRUE(HasProblem(Join(meta, e.Out), "the encapsulated pixel data (7FE0,0010) is cut"));
  Encoder noFragment = e;
  noFragment.SequenceEnd();
  EXPECT_TRUE(HasProblem(Join(meta, noFragment.Out), "has no fragment after its offset table"));
  e.Item(4);
  e.Out.insert(e.Out.end(), { 0xFF, 0xD8, 0xFF, 0xD9 });
  Encoder cut = e;
  cut.Item(64);
  EXPECT_TRUE(HasProblem(Join(meta, cut.Out), "pixel data fragment of 64 bytes at offset"));
  e.SequenceEnd();
  EXPECT_EQ(Check(Join(meta, e.Out)), "");
}

TEST(DICOMStructureCheck, NotDICOM)
{
  const std::string text = "hello, this is a text file and no DICOM at all\n";
  EXPECT_TRUE(HasProblem(Bytes(text.begin(), text.end()), "not a DICOM file"));
  EXPECT_TRUE(HasProblem(Bytes{ 1, 2, 3 }, "not a DICOM file"));
  EXPECT_TRUE(
    HasProblem(Meta("1.2.840.10008.1.2.1"), "no data elements after the file meta information"));
}

/** Raw deflate (no zlib header), as the deflated transfer syntax stores the data set. */
Bytes Deflate(const Bytes& in)
{
  Bytes out(compressBound(static_cast<uLong>(in.size())) + 64);
  z_stream z;
  std::memset(&z, 0, sizeof(z));
  if (deflateInit2(&z, 9, Z_DEFLATED, -MAX_WBITS, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    return {};
  z.next_in = const_cast<Bytef*>(in.data());
  z.avail_in = static_cast<uInt>(in.size());
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return rc == Z_STREAM_END ? out : Bytes{};
}

// Found by libFuzzer (docs/dicom.md): these 8 bytes, element (5555,0043) with VR SV and a 2-byte
// length 0, passed the check (SV was taken for a short-form VR) and GDCM, which reads SV with a
// 4-byte length, aborted in gdcm::ExplicitDataElement::ReadPreValue.
TEST(DICOMStructureCheck, VeryLongVRsHaveFourByteLengths)
{
  const Bytes found{ 0x55, 0x55, 0x43, 0x00, 'S', 'V', 0x00, 0x00 };
  EXPECT_TRUE(HasProblem(found, "not a DICOM file"));
  const std::string dir = lumen::test::FreshDirectory("sv-short");
  WriteFile(dir + "/found.dcm", found);
  const lumen::DICOMScanResult scan = lumen::ScanDICOM(dir);
  EXPECT_TRUE(scan.Series.empty());
  ASSERT_EQ(scan.Skipped.size(), 1u);
  EXPECT_NE(scan.Skipped[0].Reason.find("not a DICOM file"), std::string::npos)
    << scan.Skipped[0].Reason;
  // After a meta group and a sound element the same header is a truncated one.
  const Bytes meta = Meta("1.2.840.10008.1.2.1");
  Encoder cut;
  cut.Text(0x0008, 0x0060, "CS", "CT");
  cut.Out.insert(cut.Out.end(), found.begin(), found.end());
  EXPECT_TRUE(HasProblem(Join(meta, cut.Out), "truncated element (5555,0043) header"));
  // The same VRs in their long form are sound.
  for (const char* vr : { "SV", "UV", "OV" })
  {
    Encoder e;
    e.Text(0x0008, 0x0060, "CS", "CT");
    e.Header(0x5555, 0x0043, vr, 8);
    e.Out.insert(e.Out.end(), 8, 0x7F);
    EXPECT_EQ(Check(Join(meta, e.Out)), "") << vr;
  }
}

TEST(DICOMStructureCheck, DeflatedDataSetIsInflatedAndWalked)
{
  const Bytes set = SoundDataSet(true, false);
  const Bytes deflated = Deflate(set);
  ASSERT_FALSE(deflated.empty());
  const Bytes meta = Meta("1.2.840.10008.1.2.1.99");
  EXPECT_EQ(Check(Join(meta, deflated)), "");
  // Corrupt stream, and a sound stream of a broken data set.
  Bytes corrupt = Join(meta, deflated);
  corrupt.resize(corrupt.size() - deflated.size() / 2);
  EXPECT_TRUE(HasProblem(corrupt, "the deflated data set cannot be inflated"));
  Bytes broken = set;
  broken[5] = 'q'; // the first element's VR
  const Bytes out = Deflate(broken);
  ASSERT_FALSE(out.empty());
  EXPECT_TRUE(HasProblem(Join(meta, out), "has no valid VR"));
  EXPECT_TRUE(HasProblem(Join(meta, out), "of the inflated data set"));
}

TEST(DICOMStructureCheck, GDCMWrittenFilesPass)
{
  const char* syntaxes[] = { "1.2.840.10008.1.2", "1.2.840.10008.1.2.1", "1.2.840.10008.1.2.2",
    "1.2.840.10008.1.2.5", "1.2.840.10008.1.2.4.70", "1.2.840.10008.1.2.4.80",
    "1.2.840.10008.1.2.4.90" };
  int n = 0;
  for (const char* syntax : syntaxes)
  {
    lumen::test::SyntheticSeries s;
    s.Directory = lumen::test::FreshDirectory("sound" + std::to_string(n++));
    s.TransferSyntax = syntax;
    s.Columns = 12;
    s.Rows = 10;
    for (const std::string& file : lumen::test::WriteSyntheticSeries(s))
    {
      lumen::DICOMExpectedImage image;
      image.Columns = 12;
      image.Rows = 10;
      EXPECT_EQ(lumen::CheckDICOMFileStructure(file, &image), "") << syntax;
    }
  }
}

/**
 * A JPEG 2000 codestream taller than the header says: GDCM copied OpenJPEG's rows into a buffer
 * sized by the header and corrupted the heap (found by the fuzz target). Now a clear error.
 */
TEST(DICOMStructureCheck, JPEG2000LargerThanItsHeaderIsAnError)
{
  lumen::test::SyntheticSeries s;
  s.Directory = lumen::test::FreshDirectory("j2k");
  s.TransferSyntax = "1.2.840.10008.1.2.4.90";
  s.Columns = 40;
  s.Rows = 33;
  s.Positions = { { { 0, 0, 0 } } };
  const std::string file = lumen::test::WriteSyntheticSeries(s).at(0);
  const lumen::DICOMSeries series = lumen::test::OnlySeries(s.Directory);
  Bytes b = ReadFile(file);
  const std::size_t soc = Find(b, { 0xFF, 0x4F, 0xFF, 0x51 });
  ASSERT_NE(soc, std::string::npos);
  b[soc + 14] = 0x10; // Ysiz 33 -> 4129
  WriteFile(file, b);
  try
  {
    lumen::LoadDICOMSeries(series);
    FAIL() << "loaded";
  }
  catch (const lumen::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is 40 x 4129 pixels where the header says 40 x 33"),
      std::string::npos)
      << e.what();
  }
}

/** An RLE header with more segments than bytes per pixel: GDCM walked off its buffers. */
TEST(DICOMStructureCheck, RLESegmentCountIsChecked)
{
  lumen::test::SyntheticSeries s;
  s.Directory = lumen::test::FreshDirectory("rle");
  s.TransferSyntax = "1.2.840.10008.1.2.5";
  s.Positions = { { { 0, 0, 0 } } };
  const std::string file = lumen::test::WriteSyntheticSeries(s).at(0);
  const lumen::DICOMSeries series = lumen::test::OnlySeries(s.Directory);
  Bytes b = ReadFile(file);
  const std::size_t header = Find(b, { 0x02, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00, 0x00 });
  ASSERT_NE(header, std::string::npos);
  b[header + 1] = 0x9C; // 2 -> 39938 segments
  WriteFile(file, b);
  EXPECT_THROW(lumen::LoadDICOMSeries(series), lumen::Error);
  lumen::DICOMExpectedImage image;
  image.Columns = s.Columns;
  image.Rows = s.Rows;
  EXPECT_NE(lumen::CheckDICOMFileStructure(file, &image).find("has 39938 segments where 2 belong"),
    std::string::npos);
}

namespace
{
Bytes ReadBytes(const std::string& file)
{
  std::ostringstream contents;
  contents << std::ifstream(file, std::ios::binary).rdbuf();
  const std::string text = contents.str();
  return Bytes(text.begin(), text.end());
}

std::string CheckBytes(const Bytes& bytes)
{
  return CheckDICOMStructure(bytes.data(), bytes.size());
}
}

/**
 * Zero padding after the pixel data (real exports append megabytes of zeros after a frame; GDCM
 * and pydicom read such files) ends the data set; zeros anywhere else are still an error.
 */
TEST(DICOMStructureCheck, TrailingZeroPaddingAfterThePixelData)
{
  const char* syntaxes[] = { "1.2.840.10008.1.2", "1.2.840.10008.1.2.1", "1.2.840.10008.1.2.2",
    "1.2.840.10008.1.2.5", "1.2.840.10008.1.2.4.70" };
  int n = 0;
  for (const char* syntax : syntaxes)
  {
    lumen::test::SyntheticSeries s;
    s.Directory = lumen::test::FreshDirectory("padded" + std::to_string(n++));
    s.TransferSyntax = syntax;
    s.Columns = 12;
    s.Rows = 10;
    s.Positions = { { { 0, 0, 0 } } };
    const Bytes sound = ReadBytes(lumen::test::WriteSyntheticSeries(s).front());
    ASSERT_EQ(CheckBytes(sound), "") << syntax;
    for (std::size_t zeros :
      { std::size_t(1), std::size_t(7), std::size_t(8), std::size_t(2500) << 10 })
    {
      Bytes padded = sound;
      padded.resize(sound.size() + zeros, 0);
      EXPECT_EQ(CheckBytes(padded), "") << syntax << ", " << zeros << " zeros";
    }
    // A byte that is not zero after the padding: not padding, an element out of order.
    Bytes junk = sound;
    junk.resize(sound.size() + 64, 0);
    junk.back() = 1;
    EXPECT_NE(CheckBytes(junk), "") << syntax;
    // Zeros in place of the pixel data (the file cut before it, then zero-filled): an error.
    const std::size_t pixelData =
      std::string(sound.begin(), sound.end())
        .rfind(std::string(
          syntax == std::string("1.2.840.10008.1.2.2") ? "\x7f\xe0\x00\x10" : "\xe0\x7f\x10\x00",
          4));
    ASSERT_NE(pixelData, std::string::npos) << syntax;
    Bytes cut(sound.begin(), sound.begin() + static_cast<std::ptrdiff_t>(pixelData));
    cut.resize(cut.size() + 4096, 0);
    EXPECT_NE(CheckBytes(cut).find("(0000,0000)"), std::string::npos)
      << syntax << ": " << CheckBytes(cut);
  }
}

// Found by libFuzzer (issue 16): a file without a preamble that begins with implicit VR
// (0002,xxxx) elements. GDCM reads such a meta group (GE's private-syntax files have one) until
// an element of another group, and aborts in FileMetaInformation's ReadImplicitDataElement
// where the run ends the file, or a length is undefined or runs past the end. A run followed by
// the data set stays sound.
TEST(DICOMStructureCheck, ImplicitMetaGroupMustEndBeforeTheFileDoes)
{
  Encoder implicit{ false, false, {} };
  implicit.Header(0x0002, 0x0000, "UL", 0); // the fuzzer's 8 bytes: 02 00 00 00 00 00 00 00
  EXPECT_TRUE(HasProblem(implicit.Out, "run to the end of the file"));

  Encoder value{ false, false, {} };
  value.Text(0x0002, 0x0026, "UR", std::string(68, '\xaf')); // a whole element, then the end
  EXPECT_TRUE(HasProblem(value.Out, "run to the end of the file"));

  Encoder past{ false, false, {} };
  past.Header(0x0002, 0x4500, "UN", 16); // 16 bytes promised, 4 present
  past.U32(0x59000000u);
  EXPECT_TRUE(HasProblem(past.Out, "runs past the end of the file"));

  Encoder undefined{ false, false, {} };
  undefined.Header(0x0002, 0x0001, "OB", 0xFFFFFFFFu);
  undefined.U32(0);
  EXPECT_TRUE(HasProblem(undefined.Out, "undefined length"));

  Encoder cut{ false, false, {} };
  cut.Header(0x0002, 0x0010, "UI", 0);
  cut.Tag(0x0002, 0x0012); // a tag, then no length
  EXPECT_TRUE(HasProblem(cut.Out, "truncated implicit VR element"));

  Encoder sound{ false, false, {} };
  sound.Text(0x0002, 0x0010, "UI", "1.2.840.10008.1.2");
  const Bytes file = Join(sound.Out, SoundDataSet(false, false));
  EXPECT_EQ(Check(file), "");
}
