#include "session/session_file.h"

#include <absl/strings/escaping.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <utility>

#include "platform/atomic_write.h"
#include "world/json_reader.h"

namespace nesy::session {

using world::detail::JsonError;
using world::detail::JsonNode;
using Json = nlohmann::json;                 // reading: what JsonNode walks
using OrderedJson = nlohmann::ordered_json;  // writing: keeps the documented key order

namespace {

// Deeper than any session (the embedded scene's poses are the deepest, at 6). A bound
// because nlohmann's dump and destruction recurse: a hostile "[[[[…" file must not
// overflow the stack.
constexpr int kMaxDepth = 64;
struct TooDeep {};

// Messages are one line for a status bar, and short: nlohmann quotes the last token it
// read, which in a truncated file can be megabytes of base64.
std::string one_line(std::string s) {
  constexpr std::size_t kMaxLength = 400;
  if (s.size() > kMaxLength) {
    std::size_t cut = kMaxLength;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 sequence
    s = s.substr(0, cut) + "…";
  }
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  }
  return s;
}

std::string type_name(const Json& j) {
  return j.is_number() ? "number" : j.type_name();
}

// ---- reading (JsonNode has strings and numbers; the rest is here) ----

bool read_bool(const JsonNode& n) {
  if (!n.value().is_boolean()) n.fail("expected true or false, found " + type_name(n.value()));
  return n.value().get<bool>();
}

std::uint64_t read_uint64(const JsonNode& n) {
  // Seeds use all 64 bits: not through a double.
  if (!n.value().is_number_unsigned())
    n.fail("expected a whole number from 0 to 18446744073709551615, found " +
           (n.value().is_number() ? n.value().dump() : type_name(n.value())));
  return n.value().get<std::uint64_t>();
}

std::string read_base64(const JsonNode& n) {
  std::string bytes;
  if (!absl::Base64Unescape(n.string(), &bytes)) n.fail("not valid base64");
  return bytes;
}

// parse_scene's message is "FILE: PATH: message"; with FILE empty, PATH is re-rooted under
// `at`, the member that holds the scene: {"/scene/objects/2/on", "unknown support 'gren'"}.
std::pair<std::string, std::string> in_scene(const std::string& at, const std::string& scene_error) {
  std::string rest = scene_error.starts_with(": ") ? scene_error.substr(2) : scene_error;
  if (rest.starts_with("/: ")) return {at, rest.substr(3)};
  const std::size_t colon = rest.find(": ");
  if (rest.starts_with("/") && colon != std::string::npos) return {at + rest.substr(0, colon), rest.substr(colon + 2)};
  return {at, rest};
}

world::Scene read_scene(const JsonNode& n) {
  if (!n.value().is_object()) n.fail("expected a scene object, found " + type_name(n.value()));
  // One scene reader for scene files and sessions: every check it makes applies here.
  world::SceneLoad load = world::parse_scene(n.value().dump(), "");
  if (!load.ok()) {
    auto [path, message] = in_scene(n.path(), load.error);
    throw JsonError(path, message);
  }
  return std::move(*load.scene);
}

Diagnostic read_diagnostic(const JsonNode& n) {
  n.only({"severity", "code", "line", "column", "end_line", "end_column", "message", "hint"});
  return Diagnostic{n.at("severity").one_of({"error", "warning", "note"}),
                    n.at("code").string(),
                    n.at("line").integer(),
                    n.at("column").integer(),
                    n.at("end_line").integer(),
                    n.at("end_column").integer(),
                    n.at("message").string(),
                    n.at("hint").string()};
}

Attempt read_attempt(const JsonNode& n) {
  n.only({"number",
          "stage",
          "round",
          "prompt",
          "feedback",
          "reply",
          "artifact",
          "diagnostics",
          "failure",
          "failure_message",
          "cancelled",
          "started_at",
          "seconds",
          "llm_seconds",
          "prompt_tokens",
          "completion_tokens",
          "reasoning_tokens",
          "tokens_reported",
          "reasoning",
          "streamed",
          "first_token_seconds",
          "model",
          "backend",
          "simulated",
          "injected_fault",
          "edited_by_operator"});
  Attempt a;
  a.number = n.at("number").count();
  a.stage = *parse_stage(n.at("stage").one_of({"perceive", "describe", "formulate", "check", "plan", "translate",
                                               "check-code", "dry-run", "approve", "dispatch"}));
  a.round = n.at("round").count();
  a.prompt = n.at("prompt").string();
  a.feedback = n.at("feedback").string();
  a.reply = n.at("reply").string();
  a.artifact = n.at("artifact").string();
  for (const JsonNode& d : n.at("diagnostics").items()) a.diagnostics.push_back(read_diagnostic(d));
  a.failure = n.at("failure").string();
  a.failure_message = n.at("failure_message").string();
  a.cancelled = read_bool(n.at("cancelled"));
  a.started_at = n.at("started_at").number();
  a.seconds = n.at("seconds").number();
  a.llm_seconds = n.at("llm_seconds").number();
  a.prompt_tokens = n.at("prompt_tokens").count();
  a.completion_tokens = n.at("completion_tokens").count();
  a.reasoning_tokens = n.at("reasoning_tokens").count();
  a.tokens_reported = read_bool(n.at("tokens_reported"));
  a.reasoning = n.at("reasoning").string();
  a.streamed = read_bool(n.at("streamed"));
  a.first_token_seconds = n.at("first_token_seconds").number();
  a.model = n.at("model").string();
  a.backend = n.at("backend").string();
  a.simulated = read_bool(n.at("simulated"));
  a.injected_fault = n.at("injected_fault").string();
  a.edited_by_operator = read_bool(n.at("edited_by_operator"));
  return a;
}

Settings read_settings(const JsonNode& n) {
  // A key such as "llm_api_key" is refused here like any unknown key: none can be loaded.
  n.only({"llm_backend", "llm_model", "llm_base_url", "llm_api_key_env", "llm_provider", "llm_reasoning_effort",
          "llm_stream", "llm_seed", "max_replans", "fallback_translator", "planner", "detector", "execute"});
  Settings s;
  s.llm_backend = n.at("llm_backend").string();
  s.llm_model = n.at("llm_model").string();
  s.llm_base_url = n.at("llm_base_url").string();
  s.llm_api_key_env = n.at("llm_api_key_env").string();
  s.llm_provider = n.at("llm_provider").string();
  s.llm_reasoning_effort = n.at("llm_reasoning_effort").string();
  s.llm_stream = read_bool(n.at("llm_stream"));
  s.llm_seed = read_uint64(n.at("llm_seed"));
  s.replanning.max_replans = n.at("max_replans").count();
  s.replanning.fallback_translator = read_bool(n.at("fallback_translator"));
  s.planner = n.at("planner").string();
  s.detector = n.at("detector").string();
  s.execute = n.at("execute").string();
  return s;
}

Approval read_approval(const JsonNode& n) {
  n.only({"by", "at", "artifact_hash", "summary", "valid"});
  return Approval{n.at("by").string(), n.at("at").number(), n.at("artifact_hash").string(), n.at("summary").string(),
                  read_bool(n.at("valid"))};
}

LogEntry read_log_entry(const JsonNode& n) {
  n.only({"time", "kind", "arm", "text"});
  return LogEntry{n.at("time").number(), n.at("kind").string(), n.at("arm").string(), n.at("text").string()};
}

DetectionRecord read_detection(const JsonNode& n) {
  n.only({"label", "colour", "letter", "score", "box", "box3d"});
  DetectionRecord d;
  d.label = n.at("label").string();
  d.colour = n.at("colour").string();
  d.letter = n.at("letter").string();
  d.score = n.at("score").number();
  const std::vector<double> box = n.at("box").numbers(4);
  std::copy(box.begin(), box.end(), d.box.begin());
  if (const JsonNode b3 = n.at("box3d"); !b3.value().is_null()) {
    b3.only({"position", "orientation", "size"});
    const std::vector<double> p = b3.at("position").numbers(3), q = b3.at("orientation").numbers(4),
                              size = b3.at("size").numbers(3);
    d.box3d_pose = world::Pose{{p[0], p[1], p[2]}, {q[0], q[1], q[2], q[3]}};
    d.box3d_size = {size[0], size[1], size[2]};
  }
  return d;
}

Session read_session(const JsonNode& root) {
  root.only({"format", "version", "scene", "frame_png", "edited_detections", "description", "goal", "settings",
             "attempts", "problem", "plan", "program", "approvals", "log", "outcome", "failure", "final_world",
             "goal_reached"});
  Session s;
  if (const JsonNode scene = root.at("scene"); !scene.value().is_null()) s.scene = read_scene(scene);
  s.frame_png = read_base64(root.at("frame_png"));
  if (const JsonNode edited = root.at("edited_detections"); !edited.value().is_null()) {
    s.edited_detections.emplace();
    for (const JsonNode& d : edited.items()) s.edited_detections->push_back(read_detection(d));
  }
  s.description = root.at("description").string();
  s.goal = root.at("goal").string();
  s.settings = read_settings(root.at("settings"));
  for (const JsonNode& a : root.at("attempts").items()) s.attempts.push_back(read_attempt(a));
  s.problem = root.at("problem").string();
  s.plan = root.at("plan").string();
  s.program = root.at("program").string();
  for (const JsonNode& a : root.at("approvals").items()) s.approvals.push_back(read_approval(a));
  for (const JsonNode& e : root.at("log").items()) s.log.push_back(read_log_entry(e));
  s.outcome = root.at("outcome").one_of({"", "success", "failure", "cancelled"});
  s.failure = root.at("failure").string();
  const JsonNode final_world = root.at("final_world");
  if (!final_world.value().is_null()) {
    world::Scene scene = read_scene(final_world);
    // Only the world is kept: tasks here would be dropped without a word.
    if (!scene.tasks.empty()) final_world.at("tasks").fail("the final world is a world only; expected no tasks");
    s.final_world = std::move(scene.world);
  }
  s.goal_reached = read_bool(root.at("goal_reached"));
  return s;
}

// ---- migration: one step per version, on the JSON before it is decoded ----
// Each step produces exactly the next version's shape, written out literally: it must not
// follow the current writer, which a later version will change.

// v1, the draft written by development builds before the pipeline landed: one "tokens"
// count per attempt, and a top-level "approved" boolean instead of the approvals list.
void migrate_v1_to_v2(Json& doc) {
  const JsonNode root(doc, "");
  const std::vector<JsonNode> attempts = root.at("attempts").items();
  for (std::size_t i = 0; i < attempts.size(); ++i) {
    const JsonNode& a = attempts[i];
    if (a.find("prompt_tokens") || a.find("completion_tokens"))
      a.fail("a version 1 attempt has 'tokens', not 'prompt_tokens' and 'completion_tokens'");
    const int tokens = a.at("tokens").integer();
    Json& attempt = doc["attempts"][i];
    attempt.erase("tokens");
    attempt["prompt_tokens"] = tokens;  // v1 did not split the count
    attempt["completion_tokens"] = 0;
  }
  if (const auto approvals = root.find("approvals"))
    approvals->fail("a version 1 session has 'approved', not 'approvals'");
  const bool approved = read_bool(root.at("approved"));
  doc.erase("approved");
  doc["approvals"] = Json::array();
  if (approved)
    doc["approvals"].push_back(
        Json{{"by", "operator (migrated)"}, {"at", 0}, {"artifact_hash", ""}, {"summary", ""}, {"valid", true}});
}

// v2 → v3: the operator's detection edits are kept (none in a v2 file: perception's own).
void migrate_v2_to_v3(Json& doc) {
  const JsonNode root(doc, "");
  if (const auto edited = root.find("edited_detections"))
    edited->fail("a version 2 session has no 'edited_detections'");
  doc["edited_detections"] = nullptr;
}

// v3 → v4: streamed replies, reasoning and the provider's settings (a v3 reply came whole,
// with its usage, from a backend without these settings).
void migrate_v3_to_v4(Json& doc) {
  const JsonNode root(doc, "");
  const std::vector<JsonNode> attempts = root.at("attempts").items();
  for (std::size_t i = 0; i < attempts.size(); ++i) {
    if (const auto streamed = attempts[i].find("streamed")) streamed->fail("a version 3 attempt has no 'streamed'");
    Json& attempt = doc["attempts"][i];
    attempt["reasoning_tokens"] = 0;
    attempt["tokens_reported"] = true;
    attempt["reasoning"] = "";
    attempt["streamed"] = false;
    attempt["first_token_seconds"] = 0;
  }
  Json& settings = doc["settings"];
  if (settings.is_object()) {
    settings["llm_provider"] = "";
    settings["llm_reasoning_effort"] = "";
    settings["llm_stream"] = false;
  }
}

using Migration = void (*)(Json&);
// kMigrations[v - kOldestSessionVersion] turns a version v document into version v + 1.
constexpr std::array<Migration, kSessionVersion - kOldestSessionVersion> kMigrations{migrate_v1_to_v2, migrate_v2_to_v3,
                                                                                     migrate_v3_to_v4};

std::string versions_read() {
  return "this build reads versions " + std::to_string(kOldestSessionVersion) + " to " +
         std::to_string(kSessionVersion);
}

// Fills `load` or its error; JsonError (and nothing else expected) escapes.
void decode(std::string_view text, const std::string& file, SessionLoad& load) {
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    load.error = file + ": the file is empty";
    return;
  }
  Json doc;
  try {
    doc = Json::parse(text, [](int depth, Json::parse_event_t, Json&) {
      if (depth > kMaxDepth) throw TooDeep{};
      return true;
    });
  } catch (const Json::exception& e) {
    // A syntax error (nlohmann names the line and column; a truncated file ends up here) or
    // a number too large for a double: located, never an abort.
    load.error = file + ": " + world::detail::json_read_error(text, e);
    return;
  } catch (const TooDeep&) {
    load.error = file + ": not a NeSyPlan session (nested more than " + std::to_string(kMaxDepth) + " levels deep)";
    return;
  }
  if (!doc.is_object()) {
    load.error = file + ": not a NeSyPlan session (a JSON " + type_name(doc) + ", not an object)";
    return;
  }
  const JsonNode root(doc, "");
  const auto format = root.find("format");
  if (!format) {
    load.error = file + ": not a NeSyPlan session (no 'format' field)";
    return;
  }
  if (const std::string f = format->string(); f != kSessionFormat) {
    load.error = file + ": not a NeSyPlan session (format '" + f + "')";
    return;
  }
  const JsonNode version = root.at("version");
  const int v = version.integer();
  load.version_read = v;
  if (v > kSessionVersion)
    version.fail("written by a newer NeSyPlan (version " + std::to_string(v) + "); " + versions_read());
  if (v < kOldestSessionVersion)
    version.fail("version " + std::to_string(v) + " is not a session version; " + versions_read());
  for (int from = v; from < kSessionVersion; ++from) kMigrations[from - kOldestSessionVersion](doc);
  load.session = read_session(JsonNode(doc, ""));
  load.migrated = v < kSessionVersion;
}

// The whole file; "" or an error line.
std::string read_whole_file(const std::string& path, std::string& text) {
  const auto fail = [&](const char* what) { return path + ": " + what + ": " + std::strerror(errno); };
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return fail("cannot open the session file");
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    return path + ": is a folder, not a session file";
  }
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      std::string error = fail("cannot read the session file");
      ::close(fd);
      return error;
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return {};
}

// ---- writing ----

double finite(double v) {
  return std::isfinite(v) ? v : 0.0;  // JSON has no NaN or infinity; written, they would not read back
}

OrderedJson scene_json(const world::Scene& scene) {
  return OrderedJson::parse(world::write_scene(scene));
}

world::Scene final_scene(const world::World& world) {
  return world::Scene{"final", "", world, {}};
}

// The one part of a session that can be written and then refused on reading: a scene
// that breaks the scene format's rules (a block on a support that does not exist). "" or
// "PATH: message".
std::string unloadable_scene(const Session& s) {
  const auto check = [](const std::string& at, const world::Scene& scene) -> std::string {
    const world::SceneLoad load = world::parse_scene(world::write_scene(scene), "");
    if (load.ok()) return {};
    const auto [path, message] = in_scene(at, load.error);
    return path + ": " + message;
  };
  if (!(s.scene == world::Scene{})) {
    if (std::string error = check("/scene", s.scene); !error.empty()) return error;
  }
  return s.final_world ? check("/final_world", final_scene(*s.final_world)) : std::string();
}

OrderedJson write_diagnostic(const Diagnostic& d) {
  return OrderedJson{{"severity", d.severity}, {"code", d.code},         {"line", d.line},
                     {"column", d.column},     {"end_line", d.end_line}, {"end_column", d.end_column},
                     {"message", d.message},   {"hint", d.hint}};
}

OrderedJson write_attempt(const Attempt& a) {
  OrderedJson diagnostics = OrderedJson::array();
  for (const Diagnostic& d : a.diagnostics) diagnostics.push_back(write_diagnostic(d));
  OrderedJson j;
  j["number"] = a.number;
  j["stage"] = to_string(a.stage);
  j["round"] = a.round;
  j["prompt"] = a.prompt;
  j["feedback"] = a.feedback;
  j["reply"] = a.reply;
  j["artifact"] = a.artifact;
  j["diagnostics"] = std::move(diagnostics);
  j["failure"] = a.failure;
  j["failure_message"] = a.failure_message;
  j["cancelled"] = a.cancelled;
  j["started_at"] = finite(a.started_at);
  j["seconds"] = finite(a.seconds);
  j["llm_seconds"] = finite(a.llm_seconds);
  j["prompt_tokens"] = a.prompt_tokens;
  j["completion_tokens"] = a.completion_tokens;
  j["reasoning_tokens"] = a.reasoning_tokens;
  j["tokens_reported"] = a.tokens_reported;
  j["reasoning"] = a.reasoning;
  j["streamed"] = a.streamed;
  j["first_token_seconds"] = finite(a.first_token_seconds);
  j["model"] = a.model;
  j["backend"] = a.backend;
  j["simulated"] = a.simulated;
  j["injected_fault"] = a.injected_fault;
  j["edited_by_operator"] = a.edited_by_operator;
  return j;
}

OrderedJson write_settings(const Settings& s) {
  return OrderedJson{{"llm_backend", s.llm_backend},
                     {"llm_model", s.llm_model},
                     {"llm_base_url", s.llm_base_url},
                     {"llm_api_key_env", s.llm_api_key_env},  // the variable's name; its value never
                     {"llm_provider", s.llm_provider},
                     {"llm_reasoning_effort", s.llm_reasoning_effort},
                     {"llm_stream", s.llm_stream},
                     {"llm_seed", s.llm_seed},
                     {"max_replans", s.replanning.max_replans},
                     {"fallback_translator", s.replanning.fallback_translator},
                     {"planner", s.planner},
                     {"detector", s.detector},
                     {"execute", s.execute}};
}

}  // namespace

std::string write_session(const Session& s) {
  OrderedJson root;
  root["format"] = kSessionFormat;
  root["version"] = kSessionVersion;
  // A session not yet given a scene has the empty one, which no scene file can hold.
  root["scene"] = s.scene == world::Scene{} ? OrderedJson() : scene_json(s.scene);
  root["frame_png"] = absl::Base64Escape(s.frame_png);
  root["edited_detections"] = OrderedJson();
  if (s.edited_detections) {
    root["edited_detections"] = OrderedJson::array();
    for (const DetectionRecord& d : *s.edited_detections) {
      OrderedJson box3d;
      if (d.box3d_pose)
        box3d = OrderedJson{
            {"position",
             {finite(d.box3d_pose->position.x), finite(d.box3d_pose->position.y), finite(d.box3d_pose->position.z)}},
            {"orientation",
             {finite(d.box3d_pose->orientation.x), finite(d.box3d_pose->orientation.y),
              finite(d.box3d_pose->orientation.z), finite(d.box3d_pose->orientation.w)}},
            {"size", {finite(d.box3d_size.x), finite(d.box3d_size.y), finite(d.box3d_size.z)}}};
      root["edited_detections"].push_back(
          OrderedJson{{"label", d.label},
                      {"colour", d.colour},
                      {"letter", d.letter},
                      {"score", finite(d.score)},
                      {"box", {finite(d.box[0]), finite(d.box[1]), finite(d.box[2]), finite(d.box[3])}},
                      {"box3d", box3d}});
    }
  }
  root["description"] = s.description;
  root["goal"] = s.goal;
  root["settings"] = write_settings(s.settings);
  root["attempts"] = OrderedJson::array();
  for (const Attempt& a : s.attempts) root["attempts"].push_back(write_attempt(a));
  root["problem"] = s.problem;
  root["plan"] = s.plan;
  root["program"] = s.program;
  root["approvals"] = OrderedJson::array();
  for (const Approval& a : s.approvals)
    root["approvals"].push_back(OrderedJson{{"by", a.by},
                                            {"at", finite(a.at)},
                                            {"artifact_hash", a.artifact_hash},
                                            {"summary", a.summary},
                                            {"valid", a.valid}});
  root["log"] = OrderedJson::array();
  for (const LogEntry& e : s.log)
    root["log"].push_back(OrderedJson{{"time", finite(e.time)}, {"kind", e.kind}, {"arm", e.arm}, {"text", e.text}});
  root["outcome"] = s.outcome;
  root["failure"] = s.failure;
  root["final_world"] = s.final_world ? scene_json(final_scene(*s.final_world)) : OrderedJson();
  root["goal_reached"] = s.goal_reached;
  // An LLM reply cut inside a UTF-8 sequence must not make the session unsaveable.
  return root.dump(2, ' ', false, OrderedJson::error_handler_t::replace) + "\n";
}

SessionLoad parse_session(std::string_view text, const std::string& file) {
  SessionLoad load;
  try {
    decode(text, file, load);
  } catch (const JsonError& e) {
    load.session.reset();
    load.error = file + ": " + e.what();
  } catch (const std::exception& e) {  // out of memory, or a bug: still a message, not a crash
    load.session.reset();
    load.error = file + ": cannot read the session: " + e.what();
  }
  load.error = one_line(std::move(load.error));
  if (!load.ok()) load.migrated = false;
  return load;
}

SessionLoad load_session(const std::string& path) {
  std::string text;
  try {
    if (std::string error = read_whole_file(path, text); !error.empty()) {
      SessionLoad load;
      load.error = one_line(std::move(error));
      return load;
    }
  } catch (const std::exception& e) {
    SessionLoad load;
    load.error = one_line(path + ": cannot read the session: " + e.what());
    return load;
  }
  return parse_session(text, path);
}

std::string save_session(const Session& session, const std::string& path) {
  std::string text;
  try {
    // A file that would not load back loses the operator's work as surely as no file: say
    // so now, while the session is still in memory, and keep the previous file.
    if (const std::string error = unloadable_scene(session); !error.empty())
      return one_line(path + ": not saved, it would not load back: " + error);
    text = write_session(session);
  } catch (const std::exception& e) {  // write_scene is strict about UTF-8 in scene names
    return one_line(path + ": cannot write the session: " + e.what());
  }
  return platform::write_file_atomically(path, text);
}

}  // namespace nesy::session
