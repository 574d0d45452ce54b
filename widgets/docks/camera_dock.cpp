#include "widgets/docks/camera_dock.h"

#include <QButtonGroup>
#include <QHBoxLayout>
#include <QLabel>
#include <QSplitter>
#include <QStackedWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include "pipeline/scene_perception.h"
#include "widgets/captured_images.h"
#include "widgets/live_camera_feed.h"
#include "widgets/views/perceived_atoms_view.h"
#include "widgets/views/placeholder_view.h"

namespace nesy::widgets {

namespace {

QToolButton* makeToggle(const QString& text, const char* objectName, QWidget* parent) {
  auto* button = new QToolButton(parent);
  button->setObjectName(QString::fromLatin1(objectName));
  button->setText(text);
  button->setCheckable(true);
  button->setAutoRaise(true);
  return button;
}

enum Page { PlaceholderPage = 0, CapturedPage, LivePage };

}  // namespace

CameraDock::CameraDock(QWidget* parent) : QDockWidget(tr("Camera"), parent) {
  setObjectName(QStringLiteral("cameraDock"));

  auto* top = new QWidget;
  auto* layout = new QVBoxLayout(top);
  layout->setContentsMargins(4, 4, 4, 0);
  layout->setSpacing(4);

  pages_ = new QStackedWidget(top);
  view_ =
      new PlaceholderView(tr("No camera frame"), tr("The camera image with detection boxes and labels appears here."),
                          PlaceholderView::Tone::Dark, pages_);
  view_->setObjectName(QStringLiteral("cameraView"));
  frame_ = new CameraFrameView(pages_);
  live_ = new CameraFrameView(pages_);
  live_->setObjectName(QStringLiteral("liveCameraView"));
  live_->setToolTip(tr("The camera now. Detection boxes are on the captured frame."));
  pages_->insertWidget(PlaceholderPage, view_);
  pages_->insertWidget(CapturedPage, frame_);
  pages_->insertWidget(LivePage, live_);
  layout->addWidget(pages_, 1);

  auto* toggles = new QHBoxLayout;
  toggles->setSpacing(4);
  capturedButton_ = makeToggle(tr("Ca&ptured"), "capturedButton", top);
  capturedButton_->setToolTip(tr("The frame the pipeline perceived, with its detection boxes."));
  liveButton_ = makeToggle(tr("&Live"), "liveButton", top);
  auto* modes = new QButtonGroup(this);
  modes->setExclusive(true);
  modes->addButton(capturedButton_);
  modes->addButton(liveButton_);
  capturedButton_->setChecked(true);
  masks_ = makeToggle(tr("&Masks"), "masksButton", top);
  depth_ = makeToggle(tr("Dept&h"), "depthButton", top);
  fpsLabel_ = new QLabel(top);
  fpsLabel_->setObjectName(QStringLiteral("liveFpsLabel"));
  fpsLabel_->setToolTip(tr("Frames per second the live picture arrives at."));
  toggles->addWidget(capturedButton_);
  toggles->addWidget(liveButton_);
  toggles->addSpacing(8);
  toggles->addWidget(masks_);
  toggles->addWidget(depth_);
  toggles->addStretch(1);
  toggles->addWidget(fpsLabel_);
  layout->addLayout(toggles);

  atoms_ = new PerceivedAtomsView;
  splitter_ = new QSplitter(Qt::Vertical, this);
  splitter_->setObjectName(QStringLiteral("cameraSplitter"));
  splitter_->setChildrenCollapsible(false);
  splitter_->addWidget(top);
  splitter_->addWidget(atoms_);
  splitter_->setStretchFactor(0, 3);
  splitter_->setStretchFactor(1, 1);
  setWidget(splitter_);

  feed_ = new LiveCameraFeed(this);

  connect(capturedButton_, &QToolButton::toggled, this, [this](bool on) {
    if (on) setMode(Mode::Captured);
  });
  connect(liveButton_, &QToolButton::toggled, this, [this](bool on) {
    if (on) setMode(Mode::Live);
  });
  connect(masks_, &QToolButton::toggled, frame_, &CameraFrameView::setMasksShown);
  connect(depth_, &QToolButton::toggled, this, [this](bool on) {
    frame_->setDepthShown(on);
    feed_->setDepthShown(on);
  });
  connect(feed_, &LiveCameraFeed::sourceChanged, this, &CameraDock::updateState);
  connect(feed_, &LiveCameraFeed::sourceFailed, this, [this](const QString& message) {
    fpsLabel_->setText(tr("stopped"));
    fpsLabel_->setToolTip(message);
  });
  connect(feed_, &LiveCameraFeed::frameReady, this, [this](const QImage& image) {
    live_->setFrame(image, {});
    if (!fpsShown_.isValid() || fpsShown_.elapsed() > 500) {
      fpsShown_.start();
      fpsLabel_->setText(tr("%1 fps").arg(feed_->measuredFps(), 0, 'f', 0));
    }
  });

  connect(frame_, &CameraFrameView::renameRequested, this, &CameraDock::detectionRenamed);
  connect(frame_, &CameraFrameView::deleteRequested, this, &CameraDock::detectionDeleted);
  // An atom lights up the boxes it rests on; a box shows the atoms that rest on it.
  connect(atoms_, &PerceivedAtomsView::atomSelected, this, [this](const QList<int>& indices) {
    if (!indices.isEmpty()) setMode(Mode::Captured);  // the boxes are on the captured frame
    frame_->setHighlighted(indices);
  });
  connect(frame_, &CameraFrameView::boxClicked, atoms_, &PerceivedAtomsView::showAtomsOf);

  updateState();
}

void CameraDock::showFrame(bool shown) {
  captured_ = shown;
  updateState();
}

void CameraDock::setCaptured(QImage frame, QList<CameraFrameView::Box> boxes) {
  const bool shown = !frame.isNull();
  frame_->setFrame(std::move(frame), std::move(boxes));
  showFrame(shown);
}

void CameraDock::setCapturedDepth(QImage depth) {
  frame_->setDepth(std::move(depth));
  updateState();
}

void CameraDock::setAtoms(const perception::PerceivedAtoms& atoms, QStringList detectionLabels) {
  atoms_->setAtoms(atoms, std::move(detectionLabels));
}

void CameraDock::setCapturedImages(const CapturedImages& images, const perception::PerceivedAtoms& atoms) {
  const bool shown = !images.colour.isNull();
  frame_->setFrame(images.colour, images.boxes, images.maskOverlay);
  frame_->setDepth(images.depth);
  showFrame(shown);
  setAtoms(atoms, images.labels());
}

void CameraDock::setPerception(const pipeline::ScenePerception& perception) {
  setCapturedImages(capturedImages(perception, 0), perception.atoms);
}

void CameraDock::setMode(Mode mode) {
  if (mode == Mode::Live && !feed_->hasSource()) mode = Mode::Captured;
  mode_ = mode;
  {
    const QSignalBlocker a(capturedButton_), b(liveButton_);
    capturedButton_->setChecked(mode == Mode::Captured);
    liveButton_->setChecked(mode == Mode::Live);
  }
  updateState();
}

void CameraDock::showEvent(QShowEvent* event) {
  QDockWidget::showEvent(event);
  updateState();
}

void CameraDock::hideEvent(QHideEvent* event) {
  QDockWidget::hideEvent(event);
  updateState();
}

void CameraDock::updateState() {
  const bool live = mode_ == Mode::Live;
  pages_->setCurrentIndex(live ? LivePage : captured_ ? CapturedPage : PlaceholderPage);

  liveButton_->setEnabled(feed_->hasSource());
  liveButton_->setToolTip(feed_->hasSource()
                              ? tr("The camera now: %1.").arg(feed_->sourceDescription())
                              : tr("No live picture: there is no scene to render and no camera opened."));

  // Masks tint the captured detections; the live picture has none.
  const bool masks = !live && captured_ && frame_->hasMasks();
  masks_->setEnabled(masks);
  masks_->setToolTip(masks  ? tr("Tint each detection's mask over the frame.")
                     : live ? tr("Masks belong to the captured frame's detections.")
                            : tr("The captured frame's detections have no masks (or there is no frame)."));

  // The simulated camera renders depth; a recording or device may not carry any.
  const bool depth = live ? feed_->isSimulated() : captured_ && frame_->hasDepth();
  depth_->setEnabled(depth);
  depth_->setToolTip(depth  ? tr("Show the depth image (near bright, far dark, black = no reading).")
                     : live ? tr("This camera source has no depth stream.")
                            : tr("The captured frame has no depth image (a reopened session keeps only its colour "
                                 "image)."));

  fpsLabel_->setVisible(live);
  // Frames cost CPU: only while someone can see them.
  const bool run = live && isVisible();
  if (run && !feed_->isRunning()) {
    fpsLabel_->setText(QString());
    fpsLabel_->setToolTip(tr("Frames per second the live picture arrives at."));
    feed_->start(30);
  } else if (!run && feed_->isRunning()) {
    feed_->stop();
  }
}

}  // namespace nesy::widgets
