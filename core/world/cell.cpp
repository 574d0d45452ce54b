#include "world/cell.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace nesy::world {

namespace {

// The paper's tool orientation over a section (gripper pointing down), in (x, y, z, w).
constexpr Quaternion kPlaceOrientation{0.5, -0.5, -0.5, -0.5};
// Section pitch: t1 → t2 in the paper is 0.225 m; rows use the same pitch.
constexpr double kPitch = 0.225;
constexpr double kBackRowX = -0.40;
constexpr double kFirstColumnY = -0.30;
constexpr double kBlockCentreZ = 0.79;  // the paper's z: table surface 0.765 + half a 5 cm block

// Positions are computed from the pitch; rounding to the micrometre keeps them readable in
// scene files (-0.525, not -0.5249999999999999).
double metres(double v) {
  return std::round(v * 1e6) / 1e6;
}

Vec3 at(double x, double y, double z) {
  return {metres(x), metres(y), metres(z)};
}

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

std::vector<std::string_view> split(std::string_view s, char by) {
  std::vector<std::string_view> parts;
  std::size_t from = 0;
  for (std::size_t at = s.find(by); at != std::string_view::npos; at = s.find(by, from)) {
    parts.push_back(s.substr(from, at - from));
    from = at + 1;
  }
  parts.push_back(s.substr(from));
  return parts;
}

bool ipv4(std::string_view host) {
  const auto parts = split(host, '.');
  if (parts.size() != 4) return false;
  return std::all_of(parts.begin(), parts.end(), [](std::string_view p) {
    return all_digits(p) && p.size() <= 3 && std::atoi(std::string(p).c_str()) <= 255;
  });
}

// Hex groups and colons (an IPv4 tail allowed), at most 45 characters: the form, not every
// rule of RFC 4291; a wrong one fails to connect with the system's own message.
bool ipv6(std::string_view host) {
  return host.size() <= 45 && std::all_of(host.begin(), host.end(), [](unsigned char c) {
           return std::isxdigit(c) != 0 || c == ':' || c == '.';
         });
}

// "line 2 has a control character (0x0d): …" — named by its code, since it does not print.
std::string control_character_problem(const std::string& where, unsigned char c) {
  static constexpr char kHex[] = "0123456789abcdef";
  const std::string code = {'0', 'x', kHex[c >> 4], kHex[c & 0xf]};
  return where + " has a control character (" + code + "): only newlines and tabs may be in a snippet";
}

}  // namespace

std::string controller_host_problem(std::string_view host) {
  const std::string quoted = "'" + std::string(host) + "'";
  if (host.empty()) return "no host";
  if (host.front() == '[') return quoted + " is bracketed: give the address itself (fe80::1)";
  if (host.find(':') != std::string_view::npos) return ipv6(host) ? std::string() : quoted + " is not an IPv6 address";
  if (host.size() > 253) return quoted + " is longer than a host name may be (253 characters)";
  const auto labels = split(host, '.');
  for (std::string_view l : labels) {
    // RFC 1123 labels: letters, digits and inner hyphens, 1…63 each.
    if (l.empty() || l.size() > 63 || l.front() == '-' || l.back() == '-' ||
        !std::all_of(l.begin(), l.end(), [](unsigned char c) { return std::isalnum(c) != 0 || c == '-'; }))
      return quoted + " is not a host name (letters, digits and inner hyphens, in labels joined by dots)";
  }
  // "10.0.0.x", "192.168.1": meant as an address, so it must be one. A real name has a
  // non-numeric top label and at most one numeric label ("3.cell.local" is fine).
  const auto numeric = std::count_if(labels.begin(), labels.end(), [](std::string_view l) { return all_digits(l); });
  if ((all_digits(labels.back()) || numeric > 1) && !ipv4(host)) return quoted + " is not an IPv4 address";
  return {};
}

std::string gripper_snippet_problem(std::string_view snippet) {
  if (snippet.empty()) return "an empty snippet: give the URScript statements the gripper runs";
  if (snippet.find_first_not_of(" \t\n") == std::string_view::npos)
    return "a snippet of blanks only: give the URScript statements the gripper runs";
  const auto lines = split(snippet, '\n');
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const std::string_view line = lines[n];
    const std::string where = "line " + std::to_string(n + 1);
    for (unsigned char c : line) {
      if ((c < 0x20 && c != '\t') || c == 0x7f) return control_character_problem(where, c);
    }
    // The first word: a block keyword there would close the program early or open a
    // block the program's own `end` closes.
    const std::size_t from = std::min(line.find_first_not_of(" \t"), line.size());
    std::size_t to = from;
    while (to < line.size() && (std::isalnum(static_cast<unsigned char>(line[to])) != 0 || line[to] == '_')) ++to;
    const std::string_view word = line.substr(from, to - from);
    for (std::string_view keyword : {"def", "end", "sec", "thread"}) {
      if (word == keyword)
        return where + " starts with '" + std::string(keyword) +
               "': a snippet is statements inside the gripper program, not a def, end, sec or thread";
    }
  }
  return {};
}

const TableSection* Cell::section(std::string_view id) const {
  const auto it = std::find_if(sections.begin(), sections.end(), [&](const TableSection& s) { return s.id == id; });
  return it == sections.end() ? nullptr : &*it;
}

const Arm* Cell::arm(std::string_view id) const {
  const auto it = std::find_if(arms.begin(), arms.end(), [&](const Arm& a) { return a.id == id; });
  return it == arms.end() ? nullptr : &*it;
}

bool Cell::is_table_object(std::string_view id) const {
  return section(id) != nullptr || id == basket.id;
}

std::vector<std::string> Cell::table_objects() const {
  std::vector<std::string> out;
  out.reserve(sections.size() + 1);
  for (const TableSection& s : sections) out.push_back(s.id);
  out.push_back(basket.id);
  return out;
}

const Pose* Cell::place_pose(std::string_view table_object) const {
  if (const TableSection* s = section(table_object)) return &s->pose;
  if (table_object == basket.id) return &basket.pose;
  return nullptr;
}

Cell default_cell() {
  Cell cell;
  cell.table_height = 0.765;
  const char* const labels[2][3] = {{"back left", "back centre", "back right"},
                                    {"front left", "front centre", "front right"}};
  for (int row = 0; row < 2; ++row) {
    for (int column = 0; column < 3; ++column) {
      TableSection s;
      s.id = "t" + std::to_string(row * 3 + column + 1);
      s.label = labels[row][column];
      s.pose.position = at(kBackRowX - row * kPitch, kFirstColumnY - column * kPitch, kBlockCentreZ);
      s.pose.orientation = kPlaceOrientation;
      cell.sections.push_back(std::move(s));
    }
  }
  // The basket continues the front row to the right, one pitch beyond t6.
  cell.basket.pose.position = at(kBackRowX - kPitch, kFirstColumnY - 3 * kPitch, kBlockCentreZ);
  cell.basket.pose.orientation = kPlaceOrientation;
  // The arms stand on the table's centre line, 0.70 m either side of the middle column:
  // each reaches its own two columns and the middle one (the hand-over column).
  const double centre_x = kBackRowX - kPitch / 2;
  const double middle_y = kFirstColumnY - kPitch;
  // No controller: where the controllers listen is the site's, not the layout's.
  cell.arms.push_back(Arm{"left", kArmUrdf, Pose{at(centre_x, middle_y + 0.70, cell.table_height), {}}, std::nullopt});
  cell.arms.push_back(Arm{"right", kArmUrdf, Pose{at(centre_x, middle_y - 0.70, cell.table_height), {}}, std::nullopt});
  // A RealSense D455 1 m above the table centre looking straight down (optical z = world -z:
  // a half turn about x).
  cell.camera.model = "Intel RealSense D455";
  cell.camera.pose = Pose{at(centre_x, middle_y, cell.table_height + 1.0), {1, 0, 0, 0}};
  return cell;
}

}  // namespace nesy::world
