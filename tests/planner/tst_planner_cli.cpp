// `nesyplan plan` as README "Command line" promises it: exit codes 0 solved, 3 unsolvable,
// 4 limit, 1 input errors; one JSON object; the plan file; hostile sizes.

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

}  // namespace

class TestPlannerCli : public QObject {
  Q_OBJECT

  nesy::test::TempFiles files_;
  std::string write(const char* name, const std::string& content) { return files_.write(name, content); }

 private slots:
  void solvedJsonAndPlanFile() {
    const std::string plan_file = files_.path("stack.plan");
    const auto r = run_process({cli_path(), "plan", domain(), resource_path("domains/examples/stack.pddl"), "--json",
                                "--plan-file", plan_file});
    QCOMPARE(r.exit_code, 0);
    const QJsonObject o = nesy::test::json_object(r.out);
    QCOMPARE(o["status"].toString(), QString("solved"));
    QCOMPARE(o["cost"].toInt(), 8);
    QCOMPARE(o["plan"].toArray().size(), 8);
    QCOMPARE(o["plan"].toArray().at(0).toString(), QString("(unstack blue red)"));
    QCOMPARE(o["planner"].toString(), QString("astar(lmcut)"));
    for (const char* key : {"expanded", "generated", "search_time_s", "total_time_s"}) QVERIFY(o.contains(key));
    const QJsonObject two_arm = o["two_arm"].toObject();
    QCOMPARE(two_arm["makespan"].toInt(), 7);
    const QJsonArray lanes = two_arm["lanes"].toArray();
    QCOMPARE(lanes.size(), 2);
    QCOMPARE(lanes.at(0).toArray().size() + lanes.at(1).toArray().size(), 8);  // every step on one arm
    // The written plan validates.
    QCOMPARE(run_process({cli_path(), "validate", domain(), resource_path("domains/examples/stack.pddl"), plan_file})
                 .exit_code,
             0);
  }

  void unsolvableExitsThreeWithTheReason() {
    // A lamp that is switched on only when wired, and wired only when the power is on:
    // the power never is, which grounding finds without searching.
    const std::string d = write("lamp-domain.pddl",
                                "(define (domain lamp) (:requirements :strips)"
                                " (:predicates (on ?x) (wired ?x) (powered))"
                                " (:action wire :parameters (?x) :precondition (powered) :effect (wired ?x))"
                                " (:action switch :parameters (?x) :precondition (wired ?x) :effect (on ?x)))");
    const std::string p = write("lamp.pddl", "(define (problem p) (:domain lamp) (:objects a) (:init) (:goal (on a)))");
    const auto r = run_process({cli_path(), "plan", d, p, "--json"});
    QCOMPARE(r.exit_code, 3);
    const QJsonObject o = nesy::test::json_object(r.out);
    QCOMPARE(o["status"].toString(), QString("unsolvable"));
    QVERIFY2(o["explanation"].toString().contains("(switch a) needs (wired a), which never holds"), r.out.c_str());
  }

  void limitExitsFour() {
    const std::string blocks = nesy::test::data_path("benchmarks/blocks/");
    const auto r = run_process({cli_path(), "plan", blocks + "domain.pddl", blocks + "probBLOCKS-9-0.pddl", "--json",
                                "--max-expansions", "100"});
    QCOMPARE(r.exit_code, 4);
    const QJsonObject o = nesy::test::json_object(r.out);
    QCOMPARE(o["status"].toString(), QString("limit"));
    QCOMPARE(o["limit"].toString(), QString("expansion"));
  }

  void inputErrorsExitOne() {
    const std::string p = write("bad.pddl", "(define (problem p) (:domain blocksworld) (:objects a - block) (:init)");
    const auto r = run_process({cli_path(), "plan", domain(), p});
    QCOMPARE(r.exit_code, 1);
    QVERIFY2(r.err.find("[pddl.syntax.unbalanced]") != std::string::npos, r.err.c_str());
  }

  // The cell's 20 ms budget per `nesyplan plan` process cannot afford libcurl's 30
  // dependent libraries at start-up; the HTTP backend loads them on first use.
  void startsWithoutNetworkLibraries() {
    const auto r = run_process({"/usr/bin/ldd", cli_path()});
    QCOMPARE(r.exit_code, 0);
    QVERIFY2(r.out.find("libc.so") != std::string::npos, r.out.c_str());  // ldd did list the libraries
    for (const char* library : {"libcurl", "libcrypto", "libssl", "libgnutls"}) {
      QVERIFY2(r.out.find(library) == std::string::npos, (std::string(library) + " linked:\n" + r.out).c_str());
    }
  }

  void noGoalGivesAnEmptyPlan() {
    const std::string p = write("empty-goal.pddl",
                                "(define (problem p) (:domain blocksworld) (:objects a - block t1 - table)"
                                " (:init (arm-empty) (on-table a t1) (clear a)) (:goal (and)))");
    const auto r = run_process({cli_path(), "plan", domain(), p, "--json"});
    QCOMPARE(r.exit_code, 0);
    const QJsonObject o = nesy::test::json_object(r.out);
    QCOMPARE(o["status"].toString(), QString("solved"));
    QVERIFY(o["plan"].toArray().isEmpty());
  }

  void groundingExplosionStopsAtTheMemoryLimit() {
    // 10^5 blocks on the table: 10^10 (stack x y) instantiations.
    std::string objects, init;
    for (int i = 0; i < 100000; ++i) {
      objects += " b" + std::to_string(i);
      init += "(ontable b" + std::to_string(i) + ")(clear b" + std::to_string(i) + ")";
    }
    const std::string p = write("huge.pddl", "(define (problem huge) (:domain blocks) (:objects" + objects +
                                                 ")\n(:init (handempty)" + init + ")\n(:goal (on b0 b1)))");
    const auto r = run_process({cli_path(), "plan", nesy::test::data_path("benchmarks/blocks/domain.pddl"), p, "--json",
                                "--memory-limit", "200"});
    QCOMPARE(r.signal, 0);
    QCOMPARE(r.exit_code, 4);
    const QJsonObject o = nesy::test::json_object(r.out);
    QCOMPARE(o["status"].toString(), QString("limit"));
    QCOMPARE(o["limit"].toString(), QString("memory"));
    QVERIFY2(o["explanation"].toString().contains("while grounding"), qPrintable(o["explanation"].toString()));
    // What the limit watched is reported for a run stopped before the search (it said 0).
    QVERIFY(o["peak_resident_growth_bytes"].toDouble() > 0);
    qInfo("peak RSS %ld kB", r.max_rss_kb);
  }
};

QTEST_MAIN(TestPlannerCli)
#include "tst_planner_cli.moc"
