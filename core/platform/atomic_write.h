#pragma once

// Replaces a file's content all at once: the text goes to a temporary file in the same
// folder, is flushed to disk, and is renamed over the target. Readers see the old file or
// the new one, never a half-written one, and a crash mid-write leaves the old file intact.
//
// A symbolic link is written through (its target is replaced; the link stays); only a
// regular file is replaced — a device, folder, pipe or socket at the path is refused with a
// message; a replaced file keeps its permissions (and owner, when running as root); a new
// file gets 0666 less the umask, as any program's would.

#include <string>
#include <string_view>

namespace nesy::platform {

// Empty on success, else one line naming the file and the reason.
[[nodiscard]] std::string write_file_atomically(const std::string& path, std::string_view content);

}  // namespace nesy::platform
