#include "llm/cassette.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "llm/openai_wire.h"
#include "platform/atomic_write.h"

namespace nesy::llm {
namespace {

using nlohmann::json;

nlohmann::ordered_json response_to_json(const Response& r) {
  nlohmann::ordered_json usage = {{"prompt_tokens", r.usage.prompt_tokens},
                                  {"completion_tokens", r.usage.completion_tokens}};
  if (r.usage.reasoning_tokens > 0) usage["reasoning_tokens"] = r.usage.reasoning_tokens;
  if (!r.usage.reported) usage["reported"] = false;
  nlohmann::ordered_json j = {{"text", r.text},
                              {"finish_reason", r.finish_reason},
                              {"usage", std::move(usage)},
                              {"latency_seconds", r.latency_seconds},
                              {"model", r.model},
                              {"backend", r.backend},
                              {"simulated", r.simulated},
                              {"injected_fault", r.injected_fault}};
  // Newer fields only where they say something, so older cassettes stay as they were.
  if (!r.reasoning.empty()) j["reasoning"] = r.reasoning;
  if (!r.notes.empty()) j["notes"] = r.notes;
  if (r.streamed) {
    j["streamed"] = true;
    j["first_token_seconds"] = r.first_token_seconds;
    nlohmann::ordered_json pieces = nlohmann::ordered_json::array();
    for (const StreamDelta& d : r.stream) {
      nlohmann::ordered_json piece = {{"at_seconds", d.at_seconds}, {"text", d.text}};
      if (!d.reasoning.empty()) piece["reasoning"] = d.reasoning;
      pieces.push_back(std::move(piece));
    }
    j["stream"] = std::move(pieces);
  }
  return j;
}

// Reads `key` of `object` as T; a missing optional key gives `fallback`, a wrong type throws.
template <typename T>
T field(const json& object, const char* key, const std::string& where, std::optional<T> fallback = std::nullopt) {
  const auto it = object.find(key);
  if (it == object.end()) {
    if (fallback) return *fallback;
    throw std::runtime_error(fmt::format("{}: missing \"{}\"", where, key));
  }
  try {
    return it->get<T>();
  } catch (const json::exception&) {
    throw std::runtime_error(fmt::format("{}: \"{}\" has the wrong type", where, key));
  }
}

Response response_from_json(const json& j, const std::string& where) {
  if (!j.is_object()) throw std::runtime_error(where + " is not an object");
  Response r;
  r.text = field<std::string>(j, "text", where);
  r.finish_reason = field<std::string>(j, "finish_reason", where, "");
  if (const auto usage = j.find("usage"); usage != j.end()) {
    // A count like a server's: 0 to a billion (a cassette edited to -5 would print "-5 tokens").
    const auto count = [&](const char* key) {
      const int n = field<int>(*usage, key, where + ".usage", 0);
      if (n < 0 || n > wire::kMaxTokenCount) {
        throw std::runtime_error(
            fmt::format("{}.usage: \"{}\" is {}, not a token count (0 to {})", where, key, n, wire::kMaxTokenCount));
      }
      return n;
    };
    r.usage.prompt_tokens = count("prompt_tokens");
    r.usage.completion_tokens = count("completion_tokens");
    r.usage.reasoning_tokens = count("reasoning_tokens");
    r.usage.reported = field<bool>(*usage, "reported", where + ".usage", true);
  }
  r.latency_seconds = field<double>(j, "latency_seconds", where, 0.0);
  r.model = field<std::string>(j, "model", where, "");
  r.backend = field<std::string>(j, "backend", where, "");
  r.simulated = field<bool>(j, "simulated", where, false);
  r.injected_fault = field<std::string>(j, "injected_fault", where, "");
  r.reasoning = field<std::string>(j, "reasoning", where, "");
  r.notes = field<std::vector<std::string>>(j, "notes", where, std::vector<std::string>{});
  r.streamed = field<bool>(j, "streamed", where, false);
  r.first_token_seconds = field<double>(j, "first_token_seconds", where, 0.0);
  if (const auto stream = j.find("stream"); stream != j.end()) {
    if (!stream->is_array()) throw std::runtime_error(where + ": \"stream\" is not a list");
    for (std::size_t i = 0; i < stream->size(); ++i) {
      const json& piece = (*stream)[i];
      const std::string at = fmt::format("{}.stream[{}]", where, i);
      if (!piece.is_object()) throw std::runtime_error(at + " is not an object");
      r.stream.push_back({field<double>(piece, "at_seconds", at, 0.0), field<std::string>(piece, "text", at, ""),
                          field<std::string>(piece, "reasoning", at, "")});
    }
  }
  return r;
}

}  // namespace

nlohmann::ordered_json cassette_to_json(const Cassette& cassette) {
  nlohmann::ordered_json exchanges = nlohmann::ordered_json::array();
  for (const Exchange& e : cassette.exchanges) {
    exchanges.push_back({{"fingerprint", e.fingerprint},
                         {"purpose", e.purpose},
                         {"request", nlohmann::ordered_json(e.request)},
                         {"response", response_to_json(e.response)}});
  }
  return {{"format", kCassetteFormat}, {"version", kCassetteVersion}, {"exchanges", std::move(exchanges)}};
}

Cassette cassette_from_json(const json& j) {
  if (!j.is_object() || j.value("format", "") != kCassetteFormat)
    throw std::runtime_error(fmt::format("not a cassette (no \"format\": \"{}\")", kCassetteFormat));
  if (const int version = field<int>(j, "version", "cassette"); version != kCassetteVersion)
    throw std::runtime_error(fmt::format("cassette version {} (this build reads {})", version, kCassetteVersion));
  const auto exchanges = j.find("exchanges");
  if (exchanges == j.end() || !exchanges->is_array()) throw std::runtime_error("cassette has no \"exchanges\" list");
  Cassette cassette;
  for (std::size_t i = 0; i < exchanges->size(); ++i) {
    const json& e = (*exchanges)[i];
    const std::string where = fmt::format("exchange {}", i + 1);
    if (!e.is_object()) throw std::runtime_error(where + " is not an object");
    Exchange exchange;
    exchange.fingerprint = field<std::string>(e, "fingerprint", where);
    exchange.purpose = field<std::string>(e, "purpose", where, "");
    exchange.request = e.value("request", json::object());
    if (const auto r = e.find("response"); r != e.end()) {
      exchange.response = response_from_json(*r, where + ".response");
    } else {
      throw std::runtime_error(where + ": missing \"response\"");
    }
    cassette.exchanges.push_back(std::move(exchange));
  }
  return cassette;
}

std::vector<std::string> cassette_models(const Cassette& cassette) {
  std::vector<std::string> models;
  for (const Exchange& e : cassette.exchanges) {
    const std::string model = e.request.is_object() ? e.request.value("model", "") : "";
    if (std::find(models.begin(), models.end(), model) == models.end()) models.push_back(model);
  }
  return models;
}

CassetteRead read_cassette(const std::string& path) {
  CassetteRead read;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    read.error = path + ": cannot open cassette";
    return read;
  }
  std::ostringstream text;
  text << in.rdbuf();
  const json j = json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    read.error = path + ": cassette is not valid JSON";
    return read;
  }
  try {
    read.cassette = cassette_from_json(j);
  } catch (const std::runtime_error& e) {
    read.error = path + ": " + e.what();
  }
  return read;
}

std::string write_cassette(const std::string& path, const Cassette& cassette) {
  // Indented, one field a line: cassettes are reviewed and diffed like code. Invalid UTF-8
  // in a recorded prompt is replaced, so writing never throws.
  return platform::write_file_atomically(
      path, cassette_to_json(cassette).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
}

}  // namespace nesy::llm
