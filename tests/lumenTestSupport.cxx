#include "lumenTestSupport.h"

#include "lumenHeadlessDisplay.h"
#include "lumenSceneCameras.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkTesting.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <memory>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

std::string lumen::test::DataDirectory()
{
  const char* env = std::getenv("LUMEN_DATA_DIR");
  return env && *env ? env : LUMEN_DATA_DIR;
}

std::string lumen::test::DataFile(const std::string& name)
{
  const std::string path = DataDirectory() + "/" + name;
  return vtksys::SystemTools::FileExists(path, true) ? path : std::string();
}

std::string lumen::test::OutputDirectory()
{
  vtksys::SystemTools::MakeDirectory(LUMEN_TEST_OUTPUT_DIR);
  return LUMEN_TEST_OUTPUT_DIR;
}

std::string lumen::test::CurrentTestName()
{
  return ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

lumen::RenderSettings lumen::test::BaselineSettings(const std::string& mapper)
{
  RenderSettings s;
  s.Mapper = mapper;
  s.Size = { { 301, 300 } };
  s.Camera = lumen::scenes::AnteriorView().Camera;
  return s;
}

double lumen::test::MeanAbsoluteDifference(vtkImageData* a, vtkImageData* b, double* maximum)
{
  const auto* pa = static_cast<const unsigned char*>(a->GetScalarPointer());
  const auto* pb = static_cast<const unsigned char*>(b->GetScalarPointer());
  const int components = a->GetNumberOfScalarComponents();
  const vtkIdType n = a->GetNumberOfPoints();
  double sum = 0, most = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double d = std::abs(pa[components * i + c] - pb[components * i + c]) / 255.0;
      sum += d;
      most = std::max(most, d);
    }
  }
  if (maximum)
  {
    *maximum = most;
  }
  return sum / (3.0 * n);
}

void lumen::test::EnsureDisplay()
{
  static std::unique_ptr<lumen::HeadlessDisplay> display(new lumen::HeadlessDisplay);
}

std::string lumen::test::CompareWithBaseline(
  vtkImageData* image, const std::string& name, double threshold)
{
  const std::string produced = OutputDirectory() + "/" + name + ".png";
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(produced.c_str());
  writer->SetInputData(image);
  writer->Write();

  const std::string baseline = std::string(LUMEN_BASELINE_DIR) + "/" + name + ".png";
  const char* update = std::getenv("LUMEN_UPDATE_BASELINES");
  if (update && std::string(update) == "1")
  {
    vtksys::SystemTools::CopyFileAlways(produced, baseline);
    return "";
  }
  if (!vtksys::SystemTools::FileExists(baseline, true))
  {
    return "no baseline " + baseline + " (run with LUMEN_UPDATE_BASELINES=1 to create it from " +
      produced + ")";
  }
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument(baseline.c_str());
  testing->AddArgument("-T");
  testing->AddArgument(OutputDirectory().c_str());
  std::ostringstream log;
  const int result = testing->RegressionTest(produced, threshold, log);
  if (result == vtkTesting::PASSED)
  {
    return "";
  }
  return "image differs from " + baseline + " (produced " + produced + ", difference " +
    OutputDirectory() + "/" + name + ".diff.png): " + log.str();
}

lumen::test::ProcessResult lumen::test::RunProgram(const std::string& program,
  const std::vector<std::string>& args, const std::vector<std::string>& environment)
{
  ProcessResult result;
  const std::string dir = OutputDirectory();
  const std::string stem = dir + "/run-" + std::to_string(getpid());
  const std::string outPath = stem + ".out";
  const std::string errPath = stem + ".err";
  const std::string path = std::string(LUMEN_BIN_DIR) + "/" + program;

  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(path.c_str()));
  for (const auto& a : args)
  {
    argv.push_back(const_cast<char*>(a.c_str()));
  }
  argv.push_back(nullptr);

  // Entries "KEY=VALUE" set a variable, "-KEY" removes it.
  std::vector<std::string> env;
  auto keyOf = [](const std::string& entry) { return entry.substr(0, entry.find('=')); };
  for (char** e = environ; *e; ++e)
  {
    bool replaced = false;
    for (const auto& o : environment)
    {
      const std::string key = o[0] == '-' ? o.substr(1) : keyOf(o);
      replaced = replaced || keyOf(*e) == key;
    }
    if (!replaced)
    {
      env.emplace_back(*e);
    }
  }
  for (const auto& o : environment)
  {
    if (o[0] != '-')
    {
      env.push_back(o);
    }
  }
  std::vector<char*> envp;
  for (auto& e : env)
  {
    envp.push_back(const_cast<char*>(e.c_str()));
  }
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(
    &actions, STDOUT_FILENO, outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(
    &actions, STDERR_FILENO, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, path.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
  {
    result.Err = "cannot start " + path;
    return result;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status))
  {
    result.ExitCode = WEXITSTATUS(status);
  }
  else if (WIFSIGNALED(status))
  {
    result.Signal = WTERMSIG(status);
  }
  auto slurp = [](const std::string& file)
  {
    std::ifstream in(file);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  };
  result.Out = slurp(outPath);
  result.Err = slurp(errPath);
  return result;
}
