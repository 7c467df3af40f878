#ifndef lumenError_h
#define lumenError_h

#include <stdexcept>
#include <string>

namespace lumen
{
/**
 * The one exception type Lumen throws for bad input and failed operations.
 *
 * The message is a single line that names the problem (file, option, value), so that a command
 * can print it as is and exit non-zero.
 */
class Error : public std::runtime_error
{
public:
  explicit Error(const std::string& message);
};
}

#endif
