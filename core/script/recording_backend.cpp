#include "script/recording_backend.h"

#include <fmt/format.h>

#include "script/rw_api.h"
#include "script/value.h"

namespace nesy::script {

namespace {
std::string pose_text(const world::Pose& p) {
  std::string out = "[";
  for (double v : pose_numbers(p)) out += (out.size() > 1 ? ", " : "") + repr_float(v);
  return out + "]";
}
std::string arm_text(const std::string& arm) {
  return arm.empty() ? "" : fmt::format(", arm='{}'", arm);
}
}  // namespace

void RecordingBackend::maybe_fail() {
  if (fail_with.empty()) return;
  const std::string message = std::move(fail_with);
  fail_with.clear();
  throw PrimitiveError(message);
}

Detection RecordingBackend::detect_object(const std::string& label) {
  calls_.push_back(fmt::format("detect_object('{}')", label));
  maybe_fail();
  if (inner_ != nullptr) return inner_->detect_object(label);
  Detection d;
  d.label = label;
  d.object = label;
  return d;
}

world::Pose RecordingBackend::get_grasp_pose(const std::string& label, const Detection& bbox) {
  calls_.push_back(fmt::format("get_grasp_pose('{}', BBox('{}'))", label, bbox.label));
  maybe_fail();
  if (inner_ != nullptr) return inner_->get_grasp_pose(label, bbox);
  return grasp;
}

void RecordingBackend::pick_up_object(const world::Pose& pose, const std::string& arm) {
  calls_.push_back(fmt::format("pick_up_object({}{})", pose_text(pose), arm_text(arm)));
  maybe_fail();
  if (inner_ != nullptr) inner_->pick_up_object(pose, arm);
}

void RecordingBackend::place_object(const world::Pose& pose, const std::string& arm) {
  calls_.push_back(fmt::format("place_object({}{})", pose_text(pose), arm_text(arm)));
  maybe_fail();
  if (inner_ != nullptr) inner_->place_object(pose, arm);
}

}  // namespace nesy::script
