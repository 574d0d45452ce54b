#include "pddl/diagnostic_format.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace nesy::pddl {
namespace {

std::string location(const std::string& file, const SourceRange& range) {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (range.valid()) out += ":" + std::to_string(range.begin.line) + ":" + std::to_string(range.begin.column);
  return out;
}

// Long lines (a 5 MB problem on one line) are cut around the caret.
void append_snippet(std::string& out, std::string_view source, const SourceRange& range) {
  if (!range.valid() || source.empty()) return;
  std::string_view line = line_of(source, range.begin.line);
  std::size_t caret = range.begin.column - 1;
  std::size_t width = 1;
  if (range.end.line == range.begin.line && range.end.column > range.begin.column) {
    width = range.end.column - range.begin.column;
  }
  constexpr std::size_t kMax = 160;
  std::size_t shift = 0;
  if (line.size() > kMax) {
    shift = caret > kMax / 2 ? caret - kMax / 2 : 0;
    line = line.substr(shift, kMax);
    caret -= shift;
  }
  if (caret > line.size()) caret = line.size();
  width = std::max<std::size_t>(1, std::min(width, line.size() > caret ? line.size() - caret : 1));
  // Appended piece by piece: g++ 12 -O3 warns falsely (-Wrestrict) on chained '+' here.
  const std::string number = std::to_string(range.begin.line);
  out.append(" ").append(number).append(" | ");
  for (char c : line) out.push_back(c == '\t' ? ' ' : c);  // a tab as one column keeps the caret aligned
  out.append("\n ").append(number.size(), ' ').append(" | ").append(caret, ' ').append("^");
  out.append(width - 1, '~').append("\n");
}

}  // namespace

std::string_view line_of(std::string_view text, std::uint32_t line) {
  std::size_t start = 0;
  for (std::uint32_t l = 1; l < line; ++l) {
    start = text.find('\n', start);
    if (start == std::string_view::npos) return {};
    ++start;
  }
  std::size_t end = text.find('\n', start);
  if (end == std::string_view::npos) end = text.size();
  std::string_view out = text.substr(start, end - start);
  if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
  return out;
}

std::string format_diagnostic(const Diagnostic& d, std::string_view source) {
  std::string out =
      location(d.file, d.range) + ": " + std::string(to_string(d.severity)) + ": " + d.message + " [" + d.code + "]\n";
  append_snippet(out, source, d.range);
  for (const DiagnosticNote& n : d.notes) {
    out += location(n.file, n.range) + ": note: " + n.message + "\n";
    if (n.file == d.file) append_snippet(out, source, n.range);
  }
  if (!d.hint.empty()) out += "  hint: " + d.hint + "\n";
  return out;
}

std::string diagnostics_to_json(const std::vector<Diagnostic>& diagnostics) {
  nlohmann::json list = nlohmann::json::array();
  for (const Diagnostic& d : diagnostics) {
    nlohmann::json notes = nlohmann::json::array();
    for (const DiagnosticNote& n : d.notes) {
      notes.push_back(
          {{"file", n.file}, {"line", n.range.begin.line}, {"column", n.range.begin.column}, {"message", n.message}});
    }
    list.push_back({{"severity", std::string(to_string(d.severity))},
                    {"code", d.code},
                    {"file", d.file},
                    {"line", d.range.begin.line},
                    {"column", d.range.begin.column},
                    {"end_line", d.range.end.line},
                    {"end_column", d.range.end.column},
                    {"message", d.message},
                    {"hint", d.hint},
                    {"notes", notes}});
  }
  // Invalid UTF-8 in a message (quoted from a broken file) must not abort the output.
  return nlohmann::json{{"diagnostics", list}}.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace nesy::pddl
