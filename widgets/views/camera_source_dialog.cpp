#include "widgets/views/camera_source_dialog.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QInputDialog>
#include <QRegularExpression>
#include <QSettings>
#include <algorithm>
#include <utility>
#include <vector>

namespace nesy::widgets {

namespace {

const QString kLiveSourceKey = QStringLiteral("camera/liveSource");

}  // namespace

QStringList videoDevices(const QString& directory) {
  static const QRegularExpression node(QStringLiteral("^video(\\d+)$"));
  // Device nodes are "system" entries to QDir; plain files stand in for them in tests.
  const QDir dir(directory);
  std::vector<std::pair<int, QString>> found;
  for (const QString& name :
       dir.entryList({QStringLiteral("video*")}, QDir::System | QDir::Files | QDir::NoDotAndDotDot)) {
    const QRegularExpressionMatch m = node.match(name);
    if (m.hasMatch()) found.emplace_back(m.captured(1).toInt(), dir.filePath(name));
  }
  std::sort(found.begin(), found.end());  // video2 before video10
  QStringList paths;
  for (auto& [number, path] : found) paths << std::move(path);
  return paths;
}

QString askVideoFile(QWidget* parent, const QString& startIn) {
  QFileDialog dialog(parent, QCoreApplication::translate("nesy::widgets::CameraSource", "Open a Video File"), startIn,
                     QCoreApplication::translate("nesy::widgets::CameraSource",
                                                 "Videos (*.avi *.mp4 *.mkv *.mov *.webm *.m4v);;All files (*)"));
  dialog.setObjectName(QStringLiteral("videoFileDialog"));
  dialog.setOption(QFileDialog::DontUseNativeDialog);  // the same dialog everywhere
  dialog.setFileMode(QFileDialog::ExistingFile);
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return {};
  return dialog.selectedFiles().constFirst();
}

QString askDevicePath(QWidget* parent, const QString& suggested) {
  QInputDialog dialog(parent);
  dialog.setObjectName(QStringLiteral("videoDeviceDialog"));
  dialog.setWindowTitle(QCoreApplication::translate("nesy::widgets::CameraSource", "Video Device"));
  dialog.setLabelText(
      QCoreApplication::translate("nesy::widgets::CameraSource", "Device &path or index (/dev/video0 or 0):"));
  dialog.setTextValue(suggested);
  if (dialog.exec() != QDialog::Accepted) return {};
  return dialog.textValue().trimmed();
}

QString rememberedLiveSource(const QSettings& settings) {
  return settings.value(kLiveSourceKey).toString();
}

void rememberLiveSource(QSettings& settings, const QString& source) {
  settings.setValue(kLiveSourceKey, source);
}

}  // namespace nesy::widgets
