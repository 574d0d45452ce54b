#include "widgets/views/scene_view_3d.h"

#include <QMouseEvent>
#include <QPainter>
#include <QTextLayout>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>

#include "robot/pose_conversion.h"
#include "widgets/views/playback_bar.h"

namespace nesy::widgets {

namespace {

constexpr int kFrameMs = 33;  // ~30 frames per second while playing
constexpr double kToolPathSampleSeconds = 0.02;
constexpr double kTimeEpsilon = 1e-9;
constexpr double kSnapDistance = 0.02;  // a released block this close to its symbolic pose snaps to it
constexpr double kInfinity = std::numeric_limits<double>::infinity();

QColor armColour(int arm) {
  // Left blue, right orange (the timeline's lanes read the same way); more arms cycle hues.
  if (arm == 0) return QColor(0x3b, 0x8e, 0xe0);
  if (arm == 1) return QColor(0xe8, 0x8b, 0x2c);
  return QColor::fromHsv((arm * 67) % 360, 170, 220);
}

}  // namespace

// --- canvas

SceneCanvas3d::SceneCanvas3d(SceneView3d* view) : QWidget(view), view_(view) {
  setObjectName(QStringLiteral("sceneCanvas"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setToolTip(tr("Drag to orbit, Shift+drag or middle-drag to pan, wheel to zoom, double-click for the home view"));
}

void SceneCanvas3d::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  view_->camera_.setViewport(size());
  view_->stats_ = view_->paintScene(painter, rect(), view_->camera_);
}

void SceneCanvas3d::resizeEvent(QResizeEvent* event) {
  view_->camera_.setViewport(size());
  QWidget::resizeEvent(event);
}

void SceneCanvas3d::mousePressEvent(QMouseEvent* event) {
  view_->camera_.setViewport(size());
  view_->camera_.beginDrag(event->position(), event->button(), event->modifiers());
  if (view_->camera_.dragging()) setCursor(Qt::ClosedHandCursor);
  event->accept();
}

void SceneCanvas3d::mouseMoveEvent(QMouseEvent* event) {
  if (view_->camera_.dragTo(event->position())) update();
  event->accept();
}

void SceneCanvas3d::mouseReleaseEvent(QMouseEvent* event) {
  view_->camera_.endDrag();
  unsetCursor();
  event->accept();
}

void SceneCanvas3d::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) view_->resetView();
  event->accept();
}

void SceneCanvas3d::wheelEvent(QWheelEvent* event) {
  if (view_->camera_.wheel(event->angleDelta())) update();
  event->accept();
}

// --- view

SceneView3d::SceneView3d(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("sceneView"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  canvas_ = new SceneCanvas3d(this);
  bar_ = new PlaybackBar(this);
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(0);
  column->addWidget(canvas_, 1);
  column->addWidget(bar_);

  timer_.setInterval(kFrameMs);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &SceneView3d::tick);
  connect(bar_, &PlaybackBar::playPauseRequested, this, &SceneView3d::togglePlay);
  connect(bar_, &PlaybackBar::stepBackwardRequested, this, &SceneView3d::stepBackward);
  connect(bar_, &PlaybackBar::stepForwardRequested, this, &SceneView3d::stepForward);
  connect(bar_, &PlaybackBar::scrubbed, this, [this](double s) {
    pause();
    setTime(s);
  });
  connect(bar_, &PlaybackBar::speedChanged, this, &SceneView3d::setSpeed);
  connect(bar_, &PlaybackBar::resetViewRequested, this, &SceneView3d::resetView);
  bar_->installShortcuts(this);

  fitHomeView();
  syncBar();
}

SceneView3d::~SceneView3d() = default;

void SceneView3d::setRobotModel(std::shared_ptr<const robot::RobotModel> model) {
  geometry_.setRobotModel(std::move(model));
  updateRest();
  if (trace_) {
    // The trace's joints are the model's arms': map them again (the time starts over).
    const exec::ExecutionTrace trace = *trace_;
    const world::World before = before_;
    const ArmJoints initial = initialGiven_;
    setTrace(trace, before, initial);
  }
  fitHomeView();
  invalidate();
}

void SceneView3d::setWorld(const world::World& w) {
  world_ = w;
  if (!(w.cell == geometry_.cell()) && !w.cell.sections.empty()) {
    geometry_.setCell(w.cell);
    updateRest();
    fitHomeView();
  }
  if (!trace_ && mode_ != Mode::Still) mode_ = Mode::Rest;
  invalidate();
}

void SceneView3d::setRestJoints(const ArmJoints& joints) {
  restOverrides_ = joints;
  updateRest();
  invalidate();
}

void SceneView3d::updateRest() {
  rest_.clear();
  for (int arm = 0; arm < geometry_.armCount(); ++arm) {
    const auto it = restOverrides_.find(geometry_.armName(arm));
    rest_.push_back(it != restOverrides_.end() ? it->second : geometry_.restJoints(arm));
  }
}

void SceneView3d::setTrace(const exec::ExecutionTrace& trace, const world::World& before, const ArmJoints& initial) {
  pause();
  trace_ = trace;
  before_ = before;
  initialGiven_ = initial;
  if (!(before.cell == geometry_.cell()) && !before.cell.sections.empty()) {
    geometry_.setCell(before.cell);
    updateRest();
    fitHomeView();
  }
  initial_.clear();
  for (int arm = 0; arm < geometry_.armCount(); ++arm) {
    const std::string name = geometry_.armName(arm);
    robot::Joints q = rest_[arm];
    if (const auto it = initial.find(name); it != initial.end()) {
      q = it->second;
    } else {
      const auto first = std::find_if(trace_->segments.begin(), trace_->segments.end(),
                                      [&](const exec::TimedSegment& s) { return s.arm == name; });
      if (first != trace_->segments.end() && !first->motion.waypoints.empty()) q = first->motion.waypoints.front();
    }
    initial_.push_back(q);
  }
  buildHolds();
  buildToolPaths();
  mode_ = Mode::Playback;
  const bool timeMoved = time_ != 0, stepMoved = step_ != -1;
  time_ = 0;
  step_ = -1;
  invalidate();
  syncBar();
  if (timeMoved) emit timeChanged(time_);
  if (stepMoved) emit stepChanged(step_);
}

void SceneView3d::clearTrace() {
  pause();
  trace_.reset();
  holds_.clear();
  startPoses_.clear();
  toolPaths_.clear();
  initial_.clear();
  initialGiven_.clear();
  if (mode_ == Mode::Playback) mode_ = Mode::Rest;
  const bool timeMoved = time_ != 0, stepMoved = step_ != -1;
  time_ = 0;
  step_ = -1;
  invalidate();
  syncBar();
  if (timeMoved) emit timeChanged(time_);
  if (stepMoved) emit stepChanged(step_);
}

void SceneView3d::showState(const world::World& w, const std::optional<ArmJoints>& joints, const QString& caption) {
  pause();
  still_ = w;
  stillCaption_ = caption;
  if (!(w.cell == geometry_.cell()) && !w.cell.sections.empty()) {
    geometry_.setCell(w.cell);
    updateRest();
  }
  stillJoints_ = rest_;
  if (joints) {
    for (int arm = 0; arm < geometry_.armCount(); ++arm) {
      if (const auto it = joints->find(geometry_.armName(arm)); it != joints->end()) stillJoints_[arm] = it->second;
    }
  }
  mode_ = Mode::Still;
  invalidate();
}

void SceneView3d::showStep(int stepIndex) {
  if (!trace_ || stepIndex < 0 || stepIndex >= stepCount()) return;
  pause();
  applyTime(trace_->steps[stepIndex].end_time, stepIndex);
}

// --- playback

double SceneView3d::duration() const {
  if (!trace_) return 0;
  double d = trace_->duration();
  for (const exec::PrimitiveStep& s : trace_->steps) d = std::max(d, s.end_time);
  return d;
}

int SceneView3d::stepCount() const {
  return trace_ ? static_cast<int>(trace_->steps.size()) : 0;
}

int SceneView3d::stepAt(double t) const {
  if (!trace_ || trace_->steps.empty() || t <= kTimeEpsilon) return -1;
  // The first step not yet over: steps without motion (detect_object) end where the one
  // before them did, so they are passed over while time runs.
  for (int k = 0; k < stepCount(); ++k)
    if (trace_->steps[k].end_time >= t - kTimeEpsilon) return k;
  return stepCount() - 1;
}

void SceneView3d::applyTime(double seconds, std::optional<int> forcedStep) {
  const double t = std::clamp(seconds, 0.0, duration());
  const bool timeMoved = t != time_;
  const int step = forcedStep ? *forcedStep : stepAt(t);
  const bool stepMoved = step != step_;
  time_ = t;
  step_ = step;
  mode_ = Mode::Playback;
  invalidate();
  syncBar();
  if (timeMoved) emit timeChanged(time_);
  if (stepMoved) emit stepChanged(step_);
}

void SceneView3d::setTime(double seconds) {
  if (!trace_) return;
  applyTime(seconds, std::nullopt);
}

void SceneView3d::play() {
  if (!trace_ || duration() <= 0 || playing()) return;
  if (time_ >= duration() - kTimeEpsilon) applyTime(0, std::nullopt);
  if (mode_ != Mode::Playback) {
    mode_ = Mode::Playback;
    invalidate();
  }
  clock_.start();
  timer_.start();
  bar_->setPlaying(true);
  emit playingChanged(true);
}

void SceneView3d::pause() {
  if (!timer_.isActive()) return;
  timer_.stop();
  bar_->setPlaying(false);
  emit playingChanged(false);
}

void SceneView3d::togglePlay() {
  if (playing())
    pause();
  else
    play();
}

void SceneView3d::tick() {
  // Wall-clock time since the last tick, so a slow frame does not slow the robot down.
  const double dt = static_cast<double>(clock_.restart()) / 1000.0 * speed_;
  const double t = time_ + dt;
  if (t >= duration()) {
    applyTime(duration(), std::nullopt);
    pause();
  } else {
    applyTime(t, std::nullopt);
  }
}

void SceneView3d::stepForward() {
  if (!trace_ || stepCount() == 0) return;
  pause();
  int target = step_ + 1;
  // Inside a step, the first press finishes it.
  if (step_ >= 0 && time_ < trace_->steps[step_].end_time - kTimeEpsilon) target = step_;
  target = std::min(target, stepCount() - 1);
  applyTime(trace_->steps[target].end_time, target);
}

void SceneView3d::stepBackward() {
  if (!trace_ || stepCount() == 0) return;
  pause();
  const int target = step_ - 1;
  if (target < 0)
    applyTime(0, -1);
  else
    applyTime(trace_->steps[target].end_time, target);
}

void SceneView3d::setSpeed(double factor) {
  speed_ = std::clamp(factor, 0.05, 20.0);
}

void SceneView3d::syncBar() {
  bar_->setDuration(duration());
  bar_->setTime(time_);
  bar_->setPlaying(playing());
  QString primitive;
  if (trace_ && step_ >= 0 && step_ < stepCount()) primitive = QString::fromStdString(trace_->steps[step_].primitive);
  bar_->setStep(step_, stepCount(), primitive);
}

// --- state at a time

std::vector<robot::Joints> SceneView3d::jointsAt(double t) const {
  std::vector<robot::Joints> q;
  for (int arm = 0; arm < geometry_.armCount(); ++arm)
    q.push_back(trace_->joints_at(geometry_.armName(arm), t, initial_.at(arm)));
  return q;
}

void SceneView3d::buildHolds() {
  holds_.clear();
  startPoses_.assign(before_.blocks.size(), std::nullopt);
  const std::vector<robot::Joints> q0 = jointsAt(0);
  std::vector<Eigen::Isometry3d> pose(before_.blocks.size(), Eigen::Isometry3d::Identity());
  std::vector<int> open(before_.blocks.size(), -1);  // the block's hold still running
  for (const PlacedBlock& pb : geometry_.placeBlocks(before_, q0)) {
    const auto b = static_cast<std::size_t>(pb.block - before_.blocks.data());
    startPoses_[b] = pb.pose;
    pose[b] = pb.pose;
    if (pb.block->on.kind == world::Support::Kind::Held) {
      const int arm = geometry_.armIndex(pb.block->on.id);
      holds_.push_back(
          Hold{b, arm, -kInfinity, kInfinity, geometry_.tcpPose(arm, q0[arm]).inverse() * pb.pose, pb.pose});
      open[b] = static_cast<int>(holds_.size() - 1);
    }
  }
  auto blockIndex = [&](const std::string& id) -> int {
    for (std::size_t i = 0; i < before_.blocks.size(); ++i)
      if (before_.blocks[i].id == id) return static_cast<int>(i);
    return -1;
  };
  std::vector<exec::GripperEvent> events = trace_->gripper;
  std::stable_sort(events.begin(), events.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  for (const exec::GripperEvent& e : events) {
    const int b = blockIndex(e.block);
    const int arm = geometry_.armIndex(e.arm);
    if (b < 0 || arm < 0 || !startPoses_[b]) continue;
    const Eigen::Isometry3d tcp = geometry_.tcpPose(arm, jointsAt(e.time)[arm]);
    if (e.closed) {
      if (open[b] >= 0) holds_[open[b]].to = e.time;  // taken from another gripper without a release
      holds_.push_back(Hold{static_cast<std::size_t>(b), arm, e.time, kInfinity, tcp.inverse() * pose[b], pose[b]});
      open[b] = static_cast<int>(holds_.size() - 1);
    } else if (open[b] >= 0 && holds_[open[b]].arm == arm) {
      Hold& h = holds_[open[b]];
      h.to = e.time;
      h.released = tcp * h.tcpToBlock;
      // Where the world says it now stands, when that is where the gripper let go of it.
      const auto step = std::find_if(trace_->steps.begin(), trace_->steps.end(),
                                     [&](const exec::PrimitiveStep& s) { return s.end_time >= e.time - kTimeEpsilon; });
      if (step != trace_->steps.end()) {
        if (const auto p = world::pose_of(step->world_after, e.block)) {
          const Eigen::Isometry3d symbolic = robot::to_eigen(*p);
          if ((symbolic.translation() - h.released.translation()).norm() < kSnapDistance) h.released = symbolic;
        }
      }
      pose[b] = h.released;
      open[b] = -1;
    }
  }
}

void SceneView3d::buildToolPaths() {
  toolPaths_.clear();
  for (const exec::TimedSegment& s : trace_->segments) {
    const int arm = geometry_.armIndex(s.arm);
    const double d = s.trajectory.duration();
    if (arm < 0 || d <= 0) continue;
    ToolPath path{arm, s.start, s.end(), {}};
    const int n = std::max(2, static_cast<int>(std::ceil(d / kToolPathSampleSeconds)) + 1);
    path.points.reserve(n);
    for (int i = 0; i < n; ++i) {
      const double tau = d * i / (n - 1);
      path.points.push_back(geometry_.tcpPose(arm, s.trajectory.sample(tau).position).translation().cast<float>());
    }
    toolPaths_.push_back(std::move(path));
  }
}

std::vector<PlacedBlock> SceneView3d::blocksAt(double t, const std::vector<robot::Joints>& joints) const {
  std::vector<PlacedBlock> out;
  for (std::size_t b = 0; b < before_.blocks.size(); ++b) {
    if (!startPoses_[b]) continue;
    Eigen::Isometry3d pose = *startPoses_[b];
    for (const Hold& h : holds_) {
      if (h.block != b) continue;
      if (h.from <= t && t < h.to) {
        pose = geometry_.tcpPose(h.arm, joints[h.arm]) * h.tcpToBlock;
        break;
      }
      if (h.to <= t) pose = h.released;  // holds are in time order: the last one before t wins
    }
    out.push_back(PlacedBlock{&before_.blocks[b], pose});
  }
  return out;
}

std::vector<robot::Joints> SceneView3d::currentJoints() const {
  switch (mode_) {
    case Mode::Playback:
      if (trace_) return jointsAt(time_);
      return rest_;
    case Mode::Still:
      return stillJoints_;
    case Mode::Rest:
      break;
  }
  return rest_;
}

std::vector<PlacedBlock> SceneView3d::currentBlocks(const std::vector<robot::Joints>& joints) const {
  switch (mode_) {
    case Mode::Playback:
      if (trace_) return blocksAt(time_, joints);
      break;
    case Mode::Still:
      return geometry_.placeBlocks(still_, joints);
    case Mode::Rest:
      break;
  }
  return geometry_.placeBlocks(world_, joints);
}

std::optional<Eigen::Isometry3d> SceneView3d::blockPose(const std::string& id) const {
  for (const PlacedBlock& pb : currentBlocks(currentJoints()))
    if (pb.block->id == id) return pb.pose;
  return std::nullopt;
}

std::vector<ScenePolyline> SceneView3d::toolPathLines() const {
  std::vector<ScenePolyline> lines;
  if (!trace_) return lines;
  const bool still = mode_ != Mode::Playback;
  for (const ToolPath& p : toolPaths_) {
    ScenePolyline line;
    line.points = p.points;
    line.colour = armColour(p.arm);
    line.layer = SceneLayer::Overlay;
    if (still) {
      line.colour.setAlpha(120);
      line.width = 1.4f;
    } else if (time_ >= p.end) {
      line.colour.setAlpha(70);  // done
      line.width = 1.4f;
    } else if (time_ >= p.start) {
      line.width = 2.6f;  // running
    } else {
      line.colour.setAlpha(160);  // to come
      line.width = 1.6f;
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

const SceneFrame& SceneView3d::frame() const {
  if (!frame_) {
    const std::vector<robot::Joints> joints = currentJoints();
    frame_ = geometry_.build(joints, currentBlocks(joints), toolPathLines());
    if (mode_ == Mode::Playback && trace_) {
      for (const Eigen::Isometry3d& tcp : frame_->tcp)
        frame_->labels.push_back(SceneLabel{tcp.translation().cast<float>(), {}, SceneLabel::Kind::Marker});
    }
  }
  return *frame_;
}

void SceneView3d::invalidate() {
  frame_.reset();
  canvas_->update();
}

// --- camera and pictures

void SceneView3d::fitHomeView() {
  const Eigen::Vector3d centre = geometry_.cellCentre();
  const Eigen::Vector3d target(centre.x(), centre.y(), geometry_.cell().table_height + 0.12);
  // From the operator's side (-x), a little to their left and above.
  // Far enough back that both arms, raised at rest, stay in a 16:10 view.
  camera_.setHome(target, M_PI - 0.32, 0.6, std::max(1.5, 2.35 * geometry_.cellRadius()));
}

void SceneView3d::resetView() {
  camera_.reset();
  canvas_->update();
}

QString SceneView3d::caption() const {
  switch (mode_) {
    case Mode::Rest:
      return tr("Cell at rest");
    case Mode::Still:
      return stillCaption_.isEmpty() ? tr("Planned state") : stillCaption_;
    case Mode::Playback:
      break;
  }
  if (!trace_) return {};
  if (step_ < 0) return tr("Dry run: ready");
  const exec::PrimitiveStep& s = trace_->steps[step_];
  // The step's last log line says what happened ("pick_up_object: left arm took 'blue' from
  // 'red'"); a failure says why.
  QString what = QString::fromStdString(s.primitive);
  if (s.failure_code)
    what = tr("%1 failed: %2").arg(what, QString::fromStdString(s.failure));
  else if (!s.log.empty())
    what = QString::fromStdString(s.log.back());
  return tr("Dry run, step %1 of %2 — %3").arg(step_ + 1).arg(stepCount()).arg(what);
}

namespace {

// Room between a caption's box and its text.
constexpr int kCaptionPadX = 8;
constexpr int kCaptionPadY = 3;
// Where the captions go inside the frame.
QRect captionArea(const QRect& area) {
  return area.adjusted(12, 8, -12, -8);
}

QFont boldOf(QFont font) {
  font.setBold(true);
  return font;
}

// `text` wrapped at word boundaries into at most `maxLines` lines of `width` pixels, the last
// one elided when the text needs more.
QStringList wrapped(const QString& text, const QFont& font, int width, int maxLines) {
  if (text.isEmpty() || width <= 0) return {};
  QTextLayout layout(text, font);
  QTextOption option;
  option.setWrapMode(QTextOption::WordWrap);
  layout.setTextOption(option);
  QStringList lines;
  layout.beginLayout();
  for (QTextLine line = layout.createLine(); line.isValid(); line = layout.createLine()) {
    line.setLineWidth(width);
    if (lines.size() + 1 == maxLines) {  // the last line takes the rest, elided
      lines << QFontMetrics(font).elidedText(text.mid(line.textStart()).trimmed(), Qt::ElideRight, width);
      break;
    }
    lines << text.mid(line.textStart(), line.textLength()).trimmed();
  }
  layout.endLayout();
  return lines;
}

constexpr int kCaptionLines = 2;

}  // namespace

QRect SceneView3d::captionRect(const QRect& area) const {
  const QFont bold = boldOf(font());
  const QFontMetrics metrics(bold);
  const QRect room = captionArea(area);
  const QStringList lines = wrapped(caption(), bold, room.width() - 2 * kCaptionPadX, kCaptionLines);
  if (lines.isEmpty()) return {};
  int width = 0;
  for (const QString& line : lines) width = std::max(width, metrics.horizontalAdvance(line));
  return {room.left(), room.top(), width + 2 * kCaptionPadX + 1,
          static_cast<int>(lines.size()) * metrics.lineSpacing() + 2 * kCaptionPadY};
}

RenderStats SceneView3d::paintScene(QPainter& painter, const QRect& area, const SceneCamera& camera) const {
  TriangleRenderer renderer = renderer_;
  renderer.setStyle(RenderStyle::forPalette(palette()));
  painter.setFont(font());
  const RenderStats stats = renderer.render(painter, area, camera, frame());

  // The captions are painted after the whole scene, each on a box of its own, so no arm, the
  // camera or a block shows through the text. What is shown: top left; how to move the
  // camera: bottom left (faint).
  const RenderStyle& style = renderer.style();
  const QRect room = captionArea(area);
  painter.save();
  painter.setClipRect(area);
  painter.setRenderHint(QPainter::Antialiasing);
  QColor box = style.labelBackground;
  box.setAlpha(std::max(box.alpha(), kCaptionBoxAlpha));
  const auto boxedText = [&](const QRect& rect, const QString& text, const QColor& colour) {
    painter.setPen(Qt::NoPen);
    painter.setBrush(box);
    painter.drawRoundedRect(QRectF(rect), 4, 4);
    painter.setPen(colour);
    painter.drawText(rect.adjusted(kCaptionPadX, kCaptionPadY, -kCaptionPadX, -kCaptionPadY),
                     Qt::AlignLeft | Qt::AlignTop, text);
  };
  const QFont bold = boldOf(font());
  const QRect captionBox = captionRect(area);
  if (!captionBox.isEmpty()) {
    painter.setFont(bold);
    boxedText(captionBox,
              wrapped(caption(), bold, room.width() - 2 * kCaptionPadX, kCaptionLines).join(QLatin1Char('\n')),
              style.labelText);
  }
  painter.setFont(font());
  const QFontMetrics metrics(font());
  const QString hint = metrics.elidedText(tr("Drag: orbit · Shift+drag: pan · Wheel: zoom · Double-click: home view"),
                                          Qt::ElideRight, room.width() - 2 * kCaptionPadX);
  if (!hint.isEmpty()) {
    QColor faint = style.labelText;
    faint.setAlpha(150);
    const int h = metrics.height() + 2 * kCaptionPadY;
    boxedText(QRect(room.left(), room.bottom() + 1 - h, metrics.horizontalAdvance(hint) + 2 * kCaptionPadX + 1, h),
              hint, faint);
  }
  if (!geometry_.robotModel()) {
    const QString missing = tr("No robot model loaded");
    const int w = metrics.horizontalAdvance(missing) + 2 * kCaptionPadX + 1;
    const int top = captionBox.isEmpty() || captionBox.right() + 8 < room.right() + 1 - w
                        ? room.top()
                        : captionBox.bottom() + 4;  // under the caption when they would meet
    boxedText(QRect(room.right() + 1 - w, top, w, metrics.height() + 2 * kCaptionPadY), missing, style.labelText);
  }
  painter.restore();
  return stats;
}

QImage SceneView3d::render(QSize size) const {
  QImage image(size, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::transparent);
  SceneCamera camera = camera_;
  camera.setViewport(size);
  QPainter painter(&image);
  stats_ = paintScene(painter, image.rect(), camera);
  return image;
}

}  // namespace nesy::widgets
