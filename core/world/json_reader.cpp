#include "world/json_reader.h"

#include <algorithm>
#include <cmath>

#include "world/names.h"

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
      JsonNode(*value_, path_ + "/" + escape(key))
          .fail("unknown key '" + shown(key) + "' (expected one of: " + list + ")");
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

int JsonNode::count() const {
  const int v = integer();
  if (v < 0) fail("expected a count (0 or more), found " + value_->dump());
  return v;
}

std::string JsonNode::one_of(std::initializer_list<std::string_view> allowed) const {
  std::string v = string();
  std::string list;
  for (const std::string_view a : allowed) {
    if (a == v) return v;
    list += (list.empty() ? "" : ", ") + (a.empty() ? std::string("\"\"") : std::string(a));
  }
  fail("unknown value " + value_->dump() + " (expected one of: " + list + ")");
}

std::vector<double> JsonNode::numbers(std::size_t n) const {
  const std::vector<JsonNode> elements = items();
  if (elements.size() != n)
    fail("expected " + std::to_string(n) + " numbers, found " + std::to_string(elements.size()));
  std::vector<double> out;
  for (const JsonNode& e : elements) out.push_back(e.number());
  return out;
}

namespace {

bool is_number_char(char c) {
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}

// Where the number token `number` first stands as a value in `text` (not inside a string
// or a longer number): 1-based line and column, or {0, 0}.
std::pair<std::size_t, std::size_t> number_position(std::string_view text, std::string_view number) {
  bool in_string = false;
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
        column += 2;
        continue;
      }
      if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (text.substr(i, number.size()) == number && (i == 0 || !is_number_char(text[i - 1])) &&
               (i + number.size() == text.size() || !is_number_char(text[i + number.size()]))) {
      return {line, column};
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {0, 0};
}

}  // namespace

std::string json_read_error(std::string_view text, const nlohmann::json::exception& e) {
  if (dynamic_cast<const nlohmann::json::parse_error*>(&e) != nullptr)
    return std::string("not valid JSON: ") + e.what();
  const std::string what = e.what();
  if (e.id == 406) {
    // "[json.exception.out_of_range.406] number overflow parsing '1e999'"
    const std::size_t open = what.find('\'');
    const std::size_t close = what.rfind('\'');
    if (open != std::string::npos && close > open) {
      const std::string number = what.substr(open + 1, close - open - 1);
      const auto [line, column] = number_position(text, number);
      if (line > 0)
        return "line " + std::to_string(line) + ", column " + std::to_string(column) + ": the number '" + number +
               "' is too large";
      return "the number '" + number + "' is too large";
    }
  }
  return "not valid JSON: " + what;
}

}  // namespace nesy::world::detail
