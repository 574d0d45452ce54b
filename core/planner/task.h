#pragma once

// A grounded planning task: facts and operators over integer ids, the form every
// heuristic and search works on. Built from a checked domain and problem by ground();
// independent of the PDDL tree afterwards.

#include <cstdint>
#include <string>
#include <vector>

namespace nesy::planner {

using FactId = std::uint32_t;
using OperatorId = std::uint32_t;
using Cost = std::int64_t;

struct Operator {
  std::string name;             // "(unstack blue red)", as a plan file writes it
  std::vector<FactId> pre;      // must hold
  std::vector<FactId> neg_pre;  // must not hold (:negative-preconditions)
  std::vector<FactId> add;
  std::vector<FactId> del;  // without the facts also in add (add wins, as in PDDL)
  Cost cost = 1;
};

struct GroundingStats {
  std::size_t objects = 0;
  std::size_t schemas = 0;
  std::size_t facts = 0;                // reachable fluent facts kept
  std::size_t static_facts = 0;         // true static facts folded into operators
  std::size_t operators = 0;            // reachable operators kept
  std::size_t candidate_operators = 0;  // instantiations tried (after type filtering)
  std::size_t groups = 0;               // instances of the domain's invariants kept
  double seconds = 0;
};

// Facts of which at most one holds in every reachable state (exactly one when
// `exactly_one`): one instance of a domain invariant (pddl/invariants.h), e.g. the places
// of block red {(on red blue), (on red green), (on-table red t1), ..., (holding red)}.
struct FactGroup {
  std::vector<FactId> facts;  // sorted
  bool exactly_one = false;
};

struct Task {
  std::vector<std::string> facts;  // "(on a b)"
  std::vector<Operator> operators;
  std::vector<FactId> init;        // the facts true initially (all others false)
  std::vector<FactId> goal;        // must hold at the end
  std::vector<FactId> goal_false;  // must not hold at the end (negative goal literals)
  bool unit_cost = true;
  // Instances of the domain's invariants that the initial state satisfies; the state
  // encoding packs each into one multi-valued variable.
  std::vector<FactGroup> groups;
  GroundingStats stats;

  [[nodiscard]] std::size_t fact_count() const { return facts.size(); }
};

}  // namespace nesy::planner
