// Fuzz target for the LLM reply extractor (core/llm/extract): a chatty reply, from which the
// problem, the domain and the program are each extracted (fenced blocks of any info string,
// unfenced `(define ...` in prose, runs of Python-looking lines, unclosed fences, the last
// complete candidate).
//
// Beyond "no crash, no sanitizer report, no leak, no hang", a broken invariant is
// __builtin_trap() (libFuzzer saves the input). For each of the three artifacts:
//  - a block or a one-line error, never both; a block came from at least one candidate;
//  - the block's text has LF line endings only, ends in '\n' (or is empty), has no blank
//    first or last line; its fence info is lower-case; unfenced PDDL that is complete
//    starts with '(' and ends with ")\n";
//  - line endings do not matter: the reply with CRLF/CR already turned into LF, and that
//    again with every LF as CRLF, extract to the same result;
//  - what was extracted extracts again from a ```pddl / ```python block around it, to the
//    same text (when it holds no fence of its own): the pipeline shows and re-checks the
//    artifact, and re-asking with it must not change it.

#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "llm/extract.h"

namespace {

using namespace nesy;

[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "fuzz_reply: invariant broken: %s\n%s\n", what, detail.c_str());
  __builtin_trap();
}

bool same(const llm::ExtractResult& a, const llm::ExtractResult& b) {
  if (a.ok() != b.ok() || a.error != b.error) return false;
  if (!a.ok()) return true;
  const llm::Extraction &x = *a.block, &y = *b.block;
  return x.text == y.text && x.fence_info == y.fence_info && x.fenced == y.fenced && x.complete == y.complete &&
         x.candidates == y.candidates;
}

std::string lf_only(std::string_view in) {
  std::string out;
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

std::string crlf(std::string_view lf) {
  std::string out;
  for (const char c : lf) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

bool blank(std::string_view line) {
  return line.find_first_not_of(" \t") == std::string_view::npos;
}

void check_shape(const llm::ExtractResult& r) {
  if (!r.ok()) {
    if (r.error.empty() || r.error.find('\n') != std::string::npos) fail("no block and not a one-line error", r.error);
    return;
  }
  if (!r.error.empty()) fail("a block and an error", r.error);
  const llm::Extraction& e = *r.block;
  if (e.candidates == 0) fail("a block from no candidate");
  if (e.text.find('\r') != std::string::npos) fail("a CR in the extracted text", e.text);
  for (const char c : e.fence_info)
    if (std::isupper(static_cast<unsigned char>(c))) fail("fence info not lower-case", e.fence_info);
  if (e.text.empty()) return;
  if (e.text.back() != '\n') fail("extracted text does not end in a newline", e.text);
  const std::string_view t(e.text);
  if (blank(t.substr(0, t.find('\n')))) fail("a blank first line", e.text);
  const std::string_view body = t.substr(0, t.size() - 1);
  if (blank(body.substr(body.rfind('\n') + 1))) fail("a blank last line", e.text);
}

void check_artifact(std::string_view reply, llm::Artifact want) {
  const llm::ExtractResult r = llm::extract(reply, want);
  check_shape(r);

  const std::string lf = lf_only(reply);
  if (!same(r, llm::extract(lf, want))) fail("CR/CRLF line endings change the extraction");
  if (!same(r, llm::extract(crlf(lf), want))) fail("CRLF line endings change the extraction");
  if (!r.ok()) return;

  const llm::Extraction& e = *r.block;
  const bool pddl = want != llm::Artifact::Program;
  if (pddl && !e.fenced && e.complete && (e.text.front() != '(' || !e.text.ends_with(")\n")))
    fail("complete unfenced PDDL that is not one parenthesised form", e.text);

  // A fence or a glued closing fence inside the text would end the wrapping block early.
  if (e.text.find("```") != std::string::npos || e.text.find("~~~") != std::string::npos) return;
  const std::string wrapped = std::string(pddl ? "```pddl\n" : "```python\n") + e.text + "```\n";
  const llm::ExtractResult again = llm::extract(wrapped, want);
  if (!again.ok() || again.block->text != e.text)
    fail("the extraction does not extract again from its own block", wrapped);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view reply(reinterpret_cast<const char*>(data), size);
  check_artifact(reply, llm::Artifact::Problem);
  check_artifact(reply, llm::Artifact::Domain);
  check_artifact(reply, llm::Artifact::Program);
  return 0;
}
