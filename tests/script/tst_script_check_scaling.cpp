// The static check on programs built to make it slow (issue 21): its did-you-mean and its
// assignment analysis are near-linear, and what still costs too much stops at the check's
// budget with a located RuntimeError. Every case asserts the findings, never a time.

#include <QtTest>
#include <string>
#include <vector>

#include "script/program.h"
#include "world/cell.h"

using namespace nesy;

namespace {

std::vector<script::ScriptError> check(const std::string& program, const script::Budgets& budgets = {}) {
  return script::check_robot_program(program, world::default_cell(), budgets);
}

std::string headlines(const std::vector<script::ScriptError>& findings) {
  std::string out;
  for (const auto& f : findings) out += f.headline().substr(0, 200) + "\n";
  return out;
}

}  // namespace

class TestScriptCheckScaling : public QObject {
  Q_OBJECT

 private slots:
  // Two 400,000-character names: the unknown one is reported without a suggestion (the
  // did-you-mean once compared them character by character: minutes).
  void twoHugeNames() {
    const std::string assigned(400'000, 'a');
    const std::string used(400'000, 'b');
    const auto findings = check(assigned + " = 1\nprint(" + used + ")\n");
    QCOMPARE(findings.size(), std::size_t{1});
    QCOMPARE(findings[0].type(), std::string("NameError"));
    QCOMPARE(findings[0].message(), "name '" + used + "' is not defined");
    QCOMPARE(findings[0].line(), 2);
  }

  // A short typo still gets its suggestion next to a huge name.
  void shortTypoNextToAHugeName() {
    const auto findings = check(std::string(400'000, 'a') + " = 1\ngrasp_pose = 2\nprint(grasp_pos)\n");
    QCOMPARE(findings.size(), std::size_t{1});
    QCOMPARE(findings[0].message(), std::string("name 'grasp_pos' is not defined. Did you mean: 'grasp_pose'?"));
  }

  // 20,000 `if` blocks each assigning its own name (the analysis once copied every name
  // known at each branch: 35 s). Each name is assigned on some paths only.
  void twentyThousandIfBlocks() {
    std::string program = "x = 0\n";
    for (int i = 0; i < 20'000; ++i) program += "if x:\n    v" + std::to_string(i) + " = " + std::to_string(i) + "\n";
    program += "print(v0, v19999)\nprint(y)\n";
    const auto findings = check(program);
    QCOMPARE(findings.size(), std::size_t{3});
    QCOMPARE(findings[0].message(),
             std::string("name 'v0' may be used before it is assigned: not every path to line 40002 assigns it"));
    QCOMPARE(findings[1].message(),
             std::string("name 'v19999' may be used before it is assigned: not every path to line 40002 assigns it"));
    QCOMPARE(findings[2].message(), std::string("name 'y' is not defined"));
    QCOMPARE(findings[2].line(), 40003);
    script::Budgets tenth;  // linear: far below the default budget
    tenth.max_check_steps = 1'000'000;
    QCOMPARE(headlines(check(program, tenth)), headlines(findings));
  }

  // 15,000 `if`/`else` blocks (48 s before): a name both branches assign is assigned on
  // every path, one assigned by one branch is not.
  void fifteenThousandIfElseBlocks() {
    std::string program = "x = 0\n";
    for (int i = 0; i < 15'000; ++i) {
      const std::string n = std::to_string(i);
      program += "if x:\n b" + n + " = 1\nelse:\n b" + n + " = 2\n w" + n + " = 1\n";
    }
    program += "print(b0, b14999, w7)\n";
    const auto findings = check(program);
    QVERIFY2(findings.size() == 1, headlines(findings).c_str());
    QCOMPARE(findings[0].message(),
             std::string("name 'w7' may be used before it is assigned: not every path to line 75002 assigns it"));
  }

  // What the analysis still cannot do in near-linear time — here every break of a loop
  // carries the thousands of names assigned maybe before it — stops at the budget, at the
  // statement it reached, after the findings made until then.
  void budgetStopsAPathologicalProgram() {
    std::string program = "x = 0\nprint(early)\nwhile True:\n";
    for (int i = 0; i < 6'000; ++i)
      program += "    if x:\n        v" + std::to_string(i) + " = 1\n    if x:\n        break\n";
    program += "print(late)\n";
    const auto findings = check(program);
    QVERIFY2(findings.size() == 2, headlines(findings).c_str());
    QCOMPARE(findings[0].message(), std::string("name 'early' is not defined"));
    QCOMPARE(findings[1].type(), std::string("RuntimeError"));
    QCOMPARE(findings[1].message(), std::string("static check budget exceeded (10000000 analysis steps)"));
    const int line = findings[1].line();
    QVERIFY(line > 3 && line < 24'004);
    QCOMPARE((line - 4) % 4, 3);  // a `break` line: the statement where the steps ran out
  }

  void budgetIsASetting() {
    script::Budgets budgets;
    budgets.max_check_steps = 20;
    const auto findings = check("a = 1\nb = a + 1\nc = b + 1\nd = c + 1\ne = d + 1\nf = e + 1\nprint(zz)\n", budgets);
    QVERIFY2(findings.size() == 1, headlines(findings).c_str());
    QCOMPARE(findings[0].headline(),
             std::string("RuntimeError: static check budget exceeded (20 analysis steps) (line 6)"));
    QVERIFY(check("a = 1\nprint(a)\n", budgets).empty());
  }
};

QTEST_APPLESS_MAIN(TestScriptCheckScaling)
#include "tst_script_check_scaling.moc"
