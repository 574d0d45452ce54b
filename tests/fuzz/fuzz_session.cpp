// Fuzz target for the session reader (core/session/session_file): the text of a `*.nesy`,
// through parse_session — the JSON with its depth bound, the version check, the migrations
// from versions 1–3 and the reader of every member (the embedded scenes go through the scene
// reader).
//
// Beyond "no crash, no sanitizer report, no leak, no hang", a broken invariant is
// __builtin_trap() (libFuzzer saves the input):
//  - the result is a session or an error, never both; the error is one line, names the
//    file and is short (parse_session's one_line); a refused file is never "migrated";
//  - a loaded session (migrated or not) writes, and what write_session writes loads again
//    as the current version, not migrated, and as the same session. The embedded scenes
//    are compared by their written text (write_scene rounds positions to 1e-6 m), so the
//    second write must also give the same text: write ∘ read is a fixpoint after one trip.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

#include "session/session_file.h"
#include "world/scene_file.h"

namespace {

using namespace nesy;

[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "fuzz_session: invariant broken: %s\n%s\n", what, detail.c_str());
  __builtin_trap();
}

// The session without its scenes, which are compared by their written text.
session::Session without_scenes(session::Session s) {
  s.scene = {};
  s.final_world.reset();
  return s;
}

bool same_scenes(const session::Session& a, const session::Session& b) {
  if (world::write_scene(a.scene) != world::write_scene(b.scene)) return false;
  if (a.final_world.has_value() != b.final_world.has_value()) return false;
  return !a.final_world || world::write_scene(world::Scene{"final", "", *a.final_world, {}}) ==
                               world::write_scene(world::Scene{"final", "", *b.final_world, {}});
}

void check_error_line(const session::SessionLoad& load) {
  if (load.ok() == !load.error.empty()) fail("a session and an error, or neither", load.error);
  if (load.ok()) return;
  if (load.migrated) fail("a refused file marked as migrated");
  if (!load.error.starts_with("fuzz.nesy:")) fail("an error that does not name the file", load.error);
  // one_line: at most 400 bytes and an ellipsis (3 bytes), no control characters.
  if (load.error.size() > 403) fail("an error line longer than 400 bytes", load.error);
  for (const char c : load.error)
    if (static_cast<unsigned char>(c) < 0x20) fail("a control character in the error line", load.error);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const session::SessionLoad load = session::parse_session(text, "fuzz.nesy");
  check_error_line(load);
  if (!load.ok()) return 0;
  if (load.migrated != (load.version_read < session::kSessionVersion)) fail("migrated does not match the version read");

  std::string written;
  try {
    written = session::write_session(*load.session);
  } catch (const std::exception& e) {
    fail("write_session throws on a session parse_session accepted", e.what());
  }
  const session::SessionLoad again = session::parse_session(written, "fuzz.nesy");
  if (!again.ok()) fail("write_session output does not load", again.error + "\n" + written);
  if (again.migrated || again.version_read != session::kSessionVersion)
    fail("write_session does not write the current version");
  if (!(without_scenes(*again.session) == without_scenes(*load.session)))
    fail("the written session loads as another session", written);
  if (!same_scenes(*again.session, *load.session)) fail("the written session's scenes load as other scenes", written);
  if (session::write_session(*again.session) != written) fail("write_session is not a fixpoint after one round trip");
  return 0;
}
