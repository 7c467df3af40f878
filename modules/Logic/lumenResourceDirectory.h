#ifndef lumenResourceDirectory_h
#define lumenResourceDirectory_h

#include <string>

namespace lumen
{
/**
 * The folder of the shipped resources of one kind ("presets", "segments"), found from the running
 * executable: <executable's folder>/../share/lumen/<kind> (the relative part is the install
 * layout's, LUMEN_RESOURCE_DIR_FROM_BIN in cmake/LumenInstallDirs.cmake). That is
 * <prefix>/share/lumen/<kind> for an installed build and, through the links the build creates,
 * the source tree's resources/<kind> for build/bin. The folder may not exist (a program outside
 * both layouts); callers report the missing file.
 */
std::string ShippedResourceDirectory(const std::string& kind);
}

#endif
