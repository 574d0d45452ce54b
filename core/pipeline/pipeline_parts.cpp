#include "pipeline/pipeline_parts.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "llm/fault.h"
#include "llm/simulated_backend.h"
#include "robot/robot_model.h"

namespace nesy::pipeline {
namespace {

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? (i + 1 == names.size() ? " or " : ", ") : "") + names[i];
  return out;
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

// RFC 1123 labels: letters, digits and inner hyphens, 1…63 each, 253 in all.
bool host_name(std::string_view host) {
  if (host.empty() || host.size() > 253) return false;
  const auto labels = split(host, '.');
  for (std::string_view l : labels) {
    if (l.empty() || l.size() > 63 || l.front() == '-' || l.back() == '-') return false;
    if (!std::all_of(l.begin(), l.end(), [](unsigned char c) { return std::isalnum(c) != 0 || c == '-'; }))
      return false;
  }
  // "10.0.0.x", "192.168.1": meant as an address, so it must be one. A real name has a
  // non-numeric top label and at most one numeric label ("3.cell.local" is fine).
  const auto numeric = std::count_if(labels.begin(), labels.end(), [](std::string_view l) { return all_digits(l); });
  if (all_digits(labels.back()) || numeric > 1) return ipv4(host);
  return true;
}

bool ipv6(std::string_view host) {
  return host.find(':') != std::string_view::npos && host.size() <= 45 &&
         std::all_of(host.begin(), host.end(),
                     [](unsigned char c) { return std::isxdigit(c) != 0 || c == ':' || c == '.'; });
}

bool http_url(const std::string& url) {
  const auto scheme_end = url.find("://");
  if (scheme_end == std::string::npos) return false;
  const std::string scheme = url.substr(0, scheme_end);
  return (scheme == "http" || scheme == "https") && url.size() > scheme_end + 3;
}

// "astar-lmcut", as sessions have recorded the planner since issue 8.
std::string planner_label(const PartsSpec& s) {
  const planner::PlannerInfo* info = planner::find_planner(s.planner);
  if (info == nullptr) return s.planner;
  const char* detail = info->option("heuristic") != nullptr ? "heuristic" : info->option("alias") ? "alias" : nullptr;
  if (detail == nullptr) return s.planner;
  const auto given = s.planner_options.find(detail);
  const std::string value = given != s.planner_options.end() ? given->second : info->option(detail)->default_value;
  return value.empty() ? s.planner : s.planner + "-" + value;
}

void check_controller(std::vector<PartsError>& errors, const char* field, const std::string& address) {
  if (address.empty()) {
    errors.push_back({field, "no controller address (host:port)"});
  } else if (!parse_controller_address(address)) {
    errors.push_back({field, "'" + address + "' is not host:port (e.g. 192.168.1.10:30002)"});
  }
}

}  // namespace

const std::vector<std::string>& fault_profile_names() {
  static const std::vector<std::string> names = {"paper", "none"};
  return names;
}

const std::vector<std::string>& detector_names() {
  static const std::vector<std::string> names = {"colour", "http"};
  return names;
}

const std::vector<std::string>& executor_names() {
  static const std::vector<std::string> names = {"sim", "ur"};
  return names;
}

bool parse_camera_size(const std::string& text, int& width, int& height) {
  char tail = 0;
  return std::sscanf(text.c_str(), "%dx%d%c", &width, &height, &tail) == 2 && width >= 64 && height >= 36 &&
         width <= 8192 && height <= 8192;
}

std::optional<ControllerAddress> parse_controller_address(std::string_view text) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string_view::npos) return std::nullopt;
  std::string_view host = text.substr(0, colon);
  const std::string_view port = text.substr(colon + 1);
  if (!all_digits(port) || port.size() > 5) return std::nullopt;
  const int number = std::atoi(std::string(port).c_str());
  if (number < 1 || number > 65535) return std::nullopt;
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
    if (!ipv6(host)) return std::nullopt;
  } else if (!host_name(host)) {
    return std::nullopt;
  }
  return ControllerAddress{std::string(host), number};
}

std::vector<PartsError> check_parts_spec(const PartsSpec& s) {
  std::vector<PartsError> errors;
  // The camera first: the CLI has always reported it before the backend.
  int width = 0, height = 0;
  if (!parse_camera_size(s.camera, width, height))
    errors.push_back({"camera", "'" + s.camera + "' is not WxH (e.g. 1280x720)"});
  if (!listed(llm::backend_names(), s.llm)) {
    errors.push_back({"llm", "unknown backend '" + s.llm + "' (http, replay:FILE or sim)"});
  } else if (s.llm == "http") {
    if (!http_url(s.base_url)) errors.push_back({"base_url", "'" + s.base_url + "' is not an http:// or https:// URL"});
    if (s.api_key_env.find('=') != std::string::npos)
      errors.push_back({"api_key_env", "'" + s.api_key_env + "' cannot name an environment variable"});
  } else if (s.llm == "replay") {
    if (s.cassette.empty()) errors.push_back({"cassette", "no cassette to replay (replay:FILE)"});
    if (!s.record.empty()) errors.push_back({"record", "recording a replay would record the recording"});
  } else if (s.llm == llm::kSimulatedBackend) {
    if (!listed(fault_profile_names(), s.sim_faults))
      errors.push_back(
          {"sim_faults", "unknown fault profile '" + s.sim_faults + "' (" + quoted_list(fault_profile_names()) + ")"});
    if (!(s.repair_probability >= 0 && s.repair_probability <= 1))
      errors.push_back({"repair_probability", "must be in [0, 1]"});
  }
  if (s.max_replans < 0 || s.max_replans > 100) errors.push_back({"max_replans", "must be in 0…100"});

  if (const planner::PlannerInfo* info = planner::find_planner(s.planner); info == nullptr) {
    errors.push_back(
        {"planner", "unknown planner '" + s.planner + "' (" + quoted_list(planner::planner_names()) + ")"});
  } else {
    for (const auto& [key, value] : s.planner_options) {
      const planner::PlannerOption* o = info->option(key);
      if (o == nullptr) {
        errors.push_back({"planner_options", "planner '" + s.planner + "' has no option '" + key + "'"});
      } else if (!o->choices.empty() && !listed(o->choices, value)) {
        errors.push_back({"planner_options", "option '" + key + "' of planner '" + s.planner + "' cannot be '" + value +
                                                 "' (" + quoted_list(o->choices) + ")"});
      }
    }
  }

  if (!listed(detector_names(), s.detector)) {
    errors.push_back({"detector", "unknown detector '" + s.detector + "' (" + quoted_list(detector_names()) + ")"});
  } else if (s.detector == "http" && !http_url(s.detector_url)) {
    errors.push_back({"detector_url", "'" + s.detector_url + "' is not an http:// or https:// URL"});
  }

  if (!listed(executor_names(), s.executor)) {
    errors.push_back({"executor", "unknown executor '" + s.executor + "' (" + quoted_list(executor_names()) + ")"});
  } else if (s.executor == "ur") {  // the addresses matter to the UR executor only
    check_controller(errors, "left_controller", s.left_controller);
    check_controller(errors, "right_controller", s.right_controller);
  }
  return errors;
}

std::vector<PartsError> unsupported_parts(const PartsSpec& s) {
  std::vector<PartsError> out;
  if (s.detector == "http")
    out.push_back(
        {"detector", "runs cannot use the HTTP detector yet: the pipeline perceives with the colour detector"});
  return out;
}

bool environment_has(const std::string& name) {
  if (name.empty()) return false;
  const char* value = std::getenv(name.c_str());
  return value != nullptr && *value != '\0';
}

BuiltParts build_pipeline_parts(const PartsSpec& s) {
  BuiltParts parts;
  if (const auto errors = check_parts_spec(s); !errors.empty()) {
    parts.error = errors.front();
    return parts;
  }
  if (const auto unsupported = unsupported_parts(s); !unsupported.empty()) {
    parts.error = unsupported.front();
    return parts;
  }
  int width = 0, height = 0;
  (void)parse_camera_size(s.camera, width, height);  // checked above

  llm::BackendSpec& b = parts.backend;
  b.backend = s.llm == "replay" ? "replay:" + s.cassette : s.llm;
  b.http.base_url = s.base_url;
  if (s.model) b.http.model = *s.model;
  b.model_given = s.model.has_value();
  b.http.api_key_env = s.api_key_env;
  b.sim.seed = s.seed;
  b.sim.repair_probability = s.repair_probability;
  if (s.sim_faults == "none") b.sim.rates = llm::FaultRates();
  b.record = s.record;
  llm::MadeBackend made = llm::make_backend(b);
  if (!made.backend) {
    // A replay's errors are the cassette's; a recording's, the recording's.
    parts.error = {!s.record.empty() && s.llm != "replay" ? "record"
                   : s.llm == "replay"                    ? "cassette"
                                                          : "llm",
                   made.error};
    parts.backend = {};
    return parts;
  }
  PipelineInput& in = parts.input;
  in.llm = std::move(made.backend);
  try {
    in.robot = std::make_shared<const robot::RobotModel>(robot::load_robot_model(robot::default_robot_model_path()));
  } catch (const std::exception& e) {
    parts.error = {"robot", e.what()};
    parts.input = {};
    parts.backend = {};
    return parts;
  }
  parts.api_key_set = s.llm == "http" && environment_has(s.api_key_env);

  PipelineSettings& p = in.settings;
  p.max_replans = s.max_replans;
  p.fallback_translator = s.fallback_translator;
  p.closed_loop = s.closed_loop;
  p.planner = s.planner;
  p.planner_options = s.planner_options;
  p.planner_time_limit = s.planner_time_limit;
  p.camera.width = width;
  p.camera.height = height;
  p.camera.seed = s.seed;
  if (s.executor == "ur") {
    // The address's port is the script interface's; RTDE is at the controller's fixed port.
    PipelineSettings::UrCell cell;
    for (const auto& [arm, address] :
         {std::pair{"left", &s.left_controller}, std::pair{"right", &s.right_controller}}) {
      const ControllerAddress a = *parse_controller_address(*address);  // checked above
      cell.arms[arm] = exec::UrEndpoint{a.host, a.port, kRtdePort};
    }
    p.ur_cell = std::move(cell);
  }

  session::Settings& r = in.recorded;
  r.llm_backend = b.backend;
  r.llm_model = made.model;
  if (s.llm == "http") {
    r.llm_base_url = s.base_url;
    r.llm_api_key_env = s.api_key_env;  // the variable's name, never its value
  }
  r.llm_seed = s.seed;
  r.max_replans = s.max_replans;
  r.fallback_translator = s.fallback_translator;
  r.planner = planner_label(s);
  r.detector = s.detector;
  return parts;
}

}  // namespace nesy::pipeline
