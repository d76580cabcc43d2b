#include "vision/core/resources.h"

#include <cstdlib>

namespace sv::vision {

std::filesystem::path ResourcesDir() {
  if (const char* env = std::getenv("SV_RESOURCES_DIR"); env && *env) return env;
  return SV_RESOURCES_DIR;
}

}  // namespace sv::vision
