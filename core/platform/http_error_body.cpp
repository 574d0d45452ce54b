#include "platform/http_error_body.h"

#include <cstddef>
#include <nlohmann/json.hpp>

namespace nesy::platform {
namespace {

using nlohmann::json;

// Server text shown in an error line: whitespace runs collapsed, long texts cut at a
// character boundary, so a message stays one readable line.
std::string one_line(std::string_view text, std::size_t max_bytes = 300) {
  std::string out;
  bool space = false;
  for (const char c : text) {
    if (c == '\n' || c == '\r' || c == '\t' || c == ' ') {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    // Other control characters (ESC, BEL, NUL, DEL) would act on the terminal the message
    // is printed to: shown as '?' instead.
    const auto u = static_cast<unsigned char>(c);
    out += u < 0x20 || u == 0x7F ? '?' : c;
  }
  if (out.size() > max_bytes) {
    std::size_t cut = max_bytes;
    while (cut > 0 && (static_cast<unsigned char>(out[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
    out.resize(cut);
    out += "...";
  }
  return out;
}

}  // namespace

ServerError server_error(std::string_view body) {
  json reply = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (reply.is_array() && !reply.empty()) reply = reply[0];
  if (!reply.is_object()) return {};
  const auto text_at = [](const json& object, const char* key) -> std::string {
    const auto it = object.find(key);
    return it != object.end() && it->is_string() ? one_line(it->get<std::string>()) : std::string();
  };
  ServerError out;
  if (const auto error = reply.find("error"); error != reply.end()) {
    if (error->is_string()) {
      out.message = one_line(error->get<std::string>());
    } else if (error->is_object()) {
      out.message = text_at(*error, "message");
      out.param = text_at(*error, "param");
      out.code = text_at(*error, "code");
      if (out.code.empty()) out.code = text_at(*error, "type");
    }
    return out;
  }
  out.message = text_at(reply, "message");
  if (!out.message.empty()) return out;
  const auto detail = reply.find("detail");
  if (detail != reply.end() && detail->is_array() && !detail->empty() && (*detail)[0].is_object()) {
    // FastAPI / pydantic: [{"loc": ["body", "max_completion_tokens"], "msg": "Extra inputs are not permitted"}]
    const json& first = (*detail)[0];
    out.message = text_at(first, "msg");
    if (const auto loc = first.find("loc");
        loc != first.end() && loc->is_array() && !loc->empty() && loc->back().is_string()) {
      out.param = loc->back().get<std::string>();
      out.message = out.param + ": " + out.message;
    }
    return out;
  }
  out.message = text_at(reply, "detail");
  return out;
}

std::string without_credentials(std::string text, const std::string& key) {
  static constexpr const char* kMask = "[API key]";
  if (key.size() >= 4) {
    for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 9))
      text.replace(at, key.size(), kMask);
  }
  std::string lower = text;
  for (char& c : lower) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c + 32 : c);
  // The credential follows the marker, after any spaces (and a quote: JSON-quoted headers).
  for (const std::string_view marker : {"bearer ", "api-key:", "authorization:"}) {
    for (std::size_t at = lower.find(marker); at != std::string::npos; at = lower.find(marker, at + 1)) {
      std::size_t from = at + marker.size();
      while (from < text.size() && (text[from] == ' ' || text[from] == '"' || text[from] == '\'')) ++from;
      if (marker == "authorization:" && lower.compare(from, 7, "bearer ") == 0) continue;  // the next marker's
      // An Authorization value is a scheme and its credentials ("Basic dXNl…"): all of it.
      const bool whole_value = marker == "authorization:";
      std::size_t to = from;
      while (to < text.size() && (whole_value || text[to] != ' ') && text[to] != '"' && text[to] != '\'' &&
             text[to] != ',' && text[to] != '}' && text[to] != '\n')
        ++to;
      if (to == from || text.compare(from, to - from, kMask) == 0) continue;
      text.replace(from, to - from, kMask);
      lower.replace(from, to - from, kMask);
    }
  }
  return text;
}

std::string server_error_message(std::string_view body) {
  return server_error(body).message;
}

}  // namespace nesy::platform
