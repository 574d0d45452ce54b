#pragma once

#include <absl/container/flat_hash_map.h>
#include <string_view>

namespace nesy::pddl {

// A map keyed by names that live in an AST (or any text) which outlives the map: no key
// is copied, and lookups take a string_view. Open addressing: no allocation per entry,
// which the checker's 5 MB problems need (docs/benchmarks.md).
template <class V>
using NameMap = absl::flat_hash_map<std::string_view, V>;

}  // namespace nesy::pddl
