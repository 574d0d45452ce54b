#include "script/translator.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>

#include "script/value.h"
#include "world/object_label.h"

namespace nesy::script {

namespace {

// Metres to the micrometre, so that three 5 cm blocks read 0.15, not 0.15000000000000002.
double micrometres(double v) {
  return std::round(v * 1e6) / 1e6;
}

bool is_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0])) != 0) return false;
  for (const char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') return false;
  }
  return s != "rw";
}

std::string quoted(const std::string& s) {
  return repr(make_str(s));
}

std::string step_text(const pddl::PlanStep& step) {
  std::string out = "(" + step.action;
  for (const std::string& a : step.args) out += " " + a;
  return out + ")";
}

class Writer {
 public:
  explicit Writer(world::World w) : world_(std::move(w)) {}

  Translation run(const pddl::Plan& plan) {
    Translation t;
    out_ = fmt::format("# Deterministic translation of a {}-step plan.\n", plan.steps.size());
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
      const pddl::PlanStep& s = plan.steps[i];
      out_ += "# " + step_text(s) + "\n";
      const std::string error = step(s);
      if (!error.empty()) {
        t.error = fmt::format("step {} {}: {}", i + 1, step_text(s), error);
        return t;
      }
    }
    t.program = std::move(out_);
    return t;
  }

 private:
  std::string step(const pddl::PlanStep& s) {
    const auto arg = [&](std::size_t i) { return i < s.args.size() ? s.args[i] : std::string(); };
    if (s.args.size() != 2) return fmt::format("'{}' needs two arguments", s.action);
    if (s.action == "pickup" || s.action == "unstack") return pick(arg(0), arg(1), s.action == "unstack");
    if (s.action == "putdown" || s.action == "stack") return place(arg(0), arg(1), s.action == "stack");
    return fmt::format("the translator knows pickup, putdown, stack and unstack, not '{}'", s.action);
  }

  std::string pick(const std::string& id, const std::string& from, bool from_block) {
    world::Block* b = world_.block(id);
    if (b == nullptr) return fmt::format("there is no block '{}' in the scene", id);
    const world::Support expected = from_block ? world::Support::block(from) : world::Support::table(from);
    if (!(b->on == expected)) return fmt::format("'{}' is not on '{}'", id, from);
    if (world_.block_on(id) != nullptr) return fmt::format("'{}' is not clear", id);
    const std::string label = quoted(world::detection_label(world_, *b));
    out_ += fmt::format("bbox = rw.detect_object({})\n", label);
    out_ += fmt::format("grasp_pose = rw.get_grasp_pose({}, bbox)\n", label);
    out_ += "rw.pick_up_object(grasp_pose)\n";
    b->on = world::Support::held("");
    return {};
  }

  std::string place(const std::string& id, const std::string& onto, bool on_block) {
    world::Block* b = world_.block(id);
    if (b == nullptr) return fmt::format("there is no block '{}' in the scene", id);
    if (b->on.kind != world::Support::Kind::Held) return fmt::format("'{}' is not held", id);
    std::string table_object = onto;
    if (on_block) {
      const world::Block* below = world_.block(onto);
      if (below == nullptr) return fmt::format("there is no block '{}' in the scene", onto);
      if (world_.block_on(onto) != nullptr) return fmt::format("'{}' is not clear", onto);
      // Down the stack to the section it stands on.
      const world::Block* base = below;
      for (std::size_t guard = 0; base->on.kind == world::Support::Kind::Block && guard <= world_.blocks.size();
           ++guard) {
        base = world_.block(base->on.id);
      }
      if (base->on.kind != world::Support::Kind::Table)
        return fmt::format("'{}' does not stand on a table section", onto);
      table_object = base->on.id;
    } else if (!world_.cell.is_table_object(onto)) {
      return fmt::format("'{}' is not a table section or the basket", onto);
    } else if (world_.block_on(onto) != nullptr) {
      return fmt::format("{} is not clear", onto);
    }
    const world::Pose* section = world_.cell.place_pose(table_object);
    const double height = world_.stack_height(table_object);  // the top of the stack above the floor
    // The section pose is a 5 cm block's centre; this block's centre is half its own size up.
    const double raise = micrometres(height + b->size / 2 - world::kBlockSize / 2);
    if (is_identifier(table_object)) {
      out_ += fmt::format("place_pose = {}.copy()\n", table_object);
    } else {
      out_ += fmt::format("place_pose = [{}, {}, {}, {}, {}, {}, {}]\n", repr_float(section->position.x),
                          repr_float(section->position.y), repr_float(section->position.z),
                          repr_float(section->orientation.x), repr_float(section->orientation.y),
                          repr_float(section->orientation.z), repr_float(section->orientation.w));
    }
    if (raise != 0) out_ += fmt::format("place_pose[2] += {}\n", repr_float(raise));
    out_ += "rw.place_object(place_pose)\n";
    b->on = on_block ? world::Support::block(onto) : world::Support::table(onto);
    return {};
  }

  world::World world_;
  std::string out_;
};

}  // namespace

Translation translate_plan(const world::World& initial, const pddl::Plan& plan) {
  return Writer(initial).run(plan);
}

}  // namespace nesy::script
