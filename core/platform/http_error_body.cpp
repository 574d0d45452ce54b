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
    out += c;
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

std::string server_error_message(std::string_view body) {
  const json reply = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (!reply.is_object()) return {};
  const auto text_at = [](const json& object, const char* key) -> std::string {
    const auto it = object.find(key);
    return it != object.end() && it->is_string() ? one_line(it->get<std::string>()) : std::string();
  };
  if (const auto error = reply.find("error"); error != reply.end()) {
    if (error->is_string()) return one_line(error->get<std::string>());
    if (error->is_object()) return text_at(*error, "message");
  }
  if (std::string message = text_at(reply, "message"); !message.empty()) return message;
  return text_at(reply, "detail");
}

}  // namespace nesy::platform
