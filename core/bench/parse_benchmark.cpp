#include "bench/parse_benchmark.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include "bench/synthetic_problem.h"
#include "pddl/checker.h"
#include "pddl/domain_index.h"
#include "pddl/parse.h"

namespace nesy::pddl {

ParseBenchmark run_parse_benchmark(std::string_view domain_text, std::size_t bytes, int runs) {
  ParseBenchmark result;
  Diagnostics domain_diagnostics;
  const auto domain = parse_domain(domain_text, "domain.pddl", domain_diagnostics);
  if (!domain || domain_diagnostics.has_errors()) return result;
  const DomainIndex index(*domain);
  const std::string text = synthetic_blocksworld_problem(bytes);
  result.bytes = text.size();
  result.runs = std::max(1, runs);

  std::vector<double> seconds;
  bool clean = true;
  for (int i = 0; i < result.runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    Diagnostics diags;
    const auto problem = parse_problem(text, "synthetic.pddl", diags);
    if (problem) check_problem(index, *problem, "synthetic.pddl", diags);
    const auto stop = std::chrono::steady_clock::now();
    seconds.push_back(std::chrono::duration<double>(stop - start).count());
    clean = clean && problem && !diags.has_errors();
    if (problem) result.atoms = problem->init.size();
  }
  std::sort(seconds.begin(), seconds.end());
  result.best_s = seconds.front();
  result.median_s = seconds[seconds.size() / 2];
  result.mb_per_s = static_cast<double>(result.bytes) / 1e6 / result.median_s;
  result.clean = clean;
  return result;
}

}  // namespace nesy::pddl
