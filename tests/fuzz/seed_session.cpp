// Writes seeds for fuzz_session with the project's own writer (write_session), so that they
// follow the current format: a session with every member set (both scenes, detections,
// attempts of several stages, approvals, log), a small one, and the empty one. The v1 file
// of tests/data/session is added beside them by make_seeds.sh, for the migrations.
//
//   fuzz_seed_session OUTDIR      (run by tests/fuzz/make_seeds.sh session)

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>

#include "session/session_file.h"
#include "world/scene_file.h"

#ifndef NESY_FUZZ_RESOURCE_DIR
#error "NESY_FUZZ_RESOURCE_DIR must name the resources/ directory"
#endif

namespace {

using namespace nesy;
using namespace nesy::session;

world::Scene scene(const char* name) {
  const world::SceneLoad load =
      world::load_scene(std::string(NESY_FUZZ_RESOURCE_DIR) + "/scenes/" + name + ".scene.json");
  if (!load.ok()) {
    std::fprintf(stderr, "fuzz_seed_session: %s\n", load.error.c_str());
    std::exit(1);
  }
  return *load.scene;
}

Attempt attempt(int number, Stage stage, std::string artifact) {
  Attempt a;
  a.number = number;
  a.stage = stage;
  a.artifact = std::move(artifact);
  return a;
}

Session full() {
  Session s;
  s.scene = scene("stack");
  s.frame_png = std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
  s.edited_detections = std::vector<DetectionRecord>{{"red block",
                                                      "red",
                                                      "",
                                                      0.8,
                                                      {1.5, 2, 640.25, 359},
                                                      world::Pose{{-0.4, -0.3, 0.79}, {0, 0, 0.6, 0.8}},
                                                      {0.05, 0.05, 0.05}},
                                                     {"letter X", "", "X", 1, {0, 0, 1, 1}, std::nullopt, {}}};
  s.description = "Red on t1, blue on red; \"quoted\", a tab\there, UTF-8: 빨간 블록";
  s.goal = "stack the red block on the blue one";
  s.settings = Settings{"http",
                        "gpt-4o",
                        "https://api.example.com/v1",
                        "OPENAI_API_KEY",
                        "openai",
                        "high",
                        true,
                        std::numeric_limits<std::uint64_t>::max(),
                        {},
                        "greedy-ff",
                        "http",
                        "sim"};
  s.settings.replanning.max_replans = 7;
  Attempt describe = attempt(1, Stage::Describe, "Red on t1. Blue on red.");
  describe.prompt = "Describe the blocks.";
  describe.reply = "Red on t1.\nBlue on red.";
  describe.diagnostics = {Diagnostic{"warning", "problem.semantic.perception-mismatch", 3, 4, 3, 19,
                                     "'green' is not seen", "did you mean 'red'?"}};
  describe.failure = "describe.mismatch";
  describe.started_at = 0.1 + 0.2;
  describe.llm_seconds = 12345.678901234567;
  describe.prompt_tokens = 412;
  describe.completion_tokens = 1000;
  describe.reasoning_tokens = 64;
  describe.tokens_reported = false;
  describe.reasoning = "The red block is on t1.";
  describe.streamed = true;
  describe.first_token_seconds = 0.15;
  describe.model = "gpt-4o";
  describe.backend = "http";
  describe.simulated = true;
  describe.injected_fault = "misspelt-object";
  describe.edited_by_operator = true;
  s.attempts = {describe, attempt(2, Stage::Formulate, "(define (problem p) (:domain blocksworld))"),
                attempt(3, Stage::Plan, "(unstack blue red)\n; cost = 1 (unit cost)\n"),
                attempt(4, Stage::CheckCode, "rw.pick('left', 'blue')\n"), attempt(5, Stage::Dispatch, "halted")};
  s.attempts[4].cancelled = true;
  s.problem = "(define (problem p) (:domain blocksworld) (:objects red blue - block))";
  s.plan = "(unstack blue red)\n";
  s.program = "rw.pick('left', 'blue')\n";
  s.approvals = {Approval{"operator", 9.75, "sha256:abc", "2 steps, 1 arm, 8.5 s", false}};
  s.log = {LogEntry{10.5, "primitive", "left", "pick blue"}, LogEntry{11.25, "fault", "", "gripper slipped"}};
  s.outcome = "failure";
  s.failure = "exec.fault";
  world::World final_world = scene("stack").world;
  for (world::Block& b : final_world.blocks) {
    if (final_world.block_on(b.id) == nullptr) {
      b.on = world::Support::held(final_world.cell.arms.front().id);
      break;
    }
  }
  s.final_world = final_world;
  s.goal_reached = true;
  return s;
}

Session small() {
  Session s;
  s.scene = scene("pickplace");
  s.goal = "put the red block in the basket";
  s.attempts = {attempt(1, Stage::Formulate, "")};
  s.outcome = "success";
  return s;
}

void write(const std::string& dir, const char* name, const Session& s) {
  std::ofstream(dir + "/" + name, std::ios::binary) << write_session(s);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seed_session OUTDIR\n");
    return 2;
  }
  write(argv[1], "full.nesy", full());
  write(argv[1], "small.nesy", small());
  write(argv[1], "empty.nesy", Session{});
  return 0;
}
