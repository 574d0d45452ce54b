#pragma once

// An LLM reply as it streams into the window (docs/operator-window.md "Streaming replies"):
// what has arrived of the running attempt's answer, gathered by PipelineController from
// pipeline::Observer::reply_streamed, and the figures the status bar and the attempt view
// show for it. While it streams it is a preview, never the answer: the recorded attempt is.

#include <optional>
#include <string>

#include "session/session.h"
#include "session/stage.h"

namespace nesy::widgets {

struct ReplyStream {
  session::Stage stage = session::Stage::Describe;
  int round = 0;                   // the attempt's round in its loop (stage_started's)
  std::string text;                // the answer so far
  std::string reasoning;           // the reasoning so far, where the server streams it apart
  int pieces = 0;                  // pieces received (a server's deltas, the simulator's words)
  double first_piece_seconds = 0;  // since the request was sent
  double last_piece_seconds = 0;
  friend bool operator==(const ReplyStream&, const ReplyStream&) = default;
};

// Tokens received so far, estimated: a server's delta holds at least one token, and text
// runs about four characters a token (English, PDDL, Python), so the larger of the two.
[[nodiscard]] int estimatedTokens(const ReplyStream& stream);
// The estimate per second between the first piece and the latest; none before two pieces.
[[nodiscard]] std::optional<double> estimatedTokensPerSecond(const ReplyStream& stream);

// After the attempt, from the server's count: the answer's tokens over the time from the
// first piece to the end of the call. For a reasoning model whose reasoning stayed hidden
// (no reasoning text came back), the reasoning tokens were spent before the first piece and
// are left out. None when the server gave no usage, the reply did not stream, or the
// stretch is too short to measure.
[[nodiscard]] std::optional<double> tokensPerSecond(const session::Attempt& attempt);

}  // namespace nesy::widgets
