// core/pipeline/bench_report: the `nesyplan bench replan` report from a hand-made result
// shaped like the paper's stacking figures (30 problems: 22 / 2 / 5 / 1 success / syntax /
// semantic / program without replanning, 29 / 0 / 1 / 0 with): Table 1 columns of every
// code family, the CSV's rows and quoting, the Markdown's percentages and counts, the
// JSON's fractions and counts, the chart's segments measured in pixels, and the files.

#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "bench/bench_report.h"

using namespace nesy::pipeline;

namespace {

BenchRun run(int problem, bool replanning, const std::string& failure) {
  BenchRun r;
  r.problem = problem;
  r.seed = 100 + std::uint64_t(problem);
  r.replanning = replanning;
  r.outcome = failure.empty() ? "success" : "failure";
  r.failure = failure;
  r.column = table_column(failure);
  r.attempts = {{nesy::session::Stage::Formulate, "", "", ""},
                {nesy::session::Stage::Check, failure.starts_with("problem") ? failure : "", "", ""}};
  r.tokens = 1000;
  r.seconds = 0.5;
  r.first_answers_clean = failure.empty();
  r.repaired_within_limit = failure.empty();
  r.goal_reached = failure.empty();
  return r;
}

// The paper's stacking Table 1 in miniature, with fault accounting that adds up:
// without replanning 8 faults (6 caught, 5 of them classified correctly, 2 escaped), with
// replanning 20 (19 caught, 18 classified, 1 escaped).
ReplanBenchResult stacking() {
  ReplanBenchResult r;
  r.domain = "stack";
  r.problems = 30;
  r.seed = 7;
  r.max_replans = 4;
  r.llm = "sim";
  r.simulated = true;
  r.seconds_without = 12.5;
  r.seconds_with = 20.25;
  const std::vector<std::string> failures_without = {"problem.syntax",
                                                     "problem.semantic.unknown-name",  // syntax
                                                     "problem.semantic.perception-mismatch",
                                                     "problem.semantic.perception-mismatch",  // semantic …
                                                     "problem.semantic.invariant",
                                                     "planner.limit",
                                                     "problem.pddl",
                                                     "code.name"};  // program
  for (int p = 1; p <= 30; ++p) {
    const std::size_t i = std::size_t(p - 1);
    r.without_replanning.push_back(run(p, false, i < failures_without.size() ? failures_without[i] : ""));
    r.with_replanning.push_back(run(p, true, p == 4 ? "problem.semantic.perception-mismatch" : ""));
  }
  // Faults: spread so the sums are the figures above.
  for (int i = 0; i < 8; ++i) r.without_replanning[std::size_t(i)].faults_injected = 1;
  for (int i = 0; i < 6; ++i) r.without_replanning[std::size_t(i)].faults_caught = 1;
  for (int i = 0; i < 5; ++i) r.without_replanning[std::size_t(i)].classified_correctly = 1;
  r.without_replanning[6].faults_escaped = r.without_replanning[7].faults_escaped = 1;
  for (std::size_t i = 0; i < 10; ++i) {
    BenchRun& w = r.with_replanning[i];
    w.faults_injected = 2;
    w.faults_caught = i == 3 ? 1 : 2;  // problem 4's second fault reaches execution
    w.faults_escaped = i == 3 ? 1 : 0;
    w.classified_correctly = w.faults_caught - (i == 0 ? 1 : 0);
  }
  // Problem 2 with replanning: a syntax fault repaired on the first replan.
  BenchRun& repaired = r.with_replanning[1];
  repaired.attempts = {{nesy::session::Stage::Formulate, "", "unbalanced-parens", "problem.syntax"},
                       {nesy::session::Stage::Check, "problem.syntax", "", ""},
                       {nesy::session::Stage::Formulate, "", "", ""},
                       {nesy::session::Stage::Check, "", "", ""}};
  repaired.replans = 1;
  repaired.tokens = 1500;
  r.confusion["unbalanced-parens"]["problem.syntax"] = 7;
  r.confusion["domain-name"]["problem.semantic.unknown-name"] = 4;
  r.confusion["domain-name"]["problem.syntax"] = 1;
  r.confusion["goal-order"][""] = 3;
  return r;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The longest run of exactly `colour` along row y of the image between x0 and x1.
int longest_run(const cv::Mat& img, int y, int x0, int x1, const cv::Vec3b& colour) {
  int best = 0, current = 0;
  for (int x = x0; x < x1; ++x) {
    current = img.at<cv::Vec3b>(y, x) == colour ? current + 1 : 0;
    best = std::max(best, current);
  }
  return best;
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

class TestBenchReport : public QObject {
  Q_OBJECT

 private slots:
  void tableColumnOfEveryCodeFamily() {
    QCOMPARE(table_column(""), std::string("success"));
    for (const char* code : {"problem.syntax", "problem.syntax.unbalanced", "problem.semantic.unknown-name"}) {
      QCOMPARE(table_column(code), std::string("syntax"));
    }
    for (const char* code : {"problem.semantic.perception-mismatch", "problem.semantic.invariant", "problem.pddl",
                             "planner.limit", "problem.syntaxish"}) {
      QCOMPARE(table_column(code), std::string("semantic"));
    }
    for (const char* code :
         {"code.name", "code.primitive", "code.effect-mismatch", "motion.ik", "motion.collision", "exec.timeout"}) {
      QCOMPARE(table_column(code), std::string("program"));
    }
    for (const char* code : {"llm.format", "llm.transport", "llm.cancelled", "codes.name", "problems.x"}) {
      QCOMPARE(table_column(code), std::string("other"));
    }
  }

  void csvHasAHeaderAndOneRowPerRun() {
    const std::vector<std::string> rows = lines(results_csv(stacking()));
    QCOMPARE(rows.size(), std::size_t{61});
    QCOMPARE(rows[0],
             std::string("mode,problem,seed,attempts,failures,injected_faults,outcome,failure,column,tokens,seconds,"
                         "replans"));
    QCOMPARE(rows[1], std::string("no-replan,1,101,2,-;problem.syntax,,failure,problem.syntax,syntax,1000,0.5000,0"));
    QCOMPARE(rows[8], std::string("no-replan,8,108,2,-;-,,failure,code.name,program,1000,0.5000,0"));
    QCOMPARE(rows[30], std::string("no-replan,30,130,2,-;-,,success,,success,1000,0.5000,0"));
    // The brief's example: a syntax fault, caught, repaired on the first replan.
    QCOMPARE(rows[32], std::string("replan,2,102,4,-;problem.syntax;-;-,unbalanced-parens,success,,success,1500,"
                                   "0.5000,1"));
    QVERIFY(rows[31].starts_with("replan,1,"));
  }

  void csvQuotesFieldsThatNeedIt() {
    ReplanBenchResult r;
    BenchRun odd = run(1, false, "exec.odd,\"code\"");
    odd.column = "";  // the report derives it from the failure
    odd.attempts = {{nesy::session::Stage::DryRun, "exec.odd,\"code\"", "a;b", ""},
                    {nesy::session::Stage::Dispatch, "", "line\nbreak", ""}};
    r.without_replanning.push_back(odd);
    const std::string csv = results_csv(r);
    QCOMPARE(csv.substr(csv.find('\n') + 1),
             std::string("no-replan,1,101,2,\"exec.odd,\"\"code\"\";-\",\"a;b;line\nbreak\",failure,"
                         "\"exec.odd,\"\"code\"\"\",program,1000,0.5000,0\n"));
  }

  void markdownHasTable1And2() {
    const std::string md = summary_markdown(stacking());
    QVERIFY(contains(md, "# Replanning benchmark: block stacking"));
    QVERIFY(contains(md,
                     "30 problems (`stack`), seed 7, LLM `sim` (simulated LLM: figures measure the pipeline's "
                     "fault handling, not a model), at most 4 replans."));
    QVERIFY(contains(md, "| | problem syntax error | problem semantic error | program failure | success |"));
    QVERIFY(contains(md, "| without replanning | 6.7 % (2) | 16.7 % (5) | 3.3 % (1) | 73.3 % (22) |"));
    QVERIFY(contains(md, "| with replanning (≤ 4) | 0.0 % (0) | 3.3 % (1) | 0.0 % (0) | 96.7 % (29) |"));
    QVERIFY(!contains(md, "| other"));
    // Table 2 with the paper's stacking figures beside ours.
    QVERIFY(contains(md, "| block stacking | 73.3 % → 96.7 % | 73.3 % → 96.7 % |"));
    // Fault accounting: 28 injected, 25 caught, 3 escaped, 23 of the caught classified correctly.
    QVERIFY(contains(md, "| faults injected | 8 | 20 | 28 |"));
    QVERIFY(contains(md, "| caught before dispatch (% of injected) | 6 (75.0 %) | 19 (95.0 %) | 25 (89.3 %) |"));
    QVERIFY(contains(md, "| escaped to execution (% of injected) | 2 (25.0 %) | 1 (5.0 %) | 3 (10.7 %) |"));
    QVERIFY(contains(md, "| classified correctly (% of caught) | 5 (83.3 %) | 18 (94.7 %) | 23 (92.0 %) |"));
    // Confusion: codes as columns, "not detected" last, the expected code in bold.
    QVERIFY(contains(md, "| injected fault | problem.semantic.unknown-name | problem.syntax | not detected |"));
    QVERIFY(contains(md, "| domain-name | **4** | 1 | 0 |"));
    QVERIFY(contains(md, "| goal-order | 0 | 0 | 3 |"));  // expected: problem.semantic.goal-mismatch
    QVERIFY(contains(md, "| unbalanced-parens | 0 | **7** | 0 |"));
    // Cost per problem and wall time: 1000 tokens each, one run 1500 with replanning.
    QVERIFY(contains(md, "| without replanning | 1000 | 0.500 s | 0.00 | 22 (73.3 %) | 12.50 s |"));
    QVERIFY(contains(md, "| with replanning (≤ 4) | 1017 | 0.500 s | 0.03 | 29 (96.7 %) | 20.25 s |"));
    QVERIFY(contains(md, "First answers clean (without replanning): 22 of 30 runs (73.3 %)."));
    QVERIFY(contains(md, "Repaired within the limit (with replanning): 29 of 30 runs (96.7 %)."));
  }

  void markdownOtherColumnAndDomainsWithoutPaperFigures() {
    ReplanBenchResult r = stacking();
    r.domain = "pickplace";
    r.simulated = false;
    r.llm = "http";
    r.with_replanning[4] = run(5, true, "llm.format");
    r.confusion.clear();
    const std::string md = summary_markdown(r);
    QVERIFY(contains(md, "| | problem syntax error | problem semantic error | program failure | other | success |"));
    QVERIFY(contains(md, "| with replanning (≤ 4) | 0.0 % (0) | 3.3 % (1) | 0.0 % (0) | 3.3 % (1) | 93.3 % (28) |"));
    QVERIFY(contains(md, "| pick-and-place | 73.3 % → 93.3 % | — |"));
    QVERIFY(!contains(md, "simulated LLM"));
    QVERIFY(!contains(md, "Injected fault → detected code"));
    r.domain = "rearrange";
    QVERIFY(contains(summary_markdown(r), "| block rearrangement | 73.3 % → 93.3 % | 93.3 % → 100.0 % |"));
  }

  void jsonHasFractionsAndCounts() {
    const nlohmann::json j = bench_summary_json(stacking());
    QCOMPARE(j["domain"].get<std::string>(), std::string("stack"));
    QCOMPARE(j["problems"].get<int>(), 30);
    QCOMPARE(j["seed"].get<std::uint64_t>(), std::uint64_t{7});
    QCOMPARE(j["max_replans"].get<int>(), 4);
    QCOMPARE(j["llm"].get<std::string>(), std::string("sim"));
    QVERIFY(j["simulated"].get<bool>());
    QCOMPARE(j["success_no_replan"].get<double>(), 22.0 / 30);
    QCOMPARE(j["success_replan"].get<double>(), 29.0 / 30);
    QCOMPARE(j["columns_no_replan"]["syntax"].get<double>(), 2.0 / 30);
    QCOMPARE(j["columns_no_replan"]["semantic"].get<double>(), 5.0 / 30);
    QCOMPARE(j["columns_no_replan"]["program"].get<double>(), 1.0 / 30);
    QCOMPARE(j["columns_no_replan"]["other"].get<double>(), 0.0);
    QCOMPARE(j["columns_replan"]["semantic"].get<double>(), 1.0 / 30);
    QCOMPARE(j["counts_replan"]["success"].get<int>(), 29);
    QCOMPARE(j["faults_injected"].get<int>(), 28);
    QCOMPARE(j["faults_caught"].get<int>(), 25);
    QCOMPARE(j["faults_escaped"].get<int>(), 3);
    QCOMPARE(j["classified_correctly"].get<int>(), 23);
    QCOMPARE(j["seconds_no_replan"].get<double>(), 12.5);
    QCOMPARE(j["seconds_replan"].get<double>(), 20.25);
    QCOMPARE(j["confusion"]["domain-name"]["problem.semantic.unknown-name"].get<int>(), 4);
    QCOMPARE(j["confusion"]["goal-order"][""].get<int>(), 3);
    QCOMPARE(j["first_answers_clean"].get<int>(), 22);
    QCOMPARE(j["repaired_within_limit"].get<int>(), 29);
  }

  void chartSegmentsAreInProportion() {
    const ReplanBenchResult r = stacking();
    const cv::Mat chart = summary_chart(r);
    const BenchChartLayout layout = bench_chart_layout();
    QCOMPARE(chart.cols, 900);
    QCOMPARE(chart.rows, 500);
    QCOMPARE(chart.type(), CV_8UC3);
    QCOMPARE(layout.size, chart.size());
    const std::vector<std::pair<cv::Rect, std::array<int, 5>>> bars = {{layout.bar_without, {22, 2, 5, 1, 0}},
                                                                       {layout.bar_with, {29, 0, 1, 0, 0}}};
    const std::array<const char*, 5> columns = {"success", "syntax", "semantic", "program", "other"};
    for (const auto& [bar, counts] : bars) {
      const int y = bar.y + bar.height / 2;
      for (std::size_t c = 0; c < columns.size(); ++c) {
        const double expected = bar.width * counts[c] / 30.0;
        const int measured = longest_run(chart, y, bar.x, bar.x + bar.width, bench_chart_colour(columns[c]));
        QVERIFY2(std::abs(measured - expected) <= 2,
                 qPrintable(QString("%1: %2 px, expected %3").arg(columns[c]).arg(measured).arg(expected)));
      }
    }
    // The margins stay blank.
    for (int y = 0; y < chart.rows; ++y) {
      for (const int x : {0, 5, chart.cols - 1, chart.cols - 6})
        QCOMPARE(chart.at<cv::Vec3b>(y, x), cv::Vec3b(255, 255, 255));
    }
  }

  void chartKeepsLongTextsAndOtherInsideTheMargins() {
    ReplanBenchResult r = stacking();
    r.domain = "rearrange";
    r.simulated = false;
    r.seed = 18446744073709551615u;
    r.llm = "replay:/a/very/long/path/to/a/cassette/recorded/against/gpt-4-turbo/on/a/long/afternoon.json";
    for (std::size_t i = 10; i < 14; ++i) r.with_replanning[i] = run(int(i) + 1, true, "llm.format");
    const cv::Mat chart = summary_chart(r);
    const BenchChartLayout layout = bench_chart_layout();
    const cv::Rect& bar = layout.bar_with;
    const int other = longest_run(chart, bar.y + bar.height / 2, bar.x, bar.x + bar.width, bench_chart_colour("other"));
    QVERIFY(std::abs(other - bar.width * 4 / 30.0) <= 2);
    for (int y = 0; y < chart.rows; ++y) {
      for (const int x : {0, 10, chart.cols - 1, chart.cols - 11}) {
        QCOMPARE(chart.at<cv::Vec3b>(y, x), cv::Vec3b(255, 255, 255));
      }
    }
    // No runs at all: still a chart of the same size.
    QCOMPARE(summary_chart(ReplanBenchResult{}).size(), layout.size);
    if (qEnvironmentVariableIsSet("NESY_BENCH_REPORT_OUT")) {
      std::filesystem::create_directories(qEnvironmentVariable("NESY_BENCH_REPORT_OUT").toStdString());
      cv::imwrite(qEnvironmentVariable("NESY_BENCH_REPORT_OUT").toStdString() + "/other.png", chart);
      cv::imwrite(qEnvironmentVariable("NESY_BENCH_REPORT_OUT").toStdString() + "/empty.png",
                  summary_chart(ReplanBenchResult{}));
    }
  }

  void writeReportWritesThreeFiles() {
    QTemporaryDir temp;
    const std::filesystem::path dir = std::filesystem::path(temp.path().toStdString()) / "out" / "stack";
    const ReplanBenchResult r = stacking();
    QCOMPARE(write_bench_report(r, dir.string()), std::string());
    QCOMPARE(slurp(dir / "results.csv"), results_csv(r));
    QCOMPARE(slurp(dir / "summary.md"), summary_markdown(r));
    const cv::Mat png = cv::imread((dir / "summary.png").string(), cv::IMREAD_COLOR);
    const cv::Mat chart = summary_chart(r);
    QCOMPARE(png.size(), chart.size());
    QCOMPARE(cv::norm(png, chart, cv::NORM_INF), 0.0);
    // Again into the same directory: the files are replaced.
    QCOMPARE(write_bench_report(r, dir.string()), std::string());
    // To look at the report by eye: NESY_BENCH_REPORT_OUT=/tmp/report tst_bench_report
    if (qEnvironmentVariableIsSet("NESY_BENCH_REPORT_OUT")) {
      QCOMPARE(write_bench_report(r, qEnvironmentVariable("NESY_BENCH_REPORT_OUT").toStdString()), std::string());
    }
  }

  void unwritableDirectoryIsNamed() {
    QTemporaryDir temp;
    // Under a regular file: no directory can be made there, even for root.
    const std::filesystem::path blocker = std::filesystem::path(temp.path().toStdString()) / "blocker";
    std::ofstream(blocker) << "x";
    const std::string dir = (blocker / "report").string();
    const std::string error = write_bench_report(stacking(), dir);
    QVERIFY2(contains(error, dir), error.c_str());
    QVERIFY(error.find('\n') == std::string::npos);
    QVERIFY(!std::filesystem::exists(blocker / "report"));
    // The directory itself a file.
    const std::string as_file = write_bench_report(stacking(), blocker.string());
    QVERIFY2(contains(as_file, blocker.string()), as_file.c_str());
  }
};

QTEST_APPLESS_MAIN(TestBenchReport)
#include "tst_bench_report.moc"
