#pragma once

// Internal to bench_report.cpp and bench_chart.cpp: one mode's runs counted once, so the
// CSV, the Markdown, the JSON and the chart cannot disagree about a figure.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "bench/replan_benchmark.h"

namespace nesy::pipeline {

// Table 1's columns in the chart's order (success first); indices into Tally::counts.
inline constexpr std::array<std::string_view, 5> kColumns = {"success", "syntax", "semantic", "program", "other"};
inline constexpr std::array<std::string_view, 5> kColumnTitles = {"success", "problem syntax error",
                                                                  "problem semantic error", "program failure", "other"};
inline constexpr std::size_t kSuccess = 0;
inline constexpr std::size_t kOther = 4;

inline std::size_t column_index(std::string_view column) {
  for (std::size_t i = 0; i < kColumns.size(); ++i) {
    if (kColumns[i] == column) return i;
  }
  return kOther;
}

// The runner's column; when it left it empty, the one its outcome and failure imply.
inline std::size_t column_of(const BenchRun& run) {
  if (!run.column.empty()) return column_index(run.column);
  if (run.outcome == "success") return kSuccess;
  return run.failure.empty() ? kOther : column_index(table_column(run.failure));
}

struct Tally {
  int runs = 0;
  std::array<int, 5> counts{};
  double tokens = 0;   // summed over the runs
  double seconds = 0;  // the runs' own times, summed
  double replans = 0;
  int injected = 0, caught = 0, escaped = 0, classified = 0;
  int first_clean = 0, repaired = 0, goal_reached = 0;
  double wall = 0;  // the mode's whole run

  [[nodiscard]] double share(std::size_t column) const { return runs == 0 ? 0.0 : double(counts[column]) / runs; }
  [[nodiscard]] double mean(double total) const { return runs == 0 ? 0.0 : total / runs; }

  friend Tally operator+(Tally a, const Tally& b) {
    a.runs += b.runs;
    for (std::size_t c = 0; c < a.counts.size(); ++c) a.counts[c] += b.counts[c];
    a.tokens += b.tokens;
    a.seconds += b.seconds;
    a.replans += b.replans;
    a.injected += b.injected;
    a.caught += b.caught;
    a.escaped += b.escaped;
    a.classified += b.classified;
    a.first_clean += b.first_clean;
    a.repaired += b.repaired;
    a.goal_reached += b.goal_reached;
    a.wall += b.wall;
    return a;
  }
};

inline Tally tally(const std::vector<BenchRun>& runs, double wall) {
  Tally t;
  t.wall = wall;
  for (const BenchRun& run : runs) {
    ++t.runs;
    ++t.counts[column_of(run)];
    t.tokens += run.tokens;
    t.seconds += run.seconds;
    t.replans += run.replans;
    t.injected += run.faults_injected;
    t.caught += run.faults_caught;
    t.escaped += run.faults_escaped;
    t.classified += run.classified_correctly;
    t.first_clean += run.first_answers_clean ? 1 : 0;
    t.repaired += run.repaired_within_limit ? 1 : 0;
    t.goal_reached += run.goal_reached ? 1 : 0;
  }
  return t;
}

// "block stacking" for "stack": the paper's names for its tasks.
inline std::string domain_title(const std::string& domain) {
  if (domain == "pickplace") return "pick-and-place";
  if (domain == "stack") return "block stacking";
  if (domain == "rearrange") return "block rearrangement";
  return domain;
}

}  // namespace nesy::pipeline
