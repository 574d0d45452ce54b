#pragma once

// A backend for tests: records every primitive call as one line of text and either
// forwards it to an inner backend or answers with fixed values (the detection at the
// origin, the grasp pose `grasp`).

#include <string>
#include <vector>

#include "script/robot_backend.h"

namespace nesy::script {

class RecordingBackend : public RobotBackend {
 public:
  explicit RecordingBackend(RobotBackend* inner = nullptr) : inner_(inner) {}

  Detection detect_object(const std::string& label) override;
  world::Pose get_grasp_pose(const std::string& label, const Detection& bbox) override;
  void pick_up_object(const world::Pose& pose, const std::string& arm) override;
  void place_object(const world::Pose& pose, const std::string& arm) override;

  // "detect_object('blue')", "pick_up_object([-0.4, -0.525, 0.84, ...], arm='left')"
  [[nodiscard]] const std::vector<std::string>& calls() const { return calls_; }
  world::Pose grasp;  // returned when there is no inner backend
  // When set, the next primitive call throws PrimitiveError(fail_with) (then it is cleared).
  std::string fail_with;

 private:
  void maybe_fail();
  RobotBackend* inner_;
  std::vector<std::string> calls_;
};

}  // namespace nesy::script
