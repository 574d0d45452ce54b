#pragma once

#include <optional>
#include <string>

#include "pddl/diagnostic.h"

namespace nesy::pddl {

// A file's path and its whole content.
struct SourceText {
  std::string path;
  std::string text;
};

// Reads a file; a missing, unreadable or oversized file is one pddl.input.* diagnostic.
[[nodiscard]] std::optional<SourceText> read_source(const std::string& path, Diagnostics& diagnostics);

inline constexpr std::size_t kMaxSourceBytes = std::size_t{256} << 20;  // 256 MiB

}  // namespace nesy::pddl
