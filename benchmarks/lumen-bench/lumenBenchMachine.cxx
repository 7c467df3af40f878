#include "lumenBenchMachine.h"

#include "lumenBenchGitDescribe.h" // generated at build time (cmake/LumenGitDescribe.cmake)

#include <vtkVersion.h>

#include <sys/utsname.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <thread>

namespace
{
std::string Trim(const std::string& text)
{
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos)
  {
    return "";
  }
  const auto end = text.find_last_not_of(" \t\r");
  return text.substr(begin, end - begin + 1);
}

std::string Unquote(const std::string& text)
{
  if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'') &&
    text.back() == text.front())
  {
    return text.substr(1, text.size() - 2);
  }
  return text;
}
}

std::string lumen::ParseCPUModel(std::istream& cpuinfo)
{
  for (std::string line; std::getline(cpuinfo, line);)
  {
    const auto colon = line.find(':');
    if (colon != std::string::npos && Trim(line.substr(0, colon)) == "model name")
    {
      const std::string model = Trim(line.substr(colon + 1));
      return model.empty() ? "unknown" : model;
    }
  }
  return "unknown";
}

std::string lumen::ParseMemoryTotal(std::istream& meminfo)
{
  for (std::string line; std::getline(meminfo, line);)
  {
    std::istringstream fields(line);
    std::string key, unit;
    double kibibytes = 0.0;
    if (fields >> key >> kibibytes >> unit && key == "MemTotal:" && unit == "kB")
    {
      char text[32];
      std::snprintf(text, sizeof(text), "%.1f GiB", kibibytes / (1024.0 * 1024.0));
      return text;
    }
  }
  return "unknown";
}

std::string lumen::ParseOSName(std::istream& osRelease)
{
  std::string pretty, name;
  for (std::string line; std::getline(osRelease, line);)
  {
    const auto equals = line.find('=');
    if (equals == std::string::npos)
    {
      continue;
    }
    const std::string key = line.substr(0, equals);
    const std::string value = Unquote(Trim(line.substr(equals + 1)));
    if (key == "PRETTY_NAME")
    {
      pretty = value;
    }
    else if (key == "NAME")
    {
      name = value;
    }
  }
  if (!pretty.empty())
  {
    return pretty;
  }
  return name.empty() ? "unknown" : name;
}

std::string lumen::LoadAverage()
{
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(in >> one >> five >> fifteen))
  {
    return "unknown";
  }
  return one + " " + five + " " + fifteen;
}

std::string lumen::CurrentDateUTC()
{
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char date[64];
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M UTC", &utc);
  return date;
}

lumen::MachineInfo lumen::DescribeMachine(const std::string& openGLRenderer)
{
  MachineInfo m;
  m.Cores = std::thread::hardware_concurrency();
  std::ifstream cpuinfo("/proc/cpuinfo");
  m.CPU = ParseCPUModel(cpuinfo);
  std::ifstream meminfo("/proc/meminfo");
  m.Memory = ParseMemoryTotal(meminfo);
  std::ifstream osRelease("/etc/os-release");
  m.OS = ParseOSName(osRelease);
  utsname system{};
  if (uname(&system) == 0)
  {
    m.OS += std::string(", ") + system.sysname + " " + system.release + " " + system.machine;
  }
  m.OpenGL = openGLRenderer.empty() ? "unknown" : openGLRenderer;
  m.VTK = vtkVersion::GetVTKVersion();
  m.Lumen = std::string(LUMEN_VERSION) + " (git " + LUMEN_GIT_DESCRIBE + ")";
  m.Compiler = LUMEN_COMPILER;
  m.BuildType = std::string(LUMEN_BUILD_TYPE).empty() ? "unknown" : LUMEN_BUILD_TYPE;
  m.RenderingArch = LUMEN_RENDERING_ARCH;
  return m;
}
