#pragma once

// The fixed parts of the tabletop cell (README "Layout" core/world): the table with its six
// sections t1…t6, the basket, two arms and the top-down camera. Blocks and where they
// stand are the world state (world/world.h). The layout is in docs/decisions.md.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "world/geometry.h"

namespace nesy::world {

// A place on the table a block can stand on. `pose` is the paper's: the tool pose that
// places a 5 cm block there (position = the block's centre, orientation = the gripper's).
struct TableSection {
  std::string id;     // "t1" … "t6": the PDDL object name
  std::string label;  // how an operator says it: "front right"
  Pose pose;
  friend bool operator==(const TableSection&, const TableSection&) = default;
};

// The basket is a PDDL `table` object too: a block put into it stands on its floor.
struct Basket {
  std::string id = "basket";
  Pose pose;                    // like a section's: where a 5 cm block in it has its centre
  Vec3 size{0.16, 0.16, 0.08};  // outer size, metres
  friend bool operator==(const Basket&, const Basket&) = default;
};

// Where an arm's UR controller listens: its host and the two interfaces a dispatch uses,
// and the URScript its gripper runs when that is not the dispatcher's default (Robotiq 3F
// rq_open() / rq_close()). A scene file may name it; the operator's settings, when they
// give an address, win (pipeline::add_scene_controllers, docs/dispatch.md "Where the
// controllers are").
struct ArmController {
  static constexpr int kScriptPort = 30002;  // the secondary client interface: URScript in
  static constexpr int kRtdePort = 30004;    // Real-Time Data Exchange: the state out
  std::string host;                          // a host name, IPv4 or IPv6 address (no brackets)
  int script_port = kScriptPort;
  int rtde_port = kRtdePort;
  // Statements pasted into the gripper programs (exec::gripper_program), each checked by
  // gripper_snippet_problem; nullopt: the dispatcher's. The initialisers let {host, ports}
  // aggregates leave them out.
  std::optional<std::string> gripper_open = std::nullopt;
  std::optional<std::string> gripper_close = std::nullopt;
  friend bool operator==(const ArmController&, const ArmController&) = default;
};

// The robot model every arm is (core/robot loads it: robot::default_robot_urdf), relative to
// resources/. A scene file names it and may name no other (docs/world.md).
inline constexpr const char* kArmUrdf = "robot/dual_ur5e.urdf";

struct Arm {
  std::string id;    // "left", "right": the name the robot program uses
  std::string urdf;  // relative to resources/: kArmUrdf
  Pose base;
  std::optional<ArmController> controller;  // nullopt: the scene does not say (the default cell)
  friend bool operator==(const Arm&, const Arm&) = default;
};

// Pinhole intrinsics of the colour stream, in pixels.
struct CameraIntrinsics {
  int width = 1280;
  int height = 720;
  double fx = 640;
  double fy = 640;
  double cx = 640;
  double cy = 360;
  friend bool operator==(const CameraIntrinsics&, const CameraIntrinsics&) = default;
};

struct Camera {
  std::string id = "camera";
  std::string model;  // "Intel RealSense D455"
  CameraIntrinsics intrinsics;
  Pose pose;  // optical frame: z along the viewing direction
  friend bool operator==(const Camera&, const Camera&) = default;
};

struct Cell {
  double table_height = 0.765;  // the table surface, metres above the world origin
  std::vector<TableSection> sections;
  Basket basket;
  std::vector<Arm> arms;
  Camera camera;
  friend bool operator==(const Cell&, const Cell&) = default;

  [[nodiscard]] const TableSection* section(std::string_view id) const;
  [[nodiscard]] const Arm* arm(std::string_view id) const;
  // Sections and the basket: the objects of PDDL type `table`.
  [[nodiscard]] bool is_table_object(std::string_view id) const;
  [[nodiscard]] std::vector<std::string> table_objects() const;  // t1 … t6, then the basket
  // The pose where a 5 cm block standing on the section or in the basket has its centre.
  [[nodiscard]] const Pose* place_pose(std::string_view table_object) const;
};

// What is wrong with `host` as a controller's host, "" when nothing: it is a host name
// (RFC 1123 labels), a dotted IPv4 address or an IPv6 address (written without brackets).
// A name that looks numeric ("10.0.0.x") must be an IPv4 address. The scene file and the
// settings' addresses (pipeline::parse_controller_address) share this one grammar.
[[nodiscard]] std::string controller_host_problem(std::string_view host);

// What is wrong with `snippet` as a gripper snippet, "" when nothing. A snippet is URScript
// the UR driver pastes, line by line, into a `def … end` program, and it comes from a file,
// so it must not break the program around it: not empty or blank, no control character but
// newline and tab, no line whose first word is def, end, sec or thread. The scene file and
// exec::gripper_program share this one check.
[[nodiscard]] std::string gripper_snippet_problem(std::string_view snippet);

// The paper's cell in a 2×3 layout (docs/decisions.md): t1 t2 t3 the back row at
// x = -0.40, t4 t5 t6 the front row at x = -0.625, left to right as the operator sees it
// (y = -0.30, -0.525, -0.75); the basket right of t6; the arms left and right of the table.
[[nodiscard]] Cell default_cell();

}  // namespace nesy::world
