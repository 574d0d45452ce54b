#include "script/effect_check.h"

#include <fmt/format.h>

#include <map>

#include "script/plan_state.h"
#include "script/program.h"
#include "script/symbolic_backend.h"
#include "world/atoms.h"

namespace nesy::script {

namespace {

// Where a block stands, as the atom of the domain that says it.
std::map<std::string, std::string> placement_atoms(const std::vector<pddl::Atom>& atoms) {
  std::map<std::string, std::string> out;
  for (const pddl::Atom& a : atoms) {
    if ((a.predicate == "on" || a.predicate == "on-table") && a.args.size() == 2) out[a.args[0].name] = atom_text(a);
    if (a.predicate == "holding" && a.args.size() == 1) out[a.args[0].name] = atom_text(a);
  }
  return out;
}

std::string where_program_left(const world::Block& b) {
  if (b.on.kind == world::Support::Kind::Held) {
    return b.on.id.empty() ? fmt::format("{} in a gripper", b.id) : fmt::format("{} in the {} gripper", b.id, b.on.id);
  }
  return fmt::format("{} on {}", b.id, b.on.id);
}

}  // namespace

std::string EffectCheck::mismatch_text() const {
  std::string out;
  for (const std::string& m : mismatches) out += fmt::format("{}: {}\n", kEffectMismatchCode, m);
  return out;
}

EffectCheck check_effect(std::string_view program, const world::World& initial, const pddl::Domain& domain,
                         const pddl::Plan& plan, const Budgets& budgets) {
  EffectCheck result;
  const PlanStates predicted = apply_plan(domain, world::to_atoms(initial), plan);
  if (!predicted.ok()) {
    result.plan_error = predicted.error;
    return result;
  }
  SymbolicBackend tracker(initial);
  const RunResult run = run_robot_program(program, tracker, initial.cell, budgets);
  result.output = run.output;
  result.log = tracker.log();
  if (!run.ok()) {
    result.error = run.error;
    return result;
  }
  const auto expected = placement_atoms(*predicted.final_state);
  const auto actual = placement_atoms(world::to_atoms(tracker.world()));
  for (const world::Block& b : tracker.world().blocks) {
    const auto e = expected.find(b.id);
    const auto a = actual.find(b.id);
    const std::string want = e == expected.end() ? "" : e->second;
    const std::string got = a == actual.end() ? "" : a->second;
    // Held blocks: the domain's (holding x) has no arm, so any gripper matches it.
    if (want == got) continue;
    result.mismatches.push_back(
        fmt::format("program leaves {}; plan expects {}", where_program_left(b), want.empty() ? "it nowhere" : want));
  }
  return result;
}

}  // namespace nesy::script
