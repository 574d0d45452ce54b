#pragma once

// Stage 1 (docs/pipeline.md) on the simulated cell: render what the top-down camera sees of a
// world, run the detector on it, and derive the atoms a camera can support — for the
// perception cross-check before planning and after each primitive when executing
// (closed loop). The arms are not drawn: the check looks once they are clear of the view
// (docs/pipeline.md, "Closed loop").

#include <cstdint>
#include <string>
#include <vector>

#include "perception/detection.h"
#include "perception/frame.h"
#include "perception/perceived_atoms.h"
#include "session/session.h"
#include "world/world.h"

namespace nesy::pipeline {

struct CameraSettings {
  int width = 1280;  // the cell camera's D455 colour stream
  int height = 720;
  bool noise = true;  // perception::CameraNoise::d455
  std::uint64_t seed = 1;
};

struct ScenePerception {
  perception::Frame frame;
  std::vector<perception::Detection> detections;
  perception::PerceivedAtoms atoms;
  double seconds = 0;  // render + detect + lift
  // "7 detections: red block 0.98, …" and the perceived atoms, one per line.
  [[nodiscard]] std::string summary() const;
};

// `frame_number` varies the noise from one look to the next (the same number, the same
// frame). Names are resolved against `world`'s blocks, as the pipeline knows the scene.
[[nodiscard]] ScenePerception perceive_world(const world::World& world, const CameraSettings& camera,
                                             std::uint64_t frame_number = 0);

// The colour image as PNG bytes (for the session file).
[[nodiscard]] std::string encode_png(const perception::Frame& frame);

// The operator's detection edits as the session keeps them, and back: each record is given
// the mask of the freshly seen detection whose box overlaps it most (IoU ≥ 0.5), if any —
// the camera sees the same frame again when a session is reopened.
[[nodiscard]] std::vector<session::DetectionRecord> detection_records(
    const std::vector<perception::Detection>& detections);
[[nodiscard]] std::vector<perception::Detection> detections_from_records(
    const std::vector<session::DetectionRecord>& records, const std::vector<perception::Detection>& seen);

}  // namespace nesy::pipeline
