#include "bench/replan_benchmark.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

#include "llm/fault.h"
#include "pipeline/pipeline.h"
#include "world/scenario.h"

namespace nesy::pipeline {
namespace {

// The checks that judge an LLM stage's artifact, up to the next answer of the same loop.
bool judges(session::Stage llm_stage, session::Stage stage) {
  return stage != llm_stage && session::loop_of(stage) == llm_stage;
}

}  // namespace

BenchRun bench_run_of(const session::Session& s) {
  BenchRun run;
  run.outcome = s.outcome == "success" ? "success" : "failure";
  run.failure = s.outcome == "success" ? std::string() : s.failure;
  run.column = run.failure.empty() ? "success" : table_column(run.failure);
  run.goal_reached = s.goal_reached;
  std::string first_formulate_fault = "?", first_translate_fault = "?";
  std::string last_formulate_fault, last_translate_fault;
  bool stuck = false;
  for (std::size_t i = 0; i < s.attempts.size(); ++i) {
    const session::Attempt& a = s.attempts[i];
    run.attempts.push_back({a.stage, a.failure, a.injected_fault, {}});
    run.tokens += a.prompt_tokens + a.completion_tokens;
    const bool llm_answer =
        (a.stage == session::Stage::Formulate || a.stage == session::Stage::Translate) && !a.model.empty();
    if (llm_answer && a.round > 0) ++run.replans;
    if (a.failure == kStuck) stuck = true;
    if (!llm_answer) continue;
    std::string& first = a.stage == session::Stage::Formulate ? first_formulate_fault : first_translate_fault;
    if (first == "?") first = a.injected_fault;
    (a.stage == session::Stage::Formulate ? last_formulate_fault : last_translate_fault) = a.injected_fault;
    if (a.injected_fault.empty()) continue;

    // Where did this answer's fault go: the first check after it that failed, or execution.
    ++run.faults_injected;
    std::string detected;
    bool executed = false;
    if (a.failure == kStuck) {
      // The same text as the answer before it: refused unchecked, and known to be what that
      // answer was found to be.
      detected = kStuck;
      for (std::size_t k = run.attempts.size() - 1; k-- > 0;)
        if (run.attempts[k].stage == a.stage) {
          if (!run.attempts[k].detected.empty()) detected = run.attempts[k].detected;
          break;
        }
    } else if (!a.failure.empty()) {
      detected = a.failure;  // refused as it came (llm.format)
    } else {
      for (std::size_t j = i + 1; j < s.attempts.size(); ++j) {
        const session::Attempt& b = s.attempts[j];
        if (b.stage == a.stage) break;  // the next answer of the same loop replaced it
        if (b.stage == session::Stage::Dispatch && b.failure != kNotApproved) executed = true;
        if (judges(a.stage, b.stage) && !b.failure.empty()) {
          detected = b.failure;
          break;
        }
      }
    }
    run.attempts.back().detected = detected;
    if (!detected.empty()) {
      ++run.faults_caught;
      const auto kind = llm::parse_fault_kind(a.injected_fault);
      if (kind && detected == llm::expected_failure(*kind)) ++run.classified_correctly;
    } else if (executed) {
      ++run.faults_escaped;
    }
  }
  run.first_answers_clean = first_formulate_fault.empty() && first_translate_fault.empty();
  run.repaired_within_limit = !stuck && last_formulate_fault.empty() && last_translate_fault.empty() &&
                              first_formulate_fault != "?" && first_translate_fault != "?";
  return run;
}

ReplanBenchResult run_replan_benchmark(const ReplanBenchOptions& o) {
  ReplanBenchResult result;
  result.domain = std::string(world::to_string(o.domain));
  result.problems = o.problems;
  result.seed = o.seed;
  result.max_replans = o.settings.replanning.max_replans;
  result.llm = o.llm;
  result.simulated = o.simulated;
  std::mutex progress_mutex;
  for (const bool replanning : {false, true}) {
    const auto began = std::chrono::steady_clock::now();
    std::vector<BenchRun> runs(static_cast<std::size_t>(o.problems));
    std::atomic<int> next{1};
    const auto work = [&] {
      for (int i = next++; i <= o.problems; i = next++) {
        const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(i - 1);
        const world::Scenario scenario = world::generate_scenario(o.domain, seed);
        PipelineInput input;
        input.scene = scenario.scene;
        input.goal = scenario.task().phrasings.front();
        input.llm = o.make_llm(seed);
        input.robot = o.robot;
        input.settings = o.settings;
        if (!replanning) input.settings.replanning.max_replans = 0;
        input.settings.camera.seed = seed;
        input.recorded.llm_backend = o.llm;
        input.recorded.replanning = input.settings.replanning;
        const auto run_began = std::chrono::steady_clock::now();
        // run() keeps stage exceptions in the session; only a broken installation (the
        // domain unreadable) throws here, and then every run would: stop the benchmark.
        Pipeline pipeline(std::move(input));
        pipeline.run(Execute::Simulated, "benchmark");
        BenchRun run = bench_run_of(pipeline.session());
        run.problem = i;
        run.seed = seed;
        run.replanning = replanning;
        run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_began).count();
        const std::lock_guard lock(progress_mutex);
        if (o.progress) o.progress(run, pipeline.session());
        runs[static_cast<std::size_t>(i - 1)] = std::move(run);
      }
    };
    // An exception in a worker would terminate the process: keep the first and rethrow it here.
    std::exception_ptr failure;
    std::mutex failure_mutex;
    const auto guarded = [&] {
      try {
        work();
      } catch (...) {
        const std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = o.problems + 1;  // the others stop after their current problem
      }
    };
    std::vector<std::thread> workers;
    for (int t = 1; t < std::max(1, o.threads); ++t) workers.emplace_back(guarded);
    guarded();
    for (std::thread& w : workers) w.join();
    if (failure) std::rethrow_exception(failure);
    for (const BenchRun& run : runs)
      for (const BenchAttempt& a : run.attempts)
        if (!a.injected_fault.empty()) ++result.confusion[a.injected_fault][a.detected];
    (replanning ? result.with_replanning : result.without_replanning) = std::move(runs);
    (replanning ? result.seconds_with : result.seconds_without) =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  }
  return result;
}

}  // namespace nesy::pipeline
