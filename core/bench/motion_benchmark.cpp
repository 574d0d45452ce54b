#include "bench/motion_benchmark.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pddl/diagnostic.h"
#include "pddl/parse.h"
#include "planner/planner.h"
#include "robot/joint_math.h"
#include "script/program.h"
#include "script/symbolic_backend.h"
#include "script/translator.h"
#include "world/atoms.h"

namespace nesy::exec {

namespace {

pddl::Plan solve(const pddl::Domain& domain, const world::Scenario& s) {
  pddl::Diagnostics diags;
  const auto problem = pddl::parse_problem(s.problem_pddl, "generated.pddl", diags);
  if (!problem || diags.has_errors()) throw std::runtime_error("a generated problem does not parse");
  planner::SearchOptions options;
  options.limits.time_seconds = 60;
  const planner::PlanResult r = planner::plan(domain, *problem, options);
  if (!r.search) throw std::runtime_error(fmt::format("the planner did not solve generated problem {}", problem->name));
  std::string text;
  for (const std::string& step : r.search.plan) text += (step.front() == '(' ? step : "(" + step + ")") + "\n";
  const auto plan = pddl::parse_plan(text, "plan", diags);
  if (!plan) throw std::runtime_error("the planner's plan does not parse");
  return *plan;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double rank = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const auto hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (v[hi] - v[lo]) * (rank - static_cast<double>(lo));
}

bool holds_all(const std::vector<pddl::Atom>& goal, const std::vector<pddl::Atom>& atoms) {
  const world::AtomDiff d = world::diff_atoms(goal, atoms);
  return d.missing.empty();
}

// Joint-space length and tool travel of one motion (its straight joint segments, the tool
// sampled at eight points on each).
std::pair<double, double> path_lengths(const robot::CollisionWorld& cw, const robot::MotionSegment& m) {
  const robot::UrKinematics& kin = cw.kinematics(m.arm);
  double joints = 0, tool = 0;
  for (std::size_t i = 1; i < m.waypoints.size(); ++i) {
    const robot::Joints& a = m.waypoints[i - 1];
    const robot::Joints& b = m.waypoints[i];
    joints += robot::distance(a, b);
    Eigen::Vector3d last = kin.tool_pose(a).translation();
    for (int k = 1; k <= 8; ++k) {
      const Eigen::Vector3d p = kin.tool_pose(robot::lerp(a, b, k / 8.0)).translation();
      tool += (p - last).norm();
      last = p;
    }
  }
  return {joints, tool};
}

}  // namespace

MotionBenchmarkResult run_motion_benchmark(const robot::RobotModel& model, const pddl::Domain& domain,
                                           const MotionBenchmarkOptions& options) {
  MotionBenchmarkResult out;
  double joint_total = 0, tool_total = 0;
  for (int i = 0; i < options.problems; ++i) {
    const std::uint64_t seed = options.seed + static_cast<std::uint64_t>(i);
    const world::Scenario s = world::generate_scenario(options.kind, seed, options.scenario);
    const world::World& initial = s.scene.world;
    const pddl::Plan plan = solve(domain, s);
    const script::Translation t = script::translate_plan(initial, plan);
    if (!t.ok()) throw std::runtime_error(fmt::format("seed {}: the translator failed: {}", seed, t.error));

    MotionBenchmarkProblem p;
    p.seed = seed;
    p.blocks = initial.blocks.size();
    p.plan_steps = plan.steps.size();
    SimulatedExecutor executor(initial, model, options.executor);
    const script::RunResult run = script::run_robot_program(t.program, executor, initial.cell);
    if (run.error) p.failure = run.error->headline();

    for (const PrimitiveStep& step : executor.trace().steps) {
      if (step.primitive != "pick_up_object" && step.primitive != "place_object") continue;
      if (step.failure_code) {
        ++out.failures[*step.failure_code];
        continue;
      }
      ++p.planned;
      out.planning_ms.push_back(step.planning_ms);
      for (const std::string& line : step.log) p.hand_overs += line.starts_with("hand-over") ? 1 : 0;
      for (std::size_t k = step.first_segment; k < step.end_segment; ++k) {
        const robot::MotionSegment& m = executor.trace().segments[k].motion;
        const auto [j, tool] = path_lengths(executor.collision_world(), m);
        joint_total += j;
        tool_total += tool;
        ++out.motions;
        if (m.kind == robot::SegmentKind::Transit) ++(m.direct ? out.direct_transits : out.sampled_transits);
      }
    }
    // The plan's predicted final state: the same program on the symbolic tracker.
    script::SymbolicBackend symbolic(initial);
    const script::RunResult symbolic_run = script::run_robot_program(t.program, symbolic, initial.cell);
    const std::vector<pddl::Atom> executed = world::to_atoms(executor.world());
    p.goal_reached = !run.error && holds_all(s.expected_goal, executed);
    p.final_state_exact =
        !run.error && !symbolic_run.error && world::diff_atoms(world::to_atoms(symbolic.world()), executed).empty();

    out.segments += p.plan_steps;
    out.planned += p.planned;
    out.hand_overs += p.hand_overs;
    out.goals_reached += p.goal_reached ? 1 : 0;
    out.final_states_exact += p.final_state_exact ? 1 : 0;
    out.verified += executor.verified_segments();
    out.verification_failures += executor.verification_failures();
    out.simulated_seconds += executor.trace().duration();
    out.problems.push_back(std::move(p));
  }
  out.median_ms = percentile(out.planning_ms, 0.5);
  out.p95_ms = percentile(out.planning_ms, 0.95);
  out.max_ms = out.planning_ms.empty() ? 0 : *std::max_element(out.planning_ms.begin(), out.planning_ms.end());
  if (out.planned > 0) {
    out.mean_joint_path_rad = joint_total / static_cast<double>(out.planned);
    out.mean_tcp_path_m = tool_total / static_cast<double>(out.planned);
  }
  return out;
}

}  // namespace nesy::exec
