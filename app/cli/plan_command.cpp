#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "pddl/analysis.h"
#include "pddl/diagnostic_format.h"
#include "pddl/plan_validator.h"
#include "planner/heuristic.h"
#include "planner/planner.h"

namespace nesy::cli {
namespace {

// Exit codes in ranges, as Fast Downward's driver has them (DESIGN.md §5).
constexpr int kExitUnsolvable = 3;
constexpr int kExitLimit = 4;

struct PlanOptions {
  std::string domain;
  std::string problem;
  std::string search = "astar";
  std::string heuristic = "lmcut";
  double time_limit = 60;
  double memory_limit_mb = 2048;
  std::uint64_t max_expansions = 0;
  std::string plan_file;
  bool json = false;
};

int run_plan(const PlanOptions& o) {
  pddl::Diagnostics diags;
  const auto domain = pddl::read_source(o.domain, diags);
  const auto problem = pddl::read_source(o.problem, diags);
  pddl::Analysis analysis;
  if (domain && problem) analysis = pddl::analyze(*domain, &*problem);
  diags.append(analysis.diagnostics);
  if (!domain || !problem || !analysis.ok() || !analysis.problem) {
    for (const pddl::Diagnostic& d : diags.items()) {
      const std::string_view text = (domain && d.file == domain->path)     ? std::string_view(domain->text)
                                    : (problem && d.file == problem->path) ? std::string_view(problem->text)
                                                                           : std::string_view();
      std::cerr << pddl::format_diagnostic(d, text);
    }
    if (o.json) std::cout << nlohmann::json{{"status", "error"}, {"explanation", "input errors"}}.dump(2) << "\n";
    return kExitErrors;
  }

  planner::SearchOptions options;
  options.algorithm = *planner::parse_algorithm(o.search);
  options.heuristic = o.heuristic;
  options.limits.time_seconds = o.time_limit;
  options.limits.memory_bytes = static_cast<std::size_t>(o.memory_limit_mb * 1024 * 1024);
  options.limits.expansions = o.max_expansions;
  const planner::PlanResult r = planner::plan(*analysis.domain, *analysis.problem, options);
  const planner::SearchResult& s = r.search;

  if (s.status == planner::SearchStatus::Solved && !o.plan_file.empty()) {
    std::ofstream out(o.plan_file);
    for (const std::string& step : s.plan) out << step << "\n";
    out << "; cost = " << s.cost
        << (r.grounding.operators > 0 && analysis.domain->has_requirement(":action-costs") ? " (general cost)\n"
                                                                                           : " (unit cost)\n");
    if (!out) {
      std::cerr << "nesyplan plan: cannot write " << o.plan_file << "\n";
      return kExitErrors;
    }
  }
  if (o.json) {
    nlohmann::json j{{"status", planner::to_string(s.status)},
                     {"plan", s.plan},
                     {"cost", s.cost},
                     {"expanded", s.stats.expanded},
                     {"generated", s.stats.generated},
                     {"evaluated", s.stats.evaluated},
                     {"search_time_s", s.stats.search_seconds},
                     {"total_time_s", r.total_seconds},
                     {"peak_search_memory_bytes", s.stats.peak_memory_bytes},
                     {"planner", s.planner},
                     {"grounding",
                      {{"facts", r.grounding.facts},
                       {"operators", r.grounding.operators},
                       {"static_facts", r.grounding.static_facts},
                       {"seconds", r.grounding.seconds}}}};
    if (s.stats.initial_h) j["initial_h"] = *s.stats.initial_h;
    if (s.status == planner::SearchStatus::Limit) j["limit"] = planner::to_string(s.limit);
    if (!s.explanation.empty()) j["explanation"] = s.explanation;
    std::cout << j.dump(2) << "\n";
  } else if (s.status == planner::SearchStatus::Solved) {
    for (const std::string& step : s.plan) std::cout << step << "\n";
    std::cout << "; cost = " << s.cost << ", " << s.plan.size() << " steps, " << s.stats.expanded << " expanded, "
              << s.stats.generated << " generated, search " << s.stats.search_seconds << " s, total " << r.total_seconds
              << " s, " << s.planner << "\n";
  } else {
    std::cout << planner::to_string(s.status) << ": " << s.explanation << "\n";
  }
  switch (s.status) {
    case planner::SearchStatus::Solved:
      return kExitOk;
    case planner::SearchStatus::Unsolvable:
      return kExitUnsolvable;
    case planner::SearchStatus::Limit:
      return kExitLimit;
    case planner::SearchStatus::Error:
      return kExitErrors;
  }
  return kExitErrors;
}

}  // namespace

Command add_plan_command(CLI::App& app) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* sub = app.add_subcommand("plan", "Solve a PDDL problem with the built-in planner");
  sub->add_option("DOMAIN", options->domain, "domain file")->required();
  sub->add_option("PROBLEM", options->problem, "problem file")->required();
  sub->add_option("--search", options->search, "astar (optimal), gbfs (eager greedy), lazy-gbfs")
      ->check(CLI::IsMember({"astar", "gbfs", "eager-gbfs", "lazy-gbfs"}))
      ->capture_default_str();
  sub->add_option("--heuristic", options->heuristic, "lmcut, hmax, add, ff, blind")
      ->check(CLI::IsMember(planner::heuristic_names()))
      ->capture_default_str();
  sub->add_option("--time-limit", options->time_limit, "seconds, 0 for none")->capture_default_str();
  sub->add_option("--memory-limit", options->memory_limit_mb, "MiB for the search's tables, 0 for none")
      ->capture_default_str();
  sub->add_option("--max-expansions", options->max_expansions, "0 for none");
  sub->add_option("--plan-file", options->plan_file, "write the plan here (IPC format)");
  sub->add_flag("--json", options->json, "print the result as one JSON object");
  sub->footer("Exit status: 0 solved, 3 proven unsolvable, 4 limit reached, 1 input errors, 2 usage.");
  return [options] { return run_plan(*options); };
}

}  // namespace nesy::cli
