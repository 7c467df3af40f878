#ifndef lumenMainArguments_h
#define lumenMainArguments_h

#include <string>
#include <vector>

namespace lumen
{
/**
 * The command line of the main window:
 * `lumen [--mapper NAME] [--labels PATH] [--segments FILE.json|NAME] [--screenshot FILE.png]
 * [PATH]`.
 */
struct MainArguments
{
  std::string Path;       // empty: the embedded phantom
  std::string Mapper;     // empty: the 3D view's default (lumen-raycast); else a built-in method
  std::string Screenshot; // non-empty: save the window there after the first render, then exit
  std::string Labels;     // a label map on the volume's grid, for the Segments dock
  std::string Segments;   // a segment table file or shipped name (lumen::SegmentTablePath)
  bool ResampleLabels = false; // nearest-label resampling of --labels on another grid
  bool Help = false;
};

/**
 * Parses the arguments after the program name. Throws lumen::Error on an unknown option, a
 * missing option value, a mapper that lumen::BuiltinRenderingMethods() does not know or a
 * second PATH.
 */
MainArguments ParseMainArguments(const std::vector<std::string>& arguments);

/** The text of --help. */
std::string MainUsage();
}

#endif
