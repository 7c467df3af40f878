#include "lumenOptionParsing.h"

#include "lumenError.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

double lumen::ParseNumber(const std::string& option, const std::string& text)
{
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
  {
    throw lumen::Error(option + ": '" + text + "' is not a finite number");
  }
  return value;
}

double lumen::ParseNumber(
  const std::string& option, const std::string& text, double lo, double hi, bool openLow)
{
  const double value = ParseNumber(option, text);
  if (value > hi || value < lo || (openLow && value == lo))
  {
    std::ostringstream os;
    os << option << ": " << text << " is outside " << (openLow ? "(" : "[") << lo << ", " << hi
       << "]";
    throw lumen::Error(os.str());
  }
  return value;
}

int lumen::ParseInteger(const std::string& option, const std::string& text, int lo, int hi)
{
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE)
  {
    throw lumen::Error(option + ": '" + text + "' is not an integer");
  }
  if (value < lo || value > hi)
  {
    throw lumen::Error(option + ": " + text + " is outside [" + std::to_string(lo) + ", " +
      std::to_string(hi) + "]");
  }
  return static_cast<int>(value);
}

std::array<int, 2> lumen::ParseSize(
  const std::string& option, const std::string& text, int lo, int hi)
{
  const auto x = text.find('x');
  const std::string w = x == std::string::npos ? "" : text.substr(0, x);
  const std::string h = x == std::string::npos ? "" : text.substr(x + 1);
  const auto digits = [](const std::string& s)
  { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; };
  if (!digits(w) || !digits(h))
  {
    throw lumen::Error(option + ": '" + text + "' is not WxH");
  }
  return { { ParseInteger(option, w, lo, hi), ParseInteger(option, h, lo, hi) } };
}
