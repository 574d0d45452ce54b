#pragma once

// The replanning policy's limits (docs/pipeline.md, "Replanning"): one type wherever they are
// set or read — the CLI's flags, the window's settings, the parts a pipeline is built from,
// the pipeline itself, the benchmark — and the session records them as they were. Copied
// whole, so a new limit cannot be forgotten in one of those places.

namespace nesy::session {

struct ReplanLimits {
  // Re-prompts per LLM loop after its first answer (the problem loop: formulate → check →
  // plan; the program loop: translate → check-code → dry-run), as in the paper: 4.
  int max_replans = 4;
  // After the program loop's attempts are exhausted, the built-in deterministic translator is
  // tried. Off by default: the paper's protocol has no such fallback.
  bool fallback_translator = false;
  friend bool operator==(const ReplanLimits&, const ReplanLimits&) = default;
};

}  // namespace nesy::session
