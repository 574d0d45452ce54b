#pragma once

// Session files (`*.nesy`, docs/session.md): a Session as JSON with `format` and `version`
// first. Format, versions and migration in docs/session.md. Loading reports the first
// problem as one line "FILE: JSON-PATH: message", like world::parse_scene, never throws,
// and returns no session for a bad file. Saving is atomic (platform/atomic_write.h).

#include <optional>
#include <string>
#include <string_view>

#include "session/session.h"

namespace nesy::session {

inline constexpr const char* kSessionFormat = "nesyplan-session";
inline constexpr int kSessionVersion = 4;  // 3: edited_detections; 4: streaming, reasoning, provider
// The oldest version this build still reads (migrated in memory on load).
inline constexpr int kOldestSessionVersion = 1;

struct SessionLoad {
  std::optional<Session> session;
  std::string error;      // "run.nesy: /attempts/2/prompt_tokens: expected a number, found string"
  int version_read = 0;   // the file's version, once it was read (also when loading failed later)
  bool migrated = false;  // read from an older version; saving writes kSessionVersion
  [[nodiscard]] bool ok() const { return session.has_value(); }
};

// Two-space-indented JSON. Text that is not valid UTF-8 is written with U+FFFD in its
// place (JSON cannot hold it); doubles that are not finite are written as 0 (nor those).
[[nodiscard]] std::string write_session(const Session& session);

// `file` is used in messages only.
[[nodiscard]] SessionLoad parse_session(std::string_view text, const std::string& file);
[[nodiscard]] SessionLoad load_session(const std::string& path);

// "" on success, else one line naming the file and the reason. Written atomically: a
// temporary file beside `path`, flushed, then renamed over it; a crash leaves the old file.
[[nodiscard]] std::string save_session(const Session& session, const std::string& path);

}  // namespace nesy::session
