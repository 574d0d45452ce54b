#include "script/error.h"

#include <fmt/format.h>

#include "script/utf8.h"

namespace nesy::script {

namespace {

// Frames shown at either end of a long traceback; deep recursion would otherwise bury the
// headline under hundreds of identical lines.
constexpr std::size_t kHeadFrames = 3;
constexpr std::size_t kTailFrames = 4;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

bool is_syntax(const std::string& type) {
  return type == "SyntaxError" || type == "IndentationError" || type == "TabError";
}

}  // namespace

ScriptError::ScriptError(std::string type, std::string message, int line, std::vector<TraceFrame> traceback)
    : std::runtime_error(type + ": " + message),
      type_(std::move(type)),
      message_(std::move(message)),
      line_(line),
      traceback_(std::move(traceback)) {}

std::string ScriptError::headline() const {
  if (line_ <= 0) return type_ + ": " + message_;
  return fmt::format("{}: {} (line {})", type_, message_, line_);
}

std::string ScriptError::failure_code() const {
  if (is_syntax(type_)) return "code.syntax";
  if (from_primitive) return primitive_code;
  // Asking the robot for a primitive it does not have (rw.pick_up, rw.place) is a primitive
  // failure, as the failure taxonomy (docs/diagnostics.md) counts it, not a type error.
  if (type_ == "AttributeError" && message_.starts_with("module 'rw' has no attribute")) return "code.primitive";
  if (type_ == "NameError" || type_ == "UnboundLocalError") return "code.name";
  return "code.type";
}

std::string_view source_line(std::string_view source, int line) {
  if (line <= 0) return {};
  if (source.starts_with("\xEF\xBB\xBF")) source.remove_prefix(3);
  // Lines end in "\n", "\r\n" or "\r", as the lexer reads them.
  const auto line_end = [&](std::size_t from) { return source.find_first_of("\r\n", from); };
  std::size_t start = 0;
  for (int i = 1; i < line; ++i) {
    const std::size_t end = line_end(start);
    if (end == std::string_view::npos) return {};
    start = end + (source.compare(end, 2, "\r\n") == 0 ? 2 : 1);
  }
  const std::size_t end = line_end(start);
  std::string_view text = source.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
  // A quoted line is for orientation, not a way to echo a 10 MB literal back.
  constexpr std::size_t kMaxQuoted = 200;
  if (text.size() > kMaxQuoted) {
    std::size_t cut = kMaxQuoted;
    while (cut > 0 && !utf8::is_lead(text[cut])) --cut;  // not inside a character
    text = text.substr(0, cut);
  }
  return text;
}

std::string format_error(const ScriptError& error, std::string_view source, std::string_view file) {
  std::string out;
  const auto quote = [&](int line) {
    const std::string_view text = trim(source_line(source, line));
    // A line that is not UTF-8 is not echoed (CPython shows none): the text goes to the LLM.
    if (!text.empty() && !utf8::validate(text)) out += fmt::format("    {}\n", text);
  };
  if (is_syntax(error.type())) {
    if (error.line() > 0) {
      out += fmt::format("  File \"{}\", line {}\n", file, error.line());
      quote(error.line());
    }
  } else if (!error.traceback().empty()) {
    out += "Traceback (most recent call last):\n";
    const auto& frames = error.traceback();
    const bool elide = frames.size() > kHeadFrames + kTailFrames;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (elide && i == kHeadFrames) {
        out += fmt::format("  [... {} more frames ...]\n", frames.size() - kHeadFrames - kTailFrames);
        i = frames.size() - kTailFrames;
      }
      out += fmt::format("  File \"{}\", line {}, in {}\n", file, frames[i].line, frames[i].function);
      quote(frames[i].line);
    }
  } else if (error.line() > 0) {
    // Found before the program ran (the static check): no call stack, but the line it is on.
    out += fmt::format("Traceback (most recent call last):\n  File \"{}\", line {}\n", file, error.line());
    quote(error.line());
  }
  out += error.headline();
  out += '\n';
  return out;
}

}  // namespace nesy::script
