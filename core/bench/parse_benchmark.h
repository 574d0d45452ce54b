#pragma once

#include <cstddef>
#include <string_view>

namespace nesy::pddl {

struct ParseBenchmark {
  std::size_t bytes = 0;  // size of the generated problem
  std::size_t atoms = 0;  // :init facts in it
  int runs = 0;
  double best_s = 0;  // fastest parse + check
  double median_s = 0;
  double mb_per_s = 0;  // bytes / median, in 10^6 bytes per second
  bool clean = false;   // the problem parsed and checked without errors
};

// Generates a blocksworld problem of about `bytes` bytes and times parse + check against
// `domain_text` `runs` times. Wall-clock figures: a benchmark, never a test assertion.
[[nodiscard]] ParseBenchmark run_parse_benchmark(std::string_view domain_text, std::size_t bytes, int runs);

}  // namespace nesy::pddl
