#pragma once

// The OpenAI-compatible endpoints NeSyPlan knows by name, and what each needs (docs/llm.md
// "Providers"): where it lives, how the key travels, which token-limit parameter it takes,
// whether its reasoning models refuse a temperature, and the image sizes it accepts. A
// preset only fills in defaults: every field stays a setting, and what a server still
// refuses is adapted to at run time (llm/wire_parameters.h).

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace nesy::llm {

// Which field carries the reply's token limit.
enum class TokenLimitField {
  MaxCompletionTokens,  // OpenAI's current name; its reasoning models refuse max_tokens
  MaxTokens,            // the older name, the only one many servers know
  ByModel,              // max_completion_tokens for a reasoning model's name, else max_tokens
};

struct Provider {
  std::string_view id;     // "openai", as --provider and the settings spell it
  std::string_view title;  // "OpenAI"
  std::string_view base_url;
  std::string_view api_key_env;                            // "" when the server needs no key
  std::string_view api_key_header;                         // "Authorization" (Bearer) or the bare key's header
  std::vector<std::pair<std::string, std::string>> query;  // Azure: api-version
  TokenLimitField token_limit = TokenLimitField::ByModel;
  // Its reasoning models (o-series, GPT-5) are named as OpenAI names them, and take only
  // the default temperature.
  bool openai_model_names = false;
  int max_image_edge = 2048;                            // pixels, the longer side
  std::size_t max_image_bytes = std::size_t{20} << 20;  // one image, encoded
  std::string_view quirks;                              // one line for the settings dialog and docs/llm.md
};

// Every preset, in the order the settings dialog lists them; "custom" last.
[[nodiscard]] const std::vector<Provider>& providers();
// The preset named `id`, or nullptr.
[[nodiscard]] const Provider* find_provider(std::string_view id);
// The preset a base URL belongs to, by its host (api.openai.com, *.openai.azure.com,
// openrouter.ai, generativelanguage.googleapis.com, api.anthropic.com, port 11434 for
// Ollama); "custom" for anything else.
[[nodiscard]] const Provider& provider_for_url(std::string_view base_url);
// `id`'s preset, or the URL's when `id` is empty. nullptr for an unknown id.
[[nodiscard]] const Provider* resolve_provider(std::string_view id, std::string_view base_url);
// "openai, azure, …, custom", for messages.
[[nodiscard]] std::string provider_ids();

// A reasoning model by its OpenAI name: o1, o3, o4-mini, GPT-5 and their dated or sized
// variants, also behind a router's prefix ("openai/o3-mini"); not "gpt-5-chat-latest",
// which is a chat model.
[[nodiscard]] bool is_reasoning_model(std::string_view model);

// The reasoning_effort values a setting may take ("" sends none).
[[nodiscard]] const std::vector<std::string>& reasoning_efforts();
// The image `detail` values ("auto", "low", "high").
[[nodiscard]] const std::vector<std::string>& image_details();

}  // namespace nesy::llm
