// The deterministic translator and the effect check: the translation of every plan the
// planner finds for the three example problems and for generated cell problems (3–7
// blocks on six sections, core/world's scenario generator) runs on the symbolic tracker
// and ends where the plan says; a program that does something else is caught by name.

#include <QtTest>

#include "planner/planner.h"
#include "script/plan_state.h"
#include "script/translator.h"
#include "script_test_helpers.h"
#include "world/atoms.h"
#include "world/problem.h"
#include "world/scenario.h"
#include "world/seeded_random.h"

using namespace nesy;

namespace {

// The planner's plan as a pddl::Plan (its steps are "(action args)" strings).
pddl::Plan solve(const pddl::Domain& domain, const pddl::Problem& problem) {
  planner::SearchOptions options;
  options.limits.time_seconds = 120;  // a hang guard, not a speed target
  const planner::PlanResult r = planner::plan(domain, problem, options);
  if (!r.search) qFatal("the planner did not solve %s", problem.name.c_str());
  std::string text;
  for (const std::string& step : r.search.plan) text += (step.front() == '(' ? step : "(" + step + ")") + "\n";
  return test::plan_from_text(text);
}

pddl::Problem parse_problem_text(const std::string& text) {
  pddl::Diagnostics diags;
  auto p = pddl::parse_problem(text, "problem.pddl", diags);
  if (!p || diags.has_errors()) qFatal("problem does not parse");
  return *p;
}

// Translates, runs the effect check, and also checks that the plan reaches the goal.
void translate_and_check(const world::World& w, const pddl::Plan& plan, const std::vector<pddl::Atom>& goal,
                         const char* what) {
  const script::Translation t = script::translate_plan(w, plan);
  QVERIFY2(t.ok(), (std::string(what) + ": " + t.error).c_str());
  const script::EffectCheck check = script::check_effect(t.program, w, test::blocksworld(), plan);
  const std::string detail = std::string(what) + "\n" + t.program + (check.error ? check.error->headline() : "") +
                             check.plan_error + check.mismatch_text();
  QVERIFY2(check.ok(), detail.c_str());
  // The tracker's end state holds the goal (not only "whatever the plan predicted").
  const script::PlanStates predicted = script::apply_plan(test::blocksworld(), world::to_atoms(w), plan);
  QVERIFY(predicted.ok());
  for (const pddl::Atom& g : goal) {
    const std::string text = script::atom_text(g);
    bool found = false;
    for (const pddl::Atom& a : *predicted.final_state) found = found || script::atom_text(a) == text;
    QVERIFY2(found, (std::string(what) + ": goal " + text).c_str());
  }
}

// core/world's generator stops at six blocks (one colour per section); the bar asks for up
// to seven, so this small generator puts seven blocks in random towers on the six
// sections and asks for them all in one tower, in a random order, on a random section.
world::Scenario seven_block_stack(std::uint64_t seed) {
  world::SeededRandom random(seed);
  world::Scenario s;
  world::World& w = s.scene.world;
  w.cell = world::default_cell();
  std::vector<std::string> colours{"red", "green", "blue", "yellow", "orange", "purple", "white"};
  random.shuffle(colours);
  std::vector<std::string> top(6);  // the top block of each section's tower
  for (const std::string& c : colours) {
    const std::size_t section = random.index(6);
    world::Block b;
    b.id = c;
    b.colour = c;
    b.on =
        top[section].empty() ? world::Support::table(w.cell.sections[section].id) : world::Support::block(top[section]);
    top[section] = c;
    w.blocks.push_back(b);
  }
  world::StructuredGoal goal;
  random.shuffle(colours);
  goal.placements.push_back({colours[0], world::Support::table(w.cell.sections[random.index(6)].id)});
  for (std::size_t i = 1; i < colours.size(); ++i)
    goal.placements.push_back({colours[i], world::Support::block(colours[i - 1])});
  s.expected_goal = world::goal_atoms(goal);
  s.problem_pddl = world::problem_pddl(w, goal);
  return s;
}

}  // namespace

class TestScriptTranslator : public QObject {
  Q_OBJECT

 private slots:
  void examplePlans_data() {
    QTest::addColumn<QString>("name");
    QTest::newRow("pickplace") << "pickplace";
    QTest::newRow("stack") << "stack";
    QTest::newRow("rearrange") << "rearrange";
  }
  void examplePlans() {
    QFETCH(QString, name);
    const std::string n = name.toStdString();
    const world::World w = test::scene_world(n);
    const pddl::Problem problem =
        parse_problem_text(test::read_file(test::resource_path("domains/examples/" + n + ".pddl")));
    std::vector<pddl::Atom> goal;
    for (const pddl::Condition& c :
         problem.goal.kind == pddl::Condition::Kind::And ? problem.goal.children : std::vector{problem.goal}) {
      goal.push_back(c.atom);
    }
    // The shipped plan and the one the planner finds now.
    translate_and_check(w,
                        test::plan_from_text(test::read_file(test::resource_path("domains/examples/" + n + ".plan"))),
                        goal, "shipped plan");
    translate_and_check(w, solve(test::blocksworld(), problem), goal, "planner's plan");
  }

  void generatedProblems() {
    int checked = 0;
    std::size_t fewest = 100, most = 0;
    for (const world::TaskKind kind :
         {world::TaskKind::PickPlace, world::TaskKind::Stack, world::TaskKind::Rearrange}) {
      for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        world::ScenarioOptions options;
        options.min_blocks = 3;
        options.max_blocks = 7;
        const world::Scenario s = world::generate_scenario(kind, seed, options);
        fewest = std::min(fewest, s.scene.world.blocks.size());
        most = std::max(most, s.scene.world.blocks.size());
        const pddl::Problem problem = parse_problem_text(s.problem_pddl);
        const std::string what = std::string(world::to_string(kind)) + " seed " + std::to_string(seed);
        translate_and_check(s.scene.world, solve(test::blocksworld(), problem), s.expected_goal, what.c_str());
        ++checked;
      }
    }
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const world::Scenario s = seven_block_stack(seed);
      QVERIFY(world::check_world(s.scene.world).empty());
      most = std::max(most, s.scene.world.blocks.size());
      const std::string what = "seven blocks, seed " + std::to_string(seed);
      translate_and_check(s.scene.world, solve(test::blocksworld(), parse_problem_text(s.problem_pddl)),
                          s.expected_goal, what.c_str());
      ++checked;
    }
    QCOMPARE(checked, 65);
    QCOMPARE(fewest, std::size_t{3});  // the bar: 3–7 blocks on six sections
    QCOMPARE(most, std::size_t{7});
  }

  void translationReadsLikeTheApi() {
    const world::World w = test::scene_world("stack");
    const script::Translation t =
        script::translate_plan(w, test::plan_from_text("(unstack blue red)\n(putdown blue t1)\n(unstack red green)\n"
                                                       "(putdown red t6)\n(pickup green t2)\n(stack green red)\n"));
    QVERIFY(t.ok());
    QCOMPARE(t.program, std::string("# Deterministic translation of a 6-step plan.\n"
                                    "# (unstack blue red)\n"
                                    "bbox = rw.detect_object('blue block')\n"
                                    "grasp_pose = rw.get_grasp_pose('blue block', bbox)\n"
                                    "rw.pick_up_object(grasp_pose)\n"
                                    "# (putdown blue t1)\n"
                                    "place_pose = t1.copy()\n"
                                    "rw.place_object(place_pose)\n"
                                    "# (unstack red green)\n"
                                    "bbox = rw.detect_object('red block')\n"
                                    "grasp_pose = rw.get_grasp_pose('red block', bbox)\n"
                                    "rw.pick_up_object(grasp_pose)\n"
                                    "# (putdown red t6)\n"
                                    "place_pose = t6.copy()\n"
                                    "rw.place_object(place_pose)\n"
                                    "# (pickup green t2)\n"
                                    "bbox = rw.detect_object('green block')\n"
                                    "grasp_pose = rw.get_grasp_pose('green block', bbox)\n"
                                    "rw.pick_up_object(grasp_pose)\n"
                                    "# (stack green red)\n"
                                    "place_pose = t6.copy()\n"
                                    "place_pose[2] += 0.05\n"
                                    "rw.place_object(place_pose)\n"));
  }

  void stackHeightsFollowBlockSizes() {
    world::World w = test::scene_world("stack");
    w.block("green")->size = 0.07;  // a bigger block at the bottom: the red one rests 1 cm higher
    const script::Translation t = script::translate_plan(
        w, test::plan_from_text("(unstack blue red)\n(putdown blue t1)\n(unstack red green)\n(stack red blue)\n"));
    QVERIFY(t.ok());
    QVERIFY2(t.program.find("place_pose = t1.copy()\nplace_pose[2] += 0.05\n") != std::string::npos, t.program.c_str());
  }

  void translatorRefusesAnInapplicablePlan() {
    const script::Translation t =
        script::translate_plan(test::scene_world("stack"), test::plan_from_text("(pickup green t2)\n"));
    QCOMPARE(t.error, std::string("step 1 (pickup green t2): 'green' is not clear"));
  }

  void effectMismatchNamesTheAtoms() {
    const world::World w = test::scene_world("stack");
    const pddl::Plan plan = test::plan_from_text("(unstack blue red)\n(stack blue green)\n");
    // The plan is wrong for the scene (blue cannot go onto covered green): the plan error.
    const auto bad = script::check_effect("pass", w, test::blocksworld(), plan);
    QCOMPARE(bad.plan_error, std::string("step 2 (stack blue green): precondition (clear green) is false"));
    // A program that puts blue on t2's neighbour instead of t1.
    const pddl::Plan good = test::plan_from_text("(unstack blue red)\n(putdown blue t1)\n");
    const auto check = script::check_effect(
        "b = rw.detect_object('blue')\nrw.pick_up_object(rw.get_grasp_pose('blue', b))\nrw.place_object(t3)\n", w,
        test::blocksworld(), good);
    QCOMPARE(check.mismatches, std::vector<std::string>{"program leaves blue on t3; plan expects (on-table blue t1)"});
    QCOMPARE(check.mismatch_text(),
             std::string("code.effect-mismatch: program leaves blue on t3; plan expects (on-table blue t1)\n"));
    // A block left in the gripper.
    const auto held =
        script::check_effect("b = rw.detect_object('blue')\nrw.pick_up_object(rw.get_grasp_pose('blue', b))\n", w,
                             test::blocksworld(), good);
    QCOMPARE(held.mismatches,
             std::vector<std::string>{"program leaves blue in the left gripper; plan expects (on-table blue t1)"});
  }
};

QTEST_APPLESS_MAIN(TestScriptTranslator)
#include "tst_script_translator.moc"
