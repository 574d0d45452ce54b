#pragma once

// The identity of a chat request, as the replay backend looks it up in a cassette: the
// SHA-256 of a canonical JSON form of the fields that decide the answer.
//
// Hashed: the model; every message's role and text, and per image its MIME type, byte
// count and SHA-256 (not the bytes, so cassettes stay small and readable); temperature,
// max_tokens, stop sequences and json_mode. Not hashed, because they do not change what
// a model would say: timeout, cancellation token, purpose (a label for logs) and the
// simulation context. The canonical form is JSON with sorted keys and nlohmann's
// shortest round-trip numbers, so the same request hashes the same on every machine;
// `fingerprint_version` changes whenever this list does, so old cassettes miss loudly
// instead of matching the wrong request.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "llm/chat.h"

namespace nesy::llm {

inline constexpr int kFingerprintVersion = 1;

// Lower-case hex SHA-256 of `bytes`.
[[nodiscard]] std::string sha256_hex(std::string_view bytes);

// The canonical form that is hashed (also stored in the cassette, for people to read).
[[nodiscard]] nlohmann::json canonical_request(const Request& request, const std::string& model);

// sha256_hex of canonical_request(...).dump().
[[nodiscard]] std::string request_fingerprint(const Request& request, const std::string& model);

}  // namespace nesy::llm
