#pragma once

// Why a motion could not be planned, with docs/pipeline.md's failure codes; the message names
// what blocked ("the left arm's goal is in collision: left_tcp_link touches block 'red'").

#include <string>

namespace nesy::robot {

inline constexpr const char* kMotionIk = "motion.ik";                // no joint configuration reaches the pose
inline constexpr const char* kMotionCollision = "motion.collision";  // every configuration that reaches it collides
inline constexpr const char* kMotionTimeout = "motion.timeout";      // no collision-free path found in time

struct MotionFailure {
  std::string code;
  std::string message;
};

}  // namespace nesy::robot
