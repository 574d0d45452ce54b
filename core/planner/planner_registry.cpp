#include "planner/planner_registry.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <sstream>

#include "planner/fast_downward.h"
#include "planner/heuristic.h"
#include "planner/search.h"

namespace nesy::planner {
namespace {

PlannerOption heuristic_option() {
  return {"heuristic", "lmcut",
          "lmcut (admissible, the default for optimal search), hmax (admissible), add, ff (with preferred "
          "operators; usually best for greedy search), blind",
          heuristic_names()};
}

PlannerOption preferred_operators_option() {
  return {"preferred-operators",
          "true",
          "expand the heuristic's preferred operators first (ff gives them)",
          {"true", "false"}};
}

std::vector<PlannerInfo> make_registry() {
  std::vector<PlannerInfo> r;
  r.push_back({"astar",
               "built-in A*: optimal with an admissible heuristic, ties broken towards lower h",
               true,
               {heuristic_option()}});
  r.push_back({"gbfs",
               "built-in eager greedy best-first search: fast, not optimal",
               true,
               {heuristic_option(), preferred_operators_option()}});
  r.push_back({"lazy-gbfs",
               "built-in lazy greedy best-first search (deferred evaluation): fast, not optimal",
               true,
               {heuristic_option(), preferred_operators_option()}});
  r.push_back({"fast-downward",
               "an installed Fast Downward run as a process in a private temporary folder (optional)",
               false,
               {{"path", "", "fast-downward.py to run (or its checkout folder); empty: found on PATH", {}},
                {"alias", "seq-opt-fdss-1", "Fast Downward's --alias (any of its aliases)", {}},
                {"time-limit",
                 "",
                 "seconds, passed as --overall-time-limit; empty: the run's time limit (seq-opt-fdss-1 needs one)",
                 {}}}});
  return r;
}

std::optional<bool> parse_bool(const std::string& v) {
  if (v == "true" || v == "1" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "0" || v == "no" || v == "off") return false;
  return std::nullopt;
}

SearchResult error(const std::string& planner, const std::string& message) {
  SearchResult r;
  r.status = SearchStatus::Error;
  r.planner = planner;
  r.explanation = message;
  return r;
}

}  // namespace

const PlannerOption* PlannerInfo::option(const std::string& option_name) const {
  for (const PlannerOption& o : options) {
    if (o.name == option_name) return &o;
  }
  return nullptr;
}

const std::vector<PlannerInfo>& planners() {
  static const std::vector<PlannerInfo> registry = make_registry();
  return registry;
}

const PlannerInfo* find_planner(const std::string& name) {
  for (const PlannerInfo& p : planners()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const PlannerInfo& p : planners()) names.push_back(p.name);
  return names;
}

std::string describe_planners() {
  std::ostringstream out;
  for (const PlannerInfo& p : planners()) {
    out << p.name << (p.built_in ? "" : " (external)") << ": " << p.doc << "\n";
    for (const PlannerOption& o : p.options) {
      out << "  " << o.name << " (default: " << (o.default_value.empty() ? "none" : o.default_value) << ")";
      if (!o.choices.empty()) {
        out << " [";
        for (std::size_t i = 0; i < o.choices.size(); ++i) out << (i ? "|" : "") << o.choices[i];
        out << "]";
      }
      out << ": " << o.doc << "\n";
    }
  }
  return out.str();
}

SearchResult run_planner(const std::string& name, const pddl::Domain& domain, const pddl::Problem& problem,
                         const PlannerOptions& options, const SearchLimits& limits, PlanResult* details,
                         const std::function<void(const SearchProgress&)>& progress) {
  const PlannerInfo* info = find_planner(name);
  if (info == nullptr) return error(name, "unknown planner '" + name + "'");
  PlannerOptions values;
  for (const PlannerOption& o : info->options) values[o.name] = o.default_value;
  for (const auto& [key, value] : options) {
    const PlannerOption* o = info->option(key);
    if (o == nullptr) return error(name, "planner '" + name + "' has no option '" + key + "'");
    if (!o->choices.empty() && std::find(o->choices.begin(), o->choices.end(), value) == o->choices.end()) {
      return error(name, "option '" + key + "' of planner '" + name + "' cannot be '" + value + "'");
    }
    values[key] = value;
  }

  if (!info->built_in) {  // fast-downward
    FastDownwardOptions fd;
    fd.path = values["path"];
    if (!values["alias"].empty()) fd.alias = values["alias"];
    fd.time_limit_seconds = limits.time_seconds;
    if (!values["time-limit"].empty()) {
      char* end = nullptr;
      const double t = std::strtod(values["time-limit"].c_str(), &end);
      if (end == values["time-limit"].c_str() || *end != '\0' || t < 0) {
        return error(name, "option 'time-limit' of planner '" + name + "' must be a number of seconds");
      }
      fd.time_limit_seconds = t;
    }
    fd.memory_limit_bytes = limits.memory_bytes;
    fd.cancel = limits.cancel;
    const auto start = std::chrono::steady_clock::now();
    SearchResult r = run_fast_downward(domain, problem, fd);
    if (details != nullptr) {
      *details = PlanResult{};
      details->search = r;
      details->total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return r;
  }

  SearchOptions search;
  search.algorithm = *parse_algorithm(name);
  search.heuristic = values["heuristic"];
  search.preferred_operators = parse_bool(values["preferred-operators"]).value_or(true);
  search.limits = limits;
  search.progress = progress;
  PlanResult r = plan(domain, problem, search);
  SearchResult s = r.search;
  if (details != nullptr) *details = std::move(r);
  return s;
}

}  // namespace nesy::planner
