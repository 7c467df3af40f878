// What lumen-bench reads about the machine: /proc/cpuinfo, /proc/meminfo and os-release text
// (synthetic here), and the description of this machine and build.
#include "lumenBenchMachine.h"

#include <gtest/gtest.h>

#include <sstream>

TEST(BenchMachine, CPUModelIsTheFirstModelNameLine)
{
  std::istringstream cpuinfo("processor\t: 0\nvendor_id\t: AuthenticAMD\n"
                             "model name\t: AMD EPYC 7B13 64-Core Processor\n"
                             "processor\t: 1\nmodel name\t: Another\n");
  EXPECT_EQ(lumen::ParseCPUModel(cpuinfo), "AMD EPYC 7B13 64-Core Processor");
  std::istringstream arm("processor\t: 0\nBogoMIPS\t: 50.00\n");
  EXPECT_EQ(lumen::ParseCPUModel(arm), "unknown");
}

TEST(BenchMachine, MemoryTotalInGiB)
{
  std::istringstream meminfo("MemFree:         1000 kB\nMemTotal:       16303896 kB\n");
  EXPECT_EQ(lumen::ParseMemoryTotal(meminfo), "15.5 GiB");
  std::istringstream none("MemFree: 1000 kB\n");
  EXPECT_EQ(lumen::ParseMemoryTotal(none), "unknown");
}

TEST(BenchMachine, OSNameIsPrettyNameUnquoted)
{
  std::istringstream debian("NAME=\"Debian GNU/Linux\"\nPRETTY_NAME=\"Debian GNU/Linux 12 "
                            "(bookworm)\"\nVERSION_ID=\"12\"\n");
  EXPECT_EQ(lumen::ParseOSName(debian), "Debian GNU/Linux 12 (bookworm)");
  std::istringstream nameOnly("NAME=Plain\n");
  EXPECT_EQ(lumen::ParseOSName(nameOnly), "Plain");
  std::istringstream empty("");
  EXPECT_EQ(lumen::ParseOSName(empty), "unknown");
}

TEST(BenchMachine, DescribesThisMachineAndBuild)
{
  const lumen::MachineInfo m = lumen::DescribeMachine("some renderer");
  EXPECT_GT(m.Cores, 0u);
  EXPECT_EQ(m.OpenGL, "some renderer");
  EXPECT_EQ(lumen::DescribeMachine("").OpenGL, "unknown");
  EXPECT_EQ(m.VTK.rfind("9.", 0), 0u) << m.VTK;
  EXPECT_EQ(m.Lumen.find(" (git "), std::string(LUMEN_TEST_PROJECT_VERSION).size()) << m.Lumen;
  EXPECT_EQ(m.Lumen.rfind(LUMEN_TEST_PROJECT_VERSION, 0), 0u) << m.Lumen;
  EXPECT_EQ(m.BuildType, LUMEN_TEST_BUILD_TYPE);
  EXPECT_FALSE(m.Compiler.empty());
  EXPECT_FALSE(m.OS.empty());
  EXPECT_NE(m.Memory.find(" GiB"), std::string::npos) << m.Memory; // Linux has /proc/meminfo
  EXPECT_NE(lumen::LoadAverage(), "unknown");
}

TEST(BenchMachine, DateIsUTC)
{
  const std::string date = lumen::CurrentDateUTC();
  ASSERT_EQ(date.size(), std::string("2026-12-22 10:29 UTC").size()) << date;
  EXPECT_EQ(date.substr(16), " UTC");
  EXPECT_EQ(date[4], '-');
  EXPECT_EQ(date[13], ':');
}
