#ifndef lumenVolumeFuzzInput_h
#define lumenVolumeFuzzInput_h

#include <cstddef>
#include <cstdint>
#include <string>

namespace lumen
{
namespace fuzz
{
/**
 * One volume-file input: the bytes are written to InputDirectory()/`name` (the extension picks
 * the reader) and loaded with lumen::LoadVolumeFile, the path every user of a volume file takes:
 * the reader, then the geometry policy (docs/geometry-policy.md). A lumen::Error is a refusal; a
 * volume that is returned must keep LoadVolumeFile's contract, or the process aborts (a finding):
 * a single-component scalar image with one value per point, every dimension at least 1, and a
 * geometry that issue 16's policy allows (finite, positive spacing, a finite origin and a finite,
 * non-singular direction).
 */
void ReadVolumeInput(const std::uint8_t* data, std::size_t size, const std::string& name);

/** The same, for bytes that ReadVolumeInput gzip-compresses first (a .nii.gz of a .nii). */
void ReadGzipVolumeInput(const std::uint8_t* data, std::size_t size, const std::string& name);
}
}

#endif
