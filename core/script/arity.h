#pragma once

// Argument-count checking with CPython's messages, shared by the interpreter (at the call)
// and the static check (before running), so both say the same thing:
//   get_grasp_pose() missing 1 required positional argument: 'bbox'
//   pick_up_object() takes 1 positional argument but 2 were given
//   len() takes exactly one argument (2 given)
//   range expected at most 3 arguments, got 4

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "script/value.h"

namespace nesy::script {

// The TypeError message, or nullopt when `positional` arguments and these keyword names
// fit the signature.
[[nodiscard]] std::optional<std::string> arity_error(std::string_view name, const Signature& signature,
                                                     std::size_t positional, const std::vector<std::string>& keywords);

}  // namespace nesy::script
