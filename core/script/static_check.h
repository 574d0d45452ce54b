#pragma once

// The check before a program runs (docs/pipeline.md stage 7): syntax; names that are not
// defined, or may be used before they are assigned on some path (the paper's most common
// program failure: a pose used before get_grasp_pose); unknown rw primitives, with a
// did-you-mean; wrong argument counts for primitives, builtins and the program's own
// functions. Every finding is a ScriptError worded as CPython would word the failure
// when that line runs, sorted by line: the first is what the LLM is told first.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "script/ast.h"
#include "script/budgets.h"
#include "script/error.h"
#include "script/value.h"

namespace nesy::script {

struct CheckEnvironment {
  std::vector<std::string> globals;                          // predefined: rw, t1 … t6, basket
  std::vector<std::pair<std::string, Signature>> rw_module;  // the primitives of `rw`
};

// The environment bind_rw creates for the default cell.
[[nodiscard]] CheckEnvironment default_check_environment();

[[nodiscard]] std::vector<ScriptError> check_program(std::string_view source, const CheckEnvironment& env,
                                                     const Budgets& budgets = {});
// On an already parsed module. The analysis stops at Budgets::max_check_steps with a
// RuntimeError at the statement it reached, after the findings made until then.
[[nodiscard]] std::vector<ScriptError> check_module(const ast::Module& module, const CheckEnvironment& env,
                                                    const Budgets& budgets = {});

}  // namespace nesy::script
