#include "robot/joint_motion_planner.h"

#include "robot/joint_math.h"

#include <fmt/format.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>

namespace nesy::robot {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

Joints to_joints(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  Joints q;
  for (std::size_t i = 0; i < kUrJoints; ++i) q[i] = v->values[i];
  return q;
}

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "RRTConnect") return std::make_shared<og::RRTConnect>(si);
  if (name == "RRT") return std::make_shared<og::RRT>(si);
  if (name == "RRTstar") return std::make_shared<og::RRTstar>(si);
  if (name == "BiTRRT") return std::make_shared<og::BiTRRT>(si);
  if (name == "PRM") return std::make_shared<og::PRM>(si);
  if (name == "KPIECE1") return std::make_shared<og::KPIECE1>(si);
  if (name == "BKPIECE1") return std::make_shared<og::BKPIECE1>(si);
  if (name == "LBKPIECE1") return std::make_shared<og::LBKPIECE1>(si);
  if (name == "EST") return std::make_shared<og::EST>(si);
  if (name == "SBL") return std::make_shared<og::SBL>(si);
  return nullptr;
}

// OMPL's own motion validator spaces states by joint-space distance; this one by how far
// the arm's points move (JointMotionPlanner::motion_steps), which is what a block cares about.
class SweptMotionValidator : public ob::MotionValidator {
 public:
  SweptMotionValidator(const ob::SpaceInformationPtr& si, JointMotionPlanner& planner, int arm)
      : ob::MotionValidator(si), planner_(planner), arm_(arm) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool free = !planner_.check_motion(arm_, to_joints(s1), to_joints(s2)).has_value();
    if (free)
      ++valid_;
    else
      ++invalid_;
    return free;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const Joints a = to_joints(s1), b = to_joints(s2);
    const std::size_t n = planner_.motion_steps(arm_, a, b, planner_.settings().max_step);
    // States in order from s1, so the last free one is known when one collides.
    for (std::size_t i = 1; i <= n; ++i) {
      const double t = static_cast<double>(i) / static_cast<double>(n);
      if (planner_.world().arm_collision_at(arm_, lerp(a, b, t))) {
        const double t_valid = static_cast<double>(i - 1) / static_cast<double>(n);
        if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, t_valid, last_valid.first);
        last_valid.second = t_valid;
        ++invalid_;
        return false;
      }
    }
    ++valid_;
    return true;
  }

 private:
  JointMotionPlanner& planner_;
  int arm_;
};

}  // namespace

std::vector<std::string> planner_names() {
  return {"RRTConnect", "RRT", "RRTstar", "BiTRRT", "PRM", "KPIECE1", "BKPIECE1", "LBKPIECE1", "EST", "SBL"};
}

double MotionPlan::length() const {
  double total = 0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) total += distance(waypoints[i - 1], waypoints[i]);
  return total;
}

std::string describe(const Contact& c) {
  return fmt::format("{} touches {}", c.first, c.second);
}

std::string describe(const Joints& q) {
  return fmt::format("({:.3f}, {:.3f}, {:.3f}, {:.3f}, {:.3f}, {:.3f})", q[0], q[1], q[2], q[3], q[4], q[5]);
}

JointMotionPlanner::JointMotionPlanner(CollisionWorld& world, const MotionSettings& settings)
    : world_(world), settings_(settings) {
  static std::once_flag quiet;
  std::call_once(quiet, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
  static std::once_flag seeded;
  if (settings_.seed != 0) std::call_once(seeded, [&] { ompl::RNG::setSeed(settings_.seed); });
  if (!make_planner(settings_.planner,
                    std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(kUrJoints)))) {
    throw std::invalid_argument(
        fmt::format("unknown motion planner '{}' (known: {})", settings_.planner, fmt::join(planner_names(), ", ")));
  }
}

std::size_t JointMotionPlanner::motion_steps(int arm, const Joints& a, const Joints& b, double max_step) const {
  const Joints r = world_.sweep_radii(arm);
  double sweep = 0;
  for (std::size_t i = 0; i < kUrJoints; ++i) sweep += r[i] * std::abs(b[i] - a[i]);
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(sweep / max_step)));
}

std::optional<Contact> JointMotionPlanner::check_state(int arm, const Joints& q) {
  ++states_checked_;
  return world_.arm_collision_at(arm, q);
}

std::optional<Contact> JointMotionPlanner::check_motion(int arm, Joints a, Joints b, double max_step) {
  const double step = max_step > 0 ? max_step : settings_.max_step;
  const std::size_t n = motion_steps(arm, a, b, step);
  std::optional<Contact> found = check_state(arm, b);
  // Then the interior states in bisection order (n/2, n/4 and 3n/4, …): a collision is
  // usually found after a few checks. Every i in 1 … n-1 is odd × 2^k and is visited once,
  // at stride 2^k.
  std::size_t top = 1;
  while (top * 2 < n) top *= 2;
  for (std::size_t stride = top; stride >= 1 && !found && n > 1; stride /= 2) {
    for (std::size_t i = stride; i < n && !found; i += 2 * stride) {
      found = check_state(arm, lerp(a, b, static_cast<double>(i) / static_cast<double>(n)));
    }
  }
  if (!found) found = check_state(arm, a);
  world_.set_joints(arm, a);
  return found;
}

std::optional<Contact> JointMotionPlanner::check_path(int arm, const std::vector<Joints>& path, double max_step) {
  if (path.empty()) return std::nullopt;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (auto c = check_motion(arm, path[i - 1], path[i], max_step)) return c;
  if (path.size() == 1) return check_state(arm, path.front());
  return std::nullopt;
}

MotionResult JointMotionPlanner::plan(int arm, Joints start, Joints goal, const std::vector<Joints>& via, bool sample) {
  const auto began = Clock::now();
  const std::size_t checked_before = states_checked_;
  const std::string& name = world_.arm_name(arm);
  auto fail = [&](const char* code, std::string message) {
    world_.set_joints(arm, start);
    return MotionResult{std::nullopt, MotionFailure{code, std::move(message)}};
  };
  auto done = [&](std::vector<Joints> waypoints, bool direct) {
    world_.set_joints(arm, start);
    MotionPlan p;
    p.waypoints = std::move(waypoints);
    p.direct = direct;
    p.planning_ms = elapsed_ms(began);
    p.states_checked = states_checked_ - checked_before;
    return MotionResult{std::move(p), {}};
  };

  if (auto c = check_state(arm, start)) {
    return fail(kMotionCollision, fmt::format("the {} arm's start configuration {} is in collision: {}", name,
                                              describe(start), describe(*c)));
  }
  if (auto c = check_state(arm, goal)) {
    return fail(kMotionCollision, fmt::format("the {} arm's goal configuration {} is in collision: {}", name,
                                              describe(goal), describe(*c)));
  }
  const std::optional<Contact> blocked = check_motion(arm, start, goal);
  if (!blocked) return done({start, goal}, true);
  for (const Joints& v : via) {
    if (!check_motion(arm, start, v) && !check_motion(arm, v, goal)) return done({start, v, goal}, true);
  }

  if (!sample) {
    return fail(kMotionTimeout, fmt::format("no direct motion for the {} arm from {} to {} (not sampled); the direct "
                                            "motion is blocked: {}",
                                            name, describe(start), describe(goal), describe(*blocked)));
  }
  // Sample within a window around the start and goal (half a turn beyond either, inside the
  // limits): the shortest collision-free motions are there, and a smaller space fills faster.
  auto space = std::make_shared<ob::RealVectorStateSpace>(kUrJoints);
  const JointLimits& limits = world_.kinematics(arm).limits();
  ob::RealVectorBounds bounds(kUrJoints);
  for (std::size_t i = 0; i < kUrJoints; ++i) {
    bounds.setLow(i, std::max(limits.lower[i], std::min(start[i], goal[i]) - std::numbers::pi));
    bounds.setHigh(i, std::min(limits.upper[i], std::max(start[i], goal[i]) + std::numbers::pi));
  }
  space->setBounds(bounds);
  og::SimpleSetup setup(space);
  const ob::SpaceInformationPtr si = setup.getSpaceInformation();
  setup.setStateValidityChecker([this, arm](const ob::State* s) { return !check_state(arm, to_joints(s)); });
  si->setMotionValidator(std::make_shared<SweptMotionValidator>(si, *this, arm));
  setup.setPlanner(make_planner(settings_.planner, si));
  ob::ScopedState<> from(space), to(space);
  for (std::size_t i = 0; i < kUrJoints; ++i) {
    from[i] = start[i];
    to[i] = goal[i];
  }
  setup.setStartAndGoalStates(from, to);
  // A path OMPL accepts is free at max_step; it is then re-checked at a millimetre, where a
  // corner cut close past an obstacle can still touch it. Such a path is planned again (the
  // sampler's next path takes another way), a few times within the same time budget.
  constexpr int kTries = 3;
  const double fine_step = std::min(settings_.max_step, 0.001);
  std::optional<Contact> fine;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(settings_.timeout_s);
  for (int attempt = 0; attempt < kTries; ++attempt) {
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (attempt > 0 && left <= 0) break;
    if (attempt > 0) setup.clear();
    const ob::PlannerStatus status = setup.solve(attempt == 0 ? settings_.timeout_s : left);
    if (status != ob::PlannerStatus::EXACT_SOLUTION && fine) break;  // say what the last path touched
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
      return fail(kMotionTimeout,
                  fmt::format("no collision-free path for the {} arm from {} to {} within {:g} s ({} planner); "
                              "the direct motion is blocked: {}",
                              name, describe(start), describe(goal), settings_.timeout_s, settings_.planner,
                              describe(*blocked)));
    }
    setup.simplifySolution(settings_.simplify_s);
    std::vector<Joints> waypoints;
    for (const ob::State* s : setup.getSolutionPath().getStates()) waypoints.push_back(to_joints(s));
    waypoints.front() = start;
    waypoints.back() = goal;
    fine = check_path(arm, waypoints, fine_step);
    if (!fine) return done(std::move(waypoints), false);
  }
  return fail(kMotionCollision,
              fmt::format("the {} arm's planned paths failed their 1 mm re-check: {}", name, describe(*fine)));
}

}  // namespace nesy::robot
