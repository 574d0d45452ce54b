#pragma once

// 2D → 3D (README "Layout" core/perception): a detection's mask and the frame's depth become
// world points, the points an oriented box standing on the table plane, the box a place in
// the cell (which section, which block below). Everything here is geometry on what the
// camera saw; naming blocks is perceived_atoms.h's job.

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "perception/detection.h"
#include "perception/frame.h"
#include "world/cell.h"
#include "world/geometry.h"

namespace nesy::perception {

// The world point behind every pixel (CV_32FC3: x, y, z in metres), NaN where depth has
// no reading. Frames must pass check_frame(frame, true).
[[nodiscard]] cv::Mat world_points(const Frame& frame);

// The world points behind the mask's pixels that have a depth reading.
[[nodiscard]] std::vector<world::Vec3> mask_points(const Frame& frame, const cv::Mat& mask);

// A box from the points of its top face. Yaw from cv::minAreaRect of the points' x, y
// (folded into [−45°, 45°): a square face has no preferred side), footprint the rectangle's
// sides plus one pixel's width (pixel centres sit half a pixel inside the face's edge), top
// from the median height (robust to a stray edge pixel), centre = top − height / 2.
// `height` is the object's known height (a 5 cm block, the basket's 8 cm); 0 = a cube,
// as tall as its footprint is wide. nullopt for fewer than 5 points.
[[nodiscard]] std::optional<Box3d> box_from_top_face(const std::vector<world::Vec3>& points, double pixel_metres,
                                                     double height);
// The same from a mask on a frame with depth: mask_points, then box_from_top_face with the
// pixel size at the face's depth.
[[nodiscard]] std::optional<Box3d> lift_top_face(const Frame& frame, const cv::Mat& mask, double height);

// Yaw (radians, about world z) of a box's orientation quaternion.
[[nodiscard]] double yaw_of(const world::Pose& pose);
[[nodiscard]] world::Quaternion yaw_quaternion(double yaw);

// The table object (section or basket) under a point, by x, y: the nearest within half the
// section pitch, or nullopt.
struct TablePlace {
  std::string table_object;
  double distance = 0;  // metres in x, y from its place pose
};
[[nodiscard]] std::optional<TablePlace> table_place(const world::Cell& cell, const world::Vec3& point);
// The distance between neighbouring sections (0.225 m in the paper's cell).
[[nodiscard]] double section_pitch(const world::Cell& cell);

// What each box stands on, from heights alone: a box whose centre is one block size above
// another's (± a third of it) and within half a block of it in x, y stands on it; a box
// whose bottom is at the table (± a third of a block) stands on the table object under it.
// `fit` is 1 for textbook geometry and falls towards 0 as the offsets approach the limits;
// it feeds the atoms' confidence.
struct Support3d {
  enum class Kind { Table, Block, Unknown };
  Kind kind = Kind::Unknown;
  std::string table_object;  // Table: "t2", "basket"; else the table object of the column's base, if any
  int below = -1;            // Block: index of the box it stands on
  double fit = 0;            // 0…1
};
[[nodiscard]] std::vector<Support3d> infer_supports(const std::vector<Box3d>& boxes, const world::Cell& cell,
                                                    double block_size);

}  // namespace nesy::perception
