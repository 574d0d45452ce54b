#include "pipeline/run_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

namespace nesy::pipeline {

std::string describe_lanes(const planner::TwoArmSchedule& schedule, const std::vector<std::string>& plan) {
  static constexpr const char* kArms[2] = {"left", "right"};
  std::string out;
  for (std::size_t lane = 0; lane < schedule.lanes.size(); ++lane) {
    out += fmt::format("; {} arm:", kArms[lane]);
    for (const planner::ScheduledStep& s : schedule.lanes[lane])
      if (s.step < plan.size()) out += " " + plan[s.step];
    out += "\n";
  }
  out += fmt::format("; two-arm makespan: {} slots\n", schedule.makespan);
  return out;
}

std::string dry_run_summary(const exec::ExecutionTrace& trace) {
  std::size_t sampled = 0, hand_overs = 0;
  for (const exec::TimedSegment& s : trace.segments)
    if (s.motion.kind == robot::SegmentKind::Transit && !s.motion.direct) ++sampled;
  for (const exec::PrimitiveStep& step : trace.steps)
    hand_overs += static_cast<std::size_t>(std::count_if(step.log.begin(), step.log.end(), [](const std::string& l) {
      return l.find("hand-over") != std::string::npos;
    }));
  return fmt::format("{} primitives, {} motions ({} sampled), {} hand-over{}, {:.1f} s of simulated motion\n",
                     trace.steps.size(), trace.segments.size(), sampled, hand_overs, hand_overs == 1 ? "" : "s",
                     trace.duration());
}

std::string approval_summary(const pddl::Plan& plan, const std::string& program, const exec::ExecutionTrace& trace) {
  std::map<std::string, int> motions;
  for (const exec::TimedSegment& s : trace.segments) ++motions[s.arm];
  const auto lines = std::count(program.begin(), program.end(), '\n');
  std::string out =
      fmt::format("plan: {} steps; program: {} lines; dry-run: {}", plan.steps.size(), lines, dry_run_summary(trace));
  for (const auto& [arm, count] : motions) out += fmt::format("{} arm: {} motions\n", arm, count);
  out += fmt::format("estimated duration: {:.1f} s at the dry-run's speed\n", trace.duration());
  return out;
}

}  // namespace nesy::pipeline
