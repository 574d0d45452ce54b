// Issue 2's bar on the standard benchmarks (tests/data/benchmarks, a copy of
// shared/benchmarks): every file parses and checks without errors and round-trips
// through the writer; corrupted copies are reported with the right code at the right line.

#include <QtTest>
#include <filesystem>

#include "pddl/writer.h"
#include "support/pddl_test_helpers.h"

using namespace nesy::pddl;
using nesy::test::data_path;
using nesy::test::dump;
using nesy::test::read_file;

namespace fs = std::filesystem;

namespace {

struct Instance {
  std::string domain_path;
  std::string problem_path;
};

std::vector<Instance> instances() {
  std::vector<Instance> out;
  for (const auto& dir : fs::directory_iterator(data_path("benchmarks"))) {
    if (!dir.is_directory()) continue;
    const std::string domain = (dir.path() / "domain.pddl").string();
    for (const auto& f : fs::directory_iterator(dir.path())) {
      if (f.path().extension() == ".pddl" && f.path().filename() != "domain.pddl") {
        out.push_back({domain, f.path().string()});
      }
    }
  }
  std::sort(out.begin(), out.end(),
            [](const Instance& a, const Instance& b) { return a.problem_path < b.problem_path; });
  return out;
}

// Line (1-based) of byte offset `offset` in `text`.
unsigned line_at(const std::string& text, std::size_t offset) {
  return 1 + static_cast<unsigned>(std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
}

// Checks `problem_text` against the domain file and returns the first error.
Diagnostic first_error(const std::string& domain_path, const std::string& problem_text) {
  Diagnostics diags;
  nesy::test::check_texts(read_file(domain_path), problem_text, diags);
  for (const Diagnostic& d : diags.items()) {
    if (d.severity == Severity::Error) return d;
  }
  return Diagnostic{Severity::Note, "none", "", {}, "no error", {}, {}};
}

}  // namespace

class TestPddlBenchmarks : public QObject {
  Q_OBJECT

 private slots:
  void everyInstance_data() {
    QTest::addColumn<QString>("domain");
    QTest::addColumn<QString>("problem");
    const auto all = instances();
    QVERIFY(all.size() >= 100);  // 35 blocks + 20 gripper + 28 logistics + 22 depot
    for (const Instance& i : all) {
      const std::string row = fs::path(i.problem_path).parent_path().filename().string() + "/" +
                              fs::path(i.problem_path).filename().string();
      QTest::newRow(row.c_str()) << QString::fromStdString(i.domain_path) << QString::fromStdString(i.problem_path);
    }
  }

  void everyInstance() {
    QFETCH(QString, domain);
    QFETCH(QString, problem);
    const std::string domain_text = read_file(domain.toStdString());
    const std::string problem_text = read_file(problem.toStdString());

    Diagnostics diags;
    nesy::test::check_texts(domain_text, problem_text, diags);
    QVERIFY2(!diags.has_errors(), dump(diags).c_str());
    for (const Diagnostic& d : diags.items()) {
      // The only warning the IPC files earn: blocksworld goals that already hold at the start.
      QVERIFY2(d.code == "pddl.check.goal-already-true", dump(diags).c_str());
    }

    Diagnostics parse_diags;
    const auto d = parse_domain(domain_text, "domain", parse_diags);
    const auto p = parse_problem(problem_text, "problem", parse_diags);
    QVERIFY(d && p && parse_diags.empty());
    const std::string written_domain = write_domain(*d);
    const std::string written_problem = write_problem(*p);
    const auto d2 = parse_domain(written_domain, "written-domain", parse_diags);
    const auto p2 = parse_problem(written_problem, "written-problem", parse_diags);
    QVERIFY2(d2 && p2 && parse_diags.empty(), dump(parse_diags).c_str());
    QVERIFY(*d2 == *d);
    QVERIFY(*p2 == *p);
  }

  void corruptedCopiesAreLocated_data() { everyInstance_data(); }

  void corruptedCopiesAreLocated() {
    QFETCH(QString, domain);
    QFETCH(QString, problem);
    const std::string domain_path = domain.toStdString();
    const std::string text = read_file(problem.toStdString());
    Diagnostics diags;
    const auto p = parse_problem(text, "problem", diags);
    QVERIFY(p && !p->init.empty());
    const Atom& first = p->init.front();
    const std::size_t atom_begin = first.origin.range.begin.offset;
    const std::size_t atom_end = first.origin.range.end.offset;  // one past its ')'

    {  // unbalanced: drop the ')' of the first :init fact
      std::string bad = text;
      bad.erase(atom_end - 1, 1);
      const Diagnostic e = first_error(domain_path, bad);
      QCOMPARE(e.code, std::string("pddl.syntax.unbalanced"));
      // reported where the ')' belongs: right after the fact's last argument
      QCOMPARE(e.range.begin.line, first.origin.range.end.line);
      QCOMPARE(e.range.begin.column, first.origin.range.end.column - 1);
    }
    {  // misspelled object: the first fact's first argument
      QVERIFY(!first.args.empty());
      std::string bad = text;
      const Term& arg = first.args.front();
      bad.insert(arg.origin.range.end.offset, "qq");
      const Diagnostic e = first_error(domain_path, bad);
      QCOMPARE(e.code, std::string("pddl.check.unknown-object"));
      QCOMPARE(e.range.begin.line, line_at(text, atom_begin));
      QCOMPARE(e.range.begin.column, arg.origin.range.begin.column);
    }
    {  // wrong domain name
      std::string bad = text;
      bad.insert(p->domain_name_origin.range.end.offset, "-typo");
      const Diagnostic e = first_error(domain_path, bad);
      QCOMPARE(e.code, std::string("pddl.check.domain-mismatch"));
      QCOMPARE(e.range.begin.line, p->domain_name_origin.range.begin.line);
    }
    {  // wrong arity: one argument too many in the first fact
      std::string bad = text;
      const std::string extra = " " + (first.args.empty() ? p->objects.front().name : first.args.front().name);
      bad.insert(atom_end - 1, extra);
      const Diagnostic e = first_error(domain_path, bad);
      QCOMPARE(e.code, std::string("pddl.check.arity"));
      QCOMPARE(e.range.begin.line, line_at(text, atom_begin));
    }
  }
};

QTEST_APPLESS_MAIN(TestPddlBenchmarks)
#include "tst_pddl_benchmarks.moc"
