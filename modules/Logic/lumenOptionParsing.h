#ifndef lumenOptionParsing_h
#define lumenOptionParsing_h

#include <array>
#include <string>

namespace lumen
{
/**
 * Command-line values shared by Lumen's commands. Each throws lumen::Error with a one-line
 * message naming the option and the value when the text is malformed or out of range.
 */

/** A finite number (strtod syntax, whole text). */
double ParseNumber(const std::string& option, const std::string& text);
/** A finite number in [lo, hi], or in (lo, hi] when openLow. */
double ParseNumber(
  const std::string& option, const std::string& text, double lo, double hi, bool openLow = false);
/** A decimal integer in [lo, hi]. */
int ParseInteger(const std::string& option, const std::string& text, int lo, int hi);
/** "WxH" with each side a decimal integer in [lo, hi]. */
std::array<int, 2> ParseSize(const std::string& option, const std::string& text, int lo, int hi);
}

#endif
