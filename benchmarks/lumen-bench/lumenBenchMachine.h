#ifndef lumenBenchMachine_h
#define lumenBenchMachine_h

#include <iosfwd>
#include <string>

namespace lumen
{
/**
 * The machine and build a benchmark run measured, as results.md states them. Fields that cannot
 * be read are "unknown".
 */
struct MachineInfo
{
  unsigned Cores = 0;    // std::thread::hardware_concurrency(): logical CPUs
  std::string CPU;       // /proc/cpuinfo's first "model name"
  std::string Memory;    // /proc/meminfo's MemTotal, in GiB ("15.6 GiB")
  std::string OS;        // /etc/os-release's PRETTY_NAME and uname's system and release
  std::string OpenGL;    // the render window's OpenGL renderer string
  std::string VTK;       // vtkVersion::GetVTKVersion()
  std::string Lumen;     // the project version and, when built from a git checkout, git describe
  std::string Compiler;  // CMake's compiler id and version
  std::string BuildType; // CMAKE_BUILD_TYPE
  std::string RenderingArch; // the -march the rendering core is compiled with, if any
};

/** Reads /proc, /etc/os-release and uname and adds what was known at build time. */
MachineInfo DescribeMachine(const std::string& openGLRenderer);

/** The value of the first "model name" line of /proc/cpuinfo text; "unknown" without one. */
std::string ParseCPUModel(std::istream& cpuinfo);

/** MemTotal of /proc/meminfo text in GiB with one decimal ("15.6 GiB"); "unknown" without it. */
std::string ParseMemoryTotal(std::istream& meminfo);

/** PRETTY_NAME of os-release text, unquoted; NAME when it lacks one; "unknown" without both. */
std::string ParseOSName(std::istream& osRelease);

/** The 1, 5 and 15 minute load averages from /proc/loadavg ("unknown" without it). */
std::string LoadAverage();

/** Now, in UTC: "2026-12-22 10:29 UTC". */
std::string CurrentDateUTC();
}

#endif
