#include "llm/prompt_values.h"

#include <fmt/format.h>

#include "pddl/writer.h"

namespace nesy::llm {

namespace {

std::string pose_text(const world::Pose& p) {
  return fmt::format("{:.3f}, {:.3f}, {:.3f}, {:g}, {:g}, {:g}, {:g}", p.position.x, p.position.y, p.position.z,
                     p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w);
}

}  // namespace

std::string sections_value(const world::Cell& cell) {
  std::string out;
  for (const world::TableSection& s : cell.sections) out += (out.empty() ? "" : ", ") + s.id + " (" + s.label + ")";
  return out;
}

std::string section_poses_value(const world::Cell& cell) {
  std::string out;
  for (const world::TableSection& s : cell.sections) out += s.id + " (" + s.label + "): " + pose_text(s.pose) + "\n";
  out += cell.basket.id + ": " + pose_text(cell.basket.pose) + "\n";
  return out;
}

std::string arms_value(const world::Cell& cell) {
  std::string out;
  for (const world::Arm& a : cell.arms) {
    out += fmt::format("{}{} (base at {:.3f}, {:.3f})", out.empty() ? "" : ", ", a.id, a.base.position.x,
                       a.base.position.y);
  }
  return out;
}

std::string plan_value(const pddl::Plan& plan) {
  std::string out;
  for (const pddl::PlanStep& s : plan.steps) out += pddl::to_pddl(s) + "\n";
  return out;
}

}  // namespace nesy::llm
