#pragma once

#include <stdexcept>

namespace nesy::robot {

// Every failure to load the robot model or one of its meshes: a one-line message that names
// the file, the line where known, and the element ("FILE:LINE:COL: joint 'x': ...").
class RobotModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace nesy::robot
