#pragma once

// CPython 3.11's backslash escapes in (non-raw) str literals: \\ \' \" \a \b \f \n \r \t \v,
// \ooo (1-3 octal digits), \xhh, \uXXXX, \UXXXXXXXX. Unknown escapes (\q) stay as written,
// as CPython keeps them (it warns). \N{NAME} needs the Unicode name table, which the sandbox
// does not carry: it is refused by name (docs/script.md, "Differences from CPython").

#include <cstddef>
#include <string>
#include <string_view>

namespace nesy::script {

struct EscapeResult {
  std::size_t length = 0;  // bytes of `text` the escape took, the backslash included
  std::string error;       // "" or the SyntaxError message, worded like CPython's
};

// Decodes the escape at text[0] == '\\' (text runs to the end of the literal or beyond),
// appending its value to `out`; `quote` ends the literal (a \N{ scan stops there). `position` is where the backslash is
// in the literal as CPython counts it for its "(unicode error) ... in position A-B" message.
EscapeResult decode_escape(std::string_view text, std::size_t position, char quote, std::string& out);

}  // namespace nesy::script
