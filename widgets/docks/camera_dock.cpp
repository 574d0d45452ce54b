#include "widgets/docks/camera_dock.h"

#include <QHBoxLayout>
#include <QToolButton>
#include <QVBoxLayout>

#include "widgets/views/camera_frame_view.h"
#include "widgets/views/placeholder_view.h"

namespace nesy::widgets {

namespace {

QToolButton* makeToggle(const QString& text, const char* objectName, QWidget* parent) {
  auto* button = new QToolButton(parent);
  button->setObjectName(QString::fromLatin1(objectName));
  button->setText(text);
  button->setCheckable(true);
  button->setEnabled(false);
  button->setToolTip(CameraDock::tr("Not available yet: arrives with perception."));
  return button;
}

}  // namespace

CameraDock::CameraDock(QWidget* parent) : QDockWidget(tr("Camera"), parent) {
  setObjectName(QStringLiteral("cameraDock"));

  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(4);

  view_ =
      new PlaceholderView(tr("No camera frame"), tr("The camera image with detection boxes and labels appears here."),
                          PlaceholderView::Tone::Dark, body);
  view_->setObjectName(QStringLiteral("cameraView"));
  layout->addWidget(view_, 1);
  frame_ = new CameraFrameView(body);
  frame_->hide();
  layout->addWidget(frame_, 1);

  auto* toggles = new QHBoxLayout;
  toggles->setSpacing(4);
  masks_ = makeToggle(tr("Masks"), "masksButton", body);
  depth_ = makeToggle(tr("Depth"), "depthButton", body);
  toggles->addWidget(masks_);
  toggles->addWidget(depth_);
  toggles->addStretch(1);
  layout->addLayout(toggles);

  setWidget(body);
}

void CameraDock::showFrame(bool shown) {
  frame_->setVisible(shown);
  view_->setVisible(!shown);
}

}  // namespace nesy::widgets
