// Hostile input through the real CLI: each case must end in a clear diagnostic and exit
// status 1 — no crash, no hang, no stack overflow — with peak memory under 300 MB.

#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <random>

#include "support/pddl_test_helpers.h"
#include "support/run_process.h"

using nesy::test::cli_path;
using nesy::test::resource_path;
using nesy::test::run_process;

namespace {

constexpr long kMemoryLimitKb = 300 * 1024;

void write_file(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
}

}  // namespace

class TestPddlRobustness : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

  std::string path(const char* name) const { return dir_.filePath(name).toStdString(); }

  // Runs `nesyplan check DOMAIN FILE` and checks the outcome.
  void expect_diagnostic(const std::string& file, const std::string& code, const std::string& location = {}) {
    const auto r = run_process({cli_path(), "check", resource_path("domains/blocksworld.pddl"), file});
    QVERIFY2(!r.hung, "nesyplan check did not finish");
    QCOMPARE(r.signal, 0);
    QCOMPARE(r.exit_code, 1);
    QVERIFY2(r.out.find("[" + code + "]") != std::string::npos, r.out.substr(0, 2000).c_str());
    if (!location.empty()) QVERIFY2(r.out.find(location) != std::string::npos, r.out.substr(0, 2000).c_str());
    qInfo("%s: peak RSS %ld kB", file.c_str(), r.max_rss_kb);
    QVERIFY2(r.max_rss_kb < kMemoryLimitKb, ("peak RSS " + std::to_string(r.max_rss_kb) + " kB").c_str());
  }

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void emptyFile() {
    write_file(path("empty.pddl"), "");
    expect_diagnostic(path("empty.pddl"), "pddl.input.empty");
    write_file(path("blank.pddl"), "  \n\t\n");
    expect_diagnostic(path("blank.pddl"), "pddl.input.empty");
  }

  void binaryFile() {
    std::mt19937 rng(7);
    std::string bytes(1 << 16, '\0');
    for (char& c : bytes) c = static_cast<char>(rng() & 0xFF);
    bytes[100] = '\0';
    write_file(path("random.bin"), bytes);
    expect_diagnostic(path("random.bin"), "pddl.input.binary");
  }

  void hundredMegabytesOfOpenParens() {
    write_file(path("parens.pddl"), std::string(100u << 20, '('));
    expect_diagnostic(path("parens.pddl"), "pddl.syntax.unbalanced", "104857600 '(' are not closed");
  }

  void millionNestedParens() {
    const std::size_t n = 1000000;
    write_file(path("nested.pddl"), std::string(n, '(') + std::string(n, ')'));
    expect_diagnostic(path("nested.pddl"), "pddl.syntax.expected", "nested.pddl:1:1:");
    // The same depth inside a goal, where the parser recurses.
    std::string goal = "(define (problem p) (:domain blocksworld) (:objects a - block) (:init (clear a))\n(:goal ";
    for (std::size_t i = 0; i < n; ++i) goal += "(and ";
    goal += std::string(n, ')') + "))";
    write_file(path("deep-goal.pddl"), goal);
    expect_diagnostic(path("deep-goal.pddl"), "pddl.syntax.too-deep", "deep-goal.pddl:2:");
  }

  void invalidUtf8() {
    write_file(
        path("utf8.pddl"),
        "(define (problem p) (:domain blocksworld)\n  (:objects bl\xC3\x28ue - block)\n  (:init) (:goal (and)))");
    expect_diagnostic(path("utf8.pddl"), "pddl.input.encoding", "utf8.pddl:2:15:");
    write_file(path("latin1.pddl"), "; caf\xE9\n(define (problem p) (:domain blocksworld) (:init) (:goal (and)))");
    expect_diagnostic(path("latin1.pddl"), "pddl.input.encoding", "latin1.pddl:1:6:");
  }

  void missingFileAndDirectory() {
    expect_diagnostic(path("does-not-exist.pddl"), "pddl.input.unreadable");
    expect_diagnostic(dir_.path().toStdString(), "pddl.input.unreadable");
  }
};

QTEST_APPLESS_MAIN(TestPddlRobustness)
#include "tst_pddl_robustness.moc"
