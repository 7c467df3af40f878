#ifndef lumenRenderArguments_h
#define lumenRenderArguments_h

#include "lumenRenderSettings.h"

#include <string>
#include <vector>

namespace lumen
{
struct RenderArguments
{
  RenderSettings Settings;
  bool Help = false;
  bool ListMappers = false;
  bool ListPresets = false;
};

/**
 * Parses lumen-render's command line (ARCHITECTURE.md) into settings. Values are checked here:
 * unknown options, missing or malformed values and absurd parameters throw lumen::Error with a
 * message that names the option and the value. Whether the chosen mapper supports what is asked
 * is checked later, against the registry.
 */
RenderArguments ParseRenderArguments(const std::vector<std::string>& args);

/** The --help text. */
std::string RenderUsage();
}

#endif
