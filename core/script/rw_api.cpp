#include "script/rw_api.h"

#include <fmt/format.h>

#include <cmath>

namespace nesy::script {

namespace {

constexpr const char* kArmKeyword = "arm";

Signature named(std::vector<std::string> params, std::vector<std::string> keywords = {}) {
  Signature s;
  s.style = Signature::Style::Named;
  s.params = std::move(params);
  s.keywords = std::move(keywords);
  return s;
}

Value pose_value(Interpreter& in, const world::Pose& pose) {
  std::vector<Value> items;
  for (double v : pose_numbers(pose)) items.emplace_back(v);
  return in.make_list(std::move(items));
}

// A pose argument: a list or tuple of seven finite numbers.
world::Pose to_pose(Interpreter& in, const Value& v, const char* function) {
  const std::vector<Value>* items = nullptr;
  if (const auto* l = std::get_if<ListObject*>(&v)) items = &(*l)->items;
  if (const auto* t = std::get_if<TupleObject*>(&v)) items = &(*t)->items;
  if (items == nullptr) {
    in.raise("TypeError", fmt::format("{}() argument 'pose' must be a pose (a list of 7 numbers x, y, z, qx, qy, qz, "
                                      "qw), not {}",
                                      function, type_name(v)));
  }
  if (items->size() != 7) {
    in.raise("ValueError", fmt::format("{}() argument 'pose' must have 7 numbers (x, y, z, qx, qy, qz, qw), not {}",
                                       function, items->size()));
  }
  double n[7];
  for (std::size_t i = 0; i < 7; ++i) {
    const Value& x = (*items)[i];
    if (!is_number(x)) {
      in.raise("TypeError",
               fmt::format("{}() argument 'pose' must hold numbers, but item {} is {}", function, i, type_name(x)));
    }
    n[i] = as_double(x);
    if (!std::isfinite(n[i])) {
      in.raise("ValueError", fmt::format("{}() argument 'pose' has a non-finite number at item {}", function, i));
    }
  }
  return world::Pose{{n[0], n[1], n[2]}, {n[3], n[4], n[5], n[6]}};
}

std::string label_arg(Interpreter& in, const Value& v, const char* function) {
  const auto* s = std::get_if<StrRef>(&v);
  if (s == nullptr) {
    in.raise("TypeError", fmt::format("{}() argument 'label' must be str, not {}", function, type_name(v)));
  }
  return **s;
}

std::string arm_arg(Interpreter& in, const CallArgs& args, const world::Cell& cell, const char* function) {
  for (const auto& [name, value] : args.keywords) {
    if (name != kArmKeyword || std::holds_alternative<NoneType>(value)) continue;
    const auto* s = std::get_if<StrRef>(&value);
    if (s == nullptr || (cell.arm(**s) == nullptr && !cell.arms.empty())) {
      std::string arms;
      for (const world::Arm& a : cell.arms) arms += (arms.empty() ? "'" : " or '") + a.id + "'";
      in.raise("ValueError", fmt::format("{}() argument 'arm' must be {}, not {}", function, arms, repr(value, 80)));
    }
    return **s;
  }
  return {};
}

// Runs a backend call, told first which program line makes it; its PrimitiveError becomes
// the program's RuntimeError.
template <typename F>
auto primitive(Interpreter& in, RobotBackend& backend, F&& f) {
  backend.at_line(in.line());
  try {
    return f();
  } catch (const PrimitiveError& e) {
    try {
      in.raise("RuntimeError", e.what());
    } catch (ScriptError& error) {
      error.from_primitive = true;
      error.primitive_code = e.code();
      throw;
    }
  }
}

}  // namespace

std::vector<double> pose_numbers(const world::Pose& p) {
  return {p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w};
}

std::vector<std::pair<std::string, Signature>> rw_primitives() {
  return {
      {"detect_object", named({"label"})},
      {"get_grasp_pose", named({"label", "bbox"})},
      {"pick_up_object", named({"pose"}, {kArmKeyword})},
      {"place_object", named({"pose"}, {kArmKeyword})},
  };
}

std::vector<std::string> predefined_names(const world::Cell& cell) {
  std::vector<std::string> names{"rw"};
  for (const std::string& id : cell.table_objects()) names.push_back(id);
  return names;
}

void bind_rw(Interpreter& interp, RobotBackend& backend, const world::Cell& cell) {
  HandleObject* rw = interp.make_handle("module", "<module 'rw'>");
  RobotBackend* b = &backend;
  const world::Cell* c = &cell;  // the caller keeps the cell alive for the run
  for (auto& [name, signature] : rw_primitives()) {
    std::function<Value(Interpreter&, CallArgs&)> fn;
    if (name == "detect_object") {
      fn = [b](Interpreter& in, CallArgs& args) -> Value {
        const std::string label = label_arg(in, args.positional[0], "detect_object");
        Detection d = primitive(in, *b, [&] { return b->detect_object(label); });
        HandleObject* h = in.make_handle("BBox", fmt::format("BBox({})", repr(args.positional[0], 80)));
        h->payload = std::move(d);
        return h;
      };
    } else if (name == "get_grasp_pose") {
      fn = [b](Interpreter& in, CallArgs& args) -> Value {
        const std::string label = label_arg(in, args.positional[0], "get_grasp_pose");
        const auto* h = std::get_if<HandleObject*>(&args.positional[1]);
        if (h == nullptr || (*h)->type_name != "BBox") {
          in.raise("TypeError", fmt::format("get_grasp_pose() argument 'bbox' must be a BBox from rw.detect_object(), "
                                            "not {}",
                                            type_name(args.positional[1])));
        }
        const auto& d = std::any_cast<const Detection&>((*h)->payload);
        const world::Pose pose = primitive(in, *b, [&] { return b->get_grasp_pose(label, d); });
        return pose_value(in, pose);
      };
    } else {
      const bool pick = name == "pick_up_object";
      fn = [b, c, pick](Interpreter& in, CallArgs& args) -> Value {
        const char* fname = pick ? "pick_up_object" : "place_object";
        const world::Pose pose = to_pose(in, args.positional[0], fname);
        const std::string arm = arm_arg(in, args, *c, fname);
        primitive(in, *b, [&] {
          if (pick) {
            b->pick_up_object(pose, arm);
          } else {
            b->place_object(pose, arm);
          }
          return 0;
        });
        return NoneType{};
      };
    }
    BuiltinObject* f = interp.make_builtin(name, signature, std::move(fn));
    f->primitive = true;
    rw->attributes[name] = f;
  }
  interp.define("rw", rw);
  for (const world::TableSection& s : cell.sections) interp.define(s.id, pose_value(interp, s.pose));
  interp.define(cell.basket.id, pose_value(interp, cell.basket.pose));
}

}  // namespace nesy::script
