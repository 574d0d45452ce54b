#pragma once

// The robot model's reading of URDF text (robot/robot_model.cpp builds on it). urdfdom
// reports problems only through console_bridge's log, without lines, so the text is first
// checked for well-formed XML with TinyXML (which urdfdom itself uses), which also gives
// every <link> and <joint> its line for later messages.

#include <urdf_model/model.h>
#include <map>
#include <memory>
#include <string>
#include <string_view>

namespace nesy::robot::detail {

struct XmlLocation {
  int line = 0;  // 1-based; 0 = unknown
  int column = 0;
};

struct UrdfSource {
  std::string file;  // as named in messages
  std::shared_ptr<urdf::ModelInterface> model;
  std::map<std::string, XmlLocation, std::less<>> links;
  std::map<std::string, XmlLocation, std::less<>> joints;

  // "FILE:LINE:COL" for a link or joint, just "FILE" where its line is unknown.
  std::string where_link(std::string_view name) const;
  std::string where_joint(std::string_view name) const;
};

// Throws RobotModelError "FILE[:LINE:COL]: message" for empty text, XML that is not
// well-formed, a root element other than <robot>, or a URDF urdfdom rejects.
UrdfSource read_urdf(std::string_view text, const std::string& file);

std::string where(const std::string& file, XmlLocation at);

}  // namespace nesy::robot::detail
