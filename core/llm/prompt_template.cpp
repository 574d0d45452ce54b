#include "llm/prompt_template.h"

#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include "about/resource_path.h"

namespace nesy::llm {

namespace {

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

}  // namespace

FilledPrompt fill_template(std::string_view text, const std::string& file, const TemplateValues& values) {
  FilledPrompt out;
  std::set<std::string, std::less<>> used;
  std::size_t line = 1;
  std::size_t at = 0;
  const auto fail = [&](const std::string& message) {
    out.text.clear();
    out.error = file + ":" + std::to_string(line) + ": " + message;
    return out;
  };
  while (at < text.size()) {
    const std::size_t open = text.find("{{", at);
    const std::string_view literal =
        text.substr(at, open == std::string_view::npos ? std::string_view::npos : open - at);
    out.text += literal;
    for (char c : literal) line += c == '\n' ? 1 : 0;
    if (open == std::string_view::npos) break;
    const std::size_t close = text.find("}}", open + 2);
    const std::size_t newline = text.find('\n', open);
    if (close == std::string_view::npos || (newline != std::string_view::npos && newline < close))
      return fail("'{{' is not closed by '}}' on the same line");
    const std::string_view name = trim(text.substr(open + 2, close - open - 2));
    for (char c : name) {
      if (!is_name_char(c))
        return fail("'{{" + std::string(name) + "}}' is not a placeholder name (letters, digits, _ and -)");
    }
    if (name.empty()) return fail("an empty placeholder '{{}}'");
    const auto value = values.find(name);
    if (value == values.end()) return fail("no value for the placeholder {{" + std::string(name) + "}}");
    out.text += value->second;
    used.insert(std::string(name));
    at = close + 2;
  }
  for (const auto& [name, unused] : values) {
    if (used.count(name) == 0) {
      out.text.clear();
      out.error = file + ": a value for '" + name + "' was given, but the template has no {{" + name + "}}";
      return out;
    }
  }
  return out;
}

FilledPrompt fill_prompt(const std::string& name, const TemplateValues& values) {
  const std::string path = about::resource_path("prompts/" + name + ".txt");
  std::ifstream in(path, std::ios::binary);
  if (!in) return FilledPrompt{{}, path + ": cannot open the prompt template"};
  std::ostringstream text;
  text << in.rdbuf();
  return fill_template(text.str(), "prompts/" + name + ".txt", values);
}

}  // namespace nesy::llm
