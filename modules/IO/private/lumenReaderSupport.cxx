#include "lumenReaderSupport.h"

#include "lumenError.h"
#include "lumenStderrCapture.h"
#include "lumenVTKMessageCapture.h"

#include <vtkAlgorithm.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>

#include <cmath>
#include <regex>
#include <sstream>

namespace
{
// VTK's errors and warnings also go to vtkLogger (loguru), which prints them on stderr unless a
// command switched it off, as "[date] (   0.034s) [thread]  file.cxx:30  ERR| text", coloured
// on a terminal. Those lines are VTKMessageCapture's already, so they are dropped, and so are
// the colour codes.
std::string WithoutLoggerLines(const std::string& text)
{
  static const std::regex escape("\x1b\\[[0-9;]*m");
  static const std::regex logger("\\(\\s*[0-9.]+s\\) \\[[^\\]]*\\]");
  std::istringstream lines(std::regex_replace(text, escape, ""));
  std::string line;
  std::string kept;
  while (std::getline(lines, line))
  {
    if (!std::regex_search(line, logger))
      kept += line + "\n";
  }
  return kept;
}
}

void lumen::UpdateReader(const std::string& path, vtkAlgorithm* reader, bool printedIsError)
{
  VTKMessageCapture messages;
  std::string printed;
  {
    StderrCapture capture;
    reader->Update();
    printed = OneLine(WithoutLoggerLines(capture.Finish()));
  }
  if (messages.HasError())
  {
    throw Error(
      path + ": " + messages.FirstError() + (printed.empty() ? "" : " (" + printed + ")"));
  }
  if (printedIsError && !printed.empty())
    throw Error(path + ": " + printed);
}

void lumen::SetDirectionColumns(
  vtkImageData* image, const std::array<std::array<double, 3>, 3>& axes)
{
  vtkNew<vtkMatrix3x3> direction;
  for (int c = 0; c < 3; ++c)
  {
    const double n =
      std::sqrt(axes[c][0] * axes[c][0] + axes[c][1] * axes[c][1] + axes[c][2] * axes[c][2]);
    const bool scale = std::isfinite(n) && n > 0;
    for (int r = 0; r < 3; ++r)
      direction->SetElement(r, c, scale ? axes[c][r] / n : axes[c][r]);
  }
  image->SetDirectionMatrix(direction);
}
