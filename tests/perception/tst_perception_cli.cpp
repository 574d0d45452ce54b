// `nesyplan bench perception` as a user runs it: the JSON object the issue promises
// (recall, precision, iou_min, center_err_mm_max, atoms_exact_rate, render_fps), consistent
// figures, marked simulated; and the text report.

#include <QtTest>
#include <nlohmann/json.hpp>

#include "support/run_process.h"

using nesy::test::cli_path;
using nesy::test::run_process;

class TestPerceptionCli : public QObject {
  Q_OBJECT

 private slots:
  void benchPerceptionJson() {
    const auto r = run_process({cli_path(), "bench", "perception", "--scenes", "3", "--seed", "5", "--json"});
    QVERIFY2(r.exit_code == 0, r.err.c_str());
    const nlohmann::json j = nlohmann::json::parse(r.out);
    for (const char* key : {"recall", "precision", "iou_min", "center_err_mm_max", "atoms_exact_rate", "render_fps"})
      QVERIFY2(j.contains(key) && j[key].is_number(), key);
    QCOMPARE(j["scenes"], 3);
    QCOMPARE(j["simulated"], true);
    QVERIFY(j["recall"].get<double>() > 0 && j["recall"].get<double>() <= 1);
    QVERIFY(j["iou_min"].get<double>() <= j["iou_mean"].get<double>());
    QVERIFY(j["render_fps"].get<double>() > 0);
    QCOMPARE(j["found"].get<int>() <= j["visible"].get<int>(), true);
  }

  void benchPerceptionText() {
    const auto r = run_process({cli_path(), "bench", "perception", "--scenes", "1", "--no-noise"});
    QVERIFY2(r.exit_code == 0, r.err.c_str());
    for (const char* line :
         {"recall", "precision", "mask IoU", "3D centre error", "atoms exact", "frames/s", "simulated"})
      QVERIFY2(r.out.find(line) != std::string::npos, line);
  }
};

QTEST_GUILESS_MAIN(TestPerceptionCli)
#include "tst_perception_cli.moc"
