#pragma once

// Shared by the robot-program suites: scenes, the domain, plans, and running a program
// the way the pipeline does (static check, then the run or the effect check), reduced to
// its first error line.

#include <QtTest>
#include <optional>
#include <string>

#include "pddl/parse.h"
#include "script/effect_check.h"
#include "script/program.h"
#include "script/symbolic_backend.h"
#include "support/pddl_test_helpers.h"
#include "world/scene_file.h"

namespace nesy::test {

inline world::World scene_world(const std::string& name) {
  const world::SceneLoad load = world::load_scene(resource_path("scenes/" + name + ".scene.json"));
  if (!load.ok()) qFatal("scene %s: %s", name.c_str(), load.error.c_str());
  return load.scene->world;
}

inline pddl::Domain blocksworld() {
  pddl::Diagnostics diags;
  auto d = pddl::parse_domain(read_file(resource_path("domains/blocksworld.pddl")), "blocksworld.pddl", diags);
  if (!d || diags.has_errors()) qFatal("blocksworld.pddl does not parse");
  return *d;
}

inline pddl::Plan plan_from_text(const std::string& text) {
  pddl::Diagnostics diags;
  auto p = pddl::parse_plan(text, "plan", diags);
  if (!p || diags.has_errors()) qFatal("plan does not parse: %s", text.c_str());
  return *p;
}

// "ok", or the first line the LLM would be told: the static check's first finding, the
// run's error headline, or the first effect mismatch.
inline std::string first_error_line(const std::string& program, const world::World& w,
                                    const std::optional<pddl::Plan>& plan, const script::Budgets& budgets = {}) {
  const auto findings = script::check_robot_program(program, w.cell, budgets);
  if (!findings.empty()) return findings.front().headline();
  if (plan) {
    const script::EffectCheck check = script::check_effect(program, w, blocksworld(), *plan, budgets);
    if (!check.plan_error.empty()) return "plan: " + check.plan_error;
    if (check.error) return check.error->headline();
    if (!check.mismatches.empty()) return std::string(script::kEffectMismatchCode) + ": " + check.mismatches.front();
    return "ok";
  }
  script::SymbolicBackend tracker(w);
  const script::RunResult run = script::run_robot_program(program, tracker, w.cell, budgets);
  return run.ok() ? "ok" : run.error->headline();
}

}  // namespace nesy::test
