#pragma once

#include <QFont>

namespace nesy::widgets {

// The fixed-pitch font of every text artifact (PDDL, programs, diagnostics locations).
[[nodiscard]] QFont codeFont();

}  // namespace nesy::widgets
