#include "pipeline/scene_perception.h"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>

#include "perception/colour_detector.h"
#include "perception/sim_camera.h"
#include "platform/png_encoder.h"

namespace nesy::pipeline {

std::string ScenePerception::summary() const {
  // No timing here: artifacts are what a replay must reproduce exactly (Attempt::seconds has it).
  std::string out = fmt::format("{} detections:", detections.size());
  for (const perception::Detection& d : detections) out += fmt::format(" {} {:.2f};", d.label, d.score);
  out += "\n";
  for (const perception::PerceivedAtom& a : atoms.atoms) out += fmt::format("{} {:.2f}\n", a.text, a.confidence);
  for (const std::string& n : atoms.notes) out += "note: " + n + "\n";
  return out;
}

ScenePerception perceive_world(const world::World& world, const CameraSettings& camera, std::uint64_t frame_number) {
  const auto began = std::chrono::steady_clock::now();
  perception::SimulatedCameraOptions options;
  options.width = camera.width;
  options.height = camera.height;
  if (camera.noise) options.noise = perception::CameraNoise::d455(camera.seed * 1000003 + frame_number);
  ScenePerception out;
  out.frame = perception::SimulatedCamera(options).render(world).frame;
  const perception::ColourDetector detector(perception::ColourDetectorOptions::for_cell(world.cell));
  out.detections = detector.detect_all(out.frame);
  out.atoms = perception::perceive_atoms(out.detections, world.cell, &world);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return out;
}

std::string encode_png(const perception::Frame& frame) {
  if (frame.colour.empty() || frame.colour.type() != CV_8UC3) return {};
  return platform::encode_png(frame.colour.data, frame.colour.cols, frame.colour.rows, frame.colour.step,
                              platform::PixelOrder::Bgr);
}

std::vector<session::DetectionRecord> detection_records(const std::vector<perception::Detection>& detections) {
  std::vector<session::DetectionRecord> out;
  for (const perception::Detection& d : detections) {
    session::DetectionRecord r;
    r.label = d.label;
    r.colour = d.colour;
    r.letter = d.letter;
    r.score = d.score;
    r.box = {d.box.x_min, d.box.y_min, d.box.x_max, d.box.y_max};
    if (d.box3d) {
      r.box3d_pose = d.box3d->pose;
      r.box3d_size = d.box3d->size;
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<perception::Detection> detections_from_records(const std::vector<session::DetectionRecord>& records,
                                                           const std::vector<perception::Detection>& seen) {
  constexpr double kSameBox = 0.5;
  std::vector<perception::Detection> out;
  for (const session::DetectionRecord& r : records) {
    perception::Detection d;
    d.label = r.label;
    d.colour = r.colour;
    d.letter = r.letter;
    d.score = r.score;
    d.box = {r.box[0], r.box[1], r.box[2], r.box[3]};
    if (r.box3d_pose) d.box3d = perception::Box3d{*r.box3d_pose, r.box3d_size};
    const perception::Detection* best = nullptr;
    double best_iou = kSameBox;
    for (const perception::Detection& s : seen) {
      if (const double iou = perception::box_iou(d.box, s.box); iou >= best_iou) {
        best = &s;
        best_iou = iou;
      }
    }
    if (best != nullptr) d.mask = best->mask.clone();
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace nesy::pipeline
