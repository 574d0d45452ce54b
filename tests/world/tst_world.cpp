// core/world: the paper's three scene files, world state ↔ PDDL atoms with every
// invariant the domain implies, scene file errors that name the file and the JSON path,
// and the seeded scenario generator whose every problem checks clean and is solved by the
// real planner with a plan the validator accepts.

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "pddl/analysis.h"
#include "pddl/lexer.h"
#include "pddl/parse.h"
#include "pddl/writer.h"
#include "session/session_file.h"
#include "support/planner_test_helpers.h"
#include "world/atoms.h"
#include "world/names.h"
#include "world/phrasing.h"
#include "world/problem.h"
#include "world/scenario.h"
#include "world/scene_file.h"
#include "world/section_move.h"
#include "world/table_box.h"

using namespace nesy;
using namespace nesy::world;
using nesy::test::read_file;
using nesy::test::resource_path;

namespace {

Scene load(const std::string& name) {
  const SceneLoad l = load_scene(resource_path("scenes/" + name + ".scene.json"));
  if (!l.ok()) qFatal("%s", l.error.c_str());
  return *l.scene;
}

std::set<std::string> strings(const std::vector<pddl::Atom>& atoms) {
  std::set<std::string> out;
  for (const pddl::Atom& a : atoms) out.insert(pddl::to_pddl(a));
  return out;
}

std::vector<pddl::Atom> parse_atoms(const std::string& text) {
  // Atoms through the real parser: a problem whose :init is `text`.
  const std::string problem = "(define (problem p) (:domain blocksworld) (:init " + text + ") (:goal (arm-empty)))";
  pddl::Diagnostics d;
  auto p = pddl::parse_problem(problem, "atoms.pddl", d);
  if (!p || d.has_errors()) qFatal("bad test atoms: %s", text.c_str());
  return p->init;
}

std::vector<pddl::Atom> condition_atoms(const pddl::Condition& c) {
  if (c.kind == pddl::Condition::Kind::Atom) return {c.atom};
  std::vector<pddl::Atom> out;
  for (const pddl::Condition& child : c.children) {
    for (pddl::Atom& a : condition_atoms(child)) out.push_back(std::move(a));
  }
  return out;
}

std::string domain_text() {
  return read_file(resource_path("domains/blocksworld.pddl"));
}

// A text edit of a scene file: replace the first occurrence of `from`.
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) qFatal("edit anchor not found: %s", from.c_str());
  return text.replace(at, from.size(), to);
}

// "FILE:LINE:COLUMN: rest" as "FILE: rest", for the rows that check the path and message.
std::string unlocated(const std::string& error) {
  const std::size_t end = error.find(": ");
  if (end == std::string::npos) return error;
  std::string head = error.substr(0, end);
  for (int part = 0; part < 2; ++part) {
    const std::size_t colon = head.rfind(':');
    if (colon == std::string::npos || colon + 1 == head.size() ||
        head.find_first_not_of("0123456789", colon + 1) != std::string::npos)
      return error;
    head.resize(colon);
  }
  return head + error.substr(end);
}

// "LINE:COLUMN" of byte `offset` of `text` (1-based, columns in bytes).
std::string line_column(const std::string& text, std::size_t offset) {
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + offset, '\n'));
  const std::size_t start = text.rfind('\n', offset == 0 ? 0 : offset - 1);
  const std::size_t column = start == std::string::npos || offset == 0 ? offset + 1 : offset - start;
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

class TestWorld : public QObject {
  Q_OBJECT

 private slots:
  // Issue "Hostile and huge inputs", item 5: a tower as tall as a scene may hold loads and
  // is checked (support chains, overlaps) in one pass, and a scene past the limits is a
  // located refusal, not minutes of work. check_world on a 100,000-block tower prints its
  // time (a figure, docs/benchmarks.md, not an assertion).
  void towersLoadInOnePassAndScenesHaveLimits() {
    using nlohmann::json;
    json scene = json::parse(read_file(resource_path("scenes/stack.scene.json")));
    json objects = json::array();
    json block;
    for (const json& o : scene["objects"]) {
      if (o["kind"] == "block" && block.is_null()) block = o;
      if (o["kind"] != "block") objects.push_back(o);
    }
    block.erase("pose");
    block.erase("letter");
    const std::string base_support = block["on"].get<std::string>();
    const auto tower = [&](std::size_t blocks) {
      json out = scene;
      out["tasks"] = json::array();
      out["objects"] = objects;
      for (std::size_t i = 0; i < blocks; ++i) {
        json b = block;
        b["id"] = "b" + std::to_string(i);
        b["on"] = i == 0 ? base_support : "b" + std::to_string(i - 1);
        out["objects"].push_back(std::move(b));
      }
      return out.dump();
    };
    const std::size_t room = kMaxSceneObjects - objects.size();
    const SceneLoad tall = parse_scene(tower(room), "tall.scene.json");
    QVERIFY2(tall.ok(), tall.error.c_str());
    QCOMPARE(tall.scene->world.blocks.size(), room);
    const SceneLoad taller = parse_scene(tower(room + 1), "taller.scene.json");
    QCOMPARE(unlocated(taller.error), std::string("taller.scene.json: /objects: ") +
                                          std::to_string(kMaxSceneObjects + 1) + " objects; a scene holds at most " +
                                          std::to_string(kMaxSceneObjects));
    QVERIFY2(parse_scene(std::string(kMaxSceneBytes + 1, ' '), "big.scene.json").error ==
                 "big.scene.json: " + std::to_string(kMaxSceneBytes + 1) + " bytes; a scene file is at most 16 MB",
             "size limit");

    // The checks themselves, past the file's limit: a 100,000-block tower, and the same with
    // a ring at its top and two blocks on one.
    World w = tall.scene->world;
    const Block first = w.blocks.front();
    w.blocks.clear();
    for (int i = 0; i < 100'000; ++i) {
      Block b = first;
      b.id = "b" + std::to_string(i);
      b.on = i == 0 ? first.on : Support::block("b" + std::to_string(i - 1));
      w.blocks.push_back(b);
    }
    QElapsedTimer clock;
    clock.start();
    QVERIFY(check_world(w).empty());
    qInfo("check_world on a 100,000-block tower: %lld ms", static_cast<long long>(clock.elapsed()));
    w.blocks[99'998].on = Support::block("b99999");  // the top two stand on each other
    const Issues ring = check_world(w);
    QCOMPARE(ring.size(), std::size_t{2});  // b99998 and b99999 stand on each other: a ring each
    QCOMPARE(ring.front().code, std::string("world.cycle"));
    QVERIFY2(ring.front().message.find("'b99998'") != std::string::npos, ring.front().message.c_str());
  }

  void defaultCellHasThePapersSections() {
    const Cell cell = default_cell();
    QCOMPARE(cell.sections.size(), std::size_t{6});
    const TableSection* t1 = cell.section("t1");
    QVERIFY(t1 != nullptr);
    QCOMPARE(t1->pose, (Pose{{-0.40, -0.30, 0.79}, {0.5, -0.5, -0.5, -0.5}}));
    QCOMPARE(cell.section("t2")->pose.position.y, -0.525);
    QCOMPARE(cell.section("t2")->pose.position.x, -0.40);
    // 2×3: t4 is in front of t1, t6 is the front right; the basket continues the front row.
    QCOMPARE(cell.section("t4")->pose.position.x, -0.625);
    QCOMPARE(cell.section("t6")->pose.position.y, -0.75);
    QCOMPARE(cell.section("t6")->label, std::string("front right"));
    QCOMPARE(cell.basket.pose.position.y, -0.975);
    QCOMPARE(cell.table_objects(), (std::vector<std::string>{"t1", "t2", "t3", "t4", "t5", "t6", "basket"}));
    QCOMPARE(cell.arms.size(), std::size_t{2});
    QVERIFY(cell.arm("left")->base.position.y > 0 && cell.arm("right")->base.position.y < -0.975);
  }

  // One table for the collision world, the 3D view and the simulated camera: 15 cm beyond the
  // back row (x = -0.40), the basket's front edge (x = -0.705) and the arm bases (y = 0.175,
  // -1.225), a 4 cm slab whose top is the table height.
  void defaultCellTableBox() {
    const Cell cell = default_cell();
    const TableBox box = table_box(cell);
    const auto near = [](double a, double b) { return std::abs(a - b) < 1e-12; };
    const auto same = [&](const Vec3& a, const Vec3& b) { return near(a.x, b.x) && near(a.y, b.y) && near(a.z, b.z); };
    QVERIFY(same(box.min, {-0.855, -1.375, 0.725}));
    QVERIFY(same(box.max, {-0.25, 0.325, 0.765}));
    QVERIFY(same(box.size(), {0.605, 1.7, 0.04}));
    QVERIFY(same(box.centre(), {-0.5525, -0.525, 0.745}));
    // An arm the cell does not place (a robot model's own mount) widens it; one inside does not.
    const Vec3 outside{-0.5125, 0.5, 0.765}, inside{-0.5, -0.5, 0.765};
    QVERIFY(same(table_box(cell, std::vector<Vec3>{outside}).max, {-0.25, 0.65, 0.765}));
    QCOMPARE(table_box(cell, std::vector<Vec3>{inside}), box);
  }

  // An operator's recalibration of a section: where it may stand and why not elsewhere.
  void sectionMovesAreChecked() {
    const Cell cell = default_cell();
    // Every section where the default cell has it passes (the check does not count itself).
    for (const TableSection& s : cell.sections)
      QVERIFY2(check_section_move(cell, s.id, s.pose.position.x, s.pose.position.y).empty(), s.id.c_str());
    const auto codes = [](const Issues& issues) {
      std::set<std::string> out;
      for (const Issue& i : issues) out.insert(i.code);
      return out;
    };
    const Pose& t2 = cell.section("t2")->pose;
    // 3 cm from t2: blocks on both would touch.
    const Issues close = check_section_move(cell, "t1", t2.position.x, t2.position.y + 0.03);
    QCOMPARE(codes(close), (std::set<std::string>{"world.section-overlap"}));
    QVERIFY2(close.front().message.find("t2") != std::string::npos, close.front().message.c_str());
    // Into the basket.
    QCOMPARE(codes(check_section_move(cell, "t6", cell.basket.pose.position.x, cell.basket.pose.position.y)),
             (std::set<std::string>{"world.section-overlap"}));
    // On an arm's base; out of both arms' reach; not a number; not a section.
    const Pose& left = cell.arm("left")->base;
    QCOMPARE(codes(check_section_move(cell, "t1", left.position.x, left.position.y)),
             (std::set<std::string>{"world.section-pose"}));
    QCOMPARE(codes(check_section_move(cell, "t1", 2.0, -0.5)), (std::set<std::string>{"world.section-pose"}));
    QCOMPARE(codes(check_section_move(cell, "t1", std::nan(""), -0.5)), (std::set<std::string>{"world.section-pose"}));
    QCOMPARE(codes(check_section_move(cell, "basket", -0.5, -0.5)), (std::set<std::string>{"world.unknown-object"}));
    // 2 cm along y is fine; only the position moves.
    const Cell moved = with_section_moved(cell, "t1", -0.40, -0.32);
    QCOMPARE(moved.section("t1")->pose.position.y, -0.32);
    QCOMPARE(moved.section("t1")->pose.position.z, cell.section("t1")->pose.position.z);
    QCOMPARE(moved.section("t1")->pose.orientation, cell.section("t1")->pose.orientation);
    QCOMPARE(moved.section("t2")->pose, cell.section("t2")->pose);
  }

  void theThreeScenesLoadOnTheDefaultCell() {
    for (const char* name : {"pickplace", "stack", "rearrange"}) {
      const Scene s = load(name);
      QCOMPARE(s.name, std::string(name));
      QCOMPARE(s.world.cell, default_cell());
      QVERIFY(check_world(s.world).empty());
      QVERIFY(s.tasks.size() >= 2);
      for (const Task& t : s.tasks) {
        QVERIFY2(t.phrasings.size() >= 2, t.id.c_str());
        QVERIFY(check_goal(s.world, t.goal).empty());
      }
    }
    const Scene stack = load("stack");
    QCOMPARE(stack.world.tower("t2"), (std::vector<std::string>{"green", "red", "blue"}));
    QCOMPARE(stack.tasks.front().phrasings.front(),
             std::string("stack red at the bottom, green in the middle, blue on top, on the right side"));
    const Scene rearrange = load("rearrange");
    QCOMPARE(rearrange.world.tower("t4"), (std::vector<std::string>{"blue", "y"}));
    QCOMPARE(rearrange.world.tower("t5"), (std::vector<std::string>{"red", "z"}));
    QCOMPARE(rearrange.world.tower("t6"), (std::vector<std::string>{"green", "x"}));
    QCOMPARE(rearrange.world.block("x")->letter, std::string("X"));
    const Scene pickplace = load("pickplace");
    QCOMPARE(pickplace.world.free_sections(), (std::vector<std::string>{"t1", "t2", "t3"}));
    QVERIFY(pickplace.world.block_on("basket") == nullptr);
  }

  void blockPosesFollowThePlacement() {
    const Scene stack = load("stack");
    const auto blue = pose_of(stack.world, "blue");
    QVERIFY(blue.has_value());
    QCOMPARE(blue->position.x, -0.40);
    QCOMPARE(blue->position.y, -0.525);
    QVERIFY(std::abs(blue->position.z - (0.79 + 2 * kBlockSize)) < 1e-12);
    World held = stack.world;
    held.block("blue")->on = Support::held("left");
    QVERIFY(!pose_of(held, "blue").has_value());
    QVERIFY(!pose_of(held, "nothing").has_value());
  }

  // The scenes' first tasks are the paper's demonstrations, which ship as example problems:
  // world + structured goal must give exactly their :init and :goal.
  void scenesGiveTheExampleProblems() {
    const std::pair<const char*, const char*> cases[] = {
        {"pickplace", "closest-into-basket"}, {"stack", "stack-right"}, {"rearrange", "alphabetical"}};
    for (const auto& [name, task] : cases) {
      const Scene s = load(name);
      const Task* t = s.task(task);
      QVERIFY(t != nullptr);
      const std::string text = problem_pddl(s.world, t->goal, ProblemOptions{name, "blocksworld"});
      const auto ours = test::load_texts(domain_text(), text);
      const auto paper = test::load_files(resource_path("domains/blocksworld.pddl"),
                                          resource_path(std::string("domains/examples/") + name + ".pddl"));
      QCOMPARE(strings(ours.problem.init), strings(paper.problem.init));
      QCOMPARE(strings(condition_atoms(ours.problem.goal)), strings(condition_atoms(paper.problem.goal)));
    }
  }

  void scenesRoundTripThroughTheirFile() {
    QTemporaryDir dir;
    for (const char* name : {"pickplace", "stack", "rearrange"}) {
      const Scene s = load(name);
      const SceneLoad again = parse_scene(write_scene(s), "again.scene.json");
      QVERIFY2(again.ok(), again.error.c_str());
      QCOMPARE(*again.scene, s);
      const std::string path = dir.filePath(QString(name) + ".scene.json").toStdString();
      std::string error;
      QVERIFY2(save_scene(s, path, error), error.c_str());
      const SceneLoad saved = load_scene(path);
      QVERIFY2(saved.ok(), saved.error.c_str());
      QCOMPARE(*saved.scene, s);
    }
  }

  // An arm may say where its UR controller is (issue 10); the file and a session keep it.
  void armControllersRoundTrip() {
    Scene s = load("stack");
    QVERIFY(!s.world.cell.arms[0].controller && !s.world.cell.arms[1].controller);
    QVERIFY(write_scene(s).find("\"controller\"") == std::string::npos);  // none, none written
    s.world.cell.arms[0].controller = ArmController{"192.168.1.10", 30002, 30004};
    s.world.cell.arms[1].controller = ArmController{"fe80::1", 41000, 41001};
    const std::string text = write_scene(s);
    QVERIFY(text.find("\"rtde_port\": 41001") != std::string::npos);
    const SceneLoad again = parse_scene(text, "again.scene.json");
    QVERIFY2(again.ok(), again.error.c_str());
    QCOMPARE(*again.scene, s);
    QCOMPARE(again.scene->world.cell.arm("right")->controller->host, std::string("fe80::1"));
    QCOMPARE(write_scene(*again.scene), text);  // exact: written again, the same text

    session::Session session;
    session.scene = s;
    session.goal = "stack them";
    const session::SessionLoad reread = session::parse_session(session::write_session(session), "run.nesy");
    QVERIFY2(reread.ok(), reread.error.c_str());
    QCOMPARE(reread.session->scene, s);
    QCOMPARE(*reread.session, session);
  }

  // An arm's gripper snippets (issue 10: Robotiq 3F by default, another gripper per arm) are
  // written only when set and read back exactly, multi-line ones too.
  void gripperSnippetsRoundTrip() {
    Scene s = load("stack");
    s.world.cell.arms[0].controller = ArmController{"192.168.1.10", 30002, 30004};
    s.world.cell.arms[1].controller = ArmController{"192.168.1.11", 30002, 30004};
    QVERIFY(write_scene(s).find("gripper_") == std::string::npos);  // unset, not written
    s.world.cell.arms[0].controller->gripper_open = "rq_open_and_wait()";
    s.world.cell.arms[0].controller->gripper_close = "rq_activate()\n\trq_close_and_wait()";
    s.world.cell.arms[1].controller->gripper_close = "set_tool_digital_out(0, True)";  // open: the default
    const std::string text = write_scene(s);
    QVERIFY(text.find("\"gripper_close\": \"rq_activate()\\n\\trq_close_and_wait()\"") != std::string::npos);
    const SceneLoad again = parse_scene(text, "again.scene.json");
    QVERIFY2(again.ok(), again.error.c_str());
    QCOMPARE(*again.scene, s);
    QVERIFY(!again.scene->world.cell.arm("right")->controller->gripper_open);
    QCOMPARE(again.scene->world.cell.arm("right")->controller->gripper_close,
             std::optional<std::string>("set_tool_digital_out(0, True)"));
    QCOMPARE(write_scene(*again.scene), text);
  }

  void badGripperSnippetsAreLocated_data() {
    QTest::addColumn<QString>("controller");
    QTest::addColumn<QString>("expected");
    QTest::newRow("empty") << R"j({"host": "10.0.0.1", "gripper_open": ""})j"
                           << "/arms/0/controller/gripper_open: an empty snippet";
    QTest::newRow("blank") << R"j({"host": "10.0.0.1", "gripper_close": " \n\t "})j"
                           << "/arms/0/controller/gripper_close: a snippet of blanks only";
    QTest::newRow("carriage return") << R"j({"host": "10.0.0.1", "gripper_open": "rq_open()\r\n"})j"
                                     << "/arms/0/controller/gripper_open: line 1 has a control character (0x0d)";
    QTest::newRow("escape") << R"j({"host": "10.0.0.1", "gripper_close": "rq_close()\nx\u001b"})j"
                            << "/arms/0/controller/gripper_close: line 2 has a control character (0x1b)";
    QTest::newRow("end") << R"j({"host": "10.0.0.1", "gripper_close": "rq_close()\nend"})j"
                         << "/arms/0/controller/gripper_close: line 2 starts with 'end'";
    QTest::newRow("def") << R"j({"host": "10.0.0.1", "gripper_open": "  def other():"})j"
                         << "/arms/0/controller/gripper_open: line 1 starts with 'def'";
    QTest::newRow("sec") << R"j({"host": "10.0.0.1", "gripper_open": "sec s():\n  rq_open()"})j"
                         << "/arms/0/controller/gripper_open: line 1 starts with 'sec'";
    QTest::newRow("thread") << R"j({"host": "10.0.0.1", "gripper_open": "rq_open()\n\tthread t():"})j"
                            << "/arms/0/controller/gripper_open: line 2 starts with 'thread'";
    QTest::newRow("not text") << R"j({"host": "10.0.0.1", "gripper_open": 3})j"
                              << "/arms/0/controller/gripper_open: expected a string, found number";
    QTest::newRow("misspelt") << R"j({"host": "10.0.0.1", "gripper": "rq_open()"})j"
                              << "/arms/0/controller/gripper: unknown key 'gripper'";
  }

  void badGripperSnippetsAreLocated() {
    QFETCH(QString, controller);
    QFETCH(QString, expected);
    const std::string text =
        edited(read_file(resource_path("scenes/stack.scene.json")), "\"urdf\": \"robot/dual_ur5e.urdf\",",
               "\"urdf\": \"robot/dual_ur5e.urdf\", \"controller\": " + controller.toStdString() + ",");
    const SceneLoad l = parse_scene(text, "stack.scene.json");
    QVERIFY(!l.ok());
    QVERIFY2(unlocated(l.error).rfind("stack.scene.json: " + expected.toStdString(), 0) == 0, l.error.c_str());
  }

  // Words that only begin like a block keyword are ordinary statements.
  void gripperSnippetsMayUseWordsThatBeginLikeKeywords() {
    QVERIFY(gripper_snippet_problem("ending()\nend_grip()\ndefault_grip()\nthreaded()\nsecond()").empty());
    QVERIFY(gripper_snippet_problem("rq_open()\n\trq_wait()\n").empty());
  }

  // The ports are optional and take the UR defaults.
  void anArmControllerNeedsOnlyItsHost() {
    const std::string text =
        edited(read_file(resource_path("scenes/stack.scene.json")), "\"urdf\": \"robot/dual_ur5e.urdf\",",
               "\"urdf\": \"robot/dual_ur5e.urdf\", \"controller\": {\"host\": \"ur-left.cell.local\"},");
    const SceneLoad l = parse_scene(text, "stack.scene.json");
    QVERIFY2(l.ok(), l.error.c_str());
    QCOMPARE(l.scene->world.cell.arm("left")->controller,
             (std::optional<ArmController>{{"ur-left.cell.local", 30002, 30004}}));
    QVERIFY(!l.scene->world.cell.arm("right")->controller);
  }

  void badArmControllersAreLocated_data() {
    QTest::addColumn<QString>("controller");
    QTest::addColumn<QString>("expected");
    QTest::newRow("rtde port too large")
        << R"({"host": "10.0.0.1", "rtde_port": 70000})"
        << "/arms/0/controller/rtde_port: a port is a whole number in 1…65535, found 70000";
    QTest::newRow("script port 0") << R"({"host": "10.0.0.1", "script_port": 0})"
                                   << "/arms/0/controller/script_port: a port is a whole number in 1…65535, found 0";
    QTest::newRow("fractional port") << R"({"host": "10.0.0.1", "script_port": 30002.5})"
                                     << "/arms/0/controller/script_port: expected a whole number";
    QTest::newRow("port as text") << R"({"host": "10.0.0.1", "script_port": "30002"})"
                                  << "/arms/0/controller/script_port: expected a number, found string";
    QTest::newRow("empty host") << R"({"host": ""})"
                                << "/arms/0/controller/host: no host";
    QTest::newRow("host not text") << R"({"host": 10})"
                                   << "/arms/0/controller/host: expected a string, found number";
    QTest::newRow("bad ipv4") << R"({"host": "10.0.0.x"})"
                              << "/arms/0/controller/host: '10.0.0.x' is not an IPv4 address";
    QTest::newRow("bracketed") << R"({"host": "[fe80::1]"})"
                               << "/arms/0/controller/host: '[fe80::1]' is bracketed";
    QTest::newRow("no host") << R"({"script_port": 30002})"
                             << "/arms/0/controller: missing key 'host'";
    QTest::newRow("unknown key") << R"({"host": "10.0.0.1", "port": 30002})"
                                 << "/arms/0/controller/port: unknown key 'port'";
    QTest::newRow("address as text") << R"("10.0.0.1:30002")"
                                     << "/arms/0/controller: expected an object, found string";
    QTest::newRow("null") << "null"
                          << "/arms/0/controller: expected an object, found null";
  }

  void badArmControllersAreLocated() {
    QFETCH(QString, controller);
    QFETCH(QString, expected);
    const std::string text =
        edited(read_file(resource_path("scenes/stack.scene.json")), "\"urdf\": \"robot/dual_ur5e.urdf\",",
               "\"urdf\": \"robot/dual_ur5e.urdf\", \"controller\": " + controller.toStdString() + ",");
    const SceneLoad l = parse_scene(text, "stack.scene.json");
    QVERIFY(!l.ok());
    QVERIFY2(unlocated(l.error).rfind("stack.scene.json: " + expected.toStdString(), 0) == 0, l.error.c_str());
  }

  void badScenesNameTheFileAndThePath_data() {
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("expected");
    QTest::newRow("unknown support") << "\"on\": \"green\""
                                     << "\"on\": \"gren\""
                                     << "stack.scene.json: /objects/2/on: unknown support 'gren'";
    QTest::newRow("misspelt key") << "\"colour\": \"green\""
                                  << "\"color\": \"green\""
                                  << "/objects/1/color: unknown key 'color'";
    QTest::newRow("wrong type") << "\"size\": 0.05"
                                << "\"size\": \"5cm\""
                                << "/objects/1/size: expected a number, found string";
    QTest::newRow("two bases") << "\"on\": \"green\""
                               << "\"on\": \"t2\""
                               << "/objects: two blocks stand directly on 't2'";
    QTest::newRow("on itself") << "\"on\": \"green\""
                               << "\"on\": \"red\""
                               << "/objects: block 'red' stands on itself";
    QTest::newRow("no basket") << "\"kind\": \"basket\""
                               << "\"kind\": \"bucket\""
                               << "/objects/0/kind: unknown object kind 'bucket'";
    QTest::newRow("pose disagrees") << "0.84"
                                    << "0.99"
                                    << "/objects/2/pose/position: the stored position is";
    QTest::newRow("newer version") << "\"version\": 1"
                                   << "\"version\": 7"
                                   << "/version: version 7 is newer";
    QTest::newRow("not JSON") << "\"version\": 1,"
                              << "\"version\": 1"
                              << "stack.scene.json: not valid JSON";
    QTest::newRow("bad quaternion") << "\"orientation\": [\n          0.5,"
                                    << "\"orientation\": [\n          0.9,"
                                    << "/sections/0/pose/orientation: the orientation [x, y, z, w] is not a unit";
    QTest::newRow("goal unknown block") << "\"block\": \"red\""
                                        << "\"block\": \"purple\""
                                        << "/tasks/0/goal/0/block: unknown block 'purple'";
    QTest::newRow("goal two on one") << "\"block\": \"blue\",\n          \"on\": \"green\""
                                     << "\"block\": \"blue\",\n          \"on\": \"red\""
                                     << "/tasks/0/goal: the goal puts two blocks directly on 'red'";
    QTest::newRow("unknown domain") << "\"domain\": \"stack\""
                                    << "\"domain\": \"tower\""
                                    << "/tasks/0/domain: unknown domain 'tower'";
    QTest::newRow("spaces in a name") << "\"id\": \"green\""
                                      << "\"id\": \"green block\""
                                      << "/objects/1/id: 'green block' is not a PDDL name (it has ' ')";
    QTest::newRow("duplicate name") << "\"id\": \"t2\""
                                    << "\"id\": \"t1\""
                                    << "/sections/1/id: the name 't1' is used twice";
  }

  void badScenesNameTheFileAndThePath() {
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, expected);
    const std::string text =
        edited(read_file(resource_path("scenes/stack.scene.json")), from.toStdString(), to.toStdString());
    const SceneLoad l = parse_scene(text, "stack.scene.json");
    QVERIFY(!l.ok());
    QVERIFY2(unlocated(l.error).find(expected.toStdString()) != std::string::npos, l.error.c_str());
    QVERIFY2(l.error.rfind("stack.scene.json:", 0) == 0, l.error.c_str());
  }

  void overlappingBlocksAreAnError() {
    // Sections so close that the blocks standing on them intersect: sound as atoms, not as
    // geometry. t4 moved 3 cm from t5, both occupied in the rearrange scene.
    Scene s = load("rearrange");
    TableSection* t4 = nullptr;
    for (TableSection& t : s.world.cell.sections)
      if (t.id == "t4") t4 = &t;
    QVERIFY(t4 != nullptr);
    const Pose* t5 = s.world.cell.place_pose("t5");
    t4->pose.position.y = t5->position.y + 0.03;
    const Issues issues = check_world(s.world);
    QVERIFY(!issues.empty());
    QCOMPARE(issues.front().code, std::string("world.overlap"));
    QVERIFY2(issues.front().message.find("overlap: their centres are 0.030 m apart") != std::string::npos,
             issues.front().message.c_str());
    // Blocks saved at the old poses would be refused for disagreeing poses, so the scene is
    // written anew: the loader itself must refuse the geometry, at the sections already
    // (they are closer than a move may put them).
    const SceneLoad l = parse_scene(write_scene(s), "rearrange.scene.json");
    QVERIFY(!l.ok());
    QVERIFY2(unlocated(l.error).find("rearrange.scene.json: /sections/4/pose/position: t5 is 30 mm from t4") !=
                 std::string::npos,
             l.error.c_str());
    // Touching is not overlapping: one block size apart is fine.
    t4->pose.position.y = t5->position.y + kBlockSize;
    QVERIFY(check_world(s.world).empty());
    // Sections far enough apart, blocks too large for them: the loader refuses the blocks.
    Scene big = load("rearrange");
    for (Block& b : big.world.blocks) b.size = 0.3;
    const SceneLoad wide = parse_scene(write_scene(big), "rearrange.scene.json");
    QVERIFY(!wide.ok());
    QVERIFY2(unlocated(wide.error).find("rearrange.scene.json: /objects: blocks '") != std::string::npos,
             wide.error.c_str());
    QVERIFY2(wide.error.find("overlap") != std::string::npos, wide.error.c_str());
  }

  // Issue 21, item 7: a name PDDL cannot carry, a value no UR5e cell has, a field the
  // reader would ignore — each refused where the file says it, as FILE:LINE:COLUMN: PATH:
  // message, with control characters escaped. `mark` is the text inside `to` where the
  // error must point (the value at PATH, or for a key given twice the second key).
  void scenesAreRefusedWhereTheyAreWrong_data() {
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("mark");
    QTest::addColumn<QString>("expected");
    const auto name = [](const char* row, const char* json_name, const char* message) {
      const QString to = QString("\"id\": \"%1\"").arg(QString::fromUtf8(json_name));
      QTest::newRow(row) << "\"id\": \"green\"" << to << QString("\"%1\"").arg(QString::fromUtf8(json_name))
                         << QString::fromUtf8(message);
    };
    // Names: the PDDL grammar's, ASCII, no grammar word, unique case-insensitively.
    name("dash", "-", "/objects/1/id: '-' is not a PDDL name (it starts with '-'): a PDDL name starts with an ASCII");
    name("variable", "?x", "/objects/1/id: '?x' is not a PDDL name (it starts with '?')");
    name("keyword", ":init", "/objects/1/id: ':init' is not a PDDL name (it starts with ':')");
    name("NUL", "\\u0000", "/objects/1/id: '\\x00' is not a PDDL name (it starts with the control character \\x00)");
    name("BEL", "gr\\u0007een", "/objects/1/id: 'gr\\x07een' is not a PDDL name (it has the control character \\x07)");
    name("C1 control", "g\\u009b",
         "/objects/1/id: 'g\\u009b' is not a PDDL name (it has the control character \\u009b)");
    name("hash", "g#1", "/objects/1/id: 'g#1' is not a PDDL name (it has '#')");
    name("quote", "g\\\"n", "/objects/1/id: 'g\"n' is not a PDDL name (it has '\"')");
    name("Korean", "파랑", "/objects/1/id: '파랑' is not a PDDL name (it starts with a non-ASCII character)");
    name("digit first", "1green", "/objects/1/id: '1green' is not a PDDL name (it starts with '1')");
    name("dot", "green.1", "/objects/1/id: 'green.1' is not a PDDL name (it has '.')");
    name("empty", "", "/objects/1/id: an empty name");
    name("grammar word", "and", "/objects/1/id: 'and' is a word of the PDDL grammar");
    name("grammar word in capitals", "Object", "/objects/1/id: 'Object' is a word of the PDDL grammar");
    QTest::newRow("same name in other case") << "\"id\": \"blue\""
                                             << "\"id\": \"Red\""
                                             << "\"Red\""
                                             << "/objects/3/id: the name 'Red' is 'red' again: PDDL names are "
                                                "case-insensitive";
    QTest::newRow("section and block alike") << "\"id\": \"green\""
                                             << "\"id\": \"T1\""
                                             << "\"T1\""
                                             << "/objects/1/id: the name 'T1' is 't1' again";
    QTest::newRow("arm name") << "\"id\": \"left\""
                              << "\"id\": \"left arm\""
                              << "\"left arm\""
                              << "/arms/0/id: 'left arm' is not a PDDL name (it has ' ')";
    QTest::newRow("arms alike") << "\"id\": \"right\""
                                << "\"id\": \"LEFT\""
                                << "\"LEFT\""
                                << "/arms/1/id: the name 'LEFT' is 'left' again";
    QTest::newRow("task name") << "\"id\": \"stack-right\""
                               << "\"id\": \"stack right\""
                               << "\"stack right\""
                               << "/tasks/0/id: 'stack right' is not a PDDL name";
    QTest::newRow("support with a control character") << "\"on\": \"green\""
                                                      << "\"on\": \"\\u0007\""
                                                      << "\"\\u0007\""
                                                      << "/objects/2/on: unknown support '\\x07'";
    QTest::newRow("label with a control character")
        << "\"label\": \"back left\""
        << "\"label\": \"back\\u0007left\""
        << "\"back"
        << "/sections/0/label: 'back\\x07left' has a control character (\\x07)";
    QTest::newRow("colour with an escape sequence")
        << "\"colour\": \"green\""
        << "\"colour\": \"\\u001b[31mgreen\""
        << "\"\\u001b"
        << "/objects/1/colour: '\\x1b[31mgreen' has a control character (\\x1b)";
    QTest::newRow("description with NUL") << "\"description\": \"The"
                                          << "\"description\": \"\\u0000The"
                                          << "\"\\u0000"
                                          << "/description: '\\x00The paper";
    QTest::newRow("key with a control character") << "\"colour\": \"green\""
                                                  << "\"colour\": \"green\", \"x\\u0007\": 1"
                                                  << "1"
                                                  << "/objects/1/x\\x07: unknown key 'x\\x07'";
    // Geometry: finite (the JSON reader already) and within a UR5e cell's bounds.
    QTest::newRow("table height 1e308") << "\"height\": 0.765"
                                        << "\"height\": 1e308"
                                        << "1e308"
                                        << "/table/height: a table height of 1e+308 m: the table top is 0 to 2 m";
    QTest::newRow("table height -5") << "\"height\": 0.765"
                                     << "\"height\": -5"
                                     << "-5"
                                     << "/table/height: a table height of -5 m";
    QTest::newRow("table height in mm") << "\"height\": 0.765"
                                        << "\"height\": 765"
                                        << "765"
                                        << "/table/height: a table height of 765 m";
    const QString basket_size = "\"size\": [\n        0.16,\n        0.16,\n        0.08\n      ]";
    QTest::newRow("basket size") << basket_size << "\"size\": [-1, 0, 1e308]"
                                 << "-1"
                                 << "/objects/0/size/0: the basket's x size is -1 m: each side is more than 0";
    QTest::newRow("basket of no height") << basket_size << "\"size\": [0.16, 0.16, 0]"
                                         << "0]"
                                         << "/objects/0/size/2: the basket's z size is 0 m";
    QTest::newRow("block size") << "\"size\": 0.05"
                                << "\"size\": -1"
                                << "-1"
                                << "/objects/1/size: a block's size is its edge in metres, in (0, 0.5]; found -1";
    QTest::newRow("negative focal length") << "\"fx\": 640.0"
                                           << "\"fx\": -640.0"
                                           << "-640.0"
                                           << "/camera/intrinsics/fx: a focal length fx of -640 pixels";
    QTest::newRow("zero focal length") << "\"fy\": 640.0"
                                       << "\"fy\": 0"
                                       << "0"
                                       << "/camera/intrinsics/fy: a focal length fy of 0 pixels";
    QTest::newRow("image width 0") << "\"width\": 1280"
                                   << "\"width\": 0"
                                   << "0"
                                   << "/camera/intrinsics/width: an image width of 0 pixels";
    QTest::newRow("image height huge") << "\"height\": 720"
                                       << "\"height\": 1000000"
                                       << "1000000"
                                       << "/camera/intrinsics/height: an image height of 1000000 pixels: the image "
                                          "size is 1 to 4096";
    QTest::newRow("principal point outside") << "\"cx\": 640.0"
                                             << "\"cx\": 2000"
                                             << "2000"
                                             << "/camera/intrinsics/cx: a principal point cx of 2000 pixels is outside";
    QTest::newRow("camera in mm") << "1.765"
                                  << "1765"
                                  << "1765"
                                  << "/camera/pose/position/2: z = 1765 m is outside the workspace";
    QTest::newRow("arm base far") << "0.175,"
                                  << "175,"
                                  << "175"
                                  << "/arms/0/base/position/1: y = 175 m is outside the workspace";
    QTest::newRow("section in mm") << "-0.4,"
                                   << "-400,"
                                   << "-400"
                                   << "/sections/0/pose/position/0: x = -400 m is outside the workspace";
    QTest::newRow("section above the table") << "0.79\n"
                                             << "1.79\n"
                                             << "1.79"
                                             << "/sections/0/pose/position/2: z = 1.79 m is not on the table";
    const QString t2 = "\"position\": [\n          -0.4,\n          -0.525,";
    QTest::newRow("two sections at one spot") << t2 << "\"position\": [\n          -0.4,\n          -0.3,"
                                              << "["
                                              << "/sections/1/pose/position: t2 is 0 mm from t1 (back left); "
                                                 "sections need 80 mm between centres";
    QTest::newRow("sections overlapping") << t2 << "\"position\": [\n          -0.4,\n          -0.35,"
                                          << "["
                                          << "/sections/1/pose/position: t2 is 50 mm from t1 (back left)";
    QTest::newRow("section in the basket") << "\"position\": [\n          -0.625,\n          -0.75,"
                                           << "\"position\": [\n          -0.625,\n          -0.95,"
                                           << "["
                                           << "/sections/5/pose/position: t6 stands in or against the basket";
    // Fields: none ignored.
    QTest::newRow("urdf elsewhere") << "\"urdf\": \"robot/dual_ur5e.urdf\""
                                    << "\"urdf\": \"/etc/passwd\""
                                    << "\"/etc/passwd\""
                                    << "/arms/0/urdf: '/etc/passwd': the arms are the robot model "
                                       "resources/robot/dual_ur5e.urdf";
    QTest::newRow("urdf beside") << "\"urdf\": \"robot/dual_ur5e.urdf\""
                                 << "\"urdf\": \"robot/../robot/dual_ur5e.urdf\""
                                 << "\"robot/.."
                                 << "/arms/0/urdf: 'robot/../robot/dual_ur5e.urdf': the arms are";
    QTest::newRow("key given twice") << "\"height\": 0.765"
                                     << "\"height\": 0.765, \"height\": 1e308"
                                     << "\"height\": 1e308"
                                     << "/table/height: the key 'height' is given twice in one object";
    QTest::newRow("unknown field") << "\"urdf\": \"robot/dual_ur5e.urdf\","
                                   << "\"urdf\": \"robot/dual_ur5e.urdf\", \"model\": \"ur10\","
                                   << "\"ur10\""
                                   << "/arms/0/model: unknown key 'model'";
  }

  void scenesAreRefusedWhereTheyAreWrong() {
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, mark);
    QFETCH(QString, expected);
    const std::string original = read_file(resource_path("scenes/stack.scene.json"));
    const std::string text = edited(original, from.toStdString(), to.toStdString());
    const std::size_t at = original.find(from.toStdString());
    const std::size_t in_edit = to.toStdString().find(mark.toStdString());
    QVERIFY2(in_edit != std::string::npos, "the mark is not in the edit");
    const std::string prefix = "stack.scene.json:" + line_column(text, at + in_edit) + ": " + expected.toStdString();
    const SceneLoad l = parse_scene(text, "stack.scene.json");
    QVERIFY(!l.ok());
    QVERIFY2(l.error.rfind(prefix, 0) == 0, (l.error + "\n  expected: " + prefix).c_str());
    // No raw control character reaches a terminal.
    QVERIFY2(std::none_of(l.error.begin(), l.error.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; }),
             "a control character in the message");
    // A scene inside a session is refused by the same reader, at the same path.
    QVERIFY(!parse_scene(text, "").ok());
  }

  // The rule agrees with the project's own PDDL lexer: every name it accepts is one name
  // token there (the lexer reads more — '.', '=', a leading digit — which the grammar does not).
  void sceneNamesAreOneTokenToThePddlLexer() {
    for (const char* good : {"t1", "red", "x", "Block-2", "a_b", "stack-right", "ROBOT"}) {
      QVERIFY2(pddl_name_problem(good).empty(), good);
      pddl::Diagnostics d;
      pddl::Lexer lexer(good, "name", d);
      const pddl::Token t = lexer.next();
      QCOMPARE(t.kind, pddl::TokenKind::Name);
      QCOMPARE(std::string(t.text), std::string(good));
      QCOMPARE(lexer.next().kind, pddl::TokenKind::End);
      QVERIFY(!d.has_errors());
    }
    for (const char* bad : {"-", "?x", ":init", "#", "a b", "(a)", "a;b", "1a", "a.b", "=", "either", "NOT"})
      QVERIFY2(!pddl_name_problem(bad).empty(), bad);
  }

  // Every shipped scene still loads (the bounds are the cell's, not tighter).
  void shippedScenesAreWithinTheBounds() {
    for (const char* name : {"pickplace", "stack", "rearrange"}) {
      const SceneLoad l = load_scene(resource_path(std::string("scenes/") + name + ".scene.json"));
      QVERIFY2(l.ok(), l.error.c_str());
    }
    const SceneLoad defaults = parse_scene(write_scene(Scene{"default", "", World{default_cell(), {}}, {}}), "d");
    QVERIFY2(defaults.ok(), defaults.error.c_str());
  }

  void missingFileIsOneLine() {
    const SceneLoad l = load_scene("/nonexistent/x.scene.json");
    QVERIFY(!l.ok());
    QCOMPARE(l.error, std::string("/nonexistent/x.scene.json: cannot open the scene file"));
  }

  void atomsRoundTrip() {
    for (const char* name : {"pickplace", "stack", "rearrange"}) {
      const Scene s = load(name);
      const AtomsToWorld back = from_atoms(s.world, to_atoms(s.world));
      QVERIFY(back.ok());
      QCOMPARE(*back.world, s.world);
    }
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      for (TaskKind kind : {TaskKind::PickPlace, TaskKind::Stack, TaskKind::Rearrange}) {
        const World w = generate_scenario(kind, seed).scene.world;
        const AtomsToWorld back = from_atoms(w, to_atoms(w));
        QVERIFY(back.ok());
        QCOMPARE(*back.world, w);
      }
    }
    // A held block: (holding x), no (arm-empty), no (clear x), and what it stood on is clear.
    World w = load("stack").world;
    w.block("blue")->on = Support::held("left");
    const auto atoms = strings(to_atoms(w));
    QVERIFY(atoms.count("(holding blue)") == 1 && atoms.count("(arm-empty)") == 0);
    QVERIFY(atoms.count("(clear red)") == 1 && atoms.count("(clear blue)") == 0);
    const AtomsToWorld back = from_atoms(w, to_atoms(w));
    QVERIFY(back.ok());
    QCOMPARE(back.world->block("blue")->on, Support::held(""));  // the domain does not say which arm
  }

  void stackSceneAtoms() {
    QCOMPARE(strings(to_atoms(load("stack").world)),
             (std::set<std::string>{"(arm-empty)", "(on-table green t2)", "(on red green)", "(on blue red)",
                                    "(clear blue)", "(clear-table t1)", "(clear-table t3)", "(clear-table t4)",
                                    "(clear-table t5)", "(clear-table t6)", "(clear-table basket)"}));
  }

  void inconsistentAtomsAreReported_data() {
    QTest::addColumn<QString>("atoms");
    QTest::addColumn<QString>("code");
    QTest::addColumn<QString>("message");
    // Each case edits the consistent pickplace state: red t4, green t5, blue t6.
    const QString free = "(clear-table t1) (clear-table t2) (clear-table t3) (clear-table basket) ";
    const QString ok =
        "(arm-empty) (on-table red t4) (on-table green t5) (on-table blue t6) (clear red) (clear green) (clear blue) " +
        free;
    QTest::newRow("two places") << ok + "(on red green)"
                                << "world.two-places"
                                << "block 'red' is in 2 places at once: (on-table red t4), (on red green)";
    QTest::newRow("nowhere") << "(arm-empty) (on-table red t4) (on-table green t5) (clear red) (clear green) (clear "
                                "blue) (clear-table t6) " +
                                    free
                             << "world.no-place"
                             << "block 'blue' is nowhere";
    QTest::newRow("clear but covered") << "(arm-empty) (on-table red t4) (on-table green t5) (on blue green) (clear "
                                          "red) (clear green) (clear blue) (clear-table t6) " +
                                              free
                                       << "world.clear"
                                       << "(clear green) is stated, but 'blue' stands on it";
    QTest::newRow("clear missing")
        << "(arm-empty) (on-table red t4) (on-table green t5) (on-table blue t6) (clear red) (clear green) " + free
        << "world.clear"
        << "(clear blue) is missing";
    QTest::newRow("clear-table but occupied") << ok + "(clear-table t6)"
                                              << "world.clear-table"
                                              << "(clear-table t6) is stated, but 'blue' stands on it";
    QTest::newRow("clear-table missing")
        << "(arm-empty) (on-table red t4) (on-table green t5) (on-table blue t6) (clear red) (clear green) (clear "
           "blue) (clear-table t1) (clear-table t2) (clear-table basket)"
        << "world.clear-table"
        << "(clear-table t3) is missing";
    QTest::newRow("two bases") << "(arm-empty) (on-table red t4) (on-table green t4) (on-table blue t6) (clear red) "
                                  "(clear green) (clear blue) (clear-table t5) " +
                                      free
                               << "world.two-bases"
                               << "two blocks stand directly on 't4'";
    QTest::newRow("two on a block") << "(arm-empty) (on-table red t4) (on green red) (on blue red) (clear green) "
                                       "(clear blue) (clear-table t5) (clear-table t6) " +
                                           free
                                    << "world.two-on-block"
                                    << "two blocks stand directly on 'red'";
    QTest::newRow("cycle") << "(arm-empty) (on red green) (on green red) (on-table blue t6) (clear blue) (clear-table "
                              "t4) (clear-table t5) " +
                                  free
                           << "world.cycle"
                           << "stand on each other in a ring";
    QTest::newRow("empty and holding") << "(arm-empty) (on-table red t4) (on-table green t5) (holding blue) (clear "
                                          "red) (clear green) (clear-table t6) " +
                                              free
                                       << "world.arm"
                                       << "(arm-empty) is stated, but a block is held";
    QTest::newRow("neither")
        << "(on-table red t4) (on-table green t5) (on-table blue t6) (clear red) (clear green) (clear blue) " + free
        << "world.arm"
        << "(arm-empty) is missing";
    QTest::newRow("two held")
        << "(on-table red t4) (holding green) (holding blue) (clear red) (clear-table t5) (clear-table t6) " + free
        << "world.arm"
        << "two blocks are held";
    QTest::newRow("unknown block") << ok + "(clear purple)"
                                   << "world.unknown-object"
                                   << "(clear purple): 'purple' is not a block of the scene";
    QTest::newRow("section as block") << ok + "(on red t1)"
                                      << "world.unknown-object"
                                      << "'t1' is not a block";
    QTest::newRow("unknown predicate") << ok + "(ontable red t4)"
                                       << "world.unknown-predicate"
                                       << "'ontable' is not a blocksworld predicate";
    QTest::newRow("arity") << ok + "(on-table red)"
                           << "world.arity"
                           << "'on-table' takes 2 arguments";
  }

  void inconsistentAtomsAreReported() {
    QFETCH(QString, atoms);
    QFETCH(QString, code);
    QFETCH(QString, message);
    const AtomsToWorld r = from_atoms(load("pickplace").world, parse_atoms(atoms.toStdString()));
    QVERIFY(!r.ok());
    bool found = false;
    std::string all;
    for (const Issue& i : r.issues) {
      all += i.code + ": " + i.message + "\n";
      found = found || (i.code == code.toStdString() && i.message.find(message.toStdString()) != std::string::npos);
    }
    QVERIFY2(found, all.c_str());
  }

  void diffNamesMissingAndExtraAtoms() {
    const World w = load("stack").world;
    World swapped = w;
    swapped.block("red")->on = Support::block("blue");
    swapped.block("blue")->on = Support::block("green");
    const AtomDiff d = diff_atoms(to_atoms(w), to_atoms(swapped));
    QCOMPARE(d.missing, (std::vector<std::string>{"(clear blue)", "(on blue red)", "(on red green)"}));
    QCOMPARE(d.extra, (std::vector<std::string>{"(clear red)", "(on blue green)", "(on red blue)"}));
    QVERIFY(diff_atoms(to_atoms(w), to_atoms(w)).empty());
  }

  void worldInvariants() {
    World w = load("stack").world;
    w.blocks.push_back(Block{"t3", "black", "", kBlockSize, Support::table("t1")});
    w.blocks.push_back(Block{"grey", "grey", "", kBlockSize, Support::table("t9")});
    w.blocks.push_back(Block{"white", "white", "", kBlockSize, Support::held("middle")});
    std::set<std::string> codes;
    for (const Issue& i : check_world(w)) codes.insert(i.code);
    QCOMPARE(codes, (std::set<std::string>{"world.duplicate-id", "world.unknown-object"}));
  }

  void goals() {
    const Scene s = load("stack");
    const StructuredGoal& g = s.tasks.front().goal;
    QCOMPARE(pddl::to_pddl(goal_condition(g)), std::string("(and (on-table red t6) (on green red) (on blue green))"));
    StructuredGoal one{{GoalPlacement{"blue", Support::table("basket")}}};
    QCOMPARE(pddl::to_pddl(goal_condition(one)), std::string("(on-table blue basket)"));
    StructuredGoal bad{{GoalPlacement{"red", Support::block("green")}, GoalPlacement{"green", Support::block("red")},
                        GoalPlacement{"blue", Support::block("blue")}, GoalPlacement{"red", Support::table("t1")},
                        GoalPlacement{"pink", Support::table("t1")}}};
    std::set<std::string> codes;
    for (const Issue& i : check_goal(s.world, bad)) codes.insert(i.code);
    QCOMPARE(codes, (std::set<std::string>{"world.cycle", "world.two-places", "world.unknown-object"}));
  }

  void phrasingsReadLikeAnOperator() {
    const Scene s = load("stack");
    const std::vector<std::string> p = phrase_goal(s.world, TaskKind::Stack, s.tasks.front().goal);
    QCOMPARE(p.front(),
             std::string("stack red at the bottom, green in the middle, blue on top, on the front right section"));
    QVERIFY(std::find(p.begin(), p.end(), "put blue on green on red on t6") != p.end());
    const Scene r = load("rearrange");
    const std::vector<std::string> a = phrase_goal(r.world, TaskKind::Rearrange, r.task("alphabetical")->goal);
    QCOMPARE(a.front(), std::string("put X, Y, Z in alphabetical order from left to right"));
    QVERIFY(std::find(a.begin(), a.end(), "put X on blue, Y on red and Z on green") != a.end());
    const Scene pp = load("pickplace");
    QCOMPARE(phrase_goal(pp.world, TaskKind::PickPlace, pp.tasks.front().goal).front(),
             std::string("put the blue block in the basket"));
  }

  void generatorIsDeterministicBySeed() {
    for (TaskKind kind : {TaskKind::PickPlace, TaskKind::Stack, TaskKind::Rearrange}) {
      std::set<std::string> distinct;
      for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        const Scenario a = generate_scenario(kind, seed);
        const Scenario b = generate_scenario(kind, seed);
        QCOMPARE(a.scene, b.scene);
        QCOMPARE(a.problem_pddl, b.problem_pddl);
        distinct.insert(pddl::to_pddl(goal_condition(a.task().goal)) + write_scene(a.scene));
      }
      QVERIFY2(distinct.size() >= 10, std::string(to_string(kind)).c_str());
    }
    // Pinned: seeds name benchmark sets, so a change to the generator must show up here.
    QCOMPARE(generate_scenario(TaskKind::Stack, 7).task().phrasings.front(),
             std::string("stack yellow at the bottom, red in the middle, blue on top, on the front centre section"));
  }

  void generatedProblemsCheckCleanAndSolve() {
    planner::SearchOptions options;
    options.limits.time_seconds = 120;  // a hang guard only
    for (TaskKind kind : {TaskKind::PickPlace, TaskKind::Stack, TaskKind::Rearrange}) {
      for (std::uint64_t seed = 1; seed <= 30; ++seed) {
        const Scenario s = generate_scenario(kind, seed);
        const std::string row = s.scene.name;
        QVERIFY2(check_world(s.scene.world).empty(), row.c_str());
        QVERIFY2(check_goal(s.scene.world, s.task().goal).empty(), row.c_str());
        QVERIFY2(s.task().phrasings.size() >= 3, row.c_str());
        QCOMPARE(std::set<std::string>(s.task().phrasings.begin(), s.task().phrasings.end()).size(),
                 s.task().phrasings.size());
        const pddl::SourceText d{"blocksworld.pddl", domain_text()};
        const pddl::SourceText p{row + ".pddl", s.problem_pddl};
        const pddl::Analysis a = pddl::analyze(d, &p);
        QVERIFY2(a.ok() && a.problem, (row + "\n" + test::dump(a.diagnostics) + s.problem_pddl).c_str());
        QCOMPARE(strings(condition_atoms(a.problem->goal)), strings(s.expected_goal));
        const planner::PlanResult r = planner::plan(*a.domain, *a.problem, options);
        QVERIFY2(r.search.status == planner::SearchStatus::Solved, (row + ": " + r.search.explanation).c_str());
        QVERIFY(!r.search.plan.empty());
        const test::Loaded loaded{*a.domain, *a.problem};
        QVERIFY2(test::validated_cost(loaded, r.search.plan).has_value(), row.c_str());
        // The scenario's task kinds stay what they say.
        if (kind == TaskKind::PickPlace) QCOMPARE(s.task().goal.placements.front().on, Support::table("basket"));
        if (kind == TaskKind::Stack) QCOMPARE(s.task().goal.placements.size(), s.scene.world.blocks.size());
        if (kind == TaskKind::Rearrange) QCOMPARE(s.scene.world.blocks.size(), std::size_t{6});
      }
    }
  }
};

QTEST_APPLESS_MAIN(TestWorld)
#include "tst_world.moc"
