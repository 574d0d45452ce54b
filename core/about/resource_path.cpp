#include "about/resource_path.h"

#include <cstdlib>
#include <filesystem>

namespace nesy::about {

std::string resource_dir() {
  if (const char* env = std::getenv("NESY_RESOURCES"); env != nullptr && *env != '\0') return env;
  if (std::filesystem::is_directory(NESY_INSTALLED_RESOURCE_DIR)) return NESY_INSTALLED_RESOURCE_DIR;
  return NESY_SOURCE_RESOURCE_DIR;
}

std::string resource_path(const std::string& relative) {
  return resource_dir() + "/" + relative;
}

}  // namespace nesy::about
