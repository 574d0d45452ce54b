#include "pipeline/watched_execution.h"

#include <fmt/format.h>

#include "script/plan_state.h"

namespace nesy::pipeline {

WatchedExecution::WatchedExecution(exec::SimulatedExecutor& executor, std::vector<std::vector<pddl::Atom>> predicted,
                                   const CameraSettings& camera, bool look, const std::atomic<bool>* cancel,
                                   Disturbance disturbance, Log log)
    : executor_(executor),
      predicted_(std::move(predicted)),
      camera_(camera),
      look_(look),
      cancel_(cancel),
      disturbance_(std::move(disturbance)),
      log_(std::move(log)) {}

void WatchedExecution::check_cancel() const {
  if (cancel_ != nullptr && cancel_->load()) throw script::PrimitiveError("stopped by the operator", kExecFault);
}

script::Detection WatchedExecution::detect_object(const std::string& label) {
  check_cancel();
  return executor_.detect_object(label);
}

world::Pose WatchedExecution::get_grasp_pose(const std::string& label, const script::Detection& bbox) {
  check_cancel();
  return executor_.get_grasp_pose(label, bbox);
}

void WatchedExecution::pick_up_object(const world::Pose& pose, const std::string& arm) {
  check_cancel();
  executor_.pick_up_object(pose, arm);
  after_step();
}

void WatchedExecution::place_object(const world::Pose& pose, const std::string& arm) {
  check_cancel();
  executor_.place_object(pose, arm);
  after_step();
}

void WatchedExecution::after_step() {
  ++steps_;
  const exec::PrimitiveStep& done = executor_.trace().steps.back();
  for (const std::string& line : done.log) log_("primitive", steps_, line);
  if (disturbance_) {
    world::World w = executor_.world();
    if (disturbance_(steps_, w)) {
      executor_.disturb(w);
      log_("note", steps_, fmt::format("the cell changed after step {} (simulated disturbance)", steps_));
    }
  }
  if (!look_) return;
  ScenePerception seen = perceive_world(executor_.world(), camera_, static_cast<std::uint64_t>(100 + steps_));
  if (steps_ > static_cast<int>(predicted_.size())) {
    // More picks and places than the plan has steps: the effect check should have said so.
    throw script::PrimitiveError(fmt::format("step {} is beyond the plan's {} steps", steps_, predicted_.size()),
                                 kExecFault);
  }
  const perception::PerceptionComparison cmp =
      perception::compare_with_init(seen.atoms, predicted_[static_cast<std::size_t>(steps_ - 1)]);
  // Only what the camera sees confidently stops the arms: a block under others is known
  // from a thin side strip (scores below kConfident), and an atom nothing speaks to is
  // unconfirmed, not contradicted. Those are logged and the run goes on.
  Deviation d;
  d.step = steps_;
  int unconfirmed = 0;
  for (const perception::AtomDisagreement& a : cmp.missing) {
    if (a.evidence.empty() || a.confidence < kConfident) {
      ++unconfirmed;
      continue;
    }
    d.disagreements.push_back(fmt::format("expected {}, {} ({:.2f})", a.atom, a.evidence, a.confidence));
  }
  for (const perception::AtomDisagreement& a : cmp.extra) {
    if (a.confidence < kConfident) {
      ++unconfirmed;
      continue;
    }
    d.disagreements.push_back(fmt::format("not expected: perceived {} ({:.2f})", a.atom, a.confidence));
  }
  if (d.disagreements.empty()) {
    log_("perception", steps_,
         fmt::format("after step {}: the cell agrees with the plan ({} atoms seen{})", steps_, seen.atoms.atoms.size(),
                     unconfirmed > 0 ? fmt::format(", {} not confirmed", unconfirmed) : ""));
    return;
  }
  d.seen = std::move(seen);
  std::string text = fmt::format("after step {} the cell differs from the plan:", steps_);
  for (const std::string& s : d.disagreements) text += " " + s + ";";
  text.pop_back();
  log_("fault", steps_, text);
  deviation_ = std::move(d);
  throw script::PrimitiveError(text, kExecFault);
}

std::vector<std::vector<pddl::Atom>> predicted_states(const pddl::Domain& domain, const std::vector<pddl::Atom>& init,
                                                      const pddl::Plan& plan, std::string& error) {
  std::vector<std::vector<pddl::Atom>> out;
  pddl::Plan prefix;
  for (const pddl::PlanStep& step : plan.steps) {
    prefix.steps.push_back(step);
    script::PlanStates s = script::apply_plan(domain, init, prefix);
    if (!s.ok()) {
      error = s.error;
      return {};
    }
    out.push_back(std::move(*s.final_state));
  }
  return out;
}

}  // namespace nesy::pipeline
