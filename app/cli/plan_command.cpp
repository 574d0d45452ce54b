#include <algorithm>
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
#include "planner/planner_registry.h"

namespace nesy::cli {
namespace {

// Exit codes in ranges, as Fast Downward's driver has them (README "Command line").
constexpr int kExitUnsolvable = 3;
constexpr int kExitLimit = 4;

struct PlanOptions {
  std::string domain;
  std::string problem;
  std::string search = "astar";
  std::string planner;  // --planner; empty: --search names the built-in engine
  std::string heuristic = "lmcut";
  std::string fd_path;
  std::string alias;
  bool list_planners = false;
  double time_limit = 60;
  double memory_limit_mb = 2048;
  std::uint64_t max_expansions = 0;
  std::string plan_file;
  bool json = false;
};

int run_plan(const PlanOptions& o) {
  if (o.list_planners) {
    std::cout << planner::describe_planners();
    return kExitOk;
  }
  if (o.domain.empty() || o.problem.empty()) {
    std::cerr << "nesyplan plan: DOMAIN and PROBLEM are required (or --list-planners)\n";
    return kExitUsage;
  }
  // --planner wins over --search; "eager-gbfs" is the older name of "gbfs".
  const std::string name = !o.planner.empty() ? o.planner : (o.search == "eager-gbfs" ? "gbfs" : o.search);
  const planner::PlannerInfo* info = planner::find_planner(name);
  if (info == nullptr) {
    std::cerr << "nesyplan plan: unknown planner '" << name << "' (see --list-planners)\n";
    return kExitUsage;
  }
  planner::PlannerOptions planner_options;
  if (info->built_in) {
    planner_options["heuristic"] = o.heuristic;
    if (!o.fd_path.empty() || !o.alias.empty()) {
      std::cerr << "nesyplan plan: warning: --fd-path and --alias apply to --planner fast-downward only\n";
    }
  } else {
    if (!o.fd_path.empty()) planner_options["path"] = o.fd_path;
    if (!o.alias.empty()) planner_options["alias"] = o.alias;
  }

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

  planner::SearchLimits limits;
  limits.time_seconds = o.time_limit;
  limits.memory_bytes = static_cast<std::size_t>(o.memory_limit_mb * 1024 * 1024);
  limits.expansions = o.max_expansions;
  planner::PlanResult r;
  r.search = planner::run_planner(name, *analysis.domain, *analysis.problem, planner_options, limits, &r);
  const planner::SearchResult& s = r.search;
  // The grounder's and the validator's rule: costs are general as soon as one action
  // increases (total-cost); declaring :action-costs alone does not make them so.
  const bool general_cost = std::any_of(analysis.domain->actions.begin(), analysis.domain->actions.end(),
                                        [](const pddl::Action& a) { return !a.effect.increases.empty(); });

  if (s.status == planner::SearchStatus::Solved && !o.plan_file.empty()) {
    std::ofstream out(o.plan_file);
    for (const std::string& step : s.plan) out << step << "\n";
    out << "; cost = " << s.cost << (general_cost ? " (general cost)\n" : " (unit cost)\n");
    if (!out) {
      std::cerr << "nesyplan plan: cannot write " << o.plan_file << "\n";
      return kExitErrors;
    }
  }
  if (o.json) {
    // The grounding is reported for the built-in planners only: Fast Downward grounds on its own.
    std::cout << planner::to_json(r, info->built_in).dump(2) << "\n";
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
  CLI::App* sub = app.add_subcommand("plan", "Solve a PDDL problem with the built-in planner or Fast Downward");
  sub->add_option("DOMAIN", options->domain, "domain file (required unless --list-planners)");
  sub->add_option("PROBLEM", options->problem, "problem file (required unless --list-planners)");
  sub->add_option("--search", options->search, "astar (optimal), gbfs (eager greedy), lazy-gbfs")
      ->check(CLI::IsMember({"astar", "gbfs", "eager-gbfs", "lazy-gbfs"}))
      ->capture_default_str();
  sub->add_option("--planner", options->planner,
                  "astar (built-in, the default), gbfs, lazy-gbfs, fast-downward (an installed Fast Downward); "
                  "overrides --search")
      ->check(CLI::IsMember(planner::planner_names()));
  sub->add_option("--fd-path", options->fd_path, "fast-downward.py to run with --planner fast-downward (else PATH)");
  sub->add_option("--alias", options->alias, "Fast Downward alias for --planner fast-downward (seq-opt-fdss-1)");
  sub->add_flag("--list-planners", options->list_planners, "list the planners with their options and exit");
  sub->add_option("--heuristic", options->heuristic, "lmcut, hmax, add, ff, blind")
      ->check(CLI::IsMember(planner::heuristic_names()))
      ->capture_default_str();
  sub->add_option("--time-limit", options->time_limit, "seconds, 0 for none (Fast Downward: --overall-time-limit)")
      ->capture_default_str();
  sub->add_option("--memory-limit", options->memory_limit_mb,
                  "MiB for the search's tables (Fast Downward: --overall-memory-limit), 0 for none")
      ->capture_default_str();
  sub->add_option("--max-expansions", options->max_expansions, "0 for none");
  sub->add_option("--plan-file", options->plan_file, "write the plan here (IPC format)");
  sub->add_flag("--json", options->json, "print the result as one JSON object");
  sub->footer("Exit status: 0 solved, 3 proven unsolvable, 4 limit reached, 1 input errors, 2 usage.");
  return [options] { return run_plan(*options); };
}

}  // namespace nesy::cli
