#ifndef lumenSegmentArguments_h
#define lumenSegmentArguments_h

#include <map>
#include <string>
#include <vector>

namespace lumen
{
/**
 * lumen-segment's command line: OPERATION then options, each "--name VALUE". Which options an
 * operation takes is fixed (SegmentOptionsOf); any other is a usage error, so nothing given is
 * ignored. Parsing only checks the shape; values are checked where they are used.
 */
struct SegmentArguments
{
  bool Help = false;
  std::string Operation;
  std::map<std::string, std::vector<std::string>> Options; // "--seed" -> every value given

  bool Has(const std::string& option) const { return this->Options.count(option) > 0; }
  /** The value of a once-only option; throws lumen::Error when it is missing. */
  const std::string& Required(const std::string& option) const;
  /** The value of a once-only option, or `fallback`. */
  std::string Optional(const std::string& option, const std::string& fallback) const;
};

/** The operations, in --help order. */
const std::vector<std::string>& SegmentOperations();

/** The options an operation accepts (with "--" prefix); empty for an unknown operation. */
std::vector<std::string> SegmentOptionsOf(const std::string& operation);

/** Options that may be given more than once. */
bool IsRepeatableSegmentOption(const std::string& option);

/** Parses argv; throws lumen::Error (a usage error) naming the option or value. */
SegmentArguments ParseSegmentArguments(int argc, char* argv[]);

/** The --help text. */
const char* SegmentUsage();
}

#endif
