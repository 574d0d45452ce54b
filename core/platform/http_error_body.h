#pragma once

// What an HTTP server says went wrong, read from an error reply's body, for the one-line
// messages of the HTTP clients in core (llm/http_backend.cpp, perception/http_detector.cpp).

#include <string>
#include <string_view>

namespace nesy::platform {

// The server's own explanation in an error body, as one line: `{"error":{"message":...}}`
// (OpenAI, Azure, llama.cpp), `{"error":"..."}` (Ollama), `{"message":...}` (vLLM) or
// `{"detail":...}` (FastAPI). Whitespace runs collapsed, long texts cut at a character
// boundary. Empty when the body carries none.
// A JSON list of such objects (Gemini's OpenAI-compatible endpoint) reads as its first.
[[nodiscard]] std::string server_error_message(std::string_view body);

// The fields of an OpenAI-style error beside its message, for a client that adapts to
// what a server refuses: `param` and `code` ("unsupported_parameter"), or a FastAPI
// validation error's field (`detail[0].loc`'s last element). Empty where absent.
struct ServerError {
  std::string message;
  std::string param;
  std::string code;
};
[[nodiscard]] ServerError server_error(std::string_view body);

// `text` with `key` (when it is 4 characters or more) and anything that reads as a
// credential — the word after "Bearer ", the value after "api-key:" / "x-api-key:" /
// "Authorization:" — replaced by "[API key]". For what servers say back: some gateways
// quote the request's headers in their errors.
[[nodiscard]] std::string without_credentials(std::string text, const std::string& key);

}  // namespace nesy::platform
