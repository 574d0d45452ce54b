#include "bench/perception_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "pddl/writer.h"
#include "perception/colour_detector.h"
#include "perception/colour_table.h"
#include "perception/perceived_atoms.h"
#include "world/atoms.h"
#include "world/scenario.h"

namespace nesy::perception {

namespace {

std::set<std::string> perceivable_atoms(const world::World& w) {
  std::set<std::string> out;
  for (const pddl::Atom& a : world::to_atoms(w))
    if (is_perceived_predicate(a.predicate)) out.insert(pddl::to_pddl(a));
  return out;
}

double distance_mm(const world::Vec3& a, const world::Vec3& b) {
  return 1e3 * std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

}  // namespace

PerceptionBenchmarkResult run_perception_benchmark(const PerceptionBenchmarkOptions& o) {
  PerceptionBenchmarkResult r;
  const world::TaskKind kinds[] = {world::TaskKind::PickPlace, world::TaskKind::Stack, world::TaskKind::Rearrange};
  double iou_sum = 0, centre_sum = 0, detect_ms = 0;
  std::size_t centres = 0;
  std::optional<world::World> first;
  for (int i = 0; i < o.scenes; ++i) {
    PerceptionBenchmarkScene sc;
    sc.seed = o.seed + static_cast<std::uint64_t>(i);
    const world::TaskKind kind = kinds[i % 3];
    sc.domain = std::string(world::to_string(kind));
    world::ScenarioOptions so;
    so.min_blocks = o.min_blocks;
    so.max_blocks = o.max_blocks;
    so.max_initial_height = o.max_height;
    const world::World w = world::generate_scenario(kind, sc.seed, so).scene.world;
    if (!first) first = w;

    SimulatedCameraOptions camera;
    camera.width = o.width;
    camera.height = o.height;
    camera.noise = o.noise;
    camera.noise.seed = sc.seed;
    const RenderedFrame seen = SimulatedCamera(camera).render(w);
    // Ground truth with sides: which blocks are visible at all, and the side masks of
    // blocks under others (noise-free; the noisy render's own instances are its top faces).
    SimulatedCameraOptions truth = camera;
    truth.noise = {};
    truth.instance_sides = true;
    const RenderedFrame sides = SimulatedCamera(truth).render(w);

    ColourDetector detector(ColourDetectorOptions::for_cell(w.cell));
    const auto began = std::chrono::steady_clock::now();
    const std::vector<Detection> detections = detector.detect_all(seen.frame);
    detect_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();

    sc.blocks = w.blocks.size();
    std::vector<bool> found(w.blocks.size(), false);
    for (std::size_t b = 0; b < w.blocks.size(); ++b)
      if (cv::countNonZero(sides.instances == static_cast<std::uint16_t>(b + 1)) > 0) ++sc.visible;
    for (const Detection& d : detections) {
      if (d.label == "basket") continue;
      ++sc.detections;
      // The block it covers most (in the ground truth with sides).
      int best = -1, best_overlap = 0;
      for (std::size_t b = 0; b < w.blocks.size(); ++b) {
        const cv::Mat truth_mask = sides.instances == static_cast<std::uint16_t>(b + 1);
        const int overlap = d.mask.empty() ? 0 : cv::countNonZero(truth_mask & d.mask);
        if (overlap > best_overlap) {
          best_overlap = overlap;
          best = static_cast<int>(b);
        }
      }
      const world::Block* block = best >= 0 ? &w.blocks[static_cast<std::size_t>(best)] : nullptr;
      const cv::Mat top = best >= 0 ? cv::Mat(seen.instances == static_cast<std::uint16_t>(best + 1)) : cv::Mat();
      const bool top_visible = !top.empty() && cv::countNonZero(top) > 0;
      const bool right = block != nullptr && !found[static_cast<std::size_t>(best)] && d.colour == block->colour &&
                         (d.letter == block->letter || (!top_visible && d.letter.empty()));
      if (!right) {
        ++sc.wrong;
        continue;
      }
      found[static_cast<std::size_t>(best)] = true;
      ++sc.found;
      if (top_visible) {
        const double iou = mask_iou(d.mask, top);
        sc.iou_min = std::min(sc.iou_min, iou);
        r.iou_min = std::min(r.iou_min, iou);
        iou_sum += iou;
        ++r.top_faces;
      } else {
        r.side_iou_min =
            std::min(r.side_iou_min, mask_iou(d.mask, sides.instances == static_cast<std::uint16_t>(best + 1)));
      }
      if (d.box3d) {
        const double e = distance_mm(d.box3d->pose.position, world::pose_of(w, block->id)->position);
        sc.center_err_mm_max = std::max(sc.center_err_mm_max, e);
        centre_sum += e;
        ++centres;
      }
    }

    const PerceivedAtoms atoms = perceive_atoms(detections, w.cell);
    std::set<std::string> perceived;
    for (const pddl::Atom& a : atoms.plain()) perceived.insert(pddl::to_pddl(a));
    const std::set<std::string> truth_atoms = perceivable_atoms(w);
    for (const std::string& a : truth_atoms)
      if (!perceived.contains(a)) sc.atom_differences.push_back("missing " + a);
    for (const std::string& a : perceived)
      if (!truth_atoms.contains(a)) sc.atom_differences.push_back("extra " + a);
    sc.atoms_exact = sc.atom_differences.empty();

    // Absent colours: asking for one must find nothing.
    std::set<std::string> present;
    for (const world::Block& b : w.blocks) present.insert(b.colour);
    for (const ColourRange& c : colour_table()) {
      if (present.contains(c.name)) continue;
      ++r.absent_colour_queries;
      if (!detector.detect(seen.frame, c.name + " block").empty()) ++sc.absent_colour_hits;
    }

    r.blocks += sc.blocks;
    r.visible += sc.visible;
    r.found += sc.found;
    r.detections += sc.detections;
    r.correct += sc.detections - sc.wrong;
    r.absent_colour_hits += sc.absent_colour_hits;
    r.atoms_exact += sc.atoms_exact ? 1 : 0;
    r.center_err_mm_max = std::max(r.center_err_mm_max, sc.center_err_mm_max);
    r.per_scene.push_back(std::move(sc));
  }
  r.scenes = r.per_scene.size();
  r.recall = r.visible ? static_cast<double>(r.found) / static_cast<double>(r.visible) : 0;
  r.precision = r.detections ? static_cast<double>(r.correct) / static_cast<double>(r.detections) : 1;
  r.iou_mean = r.top_faces ? iou_sum / static_cast<double>(r.top_faces) : 0;
  r.center_err_mm_mean = centres ? centre_sum / static_cast<double>(centres) : 0;
  r.atoms_exact_rate = r.scenes ? static_cast<double>(r.atoms_exact) / static_cast<double>(r.scenes) : 0;
  r.detect_ms_mean = r.scenes ? detect_ms / static_cast<double>(r.scenes) : 0;
  if (first && o.fps_frames > 0) r.render_fps = measure_render_fps(*first, 640, 360, o.fps_frames, o.noise);
  return r;
}

}  // namespace nesy::perception
