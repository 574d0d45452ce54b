#pragma once

// Prompts are text files in resources/prompts/ (describe, formulate, translate,
// fix-problem, fix-program; docs/llm-prompts.md lists their placeholders) with `{{name}}`
// placeholders, filled by one function. Both mistakes a caller can make are errors naming
// the template: a placeholder without a value (with its line), and a value the template
// never asks for (a misspelt name would otherwise vanish silently).

#include <map>
#include <string>
#include <string_view>

namespace nesy::llm {

using TemplateValues = std::map<std::string, std::string, std::less<>>;

struct FilledPrompt {
  std::string text;
  std::string error;  // "prompts/formulate.txt:14: no value for the placeholder {{goal}}"
  [[nodiscard]] bool ok() const { return error.empty(); }
};

// Replaces every `{{name}}` (name: letters, digits, '_' and '-'; spaces inside the braces
// allowed) by its value. Values are inserted as they are, never scanned for placeholders.
// `file` names the template in errors.
[[nodiscard]] FilledPrompt fill_template(std::string_view text, const std::string& file, const TemplateValues& values);

// Reads resources/prompts/NAME.txt (about::resource_path) and fills it.
[[nodiscard]] FilledPrompt fill_prompt(const std::string& name, const TemplateValues& values);

}  // namespace nesy::llm
