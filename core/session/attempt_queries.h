#pragma once

// Questions every reader of a session asks of its attempts, answered once.

#include "session/session.h"
#include "session/stage.h"

namespace nesy::session {

// The latest attempt of `stage`, or nullptr when there is none.
[[nodiscard]] const Attempt* last_attempt(const Session& session, Stage stage);
// The latest attempt of any stage of `loop`'s replanning loop (loop_of(stage) == loop:
// Stage::Formulate or Stage::Translate), or nullptr.
[[nodiscard]] const Attempt* last_attempt_in_loop(const Session& session, Stage loop);
// The number of the latest attempt of `stage`, 0 when there is none.
[[nodiscard]] int last_attempt_number(const Session& session, Stage stage);

}  // namespace nesy::session
