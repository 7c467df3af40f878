#ifndef lumenTestSupport_h
#define lumenTestSupport_h

#include "lumenRenderSettings.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkImageData;

namespace lumen
{
namespace test
{
/** The third-party data folder: $LUMEN_DATA_DIR, else the LUMEN_DATA_DIR CMake variable. */
std::string DataDirectory();
/** The path of a file in the data folder, or "" when the folder or the file is absent. */
std::string DataFile(const std::string& name);
/** Where tests write what they produce (images, differences): build/Testing/Temporary. */
std::string OutputDirectory();

/** The running GoogleTest case's name: a baseline test is named after its baseline. */
std::string CurrentTestName();

/** Settings for a baseline render: the mapper at 301 × 300 with lumen::scenes::AnteriorView(). */
RenderSettings BaselineSettings(const std::string& mapper);

/**
 * Mean absolute difference over the RGB channels of two unsigned char images of one size, in
 * [0, 1]; the largest difference goes to `maximum` when given.
 */
double MeanAbsoluteDifference(vtkImageData* a, vtkImageData* b, double* maximum = nullptr);

/** Makes sure an X display exists for the whole test process (a private Xvfb if needed). */
void EnsureDisplay();

/**
 * Compares an RGB image with Testing/Data/Baseline/<name>.png (or its _1, _2 ... alternates)
 * through vtkTesting with VTK's default threshold. The produced image is written to the output
 * directory as <name>.png; on failure vtkTesting adds the difference image there. With
 * LUMEN_UPDATE_BASELINES=1 in the environment the produced image becomes the baseline instead.
 * Returns "" on success, else why it failed.
 */
std::string CompareWithBaseline(
  vtkImageData* image, const std::string& name, double threshold = 10.0);

struct ProcessResult
{
  int ExitCode = -1; // the exit status, or -1 when the process did not exit normally
  int Signal = 0;    // the signal that ended it, if any
  std::string Out;
  std::string Err;
};

/**
 * Runs build/bin/<program> with arguments; `environment` entries "KEY=VALUE" set a variable
 * for the child, "-KEY" removes it.
 */
ProcessResult RunProgram(const std::string& program, const std::vector<std::string>& args,
  const std::vector<std::string>& environment = {});
}
}

#endif
