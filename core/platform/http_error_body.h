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
[[nodiscard]] std::string server_error_message(std::string_view body);

}  // namespace nesy::platform
