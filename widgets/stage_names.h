#pragma once

#include <QString>
#include <string_view>

#include "pipeline/stage.h"

namespace nesy::widgets {

// A stage as the operator reads it, in the interface's language ("dry-run" → "모의 실행").
// Session files and logs keep core's stable names; only what is shown is translated.
[[nodiscard]] QString stageDisplayName(pipeline::Stage stage);
// The same for a stage name as an attempt records it; an unknown name is shown as it is.
[[nodiscard]] QString stageDisplayName(std::string_view stage);

}  // namespace nesy::widgets
