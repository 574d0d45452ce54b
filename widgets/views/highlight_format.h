#pragma once

#include <QColor>
#include <QTextCharFormat>

namespace nesy::widgets {

// A syntax-highlighting format that follows the palette: `dark` on a dark theme's base
// colour, `light` otherwise (the PDDL and program highlighters).
[[nodiscard]] QTextCharFormat highlightFormat(const QColor& light, const QColor& dark, bool bold = false,
                                              bool italic = false);

}  // namespace nesy::widgets
