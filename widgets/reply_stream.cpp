#include "widgets/reply_stream.h"

#include <algorithm>

namespace nesy::widgets {

namespace {

// Below this a rate is noise (a stream delivered in one burst, the simulator without delay).
constexpr double kShortestStretchSeconds = 0.05;
constexpr int kCharactersPerToken = 4;

}  // namespace

int estimatedTokens(const ReplyStream& stream) {
  const int characters = static_cast<int>(stream.text.size() + stream.reasoning.size());
  return std::max(stream.pieces, (characters + kCharactersPerToken - 1) / kCharactersPerToken);
}

std::optional<double> estimatedTokensPerSecond(const ReplyStream& stream) {
  const double stretch = stream.last_piece_seconds - stream.first_piece_seconds;
  if (stream.pieces < 2 || stretch < kShortestStretchSeconds) return std::nullopt;
  // The first piece's tokens came before the stretch began: about one piece's share is left out.
  return estimatedTokens(stream) * (stream.pieces - 1.0) / stream.pieces / stretch;
}

std::optional<double> tokensPerSecond(const session::Attempt& a) {
  if (!a.streamed || !a.tokens_reported || a.completion_tokens <= 0) return std::nullopt;
  const double stretch = a.llm_seconds - a.first_token_seconds;
  if (stretch < kShortestStretchSeconds) return std::nullopt;
  const bool hiddenReasoning = a.reasoning.empty() && a.reasoning_tokens > 0;
  const int tokens = hiddenReasoning ? a.completion_tokens - a.reasoning_tokens : a.completion_tokens;
  if (tokens <= 0) return std::nullopt;
  return tokens / stretch;
}

}  // namespace nesy::widgets
