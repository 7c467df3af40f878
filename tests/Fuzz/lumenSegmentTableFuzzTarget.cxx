// The segment-table fuzz target: the input is the text of a segment table, parsed in memory with
// lumen::ParseSegmentTable. A lumen::Error is a refusal. A table that parses must survive a
// round trip: WriteSegmentTable's text parses again and writes back to the same text. Anything
// else aborts.
#include "lumenFuzzSupport.h"
#include "lumenSegmentTable.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  lumen::fuzz::Initialize();
  const std::string text(reinterpret_cast<const char*>(data), size);
  lumen::fuzz::Guarded(
    [&]
    {
      const lumen::SegmentTable table = lumen::ParseSegmentTable(text, "fuzz-input.json");
      const std::string written = lumen::WriteSegmentTable(table);
      std::string again;
      try
      {
        again = lumen::WriteSegmentTable(lumen::ParseSegmentTable(written, "round-trip.json"));
      }
      catch (const std::exception& e)
      {
        std::fprintf(
          stderr, "lumen fuzz: WriteSegmentTable's text does not parse again: %s\n", e.what());
        std::abort();
      }
      if (again != written)
      {
        std::fprintf(stderr, "lumen fuzz: a segment table's round trip changes it:\n%s\n%s\n",
          written.c_str(), again.c_str());
        std::abort();
      }
    });
  return 0;
}
