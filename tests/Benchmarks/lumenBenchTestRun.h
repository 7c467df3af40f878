#ifndef lumenBenchTestRun_h
#define lumenBenchTestRun_h

#include "lumenBenchReport.h"

#include <string>
#include <vector>

namespace lumen
{
namespace test
{
/**
 * A small synthetic benchmark run for the report writer: scenes "box" (two views) and "ball"
 * (one view), a skipped scene "gone", lumen-raycast and vtk-fixed rows whose speed-ups are known
 * (box: 3.00x at spacing*4, none at spacing/1; ball: 1.50x at equal error), fixed machine fields.
 */
struct BenchTestRun
{
  BenchRun Run;
  std::vector<BenchRow> Rows;
  std::vector<ReferenceRow> References;
};

BenchTestRun MakeBenchTestRun();

/** The file's whole text ("" when it cannot be read). */
std::string ReadText(const std::string& path);
}
}

#endif
