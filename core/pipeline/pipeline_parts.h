#pragma once

// The parts a pipeline is built from, described as plain values — which LLM backend, the
// simulator's seed and faults, the planner and its options, the replanning limits, the
// detector and camera, the executor and the arm controllers — and the one builder that
// turns them into a PipelineInput. The CLI (`nesyplan run`, `bench replan`) fills a
// PartsSpec from its flags, the operator window from its settings dialog; both build here,
// so the two cannot drift apart.
//
// No secret is ever part of a spec: it names the environment variable holding the API key.
// The HTTP backend reads the key from the environment when it sends a request; the builder
// only looks whether the variable is set (api_key_set), never copies its value.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "llm/backend_factory.h"
#include "llm/http_settings.h"
#include "perception/http_detector_settings.h"
#include "pipeline/pipeline.h"
#include "planner/planner_registry.h"
#include "world/cell.h"

namespace nesy::pipeline {

struct PartsSpec {
  // LLM (llm::backend_names())
  std::string llm = "sim";                              // sim | http | replay
  std::string base_url = llm::HttpSettings{}.base_url;  // http
  std::optional<std::string> model;                     // http, replay; nullopt: http's default, a replay's one model
  std::string api_key_env = llm::HttpSettings{}.api_key_env;  // http: the variable's NAME; "" sends no key
  std::string provider;                                       // http: llm::providers()'s id; "" the base URL's
  std::string reasoning_effort;                               // http: llm::reasoning_efforts(); "" sends none
  std::string image_detail = "auto";                          // http: llm::image_details()
  bool stream = true;                // http and sim: replies stream into the window as they arrive
  std::string cassette;              // replay: the cassette file
  std::uint64_t seed = 1;            // sim: the fault injection's seed (and the camera noise's)
  std::string sim_faults = "paper";  // sim: fault_profile_names()
  double repair_probability = 0.4;   // sim: chance a fix removes the fault
  std::string record;                // append every exchange to this cassette; "" none
  // Replanning policy
  session::ReplanLimits replanning;
  bool closed_loop = true;  // look at the cell after every primitive while executing
  // Planner (planner::planners())
  std::string planner = "astar";
  planner::PlannerOptions planner_options{{"heuristic", "lmcut"}};
  double planner_time_limit = 60;  // seconds per planner run
  // Perception (detector_names())
  std::string detector = "colour";
  std::string detector_url = perception::HttpDetectorSettings{}.url;  // http
  std::string camera = "1280x720";                                    // the simulated camera, WxH
  // Execution (executor_names())
  std::string executor = "sim";
  // ur: the arm's controller, host[:script_port[:rtde_port]]; "" takes the scene file's
  // (world::Arm::controller, see add_scene_controllers).
  std::string left_controller;
  std::string right_controller;
  friend bool operator==(const PartsSpec&, const PartsSpec&) = default;
};

// The names a spec's choices take, in the order the settings dialog lists them.
[[nodiscard]] const std::vector<std::string>& fault_profile_names();  // "paper", "none"
[[nodiscard]] const std::vector<std::string>& detector_names();       // "colour", "http"
[[nodiscard]] const std::vector<std::string>& executor_names();       // "sim", "ur"

// What went wrong and where: `field` names the PartsSpec member ("camera", "llm",
// "left_controller", "planner_options", ...), `message` says what, without the field.
struct PartsError {
  std::string field;
  std::string message;
  [[nodiscard]] bool ok() const { return field.empty(); }
  [[nodiscard]] std::string located() const { return field + ": " + message; }  // "camera: '12x' is not WxH …"
};

// Malformed values, every one found (the settings dialog flags each field; the builder
// refuses the first). Files are not looked at here.
[[nodiscard]] std::vector<PartsError> check_parts_spec(const PartsSpec& spec);
// Well-formed choices a run cannot use yet: the HTTP detector (the pipeline perceives with
// the colour detector). The dialog warns of them; the builder refuses them.
[[nodiscard]] std::vector<PartsError> unsupported_parts(const PartsSpec& spec);

// A controller's address: "host", "host:script_port" or "host:script_port:rtde_port". The
// host is a host name, a dotted IPv4 address or a bracketed IPv6 one ("[fe80::1]:30002");
// a name that looks numeric ("10.0.0.x") must be an IPv4 address (world::controller_host_problem).
// Ports are in 1…65535; one not given is the UR default.
inline constexpr int kScriptPort = world::ArmController::kScriptPort;  // 30002, the secondary client interface
inline constexpr int kRtdePort = world::ArmController::kRtdePort;      // 30004, RTDE
struct ControllerAddress {
  std::string host;  // without the brackets
  int script_port = kScriptPort;
  int rtde_port = kRtdePort;
  friend bool operator==(const ControllerAddress&, const ControllerAddress&) = default;
};
[[nodiscard]] std::optional<ControllerAddress> parse_controller_address(std::string_view text);
// Why `text` is not an address, "" when it is one: "the RTDE port '70000' is not in 1…65535".
[[nodiscard]] std::string controller_address_problem(std::string_view text);

// The camera's "WxH", 64x36 … 8192x8192.
[[nodiscard]] bool parse_camera_size(const std::string& text, int& width, int& height);

struct BuiltParts {
  // llm, robot, recorded and settings are set; the scene, the goal and the observer are the
  // caller's, and so is recorded.execute.
  PipelineInput input;
  llm::BackendSpec backend;  // to build another backend like this one (the benchmark, per problem)
  bool api_key_set = false;  // http: the key's variable is set and not empty
  PartsError error;          // when not ok(), input and backend are unset
  [[nodiscard]] bool ok() const { return error.ok(); }
};

// Checks the spec, makes the backend (reading a replay's cassette, opening a recording),
// loads the shipped robot model. Never throws.
[[nodiscard]] BuiltParts build_pipeline_parts(const PartsSpec& spec);

// The settings beat the scene: build_pipeline_parts puts into PipelineSettings::ur_cell only
// the arms whose address the spec gives; the pipeline fills the others from its scene.
// Each arm of `cell` without an endpoint in `ur` takes the scene's (world::Arm::controller), when it has one;
// every arm, also one the settings gave, takes the scene's gripper snippets its endpoint lacks.
void add_scene_controllers(PipelineSettings::UrCell& ur, const world::Cell& cell);
// The arms of `cell`, in its order, that have no endpoint in `ur`: a dispatch cannot reach them.
[[nodiscard]] std::vector<std::string> arms_without_controller(const PipelineSettings::UrCell& ur,
                                                               const world::Cell& cell);

// Whether the environment variable `name` is set and not empty; its value is not kept.
[[nodiscard]] bool environment_has(const std::string& name);

}  // namespace nesy::pipeline
