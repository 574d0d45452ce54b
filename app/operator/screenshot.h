#pragma once

#include <QSize>
#include <QString>

class QWidget;

namespace nesy::app {

// Shows `window` at `size`, lets it lay out and paint, grabs it with QWidget::grab and saves
// the PNG at `path`. Returns an error message, empty on success; one when the window could
// not be made `size` (its minimum size is larger).
[[nodiscard]] QString saveScreenshot(QWidget& window, const QSize& size, const QString& path);

}  // namespace nesy::app
