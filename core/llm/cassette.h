#pragma once

// Cassettes (`*.cassette.json`, docs/llm.md): recorded LLM exchanges, each a request
// fingerprint (llm/fingerprint.h) with the reply it got, for the replay backend.
//
//   {"format": "nesyplan-cassette", "version": 1,
//    "exchanges": [{"fingerprint": "<sha256 hex>", "purpose": "formulate",
//                   "request": {<canonical request: what the fingerprint hashes>},
//                   "response": {"text", "finish_reason", "usage": {"prompt_tokens",
//                                "completion_tokens"[, "reasoning_tokens", "reported"]},
//                                "latency_seconds", "model", "backend", "simulated",
//                                "injected_fault"[, "reasoning", "notes", "streamed",
//                                "first_token_seconds", "stream": [{"at_seconds", "text"
//                                [, "reasoning"]}]]}}]}
//
// A streamed exchange keeps its pieces, so a replay streams as the live run did (the
// optional fields appear only where they say something: older cassettes read unchanged).
//
// A cassette holds prompts and replies, never a key or a header: requests are stored in
// their canonical form, which has no field for either. Written atomically (a temporary file
// in the same folder, flushed, then renamed over the old one), so a crash mid-write leaves
// the previous cassette intact.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "llm/chat.h"

namespace nesy::llm {

inline constexpr const char* kCassetteFormat = "nesyplan-cassette";
inline constexpr int kCassetteVersion = 1;

struct Exchange {
  std::string fingerprint;
  std::string purpose;
  nlohmann::json request;  // canonical_request(): for people reading or diffing a cassette
  Response response;
};

struct Cassette {
  std::vector<Exchange> exchanges;
};

struct CassetteRead {
  std::optional<Cassette> cassette;
  std::string error;  // one line naming the file, when !cassette
};

// The models the exchanges were recorded with, each once, in recording order.
[[nodiscard]] std::vector<std::string> cassette_models(const Cassette& cassette);

[[nodiscard]] CassetteRead read_cassette(const std::string& path);

// Empty on success, else one line naming the file and the reason.
[[nodiscard]] std::string write_cassette(const std::string& path, const Cassette& cassette);

// Fields in the order of the format above (format and version first), for people reading it.
[[nodiscard]] nlohmann::ordered_json cassette_to_json(const Cassette& cassette);
// Throws std::runtime_error saying which field is wrong.
[[nodiscard]] Cassette cassette_from_json(const nlohmann::json& json);

}  // namespace nesy::llm
