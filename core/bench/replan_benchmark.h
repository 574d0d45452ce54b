#pragma once

// `nesyplan bench replan` (issue 8): N seeded problems of one domain, each run through the
// whole pipeline twice — without replanning (max_replans 0) and with it — recording every
// attempt's failure code and, with the simulated LLM, the fault it injected. The report
// (bench_report.h) lays the figures out like the paper's Tables 1 and 2.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "llm/chat.h"
#include "pipeline/pipeline_settings.h"
#include "robot/robot_model.h"
#include "session/session.h"
#include "world/goal.h"

namespace nesy::pipeline {

// One stage run, as the benchmark sees it.
struct BenchAttempt {
  session::Stage stage = session::Stage::Formulate;
  std::string failure;         // a docs/pipeline.md code, "" when the stage succeeded
  std::string injected_fault;  // LLM stages with the simulator: the fault in the answer, "" none
  std::string detected;        // an answer with a fault: the failure code that caught it, "" none
};

// One problem in one mode.
struct BenchRun {
  int problem = 0;  // 1-based
  std::uint64_t seed = 0;
  bool replanning = false;
  std::vector<BenchAttempt> attempts;
  std::string outcome;  // "success", "failure"
  std::string failure;  // the code that ended the run, "" on success
  // The paper's Table 1 column the run lands in: "success", or the category of the failure
  // that ended it — "syntax", "semantic", "program" (see table_column()), "other".
  std::string column;
  int tokens = 0;
  double seconds = 0;
  int replans = 0;  // LLM re-prompts made (fix-problem + fix-program)
  // Fault accounting (simulated LLM). A fault is caught when a check after its answer
  // fails before dispatch; it escapes when the answer carrying it reaches execution.
  int faults_injected = 0;
  int faults_caught = 0;
  int faults_escaped = 0;
  int classified_correctly = 0;        // caught with the code llm::expected_failure gives its kind
  bool first_answers_clean = false;    // the first formulate and translate answers carried no fault
  bool repaired_within_limit = false;  // the last answer of each LLM loop carried no fault
  bool goal_reached = false;           // the world after execution satisfies the structured goal
};

struct ReplanBenchResult {
  std::string domain;  // "pickplace", "stack", "rearrange"
  int problems = 0;
  std::uint64_t seed = 0;
  int max_replans = 4;
  std::string llm;  // "sim", "http", "replay:FILE"
  bool simulated = true;
  std::vector<BenchRun> without_replanning;  // one per problem, in order
  std::vector<BenchRun> with_replanning;
  double seconds_without = 0;  // wall time of each mode's whole run
  double seconds_with = 0;
  // Injected fault kind → detected failure code ("" never detected: escaped or harmless)
  // → count, over both modes' attempts.
  std::map<std::string, std::map<std::string, int>> confusion;
};

// The Table 1 column of a failure code: problem.syntax and problem.semantic.unknown-name
// are "syntax" (the planner rejects the file, the paper's sense); other problem.* codes and
// planner.limit are "semantic"; code.*, motion.* and exec.* are "program"; anything else
// (llm.*) is "other". Implemented in bench_report.cpp.
[[nodiscard]] std::string table_column(const std::string& failure_code);

struct ReplanBenchOptions {
  world::TaskKind domain = world::TaskKind::Stack;
  int problems = 30;
  std::uint64_t seed = 1;  // problem i (1-based) is generate_scenario(domain, seed + i - 1)
  // A fresh backend for one problem and mode, from the problem's seed: the simulator is
  // seeded by it, so both modes see the same first answers. Real backends may be shared.
  std::function<std::shared_ptr<llm::Backend>(std::uint64_t seed)> make_llm;
  std::string llm = "sim";
  bool simulated = true;
  std::shared_ptr<const robot::RobotModel> robot;
  // The replanning mode runs with settings.replanning; the other with no replans.
  PipelineSettings settings;
  int threads = 2;  // problems run side by side (each run is independent)
  // After each run, with its whole session (to print progress, or keep the session);
  // called one at a time, in completion order.
  std::function<void(const BenchRun&, const session::Session&)> progress;
};

// Runs every problem without replanning, then every problem with it, on the simulated
// cell (execution included: "escaped" faults are those that reached it).
[[nodiscard]] ReplanBenchResult run_replan_benchmark(const ReplanBenchOptions& options);

// The benchmark's view of one finished pipeline session.
[[nodiscard]] BenchRun bench_run_of(const session::Session& session);

}  // namespace nesy::pipeline
