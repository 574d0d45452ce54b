#pragma once

// range objects: a handle carrying (start, stop, step), walked lazily by `for`, so
// `for i in range(10**9)` costs steps (and hits the step budget), not memory.

#include <cstdint>

#include "script/value.h"

namespace nesy::script {

struct Range {
  std::int64_t start = 0;
  std::int64_t stop = 0;
  std::int64_t step = 1;  // never 0
};

class Interpreter;

[[nodiscard]] Value make_range(Interpreter& interp, const Range& range);
[[nodiscard]] const Range* as_range(const Value& v);  // nullptr when v is not a range
[[nodiscard]] std::int64_t range_length(const Range& r);

}  // namespace nesy::script
