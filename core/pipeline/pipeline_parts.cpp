#include "pipeline/pipeline_parts.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "llm/fault.h"
#include "llm/provider.h"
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

// An empty address is no error: the arm takes its controller from the scene file, and a
// dispatch names the arms that have none (arms_without_controller).
void check_controller(std::vector<PartsError>& errors, const char* field, const std::string& address) {
  if (address.empty()) return;
  if (const std::string problem = controller_address_problem(address); !problem.empty())
    errors.push_back({field, "'" + address + "' is not a controller address: " + problem +
                                 " (host, host:script_port or host:script_port:rtde_port, e.g. "
                                 "192.168.1.10:30002:30004)"});
}

// A port as the address gives it: digits only, 1…65535. "" or the reason.
std::string port_problem(std::string_view text, const char* which) {
  if (text.empty()) return std::string("the ") + which + " port is empty";
  if (!all_digits(text)) return std::string("the ") + which + " port '" + std::string(text) + "' is not a number";
  const int number = text.size() > 5 ? 0 : std::atoi(std::string(text).c_str());  // "0000070000" too
  if (number < 1 || number > 65535)
    return std::string("the ") + which + " port '" + std::string(text) + "' is not in 1…65535";
  return {};
}

// The one parser behind parse_controller_address and controller_address_problem.
std::optional<ControllerAddress> parse_address(std::string_view text, std::string& problem) {
  if (text.empty()) {
    problem = "no address";
    return std::nullopt;
  }
  ControllerAddress address;
  std::string_view ports;  // ":script[:rtde]" or ""
  if (text.front() == '[') {
    const std::size_t close = text.find(']');
    if (close == std::string_view::npos) {
      problem = "the IPv6 address has no closing ']'";
      return std::nullopt;
    }
    const std::string_view host = text.substr(1, close - 1);
    ports = text.substr(close + 1);
    if (!ports.empty() && ports.front() != ':') {
      problem = "expected ':' after the ']'";
      return std::nullopt;
    }
    if (host.find(':') == std::string_view::npos) {
      problem = "'" + std::string(host) + "' in brackets is not an IPv6 address";
      return std::nullopt;
    }
    address.host = std::string(host);
  } else {
    const std::size_t colon = text.find(':');
    if (std::count(text.begin(), text.end(), ':') > 2 || text.find("::") != std::string_view::npos) {
      problem = "an IPv6 address goes in brackets ([fe80::1]:30002)";
      return std::nullopt;
    }
    address.host = std::string(text.substr(0, colon));
    ports = colon == std::string_view::npos ? std::string_view() : text.substr(colon);
  }
  if (problem = world::controller_host_problem(address.host); !problem.empty()) return std::nullopt;
  if (!ports.empty()) {  // ":script" or ":script:rtde"
    const std::string_view rest = ports.substr(1);
    const std::size_t colon = rest.find(':');
    const std::string_view script = rest.substr(0, colon);
    if (problem = port_problem(script, "script"); !problem.empty()) return std::nullopt;
    address.script_port = std::atoi(std::string(script).c_str());
    if (colon != std::string_view::npos) {
      const std::string_view rtde = rest.substr(colon + 1);
      if (rtde.find(':') != std::string_view::npos) {
        problem = "more than two ports";
        return std::nullopt;
      }
      if (problem = port_problem(rtde, "RTDE"); !problem.empty()) return std::nullopt;
      address.rtde_port = std::atoi(std::string(rtde).c_str());
    }
  }
  return address;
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
  std::string problem;
  return parse_address(text, problem);
}

std::string controller_address_problem(std::string_view text) {
  std::string problem;
  (void)parse_address(text, problem);
  return problem;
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
    if (!s.provider.empty() && llm::find_provider(s.provider) == nullptr)
      errors.push_back({"provider", "unknown provider '" + s.provider + "' (" + llm::provider_ids() + ")"});
    if (!s.reasoning_effort.empty() && !listed(llm::reasoning_efforts(), s.reasoning_effort))
      errors.push_back({"reasoning_effort", "unknown reasoning effort '" + s.reasoning_effort + "' (" +
                                                quoted_list(llm::reasoning_efforts()) + ")"});
    if (!listed(llm::image_details(), s.image_detail))
      errors.push_back({"image_detail",
                        "unknown image detail '" + s.image_detail + "' (" + quoted_list(llm::image_details()) + ")"});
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
  if (s.replanning.max_replans < 0 || s.replanning.max_replans > 100)
    errors.push_back({"max_replans", "must be in 0…100"});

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

void add_scene_controllers(PipelineSettings::UrCell& ur, const world::Cell& cell) {
  for (const world::Arm& arm : cell.arms) {
    if (!arm.controller) continue;
    const world::ArmController& c = *arm.controller;
    if (const auto it = ur.arms.find(arm.id); it != ur.arms.end()) {
      // The settings give only an address: the gripper is the cell's hardware, so the
      // scene's snippets still apply to an arm the settings moved.
      if (!it->second.gripper_open) it->second.gripper_open = c.gripper_open;
      if (!it->second.gripper_close) it->second.gripper_close = c.gripper_close;
      continue;
    }
    ur.arms[arm.id] = exec::UrEndpoint{c.host, c.script_port, c.rtde_port, c.gripper_open, c.gripper_close};
  }
}

std::vector<std::string> arms_without_controller(const PipelineSettings::UrCell& ur, const world::Cell& cell) {
  std::vector<std::string> out;
  for (const world::Arm& arm : cell.arms) {
    if (!ur.arms.contains(arm.id)) out.push_back(arm.id);
  }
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
  b.http.provider = s.provider;
  b.http.reasoning_effort = s.reasoning_effort;
  b.http.image_detail = s.image_detail;
  b.http.stream = s.stream;
  b.sim.stream = s.stream;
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
  p.replanning = s.replanning;
  p.closed_loop = s.closed_loop;
  p.planner = s.planner;
  p.planner_options = s.planner_options;
  p.planner_time_limit = s.planner_time_limit;
  p.camera.width = width;
  p.camera.height = height;
  p.camera.seed = s.seed;
  if (s.executor == "ur") {
    // Only the arms the settings give an address for: the pipeline fills the others from its
    // scene (add_scene_controllers), so the settings beat the scene.
    PipelineSettings::UrCell cell;
    for (const auto& [arm, address] :
         {std::pair{"left", &s.left_controller}, std::pair{"right", &s.right_controller}}) {
      if (address->empty()) continue;
      const ControllerAddress a = *parse_controller_address(*address);  // checked above
      cell.arms[arm] = exec::UrEndpoint{a.host, a.script_port, a.rtde_port};
    }
    p.ur_cell = std::move(cell);
  }

  session::Settings& r = in.recorded;
  r.llm_backend = b.backend;
  r.llm_model = made.model;
  if (s.llm == "http") {
    r.llm_base_url = s.base_url;
    r.llm_api_key_env = s.api_key_env;  // the variable's name, never its value
    r.llm_provider = s.provider;
    r.llm_reasoning_effort = s.reasoning_effort;
  }
  r.llm_stream = s.stream;
  r.llm_seed = s.seed;
  r.replanning = s.replanning;
  r.planner = planner_label(s);
  r.detector = s.detector;
  return parts;
}

}  // namespace nesy::pipeline
