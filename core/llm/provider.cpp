#include "llm/provider.h"

#include <absl/strings/ascii.h>

#include <algorithm>

namespace nesy::llm {
namespace {

std::string_view host_of(std::string_view url) {
  if (const std::size_t scheme = url.find("://"); scheme != std::string_view::npos) url.remove_prefix(scheme + 3);
  if (const std::size_t at = url.find_first_of("/?#"); at != std::string_view::npos) url = url.substr(0, at);
  if (const std::size_t user = url.rfind('@'); user != std::string_view::npos) url.remove_prefix(user + 1);
  return url;
}

bool ends_with_host(std::string_view host, std::string_view suffix) {
  std::string_view name = host;
  if (const std::size_t colon = host.rfind(':'); colon != std::string_view::npos) {
    const std::size_t bracket = host.find(']');  // an IPv6 address's colons are inside brackets
    if (bracket == std::string_view::npos || bracket < colon) name = host.substr(0, colon);
  }
  return name == suffix.substr(suffix.starts_with('.') ? 1 : 0) || name.ends_with(suffix);
}

}  // namespace

const std::vector<Provider>& providers() {
  static const std::vector<Provider> table = {
      {"openai",
       "OpenAI",
       "https://api.openai.com/v1",
       "OPENAI_API_KEY",
       "Authorization",
       {},
       TokenLimitField::MaxCompletionTokens,
       true,
       2048,
       std::size_t{20} << 20,
       "reasoning models (o-series, GPT-5) refuse max_tokens and any temperature but the default"},
      {"azure",
       "Azure OpenAI",
       "https://RESOURCE.openai.azure.com/openai/deployments/DEPLOYMENT",
       "AZURE_OPENAI_API_KEY",
       "api-key",
       {{"api-version", "2024-10-21"}},
       TokenLimitField::MaxCompletionTokens,
       true,
       2048,
       std::size_t{20} << 20,
       "the deployment is in the URL and api-version in the query; streams open with a chunk of no choices"},
      {"openrouter",
       "OpenRouter",
       "https://openrouter.ai/api/v1",
       "OPENROUTER_API_KEY",
       "Authorization",
       {},
       TokenLimitField::MaxTokens,
       true,
       2048,
       std::size_t{20} << 20,
       "models are 'vendor/model'; streams carry ': OPENROUTER PROCESSING' comments and 'reasoning'"},
      {"vllm",
       "vLLM",
       "http://localhost:8000/v1",
       "",
       "Authorization",
       {},
       TokenLimitField::MaxTokens,
       false,
       2048,
       std::size_t{20} << 20,
       "reasoning parsers return 'reasoning_content' beside the answer"},
      {"llamacpp",
       "llama.cpp server",
       "http://localhost:8080/v1",
       "",
       "Authorization",
       {},
       TokenLimitField::MaxTokens,
       false,
       2048,
       std::size_t{20} << 20,
       "without a multimodal projector an image is refused (HTTP 500)"},
      {"ollama",
       "Ollama",
       "http://localhost:11434/v1",
       "",
       "Authorization",
       {},
       TokenLimitField::MaxTokens,
       false,
       2048,
       std::size_t{20} << 20,
       "a stream may end without usage: tokens unknown"},
      {"gemini",
       "Gemini (OpenAI-compatible)",
       "https://generativelanguage.googleapis.com/v1beta/openai",
       "GEMINI_API_KEY",
       "Authorization",
       {},
       TokenLimitField::MaxTokens,
       false,
       3072,
       std::size_t{20} << 20,
       "errors arrive as a JSON list of error objects"},
      {"anthropic",
       "Anthropic (OpenAI-compatible)",
       "https://api.anthropic.com/v1",
       "ANTHROPIC_API_KEY",
       "Authorization",
       {},
       TokenLimitField::MaxTokens,
       false,
       1568,
       std::size_t{5} << 20,
       "images over 5 MB are refused; temperature is 0 to 1"},
      {"custom",
       "Other OpenAI-compatible server",
       "http://localhost:8000/v1",
       "",
       "Authorization",
       {},
       TokenLimitField::ByModel,
       true,
       2048,
       std::size_t{20} << 20,
       "chosen by the model's name, then adapted to what the server refuses"},
  };
  return table;
}

const Provider* find_provider(std::string_view id) {
  const auto& table = providers();
  const auto it = std::find_if(table.begin(), table.end(), [&](const Provider& p) { return p.id == id; });
  return it == table.end() ? nullptr : &*it;
}

const Provider& provider_for_url(std::string_view base_url) {
  const std::string host = absl::AsciiStrToLower(std::string(host_of(base_url)));
  const char* id = "custom";
  if (ends_with_host(host, "api.openai.com")) {
    id = "openai";
  } else if (ends_with_host(host, ".openai.azure.com") || ends_with_host(host, ".cognitiveservices.azure.com")) {
    id = "azure";
  } else if (ends_with_host(host, "openrouter.ai")) {
    id = "openrouter";
  } else if (ends_with_host(host, "generativelanguage.googleapis.com")) {
    id = "gemini";
  } else if (ends_with_host(host, "api.anthropic.com")) {
    id = "anthropic";
  } else if (host.ends_with(":11434")) {
    id = "ollama";
  }
  return *find_provider(id);
}

const Provider* resolve_provider(std::string_view id, std::string_view base_url) {
  return id.empty() ? &provider_for_url(base_url) : find_provider(id);
}

std::string provider_ids() {
  std::string out;
  for (const Provider& p : providers()) {
    if (!out.empty()) out += ", ";
    out += p.id;
  }
  return out;
}

bool is_reasoning_model(std::string_view model) {
  std::string name = absl::AsciiStrToLower(std::string(model));
  if (const std::size_t slash = name.rfind('/'); slash != std::string::npos) name.erase(0, slash + 1);
  const auto family = [&name](std::string_view prefix) {
    return name.starts_with(prefix) && (name.size() == prefix.size() || name[prefix.size()] == '-');
  };
  if (family("o1") || family("o3") || family("o4") || family("o4-mini")) return true;
  return name.starts_with("gpt-5") && name.find("-chat") == std::string::npos;
}

const std::vector<std::string>& reasoning_efforts() {
  static const std::vector<std::string> values = {"none", "minimal", "low", "medium", "high"};
  return values;
}

const std::vector<std::string>& image_details() {
  static const std::vector<std::string> values = {"auto", "low", "high"};
  return values;
}

}  // namespace nesy::llm
