// `nesyplan bench perception`: seeded generated scenes rendered by the simulated camera with
// noise, detected by the built-in detector, lifted and turned into atoms
// (perception/perception_benchmark.h). Prints recall, precision, minimum IoU, maximum 3D
// centre error, the share of scenes whose atoms equal the ground truth, and the renderer's
// frames per second. Everything it sees is simulated.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "bench/perception_benchmark.h"
#include "bench_perception.h"
#include "commands.h"

namespace nesy::cli {
namespace {

struct PerceptionBenchOptions {
  int scenes = 200;
  std::uint64_t seed = 1;
  bool noise = true;
  bool json = false;
  bool list_failures = false;
};

int run_perception_bench(const PerceptionBenchOptions& o) {
  perception::PerceptionBenchmarkOptions options;
  options.scenes = o.scenes;
  options.seed = o.seed;
  if (!o.noise) options.noise = {};
  const perception::PerceptionBenchmarkResult r = perception::run_perception_benchmark(options);
  // The bar (docs/benchmarks.md "Perception").
  const bool clean = r.found == r.visible && r.correct == r.detections && r.iou_min >= 0.9 && r.center_err_mm_max < 5 &&
                     r.atoms_exact_rate >= 0.99 && r.absent_colour_hits == 0;
  if (o.json) {
    nlohmann::json failures = nlohmann::json::array();
    for (const auto& s : r.per_scene) {
      if (s.atoms_exact && s.found == s.visible && s.wrong == 0) continue;
      failures.push_back({{"seed", s.seed},
                          {"domain", s.domain},
                          {"visible", s.visible},
                          {"found", s.found},
                          {"wrong", s.wrong},
                          {"atoms", s.atom_differences}});
    }
    std::cout << nlohmann::json{{"scenes", r.scenes},
                                {"seed", o.seed},
                                {"simulated", true},
                                {"noise", o.noise},
                                {"blocks", r.blocks},
                                {"visible", r.visible},
                                {"found", r.found},
                                {"detections", r.detections},
                                {"recall", r.recall},
                                {"precision", r.precision},
                                {"iou_min", r.iou_min},
                                {"iou_mean", r.iou_mean},
                                {"top_faces", r.top_faces},
                                {"side_iou_min", r.side_iou_min},
                                {"center_err_mm_max", r.center_err_mm_max},
                                {"center_err_mm_mean", r.center_err_mm_mean},
                                {"atoms_exact_rate", r.atoms_exact_rate},
                                {"absent_colour_queries", r.absent_colour_queries},
                                {"absent_colour_hits", r.absent_colour_hits},
                                {"render_fps", r.render_fps},
                                {"detect_ms_mean", r.detect_ms_mean},
                                {"failed_scenes", failures},
                                {"clean", clean}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << fmt::format("Perception on {} generated scenes (seed {}, simulated camera, noise {})\n", r.scenes,
                             o.seed, o.noise ? "on" : "off")
              << fmt::format("  blocks          {} ({} visible)\n", r.blocks, r.visible)
              << fmt::format("  recall          {:.4f} ({} found)\n", r.recall, r.found)
              << fmt::format("  precision       {:.4f} ({} of {} detections right)\n", r.precision, r.correct,
                             r.detections)
              << fmt::format("  mask IoU        min {:.3f}, mean {:.3f} over {} top faces; sides min {:.3f}\n",
                             r.iou_min, r.iou_mean, r.top_faces, r.side_iou_min)
              << fmt::format("  3D centre error max {:.2f} mm, mean {:.2f} mm\n", r.center_err_mm_max,
                             r.center_err_mm_mean)
              << fmt::format("  atoms exact     {:.1f}% of scenes\n", 100 * r.atoms_exact_rate)
              << fmt::format("  absent colours  {} hits in {} queries\n", r.absent_colour_hits, r.absent_colour_queries)
              << fmt::format("  renderer        {:.0f} frames/s at 640x360 (noise {})\n", r.render_fps,
                             o.noise ? "on" : "off")
              << fmt::format("  detector        {:.1f} ms per frame (mean)\n", r.detect_ms_mean)
              << fmt::format("  clean           {}\n", clean ? "yes" : "NO");
    if (o.list_failures) {
      for (const auto& s : r.per_scene) {
        if (s.atoms_exact && s.found == s.visible && s.wrong == 0) continue;
        std::cout << fmt::format("  seed {} ({}): {} of {} found, {} wrong", s.seed, s.domain, s.found, s.visible,
                                 s.wrong);
        for (const std::string& d : s.atom_differences) std::cout << "; " << d;
        std::cout << "\n";
      }
    }
  }
  return clean ? kExitOk : kExitErrors;
}

}  // namespace

std::function<int()> add_bench_perception_command(CLI::App& bench) {
  auto o = std::make_shared<PerceptionBenchOptions>();
  CLI::App* sub =
      bench.add_subcommand("perception", "Render, detect and lift generated scenes; score against ground truth");
  sub->add_option("--scenes", o->scenes, "generated scenes (domains in turn)")->check(CLI::Range(1, 100000));
  sub->add_option("--seed", o->seed, "seed of the first scene");
  sub->add_flag("!--no-noise", o->noise, "render without sensor noise");
  sub->add_flag("--failures", o->list_failures, "list the scenes that were not perfect");
  sub->add_flag("--json", o->json, "print the figures as one JSON object");
  return [o, sub] { return sub->parsed() ? run_perception_bench(*o) : -1; };
}

}  // namespace nesy::cli
