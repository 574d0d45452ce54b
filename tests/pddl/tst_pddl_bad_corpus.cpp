// The bad-problem corpus (issue 2): problems for the blocks-world domain broken the way
// an LLM breaks them (Markdown fences, prose, commas, spaces in names, parentheses,
// unknown names, swapped types, unsupported constructs ...). Each must produce a precise
// FIRST diagnostic — code, line, column and message — because that is what the
// replanning loop sends back to the LLM. The expectations live in
// tests/data/pddl/bad/expected.tsv (format described in its header).

#include <QtTest>
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "pddl/analysis.h"
#include "pddl/source_text.h"
#include "support/pddl_test_helpers.h"

using nesy::test::data_path;
using nesy::test::resource_path;

namespace {

constexpr std::size_t kMinimumCases = 25;

const std::string kCorpusDir = data_path("pddl/bad");
const std::string kManifest = kCorpusDir + "/expected.tsv";

struct Expectation {
  std::string file;
  std::string code;
  int line = 0;
  int column = 0;
  std::string message;
  int manifest_line = 0;
};

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t tab = line.find('\t', start);
    fields.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) return fields;
    start = tab + 1;
  }
}

bool parse_positive(const std::string& text, int& out) {
  if (text.empty() || text.size() > 6 ||
      !std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) != 0; }))
    return false;
  out = std::stoi(text);
  return out > 0;
}

// Parses the manifest; malformed lines go to `errors` (reported by manifestIsWellFormed).
std::vector<Expectation> read_manifest(const std::string& text, std::vector<std::string>& errors) {
  std::vector<Expectation> out;
  std::size_t pos = 0;
  int number = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::string where = "expected.tsv:" + std::to_string(number) + ": ";
    const std::vector<std::string> f = split_tabs(line);
    if (f.size() != 5) {
      errors.push_back(where + "expected 5 tab-separated fields, found " + std::to_string(f.size()));
      continue;
    }
    Expectation e;
    e.file = f[0];
    e.code = f[1];
    e.message = f[4];
    e.manifest_line = number;
    if (!parse_positive(f[2], e.line) || !parse_positive(f[3], e.column)) {
      errors.push_back(where + "line and column must be positive integers");
      continue;
    }
    if (e.file.empty() || e.code.rfind("pddl.", 0) != 0 || e.message.empty()) {
      errors.push_back(where + "file, a 'pddl.' code and a message substring are required");
      continue;
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace

class TestPddlBadCorpus : public QObject {
  Q_OBJECT

  nesy::pddl::SourceText domain_;
  std::vector<Expectation> cases_;
  std::vector<std::string> manifest_errors_;

 private slots:
  void initTestCase() {
    QVERIFY2(std::filesystem::is_directory(kCorpusDir), kCorpusDir.c_str());
    QVERIFY2(std::filesystem::is_regular_file(kManifest), kManifest.c_str());
    const std::string domain_path = resource_path("domains/blocksworld.pddl");
    domain_ = nesy::pddl::SourceText{domain_path, nesy::test::read_file(domain_path)};
    cases_ = read_manifest(nesy::test::read_file(kManifest), manifest_errors_);

    // The domain itself must be clean, or every case would test the wrong thing.
    const nesy::pddl::Analysis a = nesy::pddl::analyze(domain_);
    QVERIFY2(a.ok() && a.diagnostics.empty(), nesy::test::dump(a.diagnostics).c_str());
  }

  void manifestIsWellFormed() {
    std::string errors;
    for (const std::string& e : manifest_errors_) errors += e + "\n";
    QVERIFY2(manifest_errors_.empty(), errors.c_str());

    std::set<std::string> seen;
    for (const Expectation& e : cases_) {
      QVERIFY2(seen.insert(e.file).second, ("listed twice in expected.tsv: " + e.file).c_str());
      QVERIFY2(std::filesystem::is_regular_file(kCorpusDir + "/" + e.file),
               ("expected.tsv:" + std::to_string(e.manifest_line) + " names a missing file: " + e.file).c_str());
    }
  }

  void corpusHasEnoughCases() {
    QVERIFY2(cases_.size() >= kMinimumCases, ("the corpus has " + std::to_string(cases_.size()) +
                                              " cases; issue 2 asks for at least " + std::to_string(kMinimumCases))
                                                 .c_str());
  }

  void noOrphanFiles() {
    std::set<std::string> listed;
    for (const Expectation& e : cases_) listed.insert(e.file);
    std::vector<std::string> orphans;
    for (const auto& entry : std::filesystem::directory_iterator(kCorpusDir)) {
      const std::string name = entry.path().filename().string();
      if (name == "expected.tsv") continue;
      if (!listed.contains(name)) orphans.push_back(name);
    }
    std::sort(orphans.begin(), orphans.end());
    std::string text;
    for (const std::string& o : orphans) text += " " + o;
    QVERIFY2(orphans.empty(), ("files in tests/data/pddl/bad/ not listed in expected.tsv:" + text).c_str());
  }

  void firstDiagnostic_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("code");
    QTest::addColumn<int>("line");
    QTest::addColumn<int>("column");
    QTest::addColumn<QString>("message");
    for (const Expectation& e : cases_) {
      QTest::newRow(e.file.c_str()) << QString::fromStdString(e.file) << QString::fromStdString(e.code) << e.line
                                    << e.column << QString::fromStdString(e.message);
    }
  }

  void firstDiagnostic() {
    QFETCH(QString, file);
    QFETCH(QString, code);
    QFETCH(int, line);
    QFETCH(int, column);
    QFETCH(QString, message);

    // Read the file as the CLI does, then name it relative to the corpus so that messages
    // and the "file" field are stable wherever the tree is checked out.
    nesy::pddl::Diagnostics read_errors;
    std::optional<nesy::pddl::SourceText> problem =
        nesy::pddl::read_source(kCorpusDir + "/" + file.toStdString(), read_errors);
    QVERIFY2(problem.has_value(), nesy::test::dump(read_errors).c_str());
    problem->path = file.toStdString();

    const nesy::pddl::Analysis a = nesy::pddl::analyze(domain_, &*problem);
    const std::string all = "all diagnostics:\n" + nesy::test::dump(a.diagnostics);
    QVERIFY2(!a.diagnostics.empty(), "no diagnostic at all: the broken problem was accepted");
    QVERIFY2(a.diagnostics.has_errors(), ("no error, only warnings; " + all).c_str());

    const nesy::pddl::Diagnostic& first = a.diagnostics.items().front();
    const std::string got = "first diagnostic: " + nesy::pddl::format_diagnostic(first, {}) + all;
    QVERIFY2(first.severity == nesy::pddl::Severity::Error, got.c_str());
    QVERIFY2(first.file == problem->path, got.c_str());
    QVERIFY2(QString::fromStdString(first.code) == code, ("code: expected " + code.toStdString() + "\n" + got).c_str());
    QVERIFY2(static_cast<int>(first.range.begin.line) == line && static_cast<int>(first.range.begin.column) == column,
             ("position: expected " + std::to_string(line) + ":" + std::to_string(column) + "\n" + got).c_str());
    QVERIFY2(first.message.find(message.toStdString()) != std::string::npos,
             ("message: expected it to contain \"" + message.toStdString() + "\"\n" + got).c_str());
  }
};

QTEST_APPLESS_MAIN(TestPddlBadCorpus)
#include "tst_pddl_bad_corpus.moc"
