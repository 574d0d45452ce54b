#include "exec/cell_view.h"

#include "robot/pose_conversion.h"

namespace nesy::exec {

namespace {

const cv::Scalar kLinkColour{205, 200, 195};  // UR grey-blue, BGR
const cv::Scalar kGripperColour{50, 48, 45};  // dark gripper

void add_part(perception::RenderRequest& out, const robot::PartModel& part, const Eigen::Isometry3d& frame,
              const cv::Scalar& colour) {
  for (const robot::Shape& s : part.collision) {
    perception::RenderShape r;
    r.pose = robot::to_pose(frame * s.origin);
    r.bgr = colour;
    switch (s.kind) {
      case robot::ShapeKind::Box:
        r.kind = perception::RenderShape::Kind::Box;
        r.size = {s.size.x(), s.size.y(), s.size.z()};
        break;
      case robot::ShapeKind::Cylinder:
        r.kind = perception::RenderShape::Kind::Cylinder;
        r.size = {2 * s.size.x(), 2 * s.size.x(), s.size.y()};
        break;
      case robot::ShapeKind::Sphere:
        r.kind = perception::RenderShape::Kind::Box;
        r.size = {2 * s.size.x(), 2 * s.size.x(), 2 * s.size.x()};
        break;
      case robot::ShapeKind::Mesh:
        continue;  // collision meshes are not drawn (the shipped model has none)
    }
    out.shapes.push_back(r);
  }
}

}  // namespace

perception::RenderRequest robot_render_request(const robot::CollisionWorld& world) {
  perception::RenderRequest out;
  for (int arm = 0; arm < world.arm_count(); ++arm) {
    const robot::ArmModel& model = world.arm_model(arm);
    const robot::Joints& q = world.joints(arm);
    // chain_frames is in the base frame: [0] base, [1..6] links, [7] flange.
    const std::array<Eigen::Isometry3d, 8> chain = model.chain_frames(q);
    const Eigen::Isometry3d& mount = world.mount(arm);
    add_part(out, model.base, mount * chain[0], kLinkColour);
    for (std::size_t i = 0; i < 6; ++i) add_part(out, model.links[i], mount * chain[i + 1], kLinkColour);
    for (const robot::PartModel& part : model.tool) add_part(out, part, mount * chain[7], kGripperColour);
    if (!world.attached(arm).empty()) {
      out.held[world.attached(arm)] = robot::to_pose(world.tcp_pose(arm) * world.attached_transform(arm));
    }
  }
  return out;
}

}  // namespace nesy::exec
