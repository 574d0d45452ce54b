#include "world/scene_file.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "pddl/lexer.h"
#include "platform/atomic_write.h"
#include "world/json_locate.h"
#include "world/json_reader.h"
#include "world/names.h"
#include "world/scene_bounds.h"
#include "world/section_move.h"

namespace nesy::world {

using detail::json_read_error;
using detail::JsonError;
using detail::JsonNode;
using detail::read_pose;
using Json = nlohmann::ordered_json;  // keeps the written keys in a readable order

namespace {

// How far a stored block pose may be from where its placement puts it.
constexpr double kPoseTolerance = 0.005;

// The names given so far in one namespace, by their lower case (PDDL names are
// case-insensitive: 'Red' and 'red' are one object), each as first written.
using Names = std::map<std::string, std::string, std::less<>>;

std::string read_id(const JsonNode& n, Names& seen) {
  const JsonNode id = n.at("id");
  std::string s = id.string();
  if (const std::string problem = pddl_name_problem(s); !problem.empty()) id.fail(problem);
  const auto [it, fresh] = seen.emplace(pddl::lowercase(s), s);
  if (!fresh && it->second == s) id.fail("the name '" + s + "' is used twice");
  if (!fresh) id.fail("the name '" + s + "' is '" + it->second + "' again: PDDL names are case-insensitive");
  return s;
}

// Free text that goes into prompts and messages (labels, colours, phrasings).
std::string read_text(const JsonNode& n, bool multiline = false) {
  std::string text = n.string();
  if (const std::string problem = text_problem(text, multiline); !problem.empty()) n.fail(problem);
  return text;
}

int read_port(const JsonNode& n) {
  const int port = n.integer();
  if (port < 1 || port > 65535) n.fail("a port is a whole number in 1…65535, found " + std::to_string(port));
  return port;
}

// URScript the driver pastes into a program: text from a file, so checked like a host.
std::string read_snippet(const JsonNode& n) {
  std::string snippet = n.string();
  if (const std::string problem = gripper_snippet_problem(snippet); !problem.empty()) n.fail(problem);
  return snippet;
}

// {"host": "192.168.1.10", "script_port": 30002, "rtde_port": 30004, "gripper_open": "rq_open()",
// "gripper_close": "rq_close()"}; all but the host are optional.
ArmController read_controller(const JsonNode& n) {
  n.only({"host", "script_port", "rtde_port", "gripper_open", "gripper_close"});
  ArmController c;
  const JsonNode host = n.at("host");
  c.host = host.string();
  if (const std::string problem = controller_host_problem(c.host); !problem.empty()) host.fail(problem);
  if (auto port = n.find("script_port")) c.script_port = read_port(*port);
  if (auto port = n.find("rtde_port")) c.rtde_port = read_port(*port);
  if (auto snippet = n.find("gripper_open")) c.gripper_open = read_snippet(*snippet);
  if (auto snippet = n.find("gripper_close")) c.gripper_close = read_snippet(*snippet);
  return c;
}

Support resolve(const World& world, const JsonNode& n) {
  const std::string name = n.string();
  if (auto s = world.resolve(name)) return *s;
  n.fail("unknown support '" + shown(name) + "': not a block, a table section or the basket");
}

// An arm's model: the robot floor always loads resources/robot/dual_ur5e.urdf, so a file
// naming another would be ignored without a word (and a path from a file is never opened
// on its say): only the one model there is is accepted.
std::string read_urdf(const JsonNode& n) {
  std::string urdf = n.string();
  if (urdf != kArmUrdf)
    n.fail(
        fmt::format("'{}': the arms are the robot model resources/{} (docs/robot.md), which a scene cannot "
                    "change; 'urdf' must be \"{}\"",
                    shown(urdf), kArmUrdf, kArmUrdf));
  return urdf;
}

void read_cell(const JsonNode& root, Cell& cell, Names& ids) {
  const JsonNode table = root.at("table");
  table.only({"height"});
  cell.table_height = detail::read_table_height(table.at("height"));
  for (const JsonNode& s : root.at("sections").items()) {
    s.only({"id", "label", "pose"});
    TableSection section;
    section.id = read_id(s, ids);
    section.label = read_text(s.at("label"));
    section.pose = read_pose(s.at("pose"));
    detail::check_place_height(s.at("pose"), section.pose, cell.table_height);
    cell.sections.push_back(std::move(section));
  }
  if (cell.sections.empty()) root.at("sections").fail("a scene needs at least one table section");
  Names arm_ids;
  for (const JsonNode& a : root.at("arms").items()) {
    a.only({"id", "urdf", "base", "controller"});
    Arm arm{read_id(a, arm_ids), read_urdf(a.at("urdf")), read_pose(a.at("base")), std::nullopt};
    if (auto controller = a.find("controller")) arm.controller = read_controller(*controller);
    cell.arms.push_back(std::move(arm));
  }
  const JsonNode camera = root.at("camera");
  camera.only({"id", "model", "intrinsics", "pose"});
  cell.camera.id = read_text(camera.at("id"));
  cell.camera.model = read_text(camera.at("model"));
  cell.camera.intrinsics = detail::read_intrinsics(camera.at("intrinsics"));
  cell.camera.pose = read_pose(camera.at("pose"));
}

// Sections apart from each other and from the basket by the spacing a move keeps
// (section_move.h), the later one of two named: two at one spot would put two stacks in
// one place.
void check_sections_apart(const JsonNode& root, const Cell& cell) {
  const std::vector<JsonNode> nodes = root.at("sections").items();
  for (std::size_t j = 0; j < cell.sections.size(); ++j) {
    const Vec3& p = cell.sections[j].pose.position;
    const JsonNode at = nodes[j].at("pose").at("position");
    for (std::size_t i = 0; i < j; ++i) {
      const TableSection& other = cell.sections[i];
      const double gap = section_gap(p.x, p.y, other.pose.position.x, other.pose.position.y);
      if (gap < kSectionSpacing)
        at.fail(fmt::format("{} is {:.0f} mm from {} ({}); sections need {:.0f} mm between centres",
                            cell.sections[j].id, 1000 * gap, other.id, shown(other.label), 1000 * kSectionSpacing));
    }
    if (against_basket(cell.basket, p.x, p.y))
      at.fail(fmt::format("{} stands in or against the basket '{}'", cell.sections[j].id, cell.basket.id));
  }
}

// One ASCII capital: the glyph the detector reads and the goal language names ("block X").
std::string read_letter(const JsonNode& n) {
  std::string letter = n.string();
  if (letter.size() != 1 || letter[0] < 'A' || letter[0] > 'Z')
    n.fail("'" + shown(letter) + "' is not a letter: a block's letter is one of A to Z");
  return letter;
}

// Objects in two passes: first every name, then the supports (a block may stand on one
// listed after it).
void read_objects(const JsonNode& root, World& world, Names& ids) {
  const JsonNode objects_node = root.at("objects");
  const std::vector<JsonNode> objects = objects_node.items();
  if (objects.size() > kMaxSceneObjects)
    objects_node.fail(fmt::format("{} objects; a scene holds at most {}", objects.size(), kMaxSceneObjects));
  bool have_basket = false;
  std::vector<std::pair<std::size_t, JsonNode>> block_nodes;
  for (const JsonNode& o : objects) {
    const JsonNode kind = o.at("kind");
    const std::string k = kind.string();
    if (k == "basket") {
      o.only({"id", "kind", "pose", "size"});
      if (have_basket) o.fail("a scene has one basket; this is a second one");
      have_basket = true;
      world.cell.basket.id = read_id(o, ids);
      world.cell.basket.pose = read_pose(o.at("pose"));
      detail::check_place_height(o.at("pose"), world.cell.basket.pose, world.cell.table_height);
      world.cell.basket.size = detail::read_basket_size(o.at("size"));
    } else if (k == "block") {
      o.only({"id", "kind", "colour", "letter", "size", "on", "held_by", "pose"});
      Block b;
      b.id = read_id(o, ids);
      b.colour = read_text(o.at("colour"));
      if (b.colour.empty()) o.at("colour").fail("an empty colour");
      if (auto letter = o.find("letter")) b.letter = read_letter(*letter);
      if (auto size = o.find("size")) b.size = detail::read_block_size(*size);
      block_nodes.emplace_back(world.blocks.size(), o);
      world.blocks.push_back(std::move(b));
    } else {
      kind.fail("unknown object kind '" + shown(k) + "' (expected 'block' or 'basket')");
    }
  }
  if (!have_basket) root.at("objects").fail("the scene has no object of kind 'basket'");
  check_sections_apart(root, world.cell);
  for (const auto& [index, o] : block_nodes) {
    Block& b = world.blocks[index];
    const auto on = o.find("on");
    const auto held = o.find("held_by");
    if (on.has_value() == held.has_value()) o.fail("a block needs exactly one of 'on' and 'held_by'");
    if (on) {
      b.on = resolve(world, *on);
    } else {
      const std::string arm = held->string();
      if (world.cell.arm(arm) == nullptr) held->fail("unknown arm '" + shown(arm) + "'");
      b.on = Support::held(arm);
    }
  }
  if (const Issues issues = check_world(world); !issues.empty()) root.at("objects").fail(issues.front().message);
  // A stored pose must agree with the placement: a file whose poses and relations disagree
  // would show one thing in the 3D view and plan another.
  for (const auto& [index, o] : block_nodes) {
    const auto stored = o.find("pose");
    if (!stored) continue;
    const Pose pose = read_pose(*stored);
    const std::optional<Pose> derived = pose_of(world, world.blocks[index].id);
    if (!derived) continue;
    const Vec3 d{pose.position.x - derived->position.x, pose.position.y - derived->position.y,
                 pose.position.z - derived->position.z};
    const double error = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    if (error > kPoseTolerance) {
      std::ostringstream m;
      m << "the stored position is " << error << " m from where standing on '" << world.blocks[index].on.id
        << "' puts the block (" << derived->position.x << ", " << derived->position.y << ", " << derived->position.z
        << ")";
      stored->at("position").fail(m.str());
    }
  }
}

void read_tasks(const JsonNode& root, Scene& scene) {
  Names ids;
  for (const JsonNode& t : root.at("tasks").items()) {
    t.only({"id", "domain", "phrasings", "goal"});
    Task task;
    task.id = read_id(t, ids);
    const JsonNode domain = t.at("domain");
    const auto kind = parse_task_kind(domain.string());
    if (!kind) domain.fail("unknown domain '" + shown(domain.string()) + "' (expected pickplace, stack or rearrange)");
    task.kind = *kind;
    for (const JsonNode& p : t.at("phrasings").items()) {
      task.phrasings.push_back(read_text(p));
      if (task.phrasings.back().empty()) p.fail("an empty phrasing");
    }
    if (task.phrasings.empty()) t.at("phrasings").fail("a task needs at least one phrasing");
    for (const JsonNode& g : t.at("goal").items()) {
      g.only({"block", "on"});
      const JsonNode block = g.at("block");
      if (scene.world.block(block.string()) == nullptr) block.fail("unknown block '" + shown(block.string()) + "'");
      task.goal.placements.push_back(GoalPlacement{block.string(), resolve(scene.world, g.at("on"))});
    }
    if (task.goal.placements.empty()) t.at("goal").fail("a task needs a goal");
    if (const Issues issues = check_goal(scene.world, task.goal); !issues.empty())
      t.at("goal").fail(issues.front().message);
    scene.tasks.push_back(std::move(task));
  }
}

double rounded(double v) {
  return std::round(v * 1e6) / 1e6;
}

Json write_pose(const Pose& p) {
  return Json{{"position", {rounded(p.position.x), rounded(p.position.y), rounded(p.position.z)}},
              {"orientation", {p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w}}};
}

// "FILE:LINE:COLUMN: PATH: message", the line and column of the value at PATH (for an
// editor to jump to) unless `at` is given; without a file (a scene inside a session, given as the session's
// dumped member) "": PATH: message", which the session reader re-roots under its own path.
std::string located(std::string_view text, const std::string& file, const std::string& path, const std::string& message,
                    std::optional<detail::TextPosition> position = std::nullopt) {
  const std::string where = shown(path.empty() ? "/" : path, 400);  // a key may hold a control character
  if (file.empty()) return ": " + where + ": " + message;
  const detail::TextPosition at = position ? *position : detail::position_of(text, path);
  if (at.line == 0) return file + ": " + where + ": " + message;
  return fmt::format("{}:{}:{}: {}: {}", file, at.line, at.column, where, message);
}

}  // namespace

const Task* Scene::task(std::string_view id) const {
  for (const Task& t : tasks) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

SceneLoad parse_scene(std::string_view text, const std::string& file) {
  SceneLoad load;
  if (text.size() > kMaxSceneBytes) {
    load.error = fmt::format("{}: {} bytes; a scene file is at most {} MB", file, text.size(), kMaxSceneBytes >> 20);
    return load;
  }
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // A syntax error, or a number too large for a double (1e999): located, never an
    // exception out of the reader.
    load.error = file + ": " + json_read_error(text, e);
    return load;
  }
  if (const auto twice = detail::first_duplicate_key(text)) {
    load.error = located(text, file, twice->pointer,
                         "the key '" + shown(twice->key) + "' is given twice in one object: the first would be ignored",
                         twice->position);
    return load;
  }
  try {
    const JsonNode root(doc, "");
    root.only({"format", "version", "name", "description", "table", "sections", "arms", "camera", "objects", "tasks"});
    if (root.at("format").string() != kSceneFormat)
      root.at("format").fail("expected \"" + std::string(kSceneFormat) + "\"");
    const JsonNode version = root.at("version");
    if (version.integer() > kSceneVersion)
      version.fail("version " + std::to_string(version.integer()) + " is newer than this NeSyPlan reads (" +
                   std::to_string(kSceneVersion) + ")");
    if (version.integer() < 1) version.fail("expected version " + std::to_string(kSceneVersion));
    Scene scene;
    scene.name = read_text(root.at("name"));
    if (auto d = root.find("description")) scene.description = read_text(*d, true);
    Names ids;  // sections, the basket and blocks share the PDDL namespace
    read_cell(root, scene.world.cell, ids);
    read_objects(root, scene.world, ids);
    read_tasks(root, scene);
    load.scene = std::move(scene);
  } catch (const JsonError& e) {
    load.error = located(text, file, e.path(), e.message());
  } catch (const nlohmann::json::exception& e) {
    load.error = file + ": " + e.what();
  }
  return load;
}

SceneLoad load_scene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return SceneLoad{std::nullopt, path + ": cannot open the scene file"};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path);
}

std::string write_scene(const Scene& scene) {
  const Cell& cell = scene.world.cell;
  Json root{{"format", kSceneFormat}, {"version", kSceneVersion}, {"name", scene.name}};
  if (!scene.description.empty()) root["description"] = scene.description;
  root["table"] = Json{{"height", rounded(cell.table_height)}};
  root["sections"] = Json::array();
  for (const TableSection& s : cell.sections)
    root["sections"].push_back(Json{{"id", s.id}, {"label", s.label}, {"pose", write_pose(s.pose)}});
  root["arms"] = Json::array();
  for (const Arm& a : cell.arms) {
    Json arm{{"id", a.id}, {"urdf", a.urdf}, {"base", write_pose(a.base)}};
    // Both ports always: a reader sees where the arm's controller is without knowing defaults.
    // The snippets only when set: unset, the dispatcher's own (which may change) apply.
    if (const auto& c = a.controller) {
      Json controller{{"host", c->host}, {"script_port", c->script_port}, {"rtde_port", c->rtde_port}};
      if (c->gripper_open) controller["gripper_open"] = *c->gripper_open;
      if (c->gripper_close) controller["gripper_close"] = *c->gripper_close;
      arm["controller"] = std::move(controller);
    }
    root["arms"].push_back(std::move(arm));
  }
  const CameraIntrinsics& k = cell.camera.intrinsics;
  root["camera"] =
      Json{{"id", cell.camera.id},
           {"model", cell.camera.model},
           {"intrinsics",
            {{"width", k.width}, {"height", k.height}, {"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy}}},
           {"pose", write_pose(cell.camera.pose)}};
  Json objects = Json::array();
  objects.push_back(
      Json{{"id", cell.basket.id},
           {"kind", "basket"},
           {"pose", write_pose(cell.basket.pose)},
           {"size", {rounded(cell.basket.size.x), rounded(cell.basket.size.y), rounded(cell.basket.size.z)}}});
  for (const Block& b : scene.world.blocks) {
    Json o{{"id", b.id}, {"kind", "block"}, {"colour", b.colour}};
    if (!b.letter.empty()) o["letter"] = b.letter;
    o["size"] = rounded(b.size);
    if (b.on.kind == Support::Kind::Held)
      o["held_by"] = b.on.id;
    else
      o["on"] = b.on.id;
    if (const auto pose = pose_of(scene.world, b.id)) o["pose"] = write_pose(*pose);
    objects.push_back(std::move(o));
  }
  root["objects"] = std::move(objects);
  root["tasks"] = Json::array();
  for (const Task& t : scene.tasks) {
    Json goal = Json::array();
    for (const GoalPlacement& p : t.goal.placements) goal.push_back(Json{{"block", p.block}, {"on", p.on.id}});
    root["tasks"].push_back(
        Json{{"id", t.id}, {"domain", std::string(to_string(t.kind))}, {"phrasings", t.phrasings}, {"goal", goal}});
  }
  return root.dump(2) + "\n";
}

bool save_scene(const Scene& scene, const std::string& path, std::string& error) {
  error = platform::write_file_atomically(path, write_scene(scene));
  return error.empty();
}

}  // namespace nesy::world
