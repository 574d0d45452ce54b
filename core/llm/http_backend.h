#pragma once

// The chat backend for OpenAI-compatible servers: POST {base_url}/chat/completions over
// libcurl (OpenAI, Azure OpenAI, vLLM, llama.cpp's server, Ollama's /v1; docs/llm.md).
//
// One call is one logical request: retries with jittered exponential back-off on 429, 5xx
// and dropped connections (honouring Retry-After), all within Request::timeout_seconds,
// cancellable through Request::cancel at any point, including during a back-off wait.
// TLS is always verified; proxies come from the environment (http_proxy, https_proxy,
// no_proxy), as libcurl reads them. The API key is read from the environment at each call
// and only ever placed in a request header: never in an error message or a log.
//
// The request is shaped for the provider and the model (llm/wire_parameters.h), streamed
// when settings.stream (llm/chat_stream.h), its images fitted to the provider's limits
// (llm/image_fit.h). A parameter the server refuses is left out and the request sent
// again; the backend remembers that for the model, and says so in Response::notes.
//
// Thread-safe: every call has its own curl handle, so worker threads may share a backend.

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "llm/chat.h"
#include "llm/http_settings.h"

namespace nesy::llm {

class HttpBackend final : public Backend {
 public:
  explicit HttpBackend(HttpSettings settings);

  [[nodiscard]] Result complete(const Request& request) override;
  [[nodiscard]] std::string name() const override { return "http"; }
  [[nodiscard]] const HttpSettings& settings() const { return settings_; }
  // The parameters a server has refused for `model`, in the order they were learnt.
  [[nodiscard]] std::vector<std::string> learnt(const std::string& model) const;

 private:
  void remember(const std::string& model, const std::string& parameter);

  HttpSettings settings_;
  mutable std::mutex mutex_;
  std::map<std::string, std::vector<std::string>> refused_;  // model → parameters refused
};

}  // namespace nesy::llm
