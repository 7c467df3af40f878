#ifndef lumenHeaderCheck_h
#define lumenHeaderCheck_h

#include <cstdint>
#include <string>
#include <vector>

namespace lumen
{
/**
 * The primitives the volume-file header checks share (lumenMetaImageHeader, lumenNiftiHeader,
 * lumenNrrdHeader, lumenVTIHeader): bounded reads, strict numbers, the voxel-count and
 * data-size checks. Every failure is a lumen::Error "<path>: <reason>".
 */

/** Text headers larger than this are refused (VTK's NRRD reader looks at 4 MiB). */
constexpr std::size_t MaxTextHeaderBytes = 1024 * 1024;

/** At most `maxBytes` from the start of the file (fewer when it is shorter). */
std::string ReadFilePrefix(const std::string& path, std::size_t maxBytes);

/** The size of a regular file, or -1 when it is missing or not a regular file. */
std::int64_t RegularFileSize(const std::string& path);

/** The folder part of `path` with its trailing '/', or "" for a bare name. */
std::string FolderOf(const std::string& path);

/** `name` as it is when absolute, else relative to `folder`. */
std::string ResolveBeside(const std::string& folder, const std::string& name);

/** Whitespace-separated tokens. */
std::vector<std::string> Tokens(const std::string& text);

/** Lower-cased copy, and the text without leading and trailing blanks. */
std::string LowerCase(std::string text);
std::string Trim(const std::string& text);

/**
 * A decimal number as C++ streams and atof read it: [sign] digits [. digits] [e [sign] digits].
 * With `allowNonFinite`, also nan and inf (NRRD and VTK's XML readers take them; MetaIO's
 * stream parsing does not). False for anything else, hex included.
 */
bool ParseDecimal(const std::string& token, double& value, bool allowNonFinite);

/** An integer-valued decimal ("64" or "64.0") within int64. */
bool ParseInteger(const std::string& token, std::int64_t& value);

/** Where a header's byte at `offset` lies, for messages: "line N". */
std::string DescribeBinaryByte(const std::string& text, std::size_t offset);

/** The offset of the first NUL or other control byte (not tab, CR or LF), or npos. */
std::size_t FindBinaryByte(const std::string& text, std::size_t end);

/**
 * The voxel grid a header describes. CheckGrid refuses sizes below 1 or above INT_MAX (VTK's
 * extents are int), and a product that exceeds VolumeMemoryLimit(); it returns the bytes of
 * voxel data (dims x components x bytes).
 */
struct VoxelGrid
{
  std::int64_t Dims[3] = { 1, 1, 1 };
  std::int64_t Components = 1;
  std::int64_t BytesPerValue = 1;
};
std::uint64_t CheckGrid(const std::string& path, const VoxelGrid& grid);

/**
 * Refuses a data file that is missing, or shorter than `offset + expected` bytes:
 * "<dataPath>: N bytes of voxel data where the header promises M" (with "truncated").
 */
void CheckDataBytes(const std::string& dataPath, std::uint64_t offset, std::uint64_t expected);

/** Throws "<path>: <reason>" when `values` does not hold one scalar per voxel. */
void CheckOneComponent(const std::string& path, std::int64_t components);
}

namespace lumen
{
/**
 * Counts the whitespace-separated numbers in `path` from `offset`, stopping once `needed` are
 * found; refuses a token that is not a decimal number ("<path>: ASCII voxel data: 'x' at value
 * N is not a number") and too few ("<path>: truncated: N ASCII values where the header
 * promises M").
 */
void CheckAsciiValues(const std::string& path, std::uint64_t offset, std::uint64_t needed);
}

#endif
