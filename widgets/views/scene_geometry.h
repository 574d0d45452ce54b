#pragma once

#include <Eigen/Geometry>
#include <QColor>
#include <QString>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "robot/robot_model.h"
#include "world/world.h"

namespace nesy::widgets {

// The world-space content of one frame of the 3D view: flat faces (triangles and quads) with
// their colour, text painted flat on faces (section names, block letters), polylines (floor
// grid, section outlines, trajectories) and billboard labels. triangle_renderer.h draws it.

// How a layer is drawn (see TriangleRenderer): Ground first, then the table (legs before the
// slab while the eye is above its top), then what is painted on the table top, then
// everything standing on the table depth-sorted, then overlays on top of it all.
enum class SceneLayer : std::uint8_t { Ground, Table, TableTop, Above, Overlay };

// What a face belongs to, for tests and for picking the part an operator points at.
struct SceneOwner {
  enum class Kind : std::uint8_t { Floor, Table, Basket, Camera, ArmBase, ArmLink, Tool, Block };
  Kind kind = Kind::Floor;
  int arm = -1;      // model arm index for ArmBase, ArmLink, Tool
  int link = -1;     // ArmLink: 0..5
  std::string name;  // URDF link ("left_shoulder_link", "left_tool"), block id, "table", ...
};

struct SceneFace {
  std::array<Eigen::Vector3f, 4> v;  // counter-clockwise seen from the front
  Eigen::Vector3f normal;            // unit, the side the face is seen from
  QRgb colour = 0;                   // unlit
  std::uint16_t owner = 0;           // index into SceneFrame::owners
  std::uint8_t count = 3;            // 3 or 4 corners
  SceneLayer layer = SceneLayer::Above;
  bool outline = false;  // drawn with a darker edge (block and table edges), else seamless
};

// Text painted on a flat quad: corners bottom-left, bottom-right, top-right, top-left as the
// text reads. Drawn right after the face it lies on, when that face is seen from the front.
struct SceneDecal {
  std::array<Eigen::Vector3f, 4> corners;
  Eigen::Vector3f normal;
  QString text;
  QRgb ink = 0;
  std::uint16_t owner = 0;
  SceneLayer layer = SceneLayer::Above;
  bool bold = true;
};

struct ScenePolyline {
  std::vector<Eigen::Vector3f> points;
  QColor colour;
  float width = 1;  // pixels
  bool dashed = false;
  SceneLayer layer = SceneLayer::Overlay;
  // Floor grid: each stretch fades out with its distance from fadeCentre (0 = no fade).
  float fadeRadius = 0;
  Eigen::Vector3f fadeCentre = Eigen::Vector3f::Zero();
};

struct SceneLabel {
  enum class Kind : std::uint8_t { Arm, Object, Marker };
  Eigen::Vector3f at;
  QString text;
  Kind kind = Kind::Object;
};

struct SceneFrame {
  std::vector<SceneOwner> owners;
  std::vector<SceneFace> faces;
  std::vector<SceneDecal> decals;
  std::vector<ScenePolyline> lines;
  std::vector<SceneLabel> labels;
  std::vector<Eigen::Isometry3d> tcp;  // per model arm: where the frame put its tool centre point

  [[nodiscard]] std::size_t facesOf(SceneOwner::Kind kind, int arm = -1) const;
  [[nodiscard]] int ownerIndex(const std::string& name) const;  // -1 when absent
};

// A block where the frame shows it (its pose comes from the world, a gripper or playback).
struct PlacedBlock {
  const world::Block* block = nullptr;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre
};

// Builds frames: the robot model's visual shapes are tessellated once per part and kept in the
// part's frame; a frame only poses them by forward kinematics (ArmModel::chain_frames) and
// adds the blocks. The cell's fixed parts (floor, table, sections, basket, camera) are built
// once per cell.
class SceneGeometry {
 public:
  SceneGeometry();
  ~SceneGeometry();

  void setRobotModel(std::shared_ptr<const robot::RobotModel> model);
  [[nodiscard]] const std::shared_ptr<const robot::RobotModel>& robotModel() const { return model_; }
  // The fixed parts and the arm mounts (the cell's arm base for a model arm of that name, as
  // robot::CollisionWorld does; the URDF mount otherwise).
  void setCell(const world::Cell& cell);
  [[nodiscard]] const world::Cell& cell() const { return cell_; }

  [[nodiscard]] int armCount() const;
  [[nodiscard]] int armIndex(const std::string& name) const;  // -1 when the model has none
  [[nodiscard]] std::string armName(int arm) const;
  [[nodiscard]] const Eigen::Isometry3d& mount(int arm) const { return mounts_.at(arm); }
  // World pose of the arm's tool centre point at q (mount · chain · flange → TCP).
  [[nodiscard]] Eigen::Isometry3d tcpPose(int arm, const robot::Joints& q) const;
  // A ready pose for an arm with nothing else to say where it is: the tool pointing down
  // 0.45 m above a point 0.25 m outward of its base (where the executor parks it).
  [[nodiscard]] robot::Joints restJoints(int arm) const;

  // joints: one per model arm (missing ones stay at restJoints).
  [[nodiscard]] SceneFrame build(const std::vector<robot::Joints>& joints, const std::vector<PlacedBlock>& blocks,
                                 std::vector<ScenePolyline> overlays = {}) const;

  // The centre and radius of the cell (table, basket, arm reach) for the home view.
  [[nodiscard]] Eigen::Vector3d cellCentre() const;
  [[nodiscard]] double cellRadius() const;

  // Blocks where the world has them; a held block hangs at its arm's tool centre point.
  [[nodiscard]] std::vector<PlacedBlock> placeBlocks(const world::World& world,
                                                     const std::vector<robot::Joints>& joints) const;

 private:
  struct Part;
  void buildArmParts();
  void buildCellFaces();

  std::shared_ptr<const robot::RobotModel> model_;
  world::Cell cell_;
  std::vector<Eigen::Isometry3d> mounts_;
  std::vector<std::vector<Part>> arms_;  // per arm: base, links 0..5, tool
  SceneFrame cellFrame_;                 // floor, table, sections, basket, camera
  Eigen::AlignedBox3d tableBox_;
};

// The colour a block's colour word is drawn in (the simulated camera's table).
[[nodiscard]] QColor blockColour(const std::string& word);

}  // namespace nesy::widgets
