#include "pipeline/scene_perception.h"

#include <fmt/format.h>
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

}  // namespace nesy::pipeline
