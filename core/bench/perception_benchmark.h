#pragma once

// The perception benchmark of issue 7 (`nesyplan bench perception`): seeded generated
// scenes rendered by the simulated camera with noise, detected by the built-in detector,
// lifted to 3D and turned into atoms, scored against the renderer's ground truth:
// which blocks were found (and with the right colour and letter), how well their masks
// fit (IoU against the rendered instance image), how far their 3D centres are off, whether
// the atoms equal the world's, and whether an absent colour ever produced a detection.

#include <cstdint>
#include <string>
#include <vector>

#include "perception/sim_camera.h"

namespace nesy::perception {

struct PerceptionBenchmarkOptions {
  int scenes = 200;
  std::uint64_t seed = 1;  // scene i: generator seed seed + i, domain i mod 3
  int min_blocks = 2, max_blocks = 6, max_height = 4;
  int width = 0, height = 0;  // 0: the cell camera's (1280×720)
  CameraNoise noise = CameraNoise::d455();
  int fps_frames = 200;  // renderer speed, measured at 640×360 with the same noise
};

struct PerceptionBenchmarkScene {
  std::uint64_t seed = 0;
  std::string domain;
  std::size_t blocks = 0, visible = 0, found = 0, detections = 0, wrong = 0, absent_colour_hits = 0;
  double iou_min = 1, center_err_mm_max = 0;
  bool atoms_exact = false;
  std::vector<std::string> atom_differences;  // "missing (on red green)", "extra …"
};

struct PerceptionBenchmarkResult {
  std::size_t scenes = 0, blocks = 0, visible = 0, found = 0;
  std::size_t detections = 0, correct = 0;  // block detections, and those matching a block's colour and letter
  std::size_t top_faces = 0;                // found blocks whose top face is visible (the IoU population)
  double recall = 0, precision = 0;
  double iou_min = 1, iou_mean = 0;  // top faces, detection mask vs rendered top face
  double side_iou_min = 1;           // blocks seen only by their side
  double center_err_mm_max = 0, center_err_mm_mean = 0;
  std::size_t atoms_exact = 0;
  double atoms_exact_rate = 0;
  std::size_t absent_colour_queries = 0, absent_colour_hits = 0;
  double render_fps = 0;  // 640×360, noise on
  double detect_ms_mean = 0;
  std::vector<PerceptionBenchmarkScene> per_scene;
};

[[nodiscard]] PerceptionBenchmarkResult run_perception_benchmark(const PerceptionBenchmarkOptions& options);

}  // namespace nesy::perception
