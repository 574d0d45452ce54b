#pragma once

#include <string>

namespace nesy::about {

// Where resources/ (domains, prompts, robot model, scenes) is: $NESY_RESOURCES if set,
// else the installed share folder if it exists, else the source tree's resources/ (a
// build run from its build folder).
[[nodiscard]] std::string resource_dir();
[[nodiscard]] std::string resource_path(const std::string& relative);

}  // namespace nesy::about
