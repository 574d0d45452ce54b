#include "llm/sim_program.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pddl/writer.h"

namespace nesy::llm {

namespace {

// Where a block put on `target` ends up, in the table plane (nullopt if unknown).
std::optional<world::Vec3> target_position(const world::World& w, const std::string& target) {
  if (const world::Pose* p = w.cell.place_pose(target)) return p->position;
  if (const auto p = world::pose_of(w, target)) return p->position;
  return std::nullopt;
}

// The arm for one move: the one whose farther reach (to the block, to where it goes) is
// the shorter. Reachability proper and hand-overs are core/robot's (issue 6).
std::string choose_arm(const world::World& w, const std::string& block, std::optional<world::Vec3> destination) {
  std::string best = w.cell.arms.empty() ? "arm" : w.cell.arms.front().id;
  const auto pose = world::pose_of(w, block);
  if (!pose) return best;
  double best_reach = std::numeric_limits<double>::infinity();
  for (const world::Arm& arm : w.cell.arms) {
    const auto distance = [&](const world::Vec3& p) {
      return std::hypot(arm.base.position.x - p.x, arm.base.position.y - p.y);
    };
    const double reach = std::max(distance(pose->position), destination ? distance(*destination) : 0.0);
    if (reach < best_reach) {
      best_reach = reach;
      best = arm.id;
    }
  }
  return best;
}

std::string quoted(const std::string& s) {
  return "\"" + s + "\"";
}

struct Line {
  std::string text;
  std::string primitive;  // the rw primitive the line calls, "" for comments
};

// Misspells the primitive of one random call line, as models do: rw.pick_up, rw.get_grasp_pos.
bool misspell_one_call(std::vector<Line>& lines, world::SeededRandom& random) {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> misspellings = {
      {"pick", {"pick_up", "pickup", "grasp"}},
      {"place", {"put", "place_at", "putdown"}},
      {"get_grasp_pose", {"get_grasp_pos", "grasp_pose", "get_pick_pose"}},
      {"get_place_pose", {"get_place_pos", "get_placement_pose", "place_pose_of"}}};
  std::vector<std::size_t> calls;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!lines[i].primitive.empty()) calls.push_back(i);
  }
  if (calls.empty()) return false;
  Line& line = lines[random.pick(calls)];
  for (const auto& [right, wrong] : misspellings) {
    if (line.primitive != right) continue;
    const std::string from = "rw." + right + "(";
    line.text.replace(line.text.find(from), from.size(), "rw." + random.pick(wrong) + "(");
    return true;
  }
  return false;
}

}  // namespace

SimulatedProgram simulated_program(const world::World& world, const pddl::Plan& plan, std::optional<FaultKind> fault,
                                   world::SeededRandom& random) {
  world::World w = world;  // advanced step by step to know where each block is
  std::string holding_arm;
  std::vector<Line> lines;
  bool first_pick = true;
  bool applied = false;
  for (std::size_t index = 0; index < plan.steps.size(); ++index) {
    const pddl::PlanStep& step = plan.steps[index];
    const std::string& a = step.action;
    if ((a == "pickup" || a == "unstack" || a == "putdown" || a == "stack") && step.args.size() != 2) {
      return {std::nullopt, "step " + pddl::to_pddl(step) + ": '" + a + "' takes two arguments"};
    }
    lines.push_back({"# " + pddl::to_pddl(step), ""});
    if (a == "pickup" || a == "unstack") {
      const std::string& block = step.args[0];
      world::Block* b = w.block(block);
      if (b == nullptr) return {std::nullopt, "step " + pddl::to_pddl(step) + ": there is no block '" + block + "'"};
      const bool placed_next = index + 1 < plan.steps.size() && plan.steps[index + 1].args.size() == 2 &&
                               (plan.steps[index + 1].action == "putdown" || plan.steps[index + 1].action == "stack");
      holding_arm =
          choose_arm(w, block, placed_next ? target_position(w, plan.steps[index + 1].args[1]) : std::nullopt);
      Line grasp{"grasp_pose = rw.get_grasp_pose(" + quoted(block) + ")", "get_grasp_pose"};
      Line pick{"rw.pick(" + quoted(holding_arm) + ", grasp_pose)", "pick"};
      if (first_pick && fault == FaultKind::PoseBeforeGrasp) {
        // The pose is used one line before it is computed: a NameError in the sandbox.
        lines.push_back(pick);
        lines.push_back(grasp);
        applied = true;
      } else {
        lines.push_back(grasp);
        lines.push_back(pick);
      }
      first_pick = false;
      b->on = world::Support::held(holding_arm);
    } else if (a == "putdown" || a == "stack") {
      const std::string& block = step.args[0];
      const std::string& target = step.args[1];
      world::Block* b = w.block(block);
      if (b == nullptr) return {std::nullopt, "step " + pddl::to_pddl(step) + ": there is no block '" + block + "'"};
      const std::string arm = holding_arm.empty() ? choose_arm(w, block, target_position(w, target)) : holding_arm;
      lines.push_back({"place_pose = rw.get_place_pose(" + quoted(target) + ")", "get_place_pose"});
      lines.push_back({"rw.place(" + quoted(arm) + ", place_pose)", "place"});
      b->on = a == "stack" ? world::Support::block(target) : world::Support::table(target);
      holding_arm.clear();
    } else {
      return {std::nullopt, "step " + pddl::to_pddl(step) +
                                ": the simulator translates only pickup, putdown, "
                                "stack and unstack"};
    }
  }
  if (fault == FaultKind::MisspelledPrimitive) applied = misspell_one_call(lines, random);
  SimulatedText out;
  if (lines.empty()) out.text = "# The plan is empty: the goal already holds.\nprint(\"nothing to do\")\n";
  for (const Line& l : lines) out.text += l.text + "\n";
  if (applied) out.fault = fault;
  return {std::move(out), {}};
}

}  // namespace nesy::llm
