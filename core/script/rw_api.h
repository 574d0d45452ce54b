#pragma once

// The `rw` module of robot programs, the paper's primitives:
//   rw.detect_object(label) -> BBox
//   rw.get_grasp_pose(label, bbox) -> pose
//   rw.pick_up_object(pose, arm=None)
//   rw.place_object(pose, arm=None)
// A pose is a list of seven numbers [x, y, z, qx, qy, qz, qw] (indexable, assignable,
// copyable: the paper's `pose[2] += 0.08`), and the table-section poses t1 … t6 and
// `basket` are predefined from the scene's cell as such lists.

#include <string>
#include <utility>
#include <vector>

#include "script/interpreter.h"
#include "script/robot_backend.h"
#include "world/cell.h"

namespace nesy::script {

// Defines `rw` bound to `backend` (which must outlive the run) and the cell's poses.
void bind_rw(Interpreter& interp, RobotBackend& backend, const world::Cell& cell);

// The primitives and their signatures, for the static check.
[[nodiscard]] std::vector<std::pair<std::string, Signature>> rw_primitives();
// The names bind_rw defines: "rw", the section ids, the basket's id.
[[nodiscard]] std::vector<std::string> predefined_names(const world::Cell& cell);

// [x, y, z, qx, qy, qz, qw] ⇄ world::Pose.
[[nodiscard]] std::vector<double> pose_numbers(const world::Pose& pose);

}  // namespace nesy::script
