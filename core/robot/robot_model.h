#pragma once

// The robot model read from a URDF (urdfdom) with its meshes (assimp): the arms as UR
// kinematic chains with their link geometry, the gripper fixed to each flange, and anything
// else fixed to the world. The file defines the arms: their DH lengths, mounts and limits are
// read back from it and checked to be UR-shaped (docs/robot.md "Robot model").

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "robot/mesh.h"
#include "robot/robot_model_error.h"
#include "robot/ur_kinematics.h"

namespace nesy::robot {

enum class ShapeKind { Box, Cylinder, Sphere, Mesh };

struct Shape {
  ShapeKind kind = ShapeKind::Box;
  // Box: full extents x, y, z; Cylinder: (radius, length along z, 0); Sphere: (radius, 0, 0);
  // Mesh: the URDF's scale.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the frame of the part it belongs to
  std::shared_ptr<const Mesh> mesh;                          // Mesh only; shared by every use of one file
  std::string mesh_file;                                     // Mesh only: the path as resolved
  std::array<float, 4> rgba{0.7f, 0.7f, 0.7f, 1.f};          // visual colour
};

// One URDF link's geometry, in the part's frame (see where it is used).
struct PartModel {
  std::string link;
  std::vector<Shape> collision;
  std::vector<Shape> visual;
};

struct ArmModel {
  std::string name;  // "left" / "right": the links' and joints' common prefix without '_'
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();  // world → base link (= UR's DH base frame)
  UrDh dh{};                                                // read back from the joint origins
  JointLimits limits{};
  Joints max_velocity{};  // rad/s
  Joints max_effort{};    // N·m
  std::array<std::string, 6> joint_names;
  PartModel base;                  // in the base link frame (= DH frame 0)
  std::array<PartModel, 6> links;  // links[i] in URDF frame L_{i+1} = link_frames(q)[i] * Rz(q[i])
  // Flange link, gripper palm and fingers, TCP: every link fixed below the flange, each with
  // its shapes in the FLANGE frame (the fixed joints composed).
  std::vector<PartModel> tool;
  Eigen::Isometry3d flange_to_tcp = Eigen::Isometry3d::Identity();

  // The URDF chain itself: joint_origins[i] = <origin> of joint i+1 (frame L_i → joint
  // frame, L_0 = base), flange_origin = L_6 → flange. Rotations about z follow each origin.
  std::array<Eigen::Isometry3d, 6> joint_origins;
  Eigen::Isometry3d flange_origin = Eigen::Isometry3d::Identity();

  // Base-frame poses along the URDF chain: [0] the base link, [i] link L_i (i = 1..6),
  // [7] the flange. Where a part's shapes are for drawing or collision at configuration q.
  std::array<Eigen::Isometry3d, 8> chain_frames(const Joints& q) const;
};

struct RobotModel {
  std::filesystem::path source;
  std::vector<ArmModel> arms;
  std::vector<PartModel> fixed;  // links fixed to the world outside any arm, shapes in the world frame

  const ArmModel* arm(std::string_view name) const;
};

// Throws RobotModelError: file missing or empty, XML not well-formed (with line:col), URDF
// rejected by urdfdom, a mesh missing or unreadable, no arm, an arm that is not UR-shaped.
RobotModel load_robot_model(const std::filesystem::path& urdf);
// As load_robot_model on text already read; meshes resolve relative to source's directory.
RobotModel parse_robot_model(std::string_view urdf_text, const std::filesystem::path& source);

// resources/robot/dual_ur5e.urdf, found like every resource (about/resource_path.h).
std::filesystem::path default_robot_model_path();

}  // namespace nesy::robot
