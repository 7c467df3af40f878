#ifndef lumenFuzzMutations_h
#define lumenFuzzMutations_h

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace lumen
{
namespace fuzz
{
using Bytes = std::vector<std::uint8_t>;

/** Which mutations the replay driver makes, beyond the byte-level ones every target gets. */
struct MutationSettings
{
  /** Text formats: numbers replaced by extreme ones, lines deleted, duplicated or cut short. */
  bool Text = false;
  /** Binary headers: little-endian 2-, 4- and 8-byte fields overwritten in the first N bytes. */
  std::size_t FieldBytes = 0;
  /** Tokens inserted at line starts or over bytes (libFuzzer's -dict file, ReadDictionary). */
  std::vector<Bytes> Tokens;
};

/** The quoted entries of a libFuzzer dictionary file (name="value", \\, \" and \xNN escapes). */
std::vector<Bytes> ReadDictionary(const std::string& path);

/**
 * One deterministic mutation of `seed`; its kind and place come from `random`, and `what`
 * describes it for the report. Half of the places fall in the first 2 KiB, where the headers are.
 */
Bytes Mutate(
  const Bytes& seed, const MutationSettings& settings, std::mt19937& random, std::string& what);
}
}

#endif
