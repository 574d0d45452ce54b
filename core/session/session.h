#pragma once

// The session's data model (README "Layout" core/session, §4 "Session"): everything one
// operator's run produced, as plain structs — the scene, the captured frame, the scene
// description and goal, every attempt of every stage with its prompt, reply, artifact,
// diagnostics, failure code, timing and tokens, the artifacts as they stand now, approvals
// and the execution log. The pipeline fills it, the GUI shows it, session_file.h saves
// and loads it; it depends on neither. It never holds an API key: settings name the
// environment variable, never its value.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "session/replan_limits.h"
#include "session/stage.h"
#include "world/scene_file.h"
#include "world/world.h"

namespace nesy::session {

// A checker's finding, as the GUI underlines it and the LLM is told it.
struct Diagnostic {
  std::string severity;  // "error", "warning", "note"
  std::string code;      // "pddl.syntax.unbalanced", "problem.semantic.perception-mismatch", "code.name"
  int line = 0;          // 1-based; 0 when not located in the artifact
  int column = 0;
  int end_line = 0;
  int end_column = 0;
  std::string message;
  std::string hint;  // "did you mean 'red'?", "" for none
  friend bool operator==(const Diagnostic&, const Diagnostic&) = default;
};

// One run of one stage (docs/pipeline.md's ten). A replanning round is a new attempt of the
// stage that is repeated, with the feedback it was given.
struct Attempt {
  int number = 0;  // 1-based, in the order attempts were made over the session
  Stage stage = Stage::Perceive;
  int round = 0;         // 0 the first try of its loop, n after n replans
  std::string prompt;    // LLM stages: the user message sent (images are not repeated here)
  std::string feedback;  // what failed before, as sent to the LLM ("" on a first try)
  std::string reply;     // LLM stages: the whole answer
  std::string artifact;  // what the stage produced: description, problem PDDL, plan (IPC), program, trace summary
  std::vector<Diagnostic> diagnostics;
  std::string failure;          // a docs/pipeline.md failure code; "" when the stage succeeded
  std::string failure_message;  // one line
  bool cancelled = false;       // stopped by the operator before it finished
  double started_at = 0;        // seconds since the session began
  double seconds = 0;           // wall time of the stage
  // LLM stages
  double llm_seconds = 0;
  int prompt_tokens = 0;
  int completion_tokens = 0;       // the reasoning tokens included
  int reasoning_tokens = 0;        // of completion_tokens
  bool tokens_reported = true;     // false: the server gave no usage; the counts are unknown
  std::string reasoning;           // the model's reasoning returned beside the reply, never the artifact
  bool streamed = false;           // the reply arrived as a stream
  double first_token_seconds = 0;  // streamed: from sending to the first piece
  std::string model;
  std::string backend;              // "sim", "http", "replay"
  bool simulated = false;           // the simulated backend answered: always shown as such
  std::string injected_fault;       // simulated backend only: the fault it put in, "" none
  bool edited_by_operator = false;  // the artifact was typed or changed by the operator
  friend bool operator==(const Attempt&, const Attempt&) = default;
};

// How the session was run; enough to rerun it. No secret: the key's variable is named.
struct Settings {
  std::string llm_backend = "sim";  // "sim", "http", "replay:FILE"
  std::string llm_model;
  std::string llm_base_url;
  std::string llm_api_key_env;
  std::string llm_provider;          // the preset (llm/provider.h), "" the URL's
  std::string llm_reasoning_effort;  // "" none sent
  bool llm_stream = false;
  std::uint64_t llm_seed = 1;  // the simulator's
  ReplanLimits replanning;
  std::string planner = "astar-lmcut";
  std::string detector = "colour";
  std::string execute = "none";  // "none", "sim"
  friend bool operator==(const Settings&, const Settings&) = default;
};

// The operator's go for a dry-run. Any later edit of what it covers invalidates it.
struct Approval {
  std::string by;             // "operator", "cli --execute sim", "benchmark"
  double at = 0;              // seconds since the session began
  std::string artifact_hash;  // hash of problem + plan + program + trajectories it approved
  std::string summary;        // what the operator saw: plan length, arms, duration, warnings
  bool valid = true;          // false once an edit invalidated it
  friend bool operator==(const Approval&, const Approval&) = default;
};

// What execution did, in order: primitives, perception checks, faults, replans.
struct LogEntry {
  double time = 0;   // seconds since the session began
  std::string kind;  // "primitive", "perception", "fault", "replan", "note"
  std::string arm;   // "" when not one arm's
  std::string text;
  friend bool operator==(const LogEntry&, const LogEntry&) = default;
};

// A detection as the operator left it (renamed, or the others after a delete): what the
// perceived atoms are derived from. Without its mask, which is the camera's to give again.
struct DetectionRecord {
  std::string label;
  std::string colour;  // "" when unread
  std::string letter;  // "" when none
  double score = 0;
  std::array<double, 4> box{};            // x_min, y_min, x_max, y_max: pixels of the colour image
  std::optional<world::Pose> box3d_pose;  // the box lifted onto the table, when depth gave one
  world::Vec3 box3d_size;
  friend bool operator==(const DetectionRecord&, const DetectionRecord&) = default;
};

struct Session {
  world::Scene scene;
  std::string frame_png;  // the captured colour frame, PNG bytes ("" when none); base64 in the file
  // The detections after the operator's edits of them; nullopt while perception's own stand
  // (a reopened session takes those from the camera again).
  std::optional<std::vector<DetectionRecord>> edited_detections;
  std::string description;  // the scene description as it stands (the LLM's, or edited)
  std::string goal;         // the operator's goal text
  Settings settings;
  std::vector<Attempt> attempts;
  // The current artifacts, as the operator sees them (the last attempt's, or edited).
  std::string problem;  // PDDL
  std::string plan;     // IPC plan text
  std::string program;  // robot program
  std::vector<Approval> approvals;
  std::vector<LogEntry> log;
  std::string outcome;                      // "" while running, "success", "failure", "cancelled"
  std::string failure;                      // the code that ended the session, "" for none
  std::optional<world::World> final_world;  // after execution, when it ran
  bool goal_reached = false;
  friend bool operator==(const Session&, const Session&) = default;
};

}  // namespace nesy::session
