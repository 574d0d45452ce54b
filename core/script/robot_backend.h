#pragma once

// What the rw API drives. The simulated executor, the symbolic tracker (effect check), the
// UR driver and the tests' recording backend implement it; the rw module (rw_api.h) turns
// program values into these calls and their failures into the program's RuntimeError.

#include <array>
#include <stdexcept>
#include <string>

#include "world/geometry.h"

namespace nesy::script {

// A primitive that cannot do what it was asked ("no block at the grasp pose ..."). The
// program sees it as `RuntimeError: <what()>` at the calling line; the attempt's failure
// code is `code()`: code.primitive, or a motion planner's motion.ik / motion.collision /
// motion.timeout when the robot could not move there.
class PrimitiveError : public std::runtime_error {
 public:
  explicit PrimitiveError(const std::string& what, std::string code = "code.primitive")
      : std::runtime_error(what), code_(std::move(code)) {}
  [[nodiscard]] const std::string& code() const { return code_; }

 private:
  std::string code_;
};

// What detect_object returns: opaque to the program, passed back to get_grasp_pose.
struct Detection {
  std::string label;            // as the program asked: "blue block"
  std::string object;           // the backend's id of what it found ("blue"); may be empty
  world::Pose pose;             // where the object was when it was detected
  std::array<double, 4> box{};  // image box x_min, y_min, x_max, y_max in pixels (0 when unknown)
};

class RobotBackend {
 public:
  virtual ~RobotBackend() = default;
  // `arm` is "left", "right", or "" to let the backend choose. All throw PrimitiveError.
  virtual Detection detect_object(const std::string& label) = 0;
  virtual world::Pose get_grasp_pose(const std::string& label, const Detection& bbox) = 0;
  virtual void pick_up_object(const world::Pose& pose, const std::string& arm) = 0;
  virtual void place_object(const world::Pose& pose, const std::string& arm) = 0;
  // The program line the next primitive is called from (1-based), told before each call:
  // what the 3D view's playback shows as the running line. Backends may ignore it.
  virtual void at_line(int /*line*/) {}
};

}  // namespace nesy::script
