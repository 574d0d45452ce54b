#pragma once

// The simulated backend ("sim", docs/llm-simulator.md): answers the pipeline's five prompts from
// the SimulationContext handed beside them — never from the prompt's prose — and injects
// the paper's failure kinds at seeded, configurable rates. The operator's goal is one of
// the scene's phrasings or read in the goal language (llm/sim_goal_reader.h); one it cannot
// read is a kNotUnderstood error naming the words. On a fix-* request it repairs
// the fault it injected with a configurable probability. Every answer is marked simulated
// and records its fault. Same seed and same request sequence → same answers.
// docs/llm-simulator.md describes the behaviour and the defaults.

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "llm/chat.h"
#include "llm/fault.h"
#include "world/goal.h"
#include "world/seeded_random.h"

namespace nesy::llm {

struct SimulatedConfig {
  std::uint64_t seed = 1;
  FaultRates rates = FaultRates::paper_defaults();
  // Per reprompt: the chance that a fix-* answer removes the fault it is asked to fix.
  // 0.4 ≈ the paper's stacking figures: 8 of 30 first answers failed and 1 was left after
  // up to four replans, (1 - p)^4 ≈ 1/8.
  double repair_probability = 0.4;
  // Streams each answer to Request::on_stream in pieces of about `stream_piece_chars`
  // (whole words), `stream_interval_seconds` apart, as a server would; a cancel between
  // pieces ends the answer. Off, or without on_stream, the answer comes whole.
  bool stream = false;
  double stream_interval_seconds = 0;
  int stream_piece_chars = 16;
};

inline constexpr const char* kSimulatedModel = "nesyplan-sim";
inline constexpr const char* kSimulatedBackend = "sim";

class SimulatedBackend final : public Backend {
 public:
  // Throws std::invalid_argument for rates FaultRates::validate() refuses or a repair
  // probability outside [0, 1].
  explicit SimulatedBackend(SimulatedConfig config = {});

  [[nodiscard]] Result complete(const Request& request) override;
  [[nodiscard]] std::string name() const override { return kSimulatedBackend; }

 private:
  // Hands the answer to request.on_stream piece by piece; false when cancelled meanwhile.
  bool stream_answer(const Request& request, Response& response, std::chrono::steady_clock::time_point start) const;

  std::mutex mutex_;  // complete() may be called from several worker threads
  SimulatedConfig config_;
  world::SeededRandom random_;
};

// The task whose phrasing the operator typed. Case, runs of spaces and a trailing '.' or
// '!' do not matter; anything else does. The simulator tries this first and reads any
// other goal with read_goal (llm/sim_goal_reader.h); a goal neither gives is answered with
// kNotUnderstood, never with a guess.
[[nodiscard]] const world::Task* match_task(const std::vector<world::Task>& tasks, std::string_view goal_text);

// The simulator's token estimate: a quarter of the characters, rounded up (OpenAI's rule
// of thumb for English), and 85 per image (a low-detail image's price).
[[nodiscard]] int estimate_tokens(std::string_view text);

}  // namespace nesy::llm
