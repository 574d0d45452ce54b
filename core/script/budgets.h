#pragma once

// The sandbox's limits. A robot program comes from an LLM and drives real arms, so every
// resource it can consume is bounded, and exceeding a bound is an ordinary Python-style
// error at the offending line ("RuntimeError: step budget exceeded ..."), never a hang or
// an OS kill. Defaults are far above what a pick-and-place program of a few dozen moves
// needs (docs/script.md, "Budgets").

#include <cstddef>
#include <cstdint>

namespace nesy::script {

struct Budgets {
  std::int64_t max_steps = 100'000;          // statements, loop iterations, calls, and O(n) work / 64
  std::size_t max_collection = 100'000;      // items in one list, tuple or dict
  std::size_t max_string = 1'000'000;        // characters in one string (literals included)
  std::size_t max_memory_cells = 4'000'000;  // items + characters/16 allocated over the whole run
  int max_depth = 50;                        // nested calls of the program's own functions
  double max_seconds = 5.0;                  // wall clock for one run
  std::size_t max_source_bytes = 1'000'000;  // the program text itself
  std::size_t max_output = 100'000;          // characters printed
  std::size_t max_check_steps = 10'000'000;  // the static check's analysis steps (static_check.h)
};

}  // namespace nesy::script
