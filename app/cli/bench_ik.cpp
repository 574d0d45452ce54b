// `nesyplan bench ik`: UR5e inverse kinematics on seeded random reachable poses (FK of random
// joint vectors within the limits). Prints solves per second and the worst FK(IK(p)) error over
// every returned solution; the timed loop does nothing but solve.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <vector>

#include "bench_ik.h"
#include "commands.h"
#include "robot/ur_kinematics.h"
#include "world/seeded_random.h"

namespace nesy::cli {
namespace {

struct IkBenchOptions {
  int poses = 100000;
  std::uint64_t seed = 1;
  bool json = false;
};

int run_ik_bench(const IkBenchOptions& o) {
  const robot::UrKinematics ur;
  const robot::JointLimits& lim = ur.limits();
  world::SeededRandom rng(o.seed);
  const auto n = static_cast<std::size_t>(o.poses);
  std::vector<robot::Joints> joints(n);
  std::vector<Eigen::Isometry3d> poses(n);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < robot::kUrJoints; ++i)
      joints[k][i] = lim.lower[i] + rng.real() * (lim.upper[i] - lim.lower[i]);
    poses[k] = ur.tool_pose(joints[k]);
  }

  std::vector<robot::IkSolutions> results(n);
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < n; ++k) results[k] = ur.inverse(poses[k]);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  double max_pos = 0, max_rot = 0;
  std::size_t solutions = 0, found = 0;
  for (std::size_t k = 0; k < n; ++k) {
    bool has_source = false;
    for (const robot::Joints& s : results[k]) {
      const Eigen::Isometry3d back = ur.tool_pose(s);
      max_pos = std::max(max_pos, (back.translation() - poses[k].translation()).norm());
      max_rot = std::max(max_rot, (back.linear() - poses[k].linear()).norm());
      bool same = true;
      for (std::size_t i = 0; i < robot::kUrJoints; ++i)
        same = same && std::abs(std::remainder(s[i] - joints[k][i], 2 * std::numbers::pi)) < 1e-6;
      has_source = has_source || same;
    }
    solutions += results[k].size();
    found += has_source ? 1 : 0;
  }
  const double rate = seconds > 0 ? static_cast<double>(n) / seconds : 0.0;
  const bool ok = found == n && max_pos < 1e-9 && max_rot < 1e-9;
  if (o.json) {
    std::cout << nlohmann::json{{"poses", n},
                                {"seed", o.seed},
                                {"seconds", seconds},
                                {"solves_per_s", rate},
                                {"mean_solutions", n ? static_cast<double>(solutions) / static_cast<double>(n) : 0.0},
                                {"source_found", found},
                                {"max_position_error_m", max_pos},
                                {"max_rotation_error", max_rot},
                                {"ok", ok}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << "UR5e analytic IK on random reachable poses (seed " << o.seed << ")\n"
              << "  poses         " << n << "\n"
              << "  time          " << seconds * 1e3 << " ms\n"
              << "  speed         " << rate << " solves/s\n"
              << "  solutions     " << (n ? static_cast<double>(solutions) / static_cast<double>(n) : 0.0)
              << " per pose\n"
              << "  source found  " << found << " / " << n << "\n"
              << "  max error     " << max_pos << " m, " << max_rot << " (rotation, Frobenius)\n"
              << "  clean         " << (ok ? "yes" : "NO") << "\n";
  }
  return ok ? kExitOk : kExitErrors;
}

}  // namespace

std::function<int()> add_bench_ik_command(CLI::App& bench) {
  auto o = std::make_shared<IkBenchOptions>();
  CLI::App* sub = bench.add_subcommand("ik", "UR5e inverse kinematics: solves per second and FK(IK) error");
  sub->add_option("--poses", o->poses, "random reachable poses to solve")->check(CLI::Range(1, 100000000));
  sub->add_option("--seed", o->seed, "seed of the pose generator");
  sub->add_flag("--json", o->json, "print the figures as JSON");
  return [o, sub] { return sub->parsed() ? run_ik_bench(*o) : -1; };
}

}  // namespace nesy::cli
