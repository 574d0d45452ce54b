// `nesyplan bench motion` as a user runs it: the JSON object the issue promises (segments,
// planned, median_ms, p95_ms, failures) with the figures consistent with each other and
// marked simulated, and clear one-line errors for a broken robot model or a domain the
// benchmark does not have.

#include <QtTest>
#include <nlohmann/json.hpp>

#include "support/run_process.h"

using nesy::test::cli_path;
using nesy::test::run_process;

class TestExecCli : public QObject {
  Q_OBJECT

 private slots:
  void benchMotionJson() {
    const auto r =
        run_process({cli_path(), "bench", "motion", "--domain", "stack", "--problems", "2", "--seed", "3", "--json"});
    QCOMPARE(r.exit_code, 0);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    for (const char* key : {"segments", "planned", "median_ms", "p95_ms", "failures"}) QVERIFY2(j.contains(key), key);
    QVERIFY(j["segments"].get<int>() > 0);
    QCOMPARE(j["planned"], j["segments"]);
    QVERIFY(j["failures"].is_object() && j["failures"].empty());
    QVERIFY(j["median_ms"].get<double>() <= j["p95_ms"].get<double>());
    QCOMPARE(j["simulated"], true);
    QCOMPARE(j["recheck_failures"], 0);
    QCOMPARE(j["goals_reached"], 2);
    QCOMPARE(j["per_problem"].size(), std::size_t{2});
  }

  void benchMotionText() {
    const auto r = run_process({cli_path(), "bench", "motion", "--domain", "rearrange", "--problems", "1"});
    QCOMPARE(r.exit_code, 0);
    for (const char* line :
         {"segments", "planned", "planning time", "median", "p95", "mean path", "re-check at 1 mm", "simulated"}) {
      QVERIFY2(r.out.find(line) != std::string::npos, line);
    }
  }

  void brokenRobotModelIsOneLine() {
    const std::string urdf = std::string(NESY_TEST_DATA_DIR) + "/robot/bad/malformed.urdf";
    const auto r = run_process({cli_path(), "bench", "motion", "--problems", "1", "--robot", urdf});
    QCOMPARE(r.exit_code, 1);
    QVERIFY2(r.err.find("malformed.urdf:") != std::string::npos, r.err.c_str());
    QVERIFY2(r.err.find("XML error") != std::string::npos, r.err.c_str());
    QCOMPARE(std::count(r.err.begin(), r.err.end(), '\n'), 1);
    const auto missing =
        run_process({cli_path(), "bench", "motion", "--problems", "1", "--robot", "/nonexistent.urdf"});
    QCOMPARE(missing.exit_code, 1);
    QVERIFY2(missing.err.find("/nonexistent.urdf") != std::string::npos, missing.err.c_str());
  }

  void unknownDomainIsUsage() {
    const auto r = run_process({cli_path(), "bench", "motion", "--domain", "pickplace"});
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.find("stack or rearrange") != std::string::npos, r.err.c_str());
  }
};

QTEST_GUILESS_MAIN(TestExecCli)
#include "tst_exec_cli.moc"
