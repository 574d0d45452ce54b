#pragma once

// The memory this process really holds, for limits that must stop work before the
// kernel's OOM killer does: what counts is the resident set, not what our tables think
// they allocated (allocator slack, fragmentation and libraries count too).

#include <cstddef>

namespace nesy::platform {

// Resident set size in bytes (Linux /proc/self/statm); 0 when it cannot be read.
[[nodiscard]] std::size_t resident_bytes();

}  // namespace nesy::platform
