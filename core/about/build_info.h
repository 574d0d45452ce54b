#pragma once

#include <string>
#include <utility>
#include <vector>

namespace nesy::about {

// NeSyPlan's version and the versions of the libraries core is built against, as
// `nesyplan --version` prints them.
[[nodiscard]] std::string version();
[[nodiscard]] std::vector<std::pair<std::string, std::string>> library_versions();

}  // namespace nesy::about
