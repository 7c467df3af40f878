// lumen-bench's command line: --markdown and the command line the results page states.
#include "lumenBenchOptions.h"
#include "lumenError.h"

#include <gtest/gtest.h>

TEST(BenchOptions, MarkdownTakesAFile)
{
  EXPECT_EQ(lumen::ParseBenchOptions({ "--out", "o" }).MarkdownFile, "");
  EXPECT_EQ(lumen::ParseBenchOptions({ "--out", "o", "--markdown", "docs/benchmark-results.md" })
              .MarkdownFile,
    "docs/benchmark-results.md");
  EXPECT_THROW(lumen::ParseBenchOptions({ "--out", "o", "--markdown" }), lumen::Error);
  EXPECT_THROW(lumen::ParseBenchOptions({ "--out", "o", "--markdown", "" }), lumen::Error);
  EXPECT_NE(lumen::BenchUsage().find("--markdown FILE"), std::string::npos);
}

TEST(BenchOptions, CommandLineIsQuotedForTheShell)
{
  EXPECT_EQ(lumen::BenchCommandLine({ "build/bin/lumen-bench", "--out", "/tmp/bd", "--scenes",
              "phantom,aorta", "--data-dir", "/work/shared/data" }),
    "build/bin/lumen-bench --out /tmp/bd --scenes phantom,aorta --data-dir /work/shared/data");
  EXPECT_EQ(lumen::BenchCommandLine(
              { "lumen-bench", "--out", "/tmp/a b", "--data-dir", "it's", "--markdown", "" }),
    "lumen-bench --out '/tmp/a b' --data-dir 'it'\\''s' --markdown ''");
  EXPECT_EQ(
    lumen::BenchCommandLine({ "lumen-bench", "--out", "$HOME/*" }), "lumen-bench --out '$HOME/*'");
}
