#include "robot/urdf_source.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <mutex>
#include <vector>

#include "robot/robot_model_error.h"

namespace nesy::robot::detail {
namespace {

// Collects urdfdom's console_bridge messages instead of printing them: they become the
// error's text. console_bridge's handler is process-wide, so one parse at a time swaps it.
class LogCollector : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/, int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

std::mutex& log_mutex() {
  static std::mutex m;
  return m;
}

class ScopedLogCapture {
 public:
  explicit ScopedLogCapture(LogCollector& c) : lock_(log_mutex()) { console_bridge::useOutputHandler(&c); }
  ~ScopedLogCapture() { console_bridge::restorePreviousOutputHandler(); }
  ScopedLogCapture(const ScopedLogCapture&) = delete;
  ScopedLogCapture& operator=(const ScopedLogCapture&) = delete;

 private:
  std::lock_guard<std::mutex> lock_;
};

bool blank(std::string_view text) {
  return text.find_first_not_of(" \t\r\n") == std::string_view::npos;
}

XmlLocation location(const TiXmlNode& node) {
  return {node.Row(), node.Column()};
}

void index_elements(const TiXmlElement& robot, UrdfSource& out) {
  for (const TiXmlElement* e = robot.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const char* name = e->Attribute("name");
    if (name == nullptr) continue;
    if (e->ValueStr() == "link") out.links.emplace(name, location(*e));
    if (e->ValueStr() == "joint") out.joints.emplace(name, location(*e));
  }
}

// urdfdom names the element in brackets ("... for Link [left_base_link]"): its line, if any.
std::string locate_urdfdom_error(const UrdfSource& source, const std::string& message) {
  for (std::size_t open = message.find('['); open != std::string::npos; open = message.find('[', open + 1)) {
    const std::size_t close = message.find(']', open);
    if (close == std::string::npos) break;
    const std::string name = message.substr(open + 1, close - open - 1);
    if (auto it = source.links.find(name); it != source.links.end()) return where(source.file, it->second);
    if (auto it = source.joints.find(name); it != source.joints.end()) return where(source.file, it->second);
  }
  return source.file;
}

}  // namespace

std::string where(const std::string& file, XmlLocation at) {
  if (at.line <= 0) return file;
  return file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
}

std::string UrdfSource::where_link(std::string_view name) const {
  const auto it = links.find(name);
  return it == links.end() ? file : where(file, it->second);
}

std::string UrdfSource::where_joint(std::string_view name) const {
  const auto it = joints.find(name);
  return it == joints.end() ? file : where(file, it->second);
}

UrdfSource read_urdf(std::string_view text, const std::string& file) {
  if (blank(text)) throw RobotModelError(file + ": empty file (expected a <robot> element)");
  const std::string xml(text);  // TinyXML and urdfdom read NUL-terminated text

  TiXmlDocument doc;
  doc.Parse(xml.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error())
    throw RobotModelError(where(file, {doc.ErrorRow(), doc.ErrorCol()}) + ": XML error: " + doc.ErrorDesc());
  const TiXmlElement* root = doc.RootElement();
  if (root == nullptr) throw RobotModelError(file + ": no XML element (expected <robot>)");
  if (root->ValueStr() != "robot")
    throw RobotModelError(where(file, location(*root)) + ": expected the root element <robot>, found <" +
                          root->ValueStr() + ">");

  UrdfSource source;
  source.file = file;
  index_elements(*root, source);

  LogCollector collector;
  try {
    const ScopedLogCapture capture(collector);
    source.model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    collector.errors.emplace_back(e.what());
    source.model.reset();
  }
  if (source.model == nullptr) {
    std::string why;
    for (const std::string& e : collector.errors) why += (why.empty() ? "" : "; ") + e;
    if (why.empty()) why = "rejected by urdfdom";
    std::replace(why.begin(), why.end(), '\n', ' ');  // one line per error
    const std::string at = collector.errors.empty() ? file : locate_urdfdom_error(source, collector.errors.front());
    throw RobotModelError(at + ": URDF error: " + why);
  }
  return source;
}

}  // namespace nesy::robot::detail
