#pragma once

// The workspace box the safety gate re-checks every waypoint against before anything is
// sent to a real arm (issue 10): where the tool centre point may be, in the world frame. The
// planner already kept the motions collision-free in its model of the cell; this is the
// independent, coarse check that a corrupted or mis-modelled trajectory cannot send the arm
// far off the table.

#include "exec/dispatch_steps.h"
#include "robot/robot_model.h"
#include "world/cell.h"
#include "world/geometry.h"

namespace nesy::exec {

struct WorkspaceBox {
  world::Vec3 min;
  world::Vec3 max;
  [[nodiscard]] bool contains(const world::Vec3& p) const;
};

// Around everything on the table (sections, basket, arm bases) with `margin` on each side,
// from the table top up to `height` above it.
[[nodiscard]] WorkspaceBox cell_workspace(const world::Cell& cell, double margin = 0.30, double height = 1.20);

// The gate's check: the arm's tool centre point at q (forward kinematics of `model`, which
// must outlive the check, on the arm's base where `cell` puts it — as the motion planner
// does — else the model's mount) inside `box`; the reason when not, or for an arm the
// model lacks.
[[nodiscard]] WorkspaceCheck workspace_check(const robot::RobotModel& model, const world::Cell& cell,
                                             const WorkspaceBox& box);

}  // namespace nesy::exec
