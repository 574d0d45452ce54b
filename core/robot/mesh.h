#pragma once

// Triangle meshes of the robot's visual geometry, read with assimp (OBJ, STL, DAE, ...).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "robot/robot_model_error.h"

namespace nesy::robot {

// One indexed triangle list: vertices and normals pair up by index (normals are unit).
struct Mesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// Every mesh of the file in one list, node transforms applied. Throws RobotModelError
// "FILE: <reason>" if the file is missing, unreadable or has no triangles.
Mesh load_mesh(const std::filesystem::path& file);

namespace detail {
// As load_mesh, but the error's message is the bare reason ("file not found"), so the
// robot model can put the URDF element in front of it.
Mesh read_mesh(const std::filesystem::path& file);
}  // namespace detail

}  // namespace nesy::robot
