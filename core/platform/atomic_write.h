#pragma once

// Replaces a file's content all at once: the text goes to a temporary file in the same
// folder, is flushed to disk, and is renamed over the target. Readers see the old file or
// the new one, never a half-written one, and a crash mid-write leaves the old file intact.

#include <string>
#include <string_view>

namespace nesy::platform {

// Empty on success, else one line naming the file and the reason.
[[nodiscard]] std::string write_file_atomically(const std::string& path, std::string_view content);

}  // namespace nesy::platform
