// `nesyplan check` and `nesyplan validate` as README "Command line" promises them: exit codes,
// compiler-style messages, JSON.

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>

#include "support/cli_test_helpers.h"
#include "support/pddl_test_helpers.h"
#include "support/run_process.h"

using nesy::test::cli_path;
using nesy::test::resource_path;
using nesy::test::run_process;

namespace {

std::string domain() {
  return resource_path("domains/blocksworld.pddl");
}
std::string example(const std::string& name) {
  return resource_path("domains/examples/" + name);
}

}  // namespace

class TestCli : public QObject {
  Q_OBJECT

  nesy::test::TempFiles files_;
  std::string write(const char* name, const std::string& content) { return files_.write(name, content); }

 private slots:
  void checkCleanExitsZero() {
    const auto r = run_process({cli_path(), "check", domain(), example("stack.pddl")});
    QCOMPARE(r.exit_code, 0);
    QVERIFY2(r.out.find("stack.pddl: ok") != std::string::npos, r.out.c_str());
  }

  void checkErrorsExitOneWithCompilerStyle() {
    const std::string bad = write("bad.pddl",
                                  "(define (problem p) (:domain blocksworld)\n"
                                  "  (:objects red blue - block t1 - table)\n"
                                  "  (:init (arm-empty) (on-table red t1) (clear red) (on blue red) (clear blue))\n"
                                  "  (:goal (on red bleu)))\n");
    const auto r = run_process({cli_path(), "check", domain(), bad});
    QCOMPARE(r.exit_code, 1);
    QVERIFY2(r.out.find(bad + ":4:18: error: unknown object 'bleu'") != std::string::npos, r.out.c_str());
    QVERIFY(r.out.find("[pddl.check.unknown-object]") != std::string::npos);
    QVERIFY(r.out.find("  (:goal (on red bleu)))") != std::string::npos);           // the line...
    QVERIFY(r.out.find("|" + std::string(18, ' ') + "^~~~") != std::string::npos);  // ...and the caret
    QVERIFY(r.out.find("hint: did you mean 'blue'?") != std::string::npos);
  }

  void checkJson() {
    const std::string bad =
        write("bad2.pddl", "(define (problem p) (:domain blocks)\n(:objects a - block)\n(:init)\n(:goal (clear a)))");
    const auto r = run_process({cli_path(), "check", domain(), bad, "--json"});
    QCOMPARE(r.exit_code, 1);
    const QJsonArray diags = nesy::test::json_object(r.out)["diagnostics"].toArray();
    QVERIFY(!diags.isEmpty());
    const QJsonObject d = diags[0].toObject();
    QCOMPARE(d["severity"].toString(), QString("error"));
    QCOMPARE(d["code"].toString(), QString("pddl.check.domain-mismatch"));
    QCOMPARE(d["file"].toString().toStdString(), bad);
    QCOMPARE(d["line"].toInt(), 1);
    QCOMPARE(d["column"].toInt(), 30);
    QVERIFY(d["message"].toString().contains("'blocks'"));
  }

  void checkDomainAlone() { QCOMPARE(run_process({cli_path(), "check", domain()}).exit_code, 0); }

  void usageErrorsExitTwo() {
    QCOMPARE(run_process({cli_path(), "check"}).exit_code, 2);
    QCOMPARE(run_process({cli_path(), "frobnicate"}).exit_code, 2);
    QCOMPARE(run_process({cli_path(), "validate", domain()}).exit_code, 2);
    QCOMPARE(run_process({cli_path(), "check", domain(), "--bogus"}).exit_code, 2);
  }

  void validateValidAndInvalid() {
    const auto ok = run_process({cli_path(), "validate", domain(), example("stack.pddl"), example("stack.plan")});
    QCOMPARE(ok.exit_code, 0);
    QVERIFY2(ok.out.find("Plan valid: 8 steps, cost 8") != std::string::npos, ok.out.c_str());

    const std::string plan = write("bad.plan", "(unstack blue red)\n(unstack red green)\n");
    const auto bad = run_process({cli_path(), "validate", domain(), example("stack.pddl"), plan});
    QCOMPARE(bad.exit_code, 1);
    QVERIFY2(bad.out.find(plan + ":2:1: error: step 2 (unstack red green) is not applicable") != std::string::npos,
             bad.out.c_str());
    QVERIFY(bad.out.find("(arm-empty)") != std::string::npos);

    const auto json = run_process({cli_path(), "validate", domain(), example("stack.pddl"), plan, "--json"});
    const QJsonObject o = nesy::test::json_object(json.out);
    QCOMPARE(o["valid"].toBool(), false);
    QCOMPARE(o["failed_step"].toInt(), 2);
    QCOMPARE(o["failed_literals"].toArray().at(0).toString(), QString("(arm-empty)"));
    QCOMPARE(o["diagnostics"].toArray().at(0).toObject()["code"].toString(), QString("pddl.plan.precondition"));
  }

  void benchParseReportsFigures() {
    const auto r = run_process({cli_path(), "bench", "parse", "--megabytes", "0.05", "--runs", "1", "--json"});
    QCOMPARE(r.exit_code, 0);
    const QJsonObject o = nesy::test::json_object(r.out);
    QVERIFY(o["clean"].toBool());
    QVERIFY(o["bytes"].toInt() > 40000);
    QVERIFY(o["init_atoms"].toInt() > 500);
    QVERIFY(o["mb_per_s"].toDouble() > 0);
  }
};

QTEST_MAIN(TestCli)
#include "tst_cli.moc"
