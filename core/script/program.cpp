#include "script/program.h"

#include <fmt/format.h>

#include "script/interpreter.h"
#include "script/parser.h"
#include "script/rw_api.h"
#include "script/static_check.h"

namespace nesy::script {

namespace {

std::optional<ScriptError> oversized(std::string_view source, const Budgets& budgets) {
  if (source.size() <= budgets.max_source_bytes) return std::nullopt;
  return program_too_large(source.size(), budgets);
}

}  // namespace

ScriptError program_too_large(std::uintmax_t bytes, const Budgets& budgets) {
  return ScriptError("RuntimeError",
                     fmt::format("program size budget exceeded: {} bytes (limit {})", bytes, budgets.max_source_bytes),
                     1);
}

std::vector<ScriptError> check_robot_program(std::string_view source, const world::Cell& cell, const Budgets& budgets) {
  CheckEnvironment env;
  env.globals = predefined_names(cell);
  env.rw_module = rw_primitives();
  return check_program(source, env, budgets);
}

RunResult run_robot_program(std::string_view source, RobotBackend& backend, const world::Cell& cell,
                            const Budgets& budgets) {
  RunResult result;
  if (auto e = oversized(source, budgets)) {
    result.error = std::move(e);
    return result;
  }
  Interpreter interp(budgets);
  try {
    ParseLimits limits;
    limits.max_string_length = budgets.max_string;
    const ast::Module module = parse_program(source, limits);
    bind_rw(interp, backend, cell);
    interp.run(module);
  } catch (const ScriptError& e) {
    result.error = e;
  }
  result.output = interp.output();
  result.steps = interp.steps();
  return result;
}

}  // namespace nesy::script
