// `nesyplan bench replan` (issue 8): the paper's experiment — N seeded problems of a
// domain through the whole pipeline, without and with replanning — and its report.

#include "bench_replan.h"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "bench/bench_report.h"
#include "bench/replan_benchmark.h"
#include "commands.h"
#include "pipeline_options.h"
#include "session/session_file.h"

namespace nesy::cli {
namespace {

struct ReplanBenchOptions {
  std::string domain = "stack";
  int problems = 30;
  std::string out;
  std::string sessions;
  bool json = false;
  bool closed_loop = false;
  int threads = 2;
  PipelineOptions pipeline;
};

int run_replan_bench(const ReplanBenchOptions& o) {
  const auto kind = world::parse_task_kind(o.domain);
  if (!kind) {
    std::cerr << "nesyplan bench replan: unknown domain '" << o.domain << "' (pickplace, stack, rearrange)\n";
    return kExitUsage;
  }
  if (o.pipeline.llm == "sim" && !o.pipeline.record.empty()) {
    // One simulator per problem and mode: there is no one conversation to record.
    std::cerr << "nesyplan bench replan: --record needs --llm http (the simulator is seeded per problem)\n";
    return kExitUsage;
  }
  PipelineParts parts = make_pipeline_parts(o.pipeline);
  if (!parts.error.empty()) {
    std::cerr << "nesyplan bench replan: " << parts.error << "\n";
    return kExitErrors;
  }
  pipeline::ReplanBenchOptions b;
  b.domain = *kind;
  b.problems = o.problems;
  b.seed = o.pipeline.seed;
  b.llm = o.pipeline.llm;
  b.simulated = o.pipeline.llm == "sim";
  b.robot = parts.robot;
  b.settings = parts.settings;
  // No one disturbs the benchmark's cell: looking after every primitive would measure the
  // detector, not the replanning loop (docs/pipeline.md). --closed-loop turns it on.
  b.settings.closed_loop = o.closed_loop;
  b.threads = o.threads;
  // The simulator is seeded per problem, so both modes see the same first answers; a real
  // backend (http, replay) is one for the whole run.
  const llm::BackendSpec spec = parts.spec;
  const std::shared_ptr<llm::Backend> shared = parts.llm;
  b.make_llm = [spec, shared](std::uint64_t seed) -> std::shared_ptr<llm::Backend> {
    if (spec.backend != "sim") return shared;
    llm::BackendSpec per_problem = spec;
    per_problem.sim.seed = seed;
    return llm::make_backend(per_problem).backend;
  };
  std::ostream& progress = o.json ? std::cerr : std::cout;
  std::string session_error;
  b.progress = [&progress, &o, &session_error](const pipeline::BenchRun& r, const session::Session& s) {
    if (!o.sessions.empty() && session_error.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(o.sessions, ec);
      session_error = session::save_session(
          s, fmt::format("{}/problem-{:03}-{}.nesy", o.sessions, r.problem, r.replanning ? "replan" : "no-replan"));
    }
    progress << fmt::format("{:<9} problem {:>3} (seed {}): {:<8} {:<36} {} replans, {:.2f} s\n",
                            r.replanning ? "replan" : "no-replan", r.problem, r.seed, r.outcome,
                            r.failure.empty() ? "" : r.failure, r.replans, r.seconds);
  };
  pipeline::ReplanBenchResult result;
  try {
    result = pipeline::run_replan_benchmark(b);
  } catch (const std::exception& e) {
    std::cerr << "nesyplan bench replan: " << e.what() << "\n";
    return kExitErrors;
  }
  if (!session_error.empty()) {
    std::cerr << "nesyplan bench replan: " << session_error << "\n";
    return kExitErrors;
  }
  if (!o.out.empty()) {
    if (const std::string e = pipeline::write_bench_report(result, o.out); !e.empty()) {
      std::cerr << "nesyplan bench replan: " << e << "\n";
      return kExitErrors;
    }
  }
  const nlohmann::json summary = pipeline::bench_summary_json(result);
  if (o.json) {
    std::cout << summary.dump(2) << "\n";
  } else {
    std::cout << pipeline::summary_markdown(result);
    if (!o.out.empty()) std::cout << "\nwritten: " << o.out << "/{results.csv,summary.md,summary.png}\n";
  }
  return kExitOk;
}

}  // namespace

std::function<int()> add_bench_replan_command(CLI::App& bench) {
  auto o = std::make_shared<ReplanBenchOptions>();
  CLI::App* sub = bench.add_subcommand(
      "replan", "The paper's experiment: seeded problems through the pipeline, without and with replanning");
  sub->add_option("--domain", o->domain, "pickplace, stack or rearrange")->capture_default_str();
  sub->add_option("--problems", o->problems, "generated problems")->check(CLI::Range(1, 100000))->capture_default_str();
  sub->add_option("--out", o->out, "write results.csv, summary.md and summary.png into this folder");
  sub->add_flag("--closed-loop", o->closed_loop, "look at the cell after every primitive while executing");
  sub->add_option("--threads", o->threads, "problems run side by side")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  sub->add_option("--sessions", o->sessions, "write every run's session file into this folder");
  sub->add_flag("--json", o->json, "print the summary as one JSON object (progress goes to stderr)");
  o->pipeline.camera = "640x360";  // the benchmark looks often; the detector is exact at this size (docs)
  add_pipeline_options(*sub, o->pipeline);
  sub->footer("--seed is the first problem's seed; with --llm sim it also seeds that problem's simulator.");
  return [o, sub] { return sub->parsed() ? run_replan_bench(*o) : -1; };
}

}  // namespace nesy::cli
