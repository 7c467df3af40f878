#include "lumenError.h"

#include <algorithm>

namespace
{
std::string OneLine(std::string text)
{
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}
}

lumen::Error::Error(const std::string& message)
  : std::runtime_error(OneLine(message))
{
}
