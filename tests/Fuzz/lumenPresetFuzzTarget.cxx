// The preset fuzz target: the input is the text of a preset, parsed in memory with
// lumen::ParsePreset. A lumen::Error is a refusal. A preset that parses is applied to a
// vtkVolumeProperty (lumen::ApplyPreset, which must not throw) and must survive a round trip:
// WritePreset's text parses again and writes back to the same text. Anything else aborts.
#include "lumenFuzzSupport.h"
#include "lumenPreset.h"
#include "lumenVolumePropertyBuilder.h"

#include <vtkNew.h>
#include <vtkVolumeProperty.h>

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
      const lumen::Preset preset = lumen::ParsePreset(text, "fuzz-input.json");
      vtkNew<vtkVolumeProperty> property;
      lumen::ApplyPreset(preset, property);
      const std::string written = lumen::WritePreset(preset);
      std::string again;
      try
      {
        again = lumen::WritePreset(lumen::ParsePreset(written, "round-trip.json"));
      }
      catch (const std::exception& e)
      {
        std::fprintf(stderr, "lumen fuzz: WritePreset's text does not parse again: %s\n", e.what());
        std::abort();
      }
      if (again != written)
      {
        std::fprintf(stderr, "lumen fuzz: a preset's round trip changes it:\n%s\n%s\n",
          written.c_str(), again.c_str());
        std::abort();
      }
    });
  return 0;
}
