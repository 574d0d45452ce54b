#pragma once

#include <string>
#include <utility>
#include <vector>

namespace nesy::about {

// NeSyPlan's version and the versions of the libraries core is built on, as
// `nesyplan --version` prints them: the runtime's own answer where a library gives one
// (assimp, libcurl, OpenCV), the compiled-against headers' otherwise.
[[nodiscard]] std::string version();
[[nodiscard]] std::vector<std::pair<std::string, std::string>> library_versions();

}  // namespace nesy::about
