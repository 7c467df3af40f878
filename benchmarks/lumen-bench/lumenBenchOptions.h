#ifndef lumenBenchOptions_h
#define lumenBenchOptions_h

#include <array>
#include <string>
#include <vector>

namespace lumen
{
/** lumen-bench's command line. */
struct BenchOptions
{
  std::string OutputDirectory; // --out, required
  std::vector<std::string> Scenes{ "phantom", "aneurism", "aorta", "abdomen" };
  std::vector<std::string> Mappers{ "lumen-raycast", "vtk-fixed", "vtk-gpu" };
  std::array<int, 2> Size{ { 512, 512 } };
  int Frames = 5;
  /**
   * --rounds: how often each scene's mappers and settings are all timed, every other round in
   * reverse order; a row's median pools the frames of every round.
   */
  int Rounds = 2;
  int Views = 3;
  /** --slices: the slice counts of methods that take one (lumen-slice3d). */
  std::vector<int> Slices;
  std::string DataDirectory; // --data-dir; the compiled-in LUMEN_DATA_DIR by default
  /** --markdown: results.md is also written here (e.g. docs/benchmark-results.md); "" for none. */
  std::string MarkdownFile;
  bool Help = false;
};

/**
 * Parses the arguments (without the program name). Throws lumen::Error with a one-line message
 * naming the option and value on anything unknown, missing or out of range. Mapper names are
 * checked against the rendering-method registry; --slices needs a listed method that takes a
 * slice count.
 */
BenchOptions ParseBenchOptions(const std::vector<std::string>& args);

/**
 * The command line as run, for results.md: the arguments (argv[0] first) joined by spaces, each
 * one that a POSIX shell would split or expand put in single quotes.
 */
std::string BenchCommandLine(const std::vector<std::string>& argv);

/** The --help text: every option, what is measured and what is written. */
std::string BenchUsage();
}

#endif
