#include "llm/extract.h"

#include <algorithm>
#include <cctype>
#include <vector>

namespace nesy::llm {

namespace {

std::string normalise_newlines(std::string_view in) {
  std::string out;
  out.reserve(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] == '\r') {
      out += '\n';
      if (i + 1 < in.size() && in[i + 1] == '\n') ++i;
    } else {
      out += in[i];
    }
  }
  return out;
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      if (start < text.size()) lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

// Blank lines around the block trimmed, one final newline.
std::string tidy(std::string_view block) {
  std::vector<std::string_view> lines = split_lines(block);
  while (!lines.empty() && trim(lines.front()).empty()) lines.erase(lines.begin());
  while (!lines.empty() && trim(lines.back()).empty()) lines.pop_back();
  std::string out;
  for (std::string_view l : lines) {
    out += l;
    out += '\n';
  }
  return out;
}

struct Fenced {
  std::string info;
  std::string content;
  bool closed = false;
};

// A fence line: optional indentation, then three or more ` or ~. Returns the marker length.
std::size_t fence_marker(std::string_view line, char& marker) {
  const std::string_view t = trim(line);
  if (t.size() < 3 || (t[0] != '`' && t[0] != '~')) return 0;
  marker = t[0];
  std::size_t n = 0;
  while (n < t.size() && t[n] == marker) ++n;
  return n >= 3 ? n : 0;
}

std::vector<Fenced> fenced_blocks(std::string_view text) {
  std::vector<Fenced> blocks;
  const std::vector<std::string_view> lines = split_lines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    char marker = 0;
    const std::size_t n = fence_marker(lines[i], marker);
    if (n == 0) continue;
    Fenced block;
    const std::string_view info = trim(trim(lines[i]).substr(n));
    block.info = lower(info.substr(0, info.find_first_of(" \t{")));
    const std::string closing(n, marker);
    for (++i; i < lines.size(); ++i) {
      const std::string_view t = trim(lines[i]);
      char m = 0;
      if (fence_marker(lines[i], m) >= n && m == marker && t.find_first_not_of(marker) == std::string_view::npos) {
        block.closed = true;
        break;
      }
      // "...))```": the fence glued to the last line of the block.
      if (t.size() > n && t.substr(t.size() - n) == closing) {
        block.content += std::string(lines[i].substr(0, lines[i].rfind(closing))) + "\n";
        block.closed = true;
        break;
      }
      block.content += std::string(lines[i]) + "\n";
    }
    blocks.push_back(std::move(block));
  }
  return blocks;
}

// The position of the next `(define (KIND` at or after `from`, case-insensitive, any
// whitespace inside; npos when there is none.
std::size_t find_define(const std::string& lowered, std::string_view kind, std::size_t from) {
  for (std::size_t at = lowered.find("(define", from); at != std::string::npos; at = lowered.find("(define", at + 1)) {
    std::size_t p = at + 7;
    while (p < lowered.size() && std::isspace(static_cast<unsigned char>(lowered[p]))) ++p;
    if (p >= lowered.size() || lowered[p] != '(') continue;
    ++p;
    while (p < lowered.size() && std::isspace(static_cast<unsigned char>(lowered[p]))) ++p;
    if (lowered.compare(p, kind.size(), kind) == 0) return at;
  }
  return std::string::npos;
}

// From the '(' at `start`: the position one past its balancing ')', or npos. Skips
// ';' comments, whose parentheses do not count.
std::size_t balanced_end(std::string_view text, std::size_t start) {
  int depth = 0;
  for (std::size_t i = start; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ';') {
      i = text.find('\n', i);
      if (i == std::string_view::npos) return std::string_view::npos;
    } else if (c == '(') {
      ++depth;
    } else if (c == ')') {
      if (--depth == 0) return i + 1;
    }
  }
  return std::string_view::npos;
}

struct Candidate {
  std::string text;
  std::string info;
  bool fenced = false;
  bool complete = false;
};

ExtractResult choose(std::vector<Candidate> candidates) {
  ExtractResult result;
  const auto last_complete =
      std::find_if(candidates.rbegin(), candidates.rend(), [](const Candidate& c) { return c.complete; });
  const Candidate& c = last_complete != candidates.rend() ? *last_complete : candidates.back();
  result.block = Extraction{tidy(c.text), c.info, c.fenced, c.complete, candidates.size()};
  return result;
}

bool is_pddl_info(const std::string& info) {
  return info == "pddl" || info == "lisp" || info == "scheme" || info == "clojure";
}

bool is_python_info(const std::string& info) {
  return info == "python" || info == "py" || info == "python3";
}

ExtractResult extract_pddl(const std::string& text, std::string_view kind) {
  std::vector<Candidate> candidates;
  const std::vector<Fenced> blocks = fenced_blocks(text);
  for (const Fenced& b : blocks) {
    const std::string lowered = lower(b.content);
    const std::size_t at = find_define(lowered, kind, 0);
    if (at == std::string::npos) continue;
    candidates.push_back({b.content, b.info, true, b.closed && balanced_end(b.content, at) != std::string::npos});
  }
  if (candidates.empty()) {
    // Unfenced: each `(define (KIND` up to its balancing ')'; an unbalanced one up to the
    // last ')' of the reply, so that trailing prose without parentheses is left out.
    const std::string lowered = lower(text);
    for (std::size_t at = find_define(lowered, kind, 0); at != std::string::npos;) {
      const std::size_t end = balanced_end(text, at);
      if (end != std::string::npos) {
        candidates.push_back({text.substr(at, end - at), "", false, true});
        at = find_define(lowered, kind, end);
      } else {
        const std::size_t last = text.rfind(')');
        candidates.push_back(
            {text.substr(at, last == std::string::npos || last < at ? std::string::npos : last - at + 1), "", false,
             false});
        break;
      }
    }
  }
  if (candidates.empty()) {
    for (const Fenced& b : blocks) {
      if (is_pddl_info(b.info)) candidates.push_back({b.content, b.info, true, false});
    }
  }
  if (candidates.empty()) {
    return ExtractResult{std::nullopt, "the reply contains no PDDL " + std::string(kind) + " (no '(define (" +
                                           std::string(kind) + "' and no ```pddl block)"};
  }
  return choose(std::move(candidates));
}

bool is_identifier_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_';
}
bool is_identifier_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

// Whether a line reads as a Python statement: a comment, a keyword statement, an
// assignment (`a = ...`, `a, b = ...`, `a += ...`) or a call (`f(...)`, `rw.pick(...)`).
// Prose ("Sure.", "Here is the program:") reads as none of these.
bool looks_like_code(std::string_view line) {
  const std::string_view t = trim(line);
  if (t.empty()) return false;
  if (t[0] == '#') return true;
  for (std::string_view kw : {"def ", "for ", "while ", "if ", "elif ", "else:", "return", "import ", "from "}) {
    if (t.substr(0, kw.size()) == kw) return t.back() == ':' || kw == "return" || kw == "import " || kw == "from ";
  }
  std::size_t i = 0;
  const auto identifier = [&] {
    if (i >= t.size() || !is_identifier_start(t[i])) return false;
    while (i < t.size() && is_identifier_char(t[i])) ++i;
    return true;
  };
  const auto spaces = [&] {
    while (i < t.size() && t[i] == ' ') ++i;
  };
  if (!identifier()) return false;
  // Dotted name for a call, or a target list for an assignment.
  while (i < t.size() && t[i] == '.') {
    ++i;
    if (!identifier()) return false;
  }
  spaces();
  if (i < t.size() && t[i] == '(') return t.back() == ')' || t.back() == ',' || t.find('#') != std::string_view::npos;
  while (i < t.size() && t[i] == ',') {
    ++i;
    spaces();
    if (!identifier()) return false;
    spaces();
  }
  if (i < t.size() && t[i] == '[') {  // a[i] = ...
    i = t.find(']', i);
    if (i == std::string_view::npos) return false;
    ++i;
    spaces();
  }
  if (i + 1 < t.size() && (t[i] == '+' || t[i] == '-' || t[i] == '*') && t[i + 1] == '=') return true;
  return i + 1 < t.size() && t[i] == '=' && t[i + 1] != '=';
}

ExtractResult extract_program(const std::string& text) {
  std::vector<Candidate> candidates;
  for (const Fenced& b : fenced_blocks(text)) {
    const bool pddl = find_define(lower(b.content), "", 0) != std::string::npos || is_pddl_info(b.info);
    if (is_python_info(b.info) || (b.info.empty() && !pddl)) candidates.push_back({b.content, b.info, true, b.closed});
  }
  if (candidates.empty()) {
    // Runs of code lines; indented lines and blank lines continue a run.
    const std::vector<std::string_view> lines = split_lines(text);
    std::string run;
    std::size_t pending_blank = 0;
    const auto flush = [&] {
      if (!run.empty()) candidates.push_back({run, "", false, true});
      run.clear();
      pending_blank = 0;
    };
    for (std::string_view line : lines) {
      const bool blank = trim(line).empty();
      const bool continuation = !run.empty() && !blank && (line[0] == ' ' || line[0] == '\t');
      if (looks_like_code(line) || continuation) {
        run += std::string(pending_blank, '\n');
        pending_blank = 0;
        run += std::string(line) + "\n";
      } else if (blank && !run.empty()) {
        ++pending_blank;
      } else {
        flush();
      }
    }
    flush();
  }
  if (candidates.empty())
    return ExtractResult{std::nullopt, "the reply contains no program (no ```python block and no line of code)"};
  return choose(std::move(candidates));
}

}  // namespace

ExtractResult extract(std::string_view reply, Artifact want) {
  std::string text = normalise_newlines(reply);
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // a UTF-8 byte order mark
  switch (want) {
    case Artifact::Problem:
      return extract_pddl(text, "problem");
    case Artifact::Domain:
      return extract_pddl(text, "domain");
    case Artifact::Program:
      return extract_program(text);
  }
  return {};
}

}  // namespace nesy::llm
