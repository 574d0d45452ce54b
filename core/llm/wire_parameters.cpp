#include "llm/wire_parameters.h"

#include <absl/strings/ascii.h>
#include <absl/strings/match.h>
#include <fmt/format.h>

#include <array>

#include "platform/http_error_body.h"

namespace nesy::llm {
namespace {

bool token_field_is_completion(const Provider& provider, const std::string& model) {
  switch (provider.token_limit) {
    case TokenLimitField::MaxCompletionTokens:
      return true;
    case TokenLimitField::MaxTokens:
      return false;
    case TokenLimitField::ByModel:
      return is_reasoning_model(model);
  }
  return false;
}

bool was_sent(const WireParameters& p, std::string_view parameter) {
  if (parameter == "max_tokens") return p.send_token_limit && !p.max_completion_tokens;
  if (parameter == "max_completion_tokens") return p.send_token_limit && p.max_completion_tokens;
  if (parameter == "temperature") return p.send_temperature;
  if (parameter == "reasoning_effort") return !p.reasoning_effort.empty();
  if (parameter == "stream_options") return p.stream && p.stream_usage;
  if (parameter == "stream") return p.stream;
  if (parameter == "response_format") return p.json_mode;
  if (parameter == "detail") return !p.image_detail.empty();
  return false;
}

// Longest first, so "max_tokens" is not found inside "max_completion_tokens" and
// "stream" not inside "stream_options".
constexpr std::array<std::string_view, 8> kAdaptable = {
    "max_completion_tokens", "reasoning_effort", "response_format", "stream_options",
    "temperature",           "max_tokens",       "stream",          "detail"};

// Where `name` occurs in `text` as a whole word (not inside a longer identifier).
std::size_t find_word(std::string_view text, std::string_view name) {
  const auto is_word = [](char c) { return absl::ascii_isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t at = text.find(name); at != std::string_view::npos; at = text.find(name, at + 1)) {
    const bool starts = at == 0 || !is_word(text[at - 1]);
    const bool ends = at + name.size() == text.size() || !is_word(text[at + name.size()]);
    if (starts && ends) return at;
  }
  return std::string_view::npos;
}

// The error says a parameter is not taken (rather than, say, out of range for this model:
// that too is adapted to, by leaving the parameter out).
bool says_not_taken(const platform::ServerError& e) {
  // "range": Anthropic's "temperature: range: 0..1".
  static constexpr std::array<std::string_view, 13> kWords = {
      "unsupported", "not supported",    "unrecognized",     "unrecognised", "unknown",       "extra", "not permitted",
      "not allowed", "does not support", "only the default", "invalid",      "not available", "range"};
  const std::string code = absl::AsciiStrToLower(e.code);
  if (code == "unsupported_parameter" || code == "unsupported_value") return true;
  const std::string message = absl::AsciiStrToLower(e.message);
  for (const std::string_view w : kWords)
    if (message.find(w) != std::string::npos) return true;
  return false;
}

}  // namespace

WireParameters initial_parameters(const Request& request, const HttpSettings& settings, const Provider& provider) {
  WireParameters p;
  const bool reasoning = is_reasoning_model(settings.model);
  p.max_completion_tokens = token_field_is_completion(provider, settings.model);
  p.token_limit = request.max_tokens;
  if (reasoning && settings.reasoning_token_allowance > 0) p.token_limit += settings.reasoning_token_allowance;
  p.send_temperature = !(reasoning && provider.openai_model_names);
  p.reasoning_effort = settings.reasoning_effort;
  p.stream = settings.stream;
  p.stream_usage = settings.stream;
  p.json_mode = request.json_mode;
  if (settings.image_detail != "auto") p.image_detail = settings.image_detail;
  return p;
}

std::optional<std::string> refused_parameter(long status, std::string_view body, const WireParameters& sent) {
  if (status != 400 && status != 422) return std::nullopt;
  const platform::ServerError e = platform::server_error(body);
  if (!says_not_taken(e)) return std::nullopt;
  // The field the server names, else the first one the message names that was sent
  // ("'max_tokens' is not supported with this model. Use 'max_completion_tokens' instead."
  // names both; the first is the refused one).
  if (!e.param.empty()) {
    for (const std::string_view name : kAdaptable)
      if (e.param == name || e.param.ends_with("." + std::string(name)))
        return was_sent(sent, name) ? std::optional<std::string>(name) : std::nullopt;
  }
  std::size_t first = std::string_view::npos;
  std::string found;
  for (const std::string_view name : kAdaptable) {
    if (!was_sent(sent, name)) continue;
    if (const std::size_t at = find_word(e.message, name); at < first) {
      first = at;
      found = name;
    }
  }
  if (found.empty()) return std::nullopt;
  return found;
}

bool adapt(WireParameters& p, std::string_view parameter, const std::string& model, std::string& note) {
  const WireParameters before = p;
  std::string change;
  if (parameter == "max_tokens") {
    p.max_completion_tokens = true;
    change = "'max_tokens': sent 'max_completion_tokens' instead";
  } else if (parameter == "max_completion_tokens") {
    p.max_completion_tokens = false;
    change = "'max_completion_tokens': sent 'max_tokens' instead";
  } else if (parameter == "temperature") {
    p.send_temperature = false;
    change = "'temperature': sent without it (the model's default)";
  } else if (parameter == "reasoning_effort") {
    p.reasoning_effort.clear();
    change = "'reasoning_effort': sent without it";
  } else if (parameter == "stream_options") {
    p.stream_usage = false;
    change = "'stream_options': streamed without it (token counts unknown)";
  } else if (parameter == "stream") {
    p.stream = false;
    p.stream_usage = false;
    change = "'stream': asked for the whole reply at once";
  } else if (parameter == "response_format") {
    p.json_mode = false;
    change = "'response_format': sent without JSON mode";
  } else if (parameter == "detail") {
    p.image_detail.clear();
    change = "the image 'detail': sent without it";
  }
  if (p == before) return false;
  note = fmt::format("the server refused {} for model '{}'; remembered for this model", change, model);
  return true;
}

}  // namespace nesy::llm
