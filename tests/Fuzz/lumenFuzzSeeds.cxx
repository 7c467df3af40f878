// Writes one fuzz target's seed corpus: small valid files of a volume format
// (lumenFuzzSeedFiles.h), or copies of the shipped presets or segment tables.
//
//   lumenFuzzSeeds metaimage|nifti|nrrd|vti DIR
//   lumenFuzzSeeds presets|segments RESOURCES DIR   (RESOURCES: the folder with presets/,
//   segments/)
//
// DIR is emptied first. Nothing here is committed: the corpus is generated in the build tree.
#include "lumenFuzzSeedFiles.h"

#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  namespace fs = std::filesystem;
  const std::string kind = argc > 1 ? argv[1] : "";
  const bool shipped = kind == "presets" || kind == "segments";
  if (argc != (shipped ? 4 : 3))
  {
    std::cerr << "usage: lumenFuzzSeeds metaimage|nifti|nrrd|vti DIR, or lumenFuzzSeeds "
                 "presets|segments RESOURCES DIR\n";
    return 2;
  }
  const std::string dir = argv[argc - 1];
  try
  {
    fs::remove_all(dir);
    fs::create_directories(dir);
    int n = 0;
    if (kind == "metaimage")
      n = lumen::fuzz::WriteMetaImageSeeds(dir);
    else if (kind == "nifti")
      n = lumen::fuzz::WriteNIfTISeeds(dir);
    else if (kind == "nrrd")
      n = lumen::fuzz::WriteNrrdSeeds(dir);
    else if (kind == "vti")
      n = lumen::fuzz::WriteVTISeeds(dir);
    else if (shipped)
    {
      for (const auto& e : fs::directory_iterator(fs::path(argv[2]) / kind))
        if (e.path().extension() == ".json")
        {
          fs::copy_file(e.path(), fs::path(dir) / e.path().filename());
          ++n;
        }
    }
    else
    {
      std::cerr << "lumenFuzzSeeds: unknown kind '" << kind << "'\n";
      return 2;
    }
    if (n == 0)
    {
      std::cerr << "lumenFuzzSeeds: no " << kind << " seeds found\n";
      return 1;
    }
    std::cout << "wrote " << n << " " << kind << " seeds to " << dir << "\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "lumenFuzzSeeds: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
