#include "lumenResourceDirectory.h"

#include <vtksys/SystemTools.hxx>

#ifndef LUMEN_RESOURCE_DIR_FROM_BIN
#error "LUMEN_RESOURCE_DIR_FROM_BIN must be defined by the build"
#endif

std::string lumen::ShippedResourceDirectory(const std::string& kind)
{
  const std::string self = vtksys::SystemTools::GetRealPath("/proc/self/exe");
  const std::string bin = vtksys::SystemTools::GetFilenamePath(self);
  return vtksys::SystemTools::CollapseFullPath(
    std::string(LUMEN_RESOURCE_DIR_FROM_BIN) + "/" + kind, bin);
}
