#ifndef lumenFuzzSeedFiles_h
#define lumenFuzzSeedFiles_h

#include <string>

namespace lumen
{
namespace fuzz
{
/**
 * Writers of the fuzz targets' seed corpora: small valid files of each format, written by hand
 * (MetaImage, NRRD, NIfTI) or with VTK's writer (VTI) so that the seeds cover the variants the
 * readers meet (element types, raw, compressed and text data, with and without spacing and
 * direction keys). Each returns the number of files written into `dir` and throws
 * std::runtime_error when a file cannot be written.
 */
int WriteMetaImageSeeds(const std::string& dir);
int WriteNIfTISeeds(const std::string& dir);
int WriteNrrdSeeds(const std::string& dir);
int WriteVTISeeds(const std::string& dir);
}
}

#endif
