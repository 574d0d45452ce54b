#pragma once

#include <QString>
#include <string_view>

#include "session/stage.h"

namespace nesy::widgets {

// A stage as the operator reads it, in the interface's language ("dry-run" → "모의 실행").
// Session files and logs keep core's stable names; only what is shown is translated.
[[nodiscard]] QString stageDisplayName(session::Stage stage);

}  // namespace nesy::widgets
