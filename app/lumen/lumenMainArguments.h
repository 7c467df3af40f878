#ifndef lumenMainArguments_h
#define lumenMainArguments_h

#include <string>
#include <vector>

namespace lumen
{
/** The command line of the main window: `lumen [--screenshot FILE.png] [PATH]`. */
struct MainArguments
{
  std::string Path;       // empty: the embedded phantom
  std::string Screenshot; // non-empty: save the window there after the first render, then exit
  bool Help = false;
};

/**
 * Parses the arguments after the program name. Throws lumen::Error on an unknown option, a
 * missing option value or a second PATH.
 */
MainArguments ParseMainArguments(const std::vector<std::string>& arguments);

/** The text of --help. */
const char* MainUsage();
}

#endif
