#include "widgets/docks/camera_dock.h"

#include <QAction>
#include <QActionGroup>
#include <QButtonGroup>
#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QSplitter>
#include <QStackedWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include "pipeline/scene_perception.h"
#include "widgets/captured_images.h"
#include "widgets/live_camera_feed.h"
#include "widgets/views/camera_source_dialog.h"
#include "widgets/views/elided_label.h"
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
  // Said above the frame and its atoms when they are history (setStale).
  staleBanner_ = new QLabel(top);
  staleBanner_->setObjectName(QStringLiteral("cameraStaleBanner"));
  staleBanner_->setWordWrap(true);
  staleBanner_->setAutoFillBackground(true);
  staleBanner_->setContentsMargins(6, 3, 6, 3);
  staleBanner_->setStyleSheet(QStringLiteral("QLabel { background: #f6d365; color: #3a2c00; }"));
  staleBanner_->hide();
  layout->addWidget(staleBanner_);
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
  sourceButton_ = new QToolButton(top);
  sourceButton_->setObjectName(QStringLiteral("liveSourceButton"));
  sourceButton_->setText(tr("&Source"));
  sourceButton_->setAutoRaise(true);
  sourceButton_->setPopupMode(QToolButton::InstantPopup);
  sourceMenu_ = new QMenu(sourceButton_);
  sourceMenu_->setObjectName(QStringLiteral("liveSourceMenu"));
  sourceMenu_->setToolTipsVisible(true);
  sourceButton_->setMenu(sourceMenu_);
  sourceLabel_ = new ElidedLabel(top);
  sourceLabel_->setObjectName(QStringLiteral("liveSourceLabel"));
  // Elided rather than widening the dock: a file path can be long (the tooltip has it whole).
  sourceLabel_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  sourceLabel_->setMinimumWidth(0);
  toggles->addWidget(capturedButton_);
  toggles->addWidget(liveButton_);
  toggles->addSpacing(8);
  toggles->addWidget(masks_);
  toggles->addWidget(depth_);
  toggles->addSpacing(8);
  toggles->addWidget(sourceButton_);
  toggles->addWidget(sourceLabel_, 1);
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
  connect(feed_, &LiveCameraFeed::sourceChanged, this, &CameraDock::updateSourceLabel);
  connect(feed_, &LiveCameraFeed::sourceChanged, this, [this] {
    if (!restorePending_ || !feed_->hasWorld()) return;
    restorePending_ = false;  // the first world came: now the remembered source
    reopenRemembered();
  });
  connect(feed_, &LiveCameraFeed::sourceFailed, this, &CameraDock::onSourceFailed);
  connect(sourceMenu_, &QMenu::aboutToShow, this, &CameraDock::fillSourceMenu);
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

  fillSourceMenu();
  updateSourceLabel();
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

void CameraDock::clearCaptured() {
  frame_->setFrame({}, {});
  frame_->setDepth({});
  showFrame(false);
  atoms_->setAtoms({}, {});
  setStale({});
}

void CameraDock::setStale(const QString& why) {
  stale_ = !why.isEmpty();
  staleBanner_->setText(why);
  staleBanner_->setVisible(stale_);
  atoms_->setEnabled(!stale_);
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

bool CameraDock::setLiveSource(const QString& source) {
  QString error;
  if (!openSource(source, &error)) {
    sourceError_ = tr("Not opened — %1").arg(error);
    updateSourceLabel();
    return false;
  }
  sourceError_.clear();
  restorePending_ = false;  // chosen now: what was remembered no longer applies
  if (settings_ != nullptr) rememberLiveSource(*settings_, source);
  updateSourceLabel();
  return true;
}

void CameraDock::restoreLiveSource(QSettings& settings) {
  settings_ = &settings;
  // Seen through the scene's camera (its image size), so not before there is a scene.
  restorePending_ = !feed_->hasWorld();
  if (!restorePending_) reopenRemembered();
}

void CameraDock::reopenRemembered() {
  const QString source = rememberedLiveSource(*settings_);
  if (source.isEmpty()) return;
  QString error;
  if (openSource(source, &error)) {
    sourceError_.clear();
  } else {
    // The setting stays: a camera unplugged today is there again tomorrow.
    sourceError_ = tr("The remembered camera source did not open — %1").arg(error);
    if (feed_->hasWorld() && !feed_->isSimulated()) {
      feed_->useSimulated();
      liveSource_.clear();
    }
  }
  updateSourceLabel();
}

void CameraDock::setDeviceDirectory(const QString& directory) {
  deviceDirectory_ = directory;
  fillSourceMenu();
}

bool CameraDock::openSource(const QString& source, QString* error) {
  if (source.isEmpty()) {
    if (!feed_->hasWorld()) {
      *error = tr("the simulated camera has no scene to render yet");
      return false;
    }
    feed_->useSimulated();
  } else if (!feed_->openVideo(source, feed_->camera(), error)) {
    return false;
  }
  liveSource_ = source;
  return true;
}

void CameraDock::chooseSource(const QString& source) {
  if (setLiveSource(source)) setMode(Mode::Live);  // chosen to be watched
}

void CameraDock::onSourceFailed(const QString& message) {
  fpsLabel_->setText(tr("stopped"));
  fpsLabel_->setToolTip(message);
  sourceError_ = tr("The camera source stopped — %1").arg(message);
  // A real camera that stopped (unplugged, frames of another size): the scene instead, as at
  // a start where the remembered source does not open.
  if (!feed_->isSimulated() && feed_->hasWorld()) {
    liveSource_.clear();
    feed_->useSimulated();  // sourceChanged: updateState runs it again while Live is shown
  }
  updateSourceLabel();
}

void CameraDock::fillSourceMenu() {
  sourceMenu_->clear();
  delete sourceGroup_;
  sourceGroup_ = new QActionGroup(sourceMenu_);
  const bool real = feed_->hasSource() && !feed_->isSimulated();

  QAction* simulated = sourceMenu_->addAction(tr("&Simulated camera (scene)"));
  simulated->setObjectName(QStringLiteral("simulatedSourceAction"));
  simulated->setCheckable(true);
  simulated->setChecked(feed_->isSimulated());
  simulated->setEnabled(feed_->hasWorld());
  simulated->setToolTip(feed_->hasWorld() ? tr("The D455 rendering the scene's cell, with its noise.")
                                          : tr("There is no scene to render yet."));
  sourceGroup_->addAction(simulated);
  connect(simulated, &QAction::triggered, this, [this] { chooseSource(QString()); });

  sourceMenu_->addSection(tr("Video devices"));
  const QStringList devices = videoDevices(deviceDirectory_);
  for (const QString& device : devices) {
    QAction* action = sourceMenu_->addAction(device);
    action->setObjectName(QStringLiteral("videoDeviceAction"));
    action->setData(device);
    action->setCheckable(true);
    action->setChecked(real && liveSource_ == device);
    action->setToolTip(tr("The camera at %1 (V4L2), asked for the scene camera's image size.").arg(device));
    sourceGroup_->addAction(action);
    connect(action, &QAction::triggered, this, [this, device] { chooseSource(device); });
  }
  if (devices.isEmpty()) {
    QAction* none = sourceMenu_->addAction(
        tr("No video devices found (%1)").arg(QDir(deviceDirectory_).filePath(QStringLiteral("video*"))));
    none->setObjectName(QStringLiteral("noVideoDevicesAction"));
    none->setEnabled(false);
  }

  sourceMenu_->addSeparator();
  QAction* file = sourceMenu_->addAction(tr("Video &File…"));
  file->setObjectName(QStringLiteral("videoFileSourceAction"));
  file->setToolTip(tr("A recording (AVI, MP4, MKV, …) of the scene camera's image size; it loops."));
  connect(file, &QAction::triggered, this, [this] {
    const QString path =
        fileChooser_ ? fileChooser_()
                     : askVideoFile(this, lastFile_.isEmpty() ? QString() : QFileInfo(lastFile_).absolutePath());
    if (path.isEmpty()) return;  // cancelled
    lastFile_ = path;
    chooseSource(path);
  });
  QAction* device = sourceMenu_->addAction(tr("Device &Path…"));
  device->setObjectName(QStringLiteral("devicePathSourceAction"));
  device->setToolTip(tr("A video device by its path or index, for one not listed above."));
  connect(device, &QAction::triggered, this, [this] {
    const QString text = deviceChooser_ ? deviceChooser_() : askDevicePath(this, QStringLiteral("/dev/video0"));
    if (text.trimmed().isEmpty()) return;  // cancelled
    chooseSource(text.trimmed());
  });
}

void CameraDock::updateSourceLabel() {
  const QString now = feed_->hasSource() ? feed_->sourceDescription() : tr("nothing yet");
  if (sourceError_.isEmpty()) {
    sourceLabel_->setText(now);
    sourceLabel_->setToolTip(tr("The live picture's source: %1.").arg(now));
  } else {
    sourceLabel_->setText(sourceError_);
    sourceLabel_->setToolTip(tr("%1\nThe live picture shows: %2.").arg(sourceError_, now));
  }
  sourceButton_->setToolTip(
      tr("Choose the live picture's source: the simulated camera, a video device or a video file. Now: %1.").arg(now));
}

}  // namespace nesy::widgets
