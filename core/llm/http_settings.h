#pragma once

// How the HTTP backend reaches an OpenAI-compatible `/chat/completions` endpoint
// (docs/llm.md has working settings for OpenAI, Azure OpenAI, vLLM, llama.cpp and Ollama).
//
// These settings may be saved with a session or printed in a report, so they hold no
// secret: only the *name* of the environment variable that holds the API key. The key
// itself is read from the environment at each call and lives only in the request headers.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace nesy::llm {

struct HttpSettings {
  // The endpoint's prefix; "/chat/completions" is appended. For Azure OpenAI this is the
  // deployment URL (https://RESOURCE.openai.azure.com/openai/deployments/DEPLOYMENT).
  std::string base_url = "https://api.openai.com/v1";
  std::string model = "gpt-4o-mini";
  // The provider's preset (llm/provider.h): which token-limit field to send, whether its
  // reasoning models take a temperature, its image limits. "" takes the base URL's.
  std::string provider;

  // Sent as `reasoning_effort` when set (llm::reasoning_efforts()); "" sends none.
  std::string reasoning_effort;
  // Added to the token limit for a reasoning model, whose limit counts its reasoning as
  // well as the answer: without it a hard question can end in an empty reply.
  int reasoning_token_allowance = 16384;
  // Server-sent events (`stream: true`, with `stream_options.include_usage`): the reply
  // is shown as it arrives. A server that answers with one JSON body is read as well.
  bool stream = true;
  // The image_url `detail` ("auto", "low", "high"). Images are downscaled to the
  // provider's limits, and to 512 pixels for "low", before they are encoded.
  std::string image_detail = "auto";

  // The environment variable holding the API key. When it is unset or empty, no key is
  // sent (local servers need none); a 401 then says which variable was missing.
  std::string api_key_env = "OPENAI_API_KEY";
  // The header the key travels in: "Authorization" sends "Bearer KEY" (OpenAI and most
  // servers); any other name sends the bare key (Azure OpenAI: "api-key").
  std::string api_key_header = "Authorization";

  // Sent with every request. Not for secrets: settings are serialised.
  std::vector<std::pair<std::string, std::string>> extra_headers;
  // Appended to the URL, percent-encoded (Azure OpenAI: {"api-version", "2024-06-01"}).
  std::vector<std::pair<std::string, std::string>> query;

  // Retries after the first attempt, on 429/500/502/503/504 and dropped connections.
  int max_retries = 4;
  // Back-off before retry n (1-based): a random time in [d/2, d], d = min(cap, base * 2^(n-1)).
  double backoff_base_seconds = 1.0;
  double backoff_cap_seconds = 30.0;
  // A server's Retry-After replaces the back-off; longer requests are shortened to this.
  double retry_after_cap_seconds = 60.0;

  // A reply larger than this is abandoned ("response exceeded N bytes"): a misbehaving
  // server must not exhaust memory. Counted after decompression.
  std::size_t max_response_bytes = std::size_t{8} << 20;
  double connect_timeout_seconds = 10.0;
};

}  // namespace nesy::llm
