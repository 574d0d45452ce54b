// The robot-program corpus (issue 5): tests/data/script/*.py, each with the exact first
// error line it must produce (tests/data/script/expected.tsv) — the paper's Fig. 5/7 style
// programs that must run and pass the effect check, broken programs for every error class,
// and the hostile programs of the bar.

#include <QtTest>
#include <filesystem>
#include <set>

#include "script_test_helpers.h"

using namespace nesy;
using nesy::test::data_path;

namespace {

constexpr std::size_t kMinimumPrograms = 40;

struct Case {
  std::string file, scene, plan, expected;
};

std::vector<Case> manifest() {
  std::vector<Case> out;
  std::istringstream in(test::read_file(data_path("script/expected.tsv")));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    Case c;
    std::istringstream fields(line);
    std::getline(fields, c.file, '\t');
    std::getline(fields, c.scene, '\t');
    std::getline(fields, c.plan, '\t');
    std::getline(fields, c.expected);
    out.push_back(c);
  }
  return out;
}

}  // namespace

class TestScriptCorpus : public QObject {
  Q_OBJECT

 private slots:
  void manifestCoversEveryProgram() {
    std::set<std::string> listed;
    for (const Case& c : manifest()) {
      QVERIFY2(!c.expected.empty(), c.file.c_str());
      listed.insert(c.file);
    }
    std::set<std::string> on_disk;
    for (const auto& e : std::filesystem::directory_iterator(data_path("script"))) {
      if (e.path().extension() == ".py") on_disk.insert(e.path().filename().string());
    }
    QCOMPARE(listed, on_disk);
    QVERIFY(listed.size() >= kMinimumPrograms);
  }

  void everyErrorClassIsCovered() {
    std::set<std::string> classes;
    for (const Case& c : manifest()) classes.insert(c.expected.substr(0, c.expected.find(':')));
    for (const char* needed : {"ok", "SyntaxError", "IndentationError", "NameError", "UnboundLocalError", "TypeError",
                               "AttributeError", "IndexError", "KeyError", "ValueError", "ZeroDivisionError",
                               "OverflowError", "RuntimeError", "code.effect-mismatch"}) {
      QVERIFY2(classes.count(needed) == 1, needed);
    }
    std::size_t good_with_plan = 0;
    for (const Case& c : manifest()) good_with_plan += c.expected == "ok" && c.plan != "-" ? 1 : 0;
    QVERIFY(good_with_plan >= 6);  // Fig. 5 and Fig. 7 style, in all three cells
  }

  void program_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("scene");
    QTest::addColumn<QString>("plan");
    QTest::addColumn<QString>("expected");
    for (const Case& c : manifest()) {
      QTest::newRow(c.file.c_str()) << QString::fromStdString(c.file) << QString::fromStdString(c.scene)
                                    << QString::fromStdString(c.plan) << QString::fromStdString(c.expected);
    }
  }
  void program() {
    QFETCH(QString, file);
    QFETCH(QString, scene);
    QFETCH(QString, plan);
    QFETCH(QString, expected);
    const std::string text = test::read_file(data_path("script/" + file.toStdString()));
    std::optional<pddl::Plan> p;
    if (plan != "-") {
      p = test::plan_from_text(
          test::read_file(test::resource_path("domains/examples/" + plan.toStdString() + ".plan")));
    }
    const std::string got = test::first_error_line(text, test::scene_world(scene.toStdString()), p);
    QCOMPARE(QString::fromStdString(got), expected);
  }
};

QTEST_APPLESS_MAIN(TestScriptCorpus)
#include "tst_script_corpus.moc"
