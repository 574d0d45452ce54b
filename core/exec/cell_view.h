#pragma once

// What the simulated camera should show of the robot: the arms' links and grippers where
// the collision world has them, and the blocks they hold. core/perception renders plain
// shapes and knows nothing of robots; this is the one place the two meet.

#include "perception/sim_camera.h"
#include "robot/collision_world.h"

namespace nesy::exec {

// Every collision primitive of every arm (boxes and cylinders; spheres as boxes), posed at
// the arms' current joints, and each held block's pose (for RenderRequest::held).
[[nodiscard]] perception::RenderRequest robot_render_request(const robot::CollisionWorld& world);

}  // namespace nesy::exec
