#pragma once

// Reading a JSON document field by field with the JSON Pointer path of every value, so
// that an error in a scene file says exactly where it is: "stack.scene.json: /objects/2/on:
// expected a string, found number". nlohmann's own exceptions do not carry the path.

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace nesy::world::detail {

// Thrown by JsonNode; what() is "PATH: message" (PATH is "/" for the document itself).
class JsonError : public std::runtime_error {
 public:
  JsonError(const std::string& path, const std::string& message)
      : std::runtime_error((path.empty() ? "/" : path) + ": " + message), path_(path), message_(message) {}
  // Apart, for a reader that also says where in the text the path is (json_locate.h).
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  std::string path_;
  std::string message_;
};

class JsonNode {
 public:
  JsonNode(const nlohmann::json& value, std::string path) : value_(&value), path_(std::move(path)) {}

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const nlohmann::json& value() const { return *value_; }

  [[nodiscard]] JsonNode at(std::string_view key) const;                   // required member
  [[nodiscard]] std::optional<JsonNode> find(std::string_view key) const;  // optional member
  [[nodiscard]] std::vector<JsonNode> items() const;                       // the elements of an array
  // Refuses members other than `allowed`: a misspelt key ("color") is an error, not ignored.
  void only(std::initializer_list<std::string_view> allowed) const;

  [[nodiscard]] std::string string() const;
  [[nodiscard]] double number() const;
  [[nodiscard]] int integer() const;
  // A whole number ≥ 0 (a count: attempts, rounds, tokens).
  [[nodiscard]] int count() const;
  // A string that is one of `allowed`: an unknown value is named with the ones it may be.
  [[nodiscard]] std::string one_of(std::initializer_list<std::string_view> allowed) const;
  // An array of exactly n numbers.
  [[nodiscard]] std::vector<double> numbers(std::size_t n) const;

  [[noreturn]] void fail(const std::string& message) const { throw JsonError(path_, message); }

 private:
  void expect(nlohmann::json::value_t type, const char* what) const;
  const nlohmann::json* value_;
  std::string path_;
};

// Why nlohmann could not read `text`, located: a syntax error as nlohmann says it (it
// names the line and column); a number no double holds ("1e999", nlohmann's
// out_of_range 406, which carries no position) as "line L, column C: the number '1e999' is
// too large"; any other library error as its message. Every JSON reader of the project
// turns every library exception into one of these, never an abort.
[[nodiscard]] std::string json_read_error(std::string_view text, const nlohmann::json::exception& e);

}  // namespace nesy::world::detail
