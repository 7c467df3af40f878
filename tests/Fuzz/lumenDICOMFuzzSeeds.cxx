// Writes the fuzz corpus seeds: small synthetic DICOM files in several syntaxes and layouts.
#include "lumenSyntheticDICOM.h"

#include <filesystem>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: lumenDICOMFuzzSeeds DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  int n = 0;
  const char* syntaxes[] = { "1.2.840.10008.1.2", "1.2.840.10008.1.2.1", "1.2.840.10008.1.2.2",
    "1.2.840.10008.1.2.5", "1.2.840.10008.1.2.4.70", "1.2.840.10008.1.2.4.80",
    "1.2.840.10008.1.2.4.90" };
  try
  {
    for (const char* syntax : syntaxes)
    {
      lumen::test::SyntheticSeries s;
      s.Directory = dir;
      s.Prefix = "seed" + std::to_string(n++) + "-";
      s.Columns = 40;
      s.Rows = 33;
      s.Positions = { { { 0, 0, 0 } } };
      s.TransferSyntax = syntax;
      lumen::test::WriteSyntheticSeries(s);
    }
    lumen::test::SyntheticSeries multi;
    multi.Directory = dir;
    multi.Prefix = "seed" + std::to_string(n++) + "-multiframe-";
    multi.MultiFrame = true;
    multi.Slopes = { 1, 2, 1 };
    lumen::test::WriteSyntheticSeries(multi);
    lumen::test::SyntheticSeries mono1;
    mono1.Directory = dir;
    mono1.Prefix = "seed" + std::to_string(n++) + "-mono1-";
    mono1.Photometric = "MONOCHROME1";
    mono1.BitsStored = 12;
    mono1.HighBit = 11;
    mono1.Positions = { { { 0, 0, 0 } } };
    lumen::test::WriteSyntheticSeries(mono1);
    lumen::test::WriteStructuredReport(dir + "/seed-sr.dcm");
  }
  catch (const std::exception& e)
  {
    std::cerr << "lumenDICOMFuzzSeeds: " << e.what() << "\n";
    return 1;
  }
  std::cout << "wrote seeds to " << dir << "\n";
  return 0;
}
