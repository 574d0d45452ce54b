#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "pddl/source_range.h"

namespace nesy::pddl {

enum class Severity { Error, Warning, Note };

[[nodiscard]] std::string_view to_string(Severity severity);

// A secondary location that explains a diagnostic ("'(' opened here").
struct DiagnosticNote {
  std::string file;
  SourceRange range;
  std::string message;
};

// One finding about a source text. `code` is stable (listed in docs/diagnostics.md) so
// that tests, the replanning loop and the GUI can act on it without parsing `message`.
struct Diagnostic {
  Severity severity = Severity::Error;
  std::string code;
  std::string file;
  SourceRange range;
  std::string message;
  std::string hint;  // optional: what to change, e.g. "did you mean 'blue_block'?"
  std::vector<DiagnosticNote> notes;
};

// Collects diagnostics in the order they are found. Caps the number kept so that
// pathological input (100 MB of '(') cannot produce gigabytes of messages; the cap is
// reported as a final diagnostic of its own.
class Diagnostics {
 public:
  static constexpr std::size_t kDefaultLimit = 200;

  explicit Diagnostics(std::size_t limit = kDefaultLimit) : limit_(limit) {}

  // Returns the stored diagnostic so callers can attach notes, or nullptr once the cap
  // has been reached (the diagnostic is then counted but dropped).
  Diagnostic* add(Diagnostic diagnostic);
  Diagnostic* error(std::string code, std::string file, SourceRange range, std::string message, std::string hint = {});
  Diagnostic* warning(std::string code, std::string file, SourceRange range, std::string message,
                      std::string hint = {});

  [[nodiscard]] const std::vector<Diagnostic>& items() const { return items_; }
  [[nodiscard]] std::size_t error_count() const { return errors_; }
  [[nodiscard]] std::size_t warning_count() const { return warnings_; }
  [[nodiscard]] bool has_errors() const { return errors_ > 0; }
  [[nodiscard]] bool empty() const { return items_.empty(); }
  [[nodiscard]] std::size_t dropped() const { return dropped_; }
  // The next diagnostic would be dropped.
  [[nodiscard]] bool full() const { return items_.size() >= limit_; }

  void append(const Diagnostics& other);

 private:
  std::vector<Diagnostic> items_;
  std::size_t limit_;
  std::size_t errors_ = 0;
  std::size_t warnings_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace nesy::pddl
