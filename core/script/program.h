#pragma once

// One call for what the pipeline and the CLI do with a robot program: check it, then run
// it in the sandbox against a backend, with the rw API bound to the scene's cell.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "script/budgets.h"
#include "script/error.h"
#include "script/robot_backend.h"
#include "world/cell.h"

namespace nesy::script {

struct RunResult {
  std::optional<ScriptError> error;  // none: the program ran to its end
  std::string output;                // what it printed
  std::int64_t steps = 0;
  [[nodiscard]] bool ok() const { return !error.has_value(); }
};

// "RuntimeError: program size budget exceeded: N bytes (limit M)" at line 1 (failure code
// code.type, like every budget). Also what `nesyplan script` reports for a file over the
// budget, found by its size before it is read.
[[nodiscard]] ScriptError program_too_large(std::uintmax_t bytes, const Budgets& budgets = {});

// Static check for a program bound to `cell`'s rw API (see static_check.h).
[[nodiscard]] std::vector<ScriptError> check_robot_program(std::string_view source, const world::Cell& cell,
                                                           const Budgets& budgets = {});

// Parses and runs (no static check: callers run check_robot_program first when they want
// it, as the pipeline does). Never throws for anything the program does.
[[nodiscard]] RunResult run_robot_program(std::string_view source, RobotBackend& backend, const world::Cell& cell,
                                          const Budgets& budgets = {});

}  // namespace nesy::script
