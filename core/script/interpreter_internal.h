#pragma once

// Internal to the script floor: what interpreter*.cpp and builtins.cpp share (not for other floors).

#include <cstddef>
#include <cstdint>
#include <variant>

#include "script/value.h"

namespace nesy::script::detail {

// O(n) work inside one operation (copying, comparing, repeating) costs n / kWorkPerStep steps.
constexpr std::size_t kWorkPerStep = 64;

// Python's int, which a bool is too.
inline bool is_int(const Value& v) {
  return std::holds_alternative<std::int64_t>(v) || std::holds_alternative<bool>(v);
}
inline std::int64_t as_int(const Value& v) {
  if (const auto* b = std::get_if<bool>(&v)) return *b ? 1 : 0;
  return std::get<std::int64_t>(v);
}

}  // namespace nesy::script::detail
