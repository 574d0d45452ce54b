// The prompt templates in resources/prompts/ and the one function that fills them: every
// template fills with exactly its placeholders, and each caller mistake is an error that
// names the template file and line.

#include <QtTest>
#include <filesystem>

#include "llm/prompt_template.h"
#include "llm/prompt_values.h"
#include "pddl/parse.h"
#include "world/cell.h"

using namespace nesy::llm;

namespace {

// The placeholders of each template (docs/llm-prompts.md), with stand-in values.
const std::map<std::string, TemplateValues>& placeholders() {
  static const std::map<std::string, TemplateValues> p = {
      {"describe", {{"sections", "t1 (back left), t2 (back centre)"}}},
      {"formulate",
       {{"domain", "(define (domain blocksworld))"},
        {"domain_name", "blocksworld"},
        {"sections", "t1 … t6"},
        {"example_description", "The blue block is on t6."},
        {"example_goal", "move the block closest to the basket into it"},
        {"example_problem", "(define (problem pickplace))"},
        {"description", "The green block is on section t2."},
        {"goal", "stack red at the bottom"}}},
      {"translate", {{"arms", "left, right"}, {"section_poses", "t1: -0.4 -0.3 0.79"}, {"plan", "(unstack blue red)"}}},
      {"fix-problem",
       {{"problem", "(define (problem p))"},
        {"feedback", "problem.pddl:2:12: error: ..."},
        {"domain_name", "blocksworld"},
        {"description", "The green block is on section t2."},
        {"goal", "stack red at the bottom"}}},
      {"ask-again", {{"error", "the reply contains no PDDL problem"}, {"artifact", "problem file"}, {"fence", "pddl"}}},
      {"fix-program",
       {{"program", "rw.pick(\"left\", grasp_pose)"},
        {"exception", "NameError: name 'grasp_pose' is not defined (line 1)"},
        {"plan", "(unstack blue red)"}}},
  };
  return p;
}

}  // namespace

class TestLlmPrompts : public QObject {
  Q_OBJECT

 private slots:
  void everyTemplateFillsWithItsPlaceholders() {
    for (const auto& [name, values] : placeholders()) {
      const FilledPrompt p = fill_prompt(name, values);
      QVERIFY2(p.ok(), p.error.c_str());
      QVERIFY2(p.text.find("{{") == std::string::npos, name.c_str());
      for (const auto& [key, value] : values)
        QVERIFY2(p.text.find(value) != std::string::npos, (name + "/" + key).c_str());
    }
  }

  void everyShippedTemplateIsListed() {
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(NESY_RESOURCE_DIR) + "/prompts")) {
      if (entry.is_directory()) continue;  // prompts/example: the formulate prompt's in-context example
      ++files;
      QVERIFY2(placeholders().count(entry.path().stem().string()) == 1, entry.path().c_str());
    }
    QCOMPARE(files, placeholders().size());
  }

  void theTemplatesSayWhatThePaperAsks() {
    const auto text = [](const std::string& name) { return fill_prompt(name, placeholders().at(name)).text; };
    QVERIFY(text("fix-problem")
                .find("Analyse the planner output step by step, decide whether the error is syntax or "
                      "semantic,\nthen return the corrected problem.") != std::string::npos);
    QVERIFY(text("describe").find("What objects are on the table?") != std::string::npos);
    // The primitive API lives in the translation template, once.
    for (const char* primitive : {"rw.detect_object(label)", "rw.get_grasp_pose(label, bbox)",
                                  "rw.pick_up_object(pose)", "rw.place_object(pose)"}) {
      QVERIFY2(text("translate").find(primitive) != std::string::npos, primitive);
      QVERIFY2(text("fix-program").find(primitive) == std::string::npos, primitive);
    }
    QVERIFY(text("formulate").find("Example.") != std::string::npos);
  }

  void cellValuesForTheTranslationPrompt() {
    const nesy::world::Cell cell = nesy::world::default_cell();
    QCOMPARE(sections_value(cell).substr(0, 30), std::string("t1 (back left), t2 (back centr"));
    const std::string poses = section_poses_value(cell);
    QVERIFY2(poses.rfind("t1 (back left): -0.400, -0.300, 0.790, 0.5, -0.5, -0.5, -0.5\n", 0) == 0, poses.c_str());
    QVERIFY2(poses.find("basket: -0.625, -0.975, 0.790") != std::string::npos, poses.c_str());
    QCOMPARE(arms_value(cell), std::string("left (base at -0.512, 0.175), right (base at -0.512, -1.225)"));
    nesy::pddl::Diagnostics d;
    const auto plan = nesy::pddl::parse_plan("(unstack blue red)\n(putdown blue t1)\n", "p", d);
    QVERIFY(plan.has_value());
    QCOMPARE(plan_value(*plan), std::string("(unstack blue red)\n(putdown blue t1)\n"));
    const FilledPrompt p =
        fill_prompt("translate", {{"arms", arms_value(cell)}, {"section_poses", poses}, {"plan", plan_value(*plan)}});
    QVERIFY2(p.ok(), p.error.c_str());
  }

  void placeholdersMayHaveSpacesAndValuesAreNotRescanned() {
    const FilledPrompt p = fill_template("a {{ x }} b {{y}}", "t.txt", {{"x", "{{y}}"}, {"y", "2"}});
    QVERIFY2(p.ok(), p.error.c_str());
    QCOMPARE(p.text, std::string("a {{y}} b 2"));
  }

  void missingValueNamesFileAndLine() {
    const FilledPrompt p = fill_template("line one\nline two\nGoal: {{goal}}\n", "prompts/formulate.txt", {});
    QVERIFY(!p.ok());
    QCOMPARE(p.error, std::string("prompts/formulate.txt:3: no value for the placeholder {{goal}}"));
    QVERIFY(p.text.empty());
  }

  void unusedValueIsAnError() {
    const FilledPrompt p = fill_template("Goal: {{goal}}\n", "prompts/formulate.txt", {{"goal", "g"}, {"gaol", "g"}});
    QVERIFY(!p.ok());
    QCOMPARE(p.error,
             std::string("prompts/formulate.txt: a value for 'gaol' was given, but the template has no {{gaol}}"));
  }

  void malformedPlaceholders() {
    QCOMPARE(fill_template("a\n{{goal\n}}", "f.txt", {{"goal", ""}}).error,
             std::string("f.txt:2: '{{' is not closed by '}}' on the same line"));
    QCOMPARE(fill_template("{{the goal}}", "f.txt", {}).error,
             std::string("f.txt:1: '{{the goal}}' is not a placeholder name (letters, digits, _ and -)"));
    QCOMPARE(fill_template("x {{}}", "f.txt", {}).error, std::string("f.txt:1: an empty placeholder '{{}}'"));
  }

  void missingTemplateFile() {
    const FilledPrompt p = fill_prompt("no-such-prompt", {});
    QVERIFY(!p.ok());
    QVERIFY2(p.error.find("prompts/no-such-prompt.txt: cannot open the prompt template") != std::string::npos,
             p.error.c_str());
  }
};

QTEST_APPLESS_MAIN(TestLlmPrompts)
#include "tst_llm_prompts.moc"
