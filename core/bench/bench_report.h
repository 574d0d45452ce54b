#pragma once

// The report of `nesyplan bench replan` (replan_benchmark.h): the runs as CSV, a Markdown
// summary laid out like the paper's Tables 1 and 2 with its figures beside ours, a chart,
// and one JSON object for scripts. Everything here is a pure function of the result, so the
// same result always gives byte-identical files.
//
// Percentages are of the runs each mode holds (one per problem). Fault accounting is the
// runs' own counters summed; "classified correctly" is a share of the faults caught.

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>

#include "bench/replan_benchmark.h"

namespace nesy::pipeline {

// mode,problem,seed,attempts,failures,injected_faults,outcome,failure,column,tokens,seconds,replans
// One row per run, no-replan mode first; `failures` lists every attempt's code, "-" for one
// that succeeded. RFC 4180 quoting; lines end in "\n".
[[nodiscard]] std::string results_csv(const ReplanBenchResult& result);

[[nodiscard]] std::string summary_markdown(const ReplanBenchResult& result);

// A 900×500 BGR chart: one 0–100 % stacked bar per mode.
[[nodiscard]] cv::Mat summary_chart(const ReplanBenchResult& result);

// Where summary_chart draws, and in which colours, so that tests measure what is drawn
// rather than guess it. Segments run left to right success, syntax, semantic, program,
// other; the bars' middle rows carry no text.
struct BenchChartLayout {
  cv::Size size;
  cv::Rect bar_without;
  cv::Rect bar_with;
};
[[nodiscard]] BenchChartLayout bench_chart_layout();
[[nodiscard]] cv::Vec3b bench_chart_colour(const std::string& column);  // BGR; "other" for unknown columns

// Creates `dir` if needed and writes results.csv, summary.md and summary.png into it.
// "" on success, else one line naming the directory or file that failed.
[[nodiscard]] std::string write_bench_report(const ReplanBenchResult& result, const std::string& dir);

// domain, problems, seed, max_replans, llm, simulated; success_no_replan / success_replan
// and columns_no_replan / columns_replan (column → fraction of the mode's runs, all five
// columns always present); counts_no_replan / counts_replan (the same as counts);
// faults_injected, faults_caught, faults_escaped, classified_correctly (both modes summed);
// seconds_no_replan / seconds_replan (wall time); mean_tokens_* and mean_seconds_* per run;
// confusion (fault kind → detected code → count, "" = never detected, as in the result);
// first_answers_clean (no-replan runs), repaired_within_limit (replan runs).
[[nodiscard]] nlohmann::json bench_summary_json(const ReplanBenchResult& result);

}  // namespace nesy::pipeline
