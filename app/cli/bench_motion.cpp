// `nesyplan bench motion`: every pick and place of seeded stack or rearrange problems,
// planned with real motions by the simulated executor (bench/motion_benchmark.h). Prints
// segments (picks and places), planned, failures by code, median/p95 planning time per
// segment, mean path length, the 1 mm re-check and the goal check. Simulated: no arm moves.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "about/resource_path.h"
#include "bench/motion_benchmark.h"
#include "bench_motion.h"
#include "commands.h"
#include "pddl/diagnostic.h"
#include "pddl/parse.h"
#include "pddl/source_text.h"
#include "robot/robot_model.h"

namespace nesy::cli {
namespace {

struct MotionBenchOptions {
  std::string domain = "stack";
  int problems = 30;
  std::uint64_t seed = 1;
  std::string planner = "RRTConnect";
  double timeout = 2.0;
  std::string robot;  // URDF; default resources/robot/dual_ur5e.urdf
  bool json = false;
};

int run_motion_bench(const MotionBenchOptions& o) {
  const auto kind = world::parse_task_kind(o.domain);
  if (!kind || *kind == world::TaskKind::PickPlace) {
    std::cerr << "nesyplan: bench motion: --domain must be stack or rearrange, not '" << o.domain << "'\n";
    return kExitUsage;
  }
  robot::RobotModel model;
  try {
    model =
        robot::load_robot_model(o.robot.empty() ? robot::default_robot_model_path() : std::filesystem::path(o.robot));
  } catch (const robot::RobotModelError& e) {
    std::cerr << "nesyplan: " << e.what() << "\n";
    return kExitErrors;
  }
  const std::string domain_file = about::resource_path("domains/blocksworld.pddl");
  pddl::Diagnostics diags;
  const auto source = pddl::read_source(domain_file, diags);
  const auto domain = source ? pddl::parse_domain(source->text, domain_file, diags) : std::nullopt;
  if (!domain || diags.has_errors()) {
    std::cerr << "nesyplan: " << domain_file << " does not parse\n";
    return kExitErrors;
  }
  exec::MotionBenchmarkOptions options;
  options.kind = *kind;
  options.problems = o.problems;
  options.seed = o.seed;
  options.executor.motion.motion.planner = o.planner;
  options.executor.motion.motion.timeout_s = o.timeout;
  options.executor.motion.motion.seed = o.seed;
  exec::MotionBenchmarkResult r;
  try {
    r = exec::run_motion_benchmark(model, *domain, options);
  } catch (const std::exception& e) {
    std::cerr << "nesyplan: bench motion: " << e.what() << "\n";
    return kExitErrors;
  }
  const bool clean = r.planned == r.segments && r.verification_failures == 0 && r.goals_reached == r.problems.size() &&
                     r.final_states_exact == r.problems.size();
  if (o.json) {
    nlohmann::json failures = nlohmann::json::object();
    for (const auto& [code, n] : r.failures) failures[code] = n;
    nlohmann::json problems = nlohmann::json::array();
    for (const exec::MotionBenchmarkProblem& p : r.problems) {
      problems.push_back({{"seed", p.seed},
                          {"blocks", p.blocks},
                          {"plan_steps", p.plan_steps},
                          {"planned", p.planned},
                          {"hand_overs", p.hand_overs},
                          {"goal_reached", p.goal_reached},
                          {"final_state_exact", p.final_state_exact},
                          {"failure", p.failure.empty() ? nlohmann::json() : nlohmann::json(p.failure)}});
    }
    std::cout << nlohmann::json{{"domain", o.domain},
                                {"problems", o.problems},
                                {"seed", o.seed},
                                {"planner", o.planner},
                                {"simulated", true},
                                {"segments", r.segments},
                                {"planned", r.planned},
                                {"failures", failures},
                                {"median_ms", r.median_ms},
                                {"p95_ms", r.p95_ms},
                                {"max_ms", r.max_ms},
                                {"mean_path_rad", r.mean_joint_path_rad},
                                {"mean_tcp_path_m", r.mean_tcp_path_m},
                                {"motions", r.motions},
                                {"direct_transits", r.direct_transits},
                                {"sampled_transits", r.sampled_transits},
                                {"rechecked_1mm", r.verified},
                                {"recheck_failures", r.verification_failures},
                                {"hand_overs", r.hand_overs},
                                {"goals_reached", r.goals_reached},
                                {"final_states_exact", r.final_states_exact},
                                {"simulated_seconds", r.simulated_seconds},
                                {"per_problem", problems},
                                {"clean", clean}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << fmt::format("Motion planning, {} problems of '{}' (seed {}, {}, simulated cell)\n", o.problems,
                             o.domain, o.seed, o.planner)
              << fmt::format("  segments         {} picks and places\n", r.segments)
              << fmt::format("  planned          {}\n", r.planned);
    for (const auto& [code, n] : r.failures) std::cout << fmt::format("  failed {:<10}{}\n", code, n);
    std::cout << fmt::format("  planning time    median {:.1f} ms, p95 {:.1f} ms, max {:.1f} ms per segment\n",
                             r.median_ms, r.p95_ms, r.max_ms)
              << fmt::format("  mean path        {:.2f} rad of joint motion, {:.2f} m of tool travel per segment\n",
                             r.mean_joint_path_rad, r.mean_tcp_path_m)
              << fmt::format("  motions          {} ({} direct transits, {} sampled)\n", r.motions, r.direct_transits,
                             r.sampled_transits)
              << fmt::format("  re-check at 1 mm {} motions, {} in collision\n", r.verified, r.verification_failures)
              << fmt::format("  hand-overs       {}\n", r.hand_overs)
              << fmt::format("  goal reached     {} / {} (final state as planned: {})\n", r.goals_reached,
                             r.problems.size(), r.final_states_exact)
              << fmt::format("  clean            {}\n", clean ? "yes" : "NO");
  }
  return clean ? kExitOk : kExitErrors;
}

}  // namespace

std::function<int()> add_bench_motion_command(CLI::App& bench) {
  auto o = std::make_shared<MotionBenchOptions>();
  CLI::App* sub = bench.add_subcommand("motion", "Plan every pick and place of generated problems with real motions");
  sub->add_option("--domain", o->domain, "stack or rearrange");
  sub->add_option("--problems", o->problems, "generated problems")->check(CLI::Range(1, 100000));
  sub->add_option("--seed", o->seed, "seed of the first problem (and of the motion planner)");
  sub->add_option("--planner", o->planner, "OMPL planner (RRTConnect, RRT, PRM, BiTRRT, KPIECE1, …)");
  sub->add_option("--timeout", o->timeout, "seconds per transit for the sampling planner")
      ->check(CLI::Range(0.01, 600.0));
  sub->add_option("--robot", o->robot, "robot model URDF (default: resources/robot/dual_ur5e.urdf)");
  sub->add_flag("--json", o->json, "print the figures as one JSON object");
  return [o, sub] { return sub->parsed() ? run_motion_bench(*o) : -1; };
}

}  // namespace nesy::cli
