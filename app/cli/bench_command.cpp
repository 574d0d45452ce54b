#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "about/resource_path.h"
#include "bench/parse_benchmark.h"
#include "bench_ik.h"
#include "bench_motion.h"
#include "bench_perception.h"
#include "bench_planner.h"
#include "bench_replan.h"
#include "commands.h"

namespace nesy::cli {
namespace {

struct ParseBenchOptions {
  double megabytes = 5.0;
  int runs = 7;
  bool json = false;
};

int run_parse_bench(const ParseBenchOptions& o) {
  const std::string domain_path = about::resource_path("domains/blocksworld.pddl");
  std::ifstream in(domain_path);
  if (!in) {
    std::cerr << "nesyplan bench parse: cannot read " << domain_path << "\n";
    return kExitErrors;
  }
  std::stringstream text;
  text << in.rdbuf();
  const auto r = pddl::run_parse_benchmark(text.str(), static_cast<std::size_t>(o.megabytes * 1e6), o.runs);
  if (o.json) {
    std::cout << nlohmann::json{{"bytes", r.bytes},   {"init_atoms", r.atoms},  {"runs", r.runs},
                                {"best_s", r.best_s}, {"median_s", r.median_s}, {"mb_per_s", r.mb_per_s},
                                {"clean", r.clean}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << "parse + check of a generated blocksworld problem\n"
              << "  size      " << r.bytes << " bytes, " << r.atoms << " :init facts\n"
              << "  runs      " << r.runs << "\n"
              << "  best      " << r.best_s * 1e3 << " ms\n"
              << "  median    " << r.median_s * 1e3 << " ms\n"
              << "  speed     " << r.mb_per_s << " MB/s (median)\n"
              << "  clean     " << (r.clean ? "yes" : "NO") << "\n";
  }
  return r.clean ? kExitOk : kExitErrors;
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks that print figures");
  bench->require_subcommand(1);
  auto parse = std::make_shared<ParseBenchOptions>();
  CLI::App* sub = bench->add_subcommand("parse", "Parse and check a generated large problem; report MB/s");
  sub->add_option("--megabytes", parse->megabytes, "size of the generated problem")->check(CLI::Range(0.001, 500.0));
  sub->add_option("--runs", parse->runs, "repetitions (the median is reported)")->check(CLI::Range(1, 1000));
  sub->add_flag("--json", parse->json, "print the figures as JSON");
  const auto planner = add_bench_planner_command(*bench);
  const auto ik = add_bench_ik_command(*bench);
  const auto motion = add_bench_motion_command(*bench);
  const auto perception = add_bench_perception_command(*bench);
  const auto replan = add_bench_replan_command(*bench);
  return [parse, sub, planner, ik, motion, perception, replan] {
    if (sub->parsed()) return run_parse_bench(*parse);
    if (const int ik_rc = ik(); ik_rc >= 0) return ik_rc;
    if (const int motion_rc = motion(); motion_rc >= 0) return motion_rc;
    if (const int perception_rc = perception(); perception_rc >= 0) return perception_rc;
    if (const int replan_rc = replan(); replan_rc >= 0) return replan_rc;
    const int rc = planner();
    return rc >= 0 ? rc : kExitUsage;
  };
}

}  // namespace nesy::cli
