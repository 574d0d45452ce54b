#pragma once

#include <QString>
#include <QStringList>

class QSettings;
class QWidget;

namespace nesy::widgets {

// Choosing the camera dock's live source (docs/operator-window.md, issue 9): the video devices there
// are, the two questions the dock's Source menu asks, and where the choice is kept between
// runs. The dock asks through replaceable choosers (CameraDock::setVideoFileChooser,
// setDevicePathChooser), so tests answer instead of a dialog.

// The capture nodes `directory`/videoN ("/dev/video0", "/dev/video2", …) in number order;
// none on a machine without cameras (CI).
[[nodiscard]] QStringList videoDevices(const QString& directory = QStringLiteral("/dev"));
// A video file from a file dialog starting in `startIn`; "" when cancelled.
[[nodiscard]] QString askVideoFile(QWidget* parent, const QString& startIn);
// A device path or index the operator types ("/dev/video2", "2"); "" when cancelled.
[[nodiscard]] QString askDevicePath(QWidget* parent, const QString& suggested);

// The only code that reads or writes the remembered source: QSettings key
// "camera/liveSource", a device or a video file; "" = the simulated camera.
[[nodiscard]] QString rememberedLiveSource(const QSettings& settings);
void rememberLiveSource(QSettings& settings, const QString& source);

}  // namespace nesy::widgets
