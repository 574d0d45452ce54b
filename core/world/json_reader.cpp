#include "world/json_reader.h"

#include <algorithm>
#include <cmath>

namespace nesy::world::detail {

namespace {

std::string type_name(const nlohmann::json& j) {
  if (j.is_number()) return "number";  // nlohmann says "number" for all three number kinds anyway
  return j.type_name();
}

// JSON Pointer escaping (RFC 6901).
std::string escape(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

}  // namespace

void JsonNode::expect(nlohmann::json::value_t type, const char* what) const {
  const bool ok = type == nlohmann::json::value_t::number_float ? value_->is_number() : value_->type() == type;
  if (!ok) fail(std::string("expected ") + what + ", found " + type_name(*value_));
}

JsonNode JsonNode::at(std::string_view key) const {
  if (auto member = find(key)) return *member;
  fail("missing key '" + std::string(key) + "'");
}

std::optional<JsonNode> JsonNode::find(std::string_view key) const {
  expect(nlohmann::json::value_t::object, "an object");
  const auto it = value_->find(std::string(key));
  if (it == value_->end()) return std::nullopt;
  return JsonNode(*it, path_ + "/" + escape(key));
}

std::vector<JsonNode> JsonNode::items() const {
  expect(nlohmann::json::value_t::array, "an array");
  std::vector<JsonNode> out;
  for (std::size_t i = 0; i < value_->size(); ++i) out.emplace_back((*value_)[i], path_ + "/" + std::to_string(i));
  return out;
}

void JsonNode::only(std::initializer_list<std::string_view> allowed) const {
  expect(nlohmann::json::value_t::object, "an object");
  for (const auto& [key, unused] : value_->items()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      JsonNode(*value_, path_ + "/" + escape(key)).fail("unknown key '" + key + "' (expected one of: " + list + ")");
    }
  }
}

std::string JsonNode::string() const {
  expect(nlohmann::json::value_t::string, "a string");
  return value_->get<std::string>();
}

double JsonNode::number() const {
  expect(nlohmann::json::value_t::number_float, "a number");
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

int JsonNode::integer() const {
  const double v = number();
  if (v != std::floor(v) || std::abs(v) > 1e9) fail("expected a whole number, found " + value_->dump());
  return static_cast<int>(v);
}

std::vector<double> JsonNode::numbers(std::size_t n) const {
  const std::vector<JsonNode> elements = items();
  if (elements.size() != n)
    fail("expected " + std::to_string(n) + " numbers, found " + std::to_string(elements.size()));
  std::vector<double> out;
  for (const JsonNode& e : elements) out.push_back(e.number());
  return out;
}

}  // namespace nesy::world::detail
