#include "widgets/live_camera_feed.h"

#include <QRegularExpression>
#include <algorithm>
#include <exception>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <utility>

#include "perception/frame_sources.h"
#include "perception/simulated_source.h"

namespace nesy::widgets {

QImage colourImage(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) return {};
  // Wrapped, then converted into an image of its own: the source reuses its buffers, and
  // RGB32 is what QPainter draws without converting on every paint.
  const QImage wrapped(bgr.data, bgr.cols, bgr.rows, static_cast<qsizetype>(bgr.step), QImage::Format_BGR888);
  return wrapped.convertToFormat(QImage::Format_RGB32);
}

QImage depthImage(const cv::Mat& depth) {
  if (depth.empty() || depth.type() != CV_32FC1) return {};
  float nearest = 0, farthest = 0;
  for (int y = 0; y < depth.rows; ++y) {
    const auto* row = depth.ptr<float>(y);
    for (int x = 0; x < depth.cols; ++x) {
      const float d = row[x];
      if (!(d > 0)) continue;
      if (nearest == 0 || d < nearest) nearest = d;
      farthest = std::max(farthest, d);
    }
  }
  QImage out(depth.cols, depth.rows, QImage::Format_Grayscale8);
  const float range = std::max(farthest - nearest, 1e-6f);
  for (int y = 0; y < depth.rows; ++y) {
    const auto* row = depth.ptr<float>(y);
    uchar* line = out.scanLine(y);
    for (int x = 0; x < depth.cols; ++x) {
      const float d = row[x];
      // 40…255 for readings, so the farthest reading still differs from "none" (0).
      line[x] = d > 0 ? static_cast<uchar>(255 - 215 * ((d - nearest) / range)) : 0;
    }
  }
  return out;
}

namespace {

// A video file that starts over at its end. core's VideoSource ends with its file, as the
// pipeline wants; the live picture stands for a camera, which never stops. Reopened rather
// than rewound: seeking back to frame 0 is not exact for every codec and container.
class LoopingVideoFile final : public perception::FrameSource {
 public:
  LoopingVideoFile(std::filesystem::path file, world::Camera camera)
      : file_(std::move(file)), camera_(std::move(camera)), source_(open()) {
    // The first frame on the opening thread: a file the camera cannot show (another size,
    // no frames) is refused where it is chosen.
    first_ = source_->next();
    if (!first_) throw std::runtime_error("video file " + file_.string() + ": has no frames");
  }

  [[nodiscard]] std::optional<perception::Frame> next() override {
    if (first_) return std::exchange(first_, std::nullopt);
    if (std::optional<perception::Frame> frame = source_->next()) return frame;
    source_ = open();  // the end: from the start again
    std::optional<perception::Frame> frame = source_->next();
    if (!frame) throw std::runtime_error("video file " + file_.string() + ": no frames when read again");
    return frame;
  }

  [[nodiscard]] std::string describe() const override { return source_->describe() + ", looping"; }

 private:
  [[nodiscard]] std::unique_ptr<perception::VideoSource> open() const {
    return std::make_unique<perception::VideoSource>(file_, camera_);
  }

  std::filesystem::path file_;
  world::Camera camera_;
  std::unique_ptr<perception::VideoSource> source_;
  std::optional<perception::Frame> first_;
};

}  // namespace

// Owns the source and reads it, on the feed's thread.
class LiveCameraFeed::Worker : public QObject {
  Q_OBJECT

 public:
  std::shared_ptr<perception::FrameSource> source;

  void grab(quint64 generation, bool depth) {
    if (!source) {
      emit grabbed(generation, {}, {}, false);
      return;
    }
    try {
      std::optional<perception::Frame> frame = source->next();
      if (!frame) {
        emit grabbed(generation, {}, {}, true);
        return;
      }
      QImage image = depth && !frame->depth.empty() ? depthImage(frame->depth) : colourImage(frame->colour);
      emit grabbed(generation, image, {}, false);
    } catch (const std::exception& e) {
      emit grabbed(generation, {}, QString::fromStdString(e.what()), false);
    }
  }

 signals:
  void grabbed(quint64 generation, const QImage& frame, const QString& error, bool ended);
};

LiveCameraFeed::LiveCameraFeed(QObject* parent) : QObject(parent) {
  thread_.setObjectName(QStringLiteral("liveCameraFeed"));
  worker_ = new Worker;
  worker_->moveToThread(&thread_);
  connect(worker_, &Worker::grabbed, this, &LiveCameraFeed::onGrabbed);  // queued: another thread
  thread_.start();
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &LiveCameraFeed::tick);
  clock_.start();
}

LiveCameraFeed::~LiveCameraFeed() {
  timer_.stop();
  thread_.quit();
  thread_.wait();  // at most the frame being read now
  delete worker_;
}

void LiveCameraFeed::setWorld(const world::World& world) {
  auto copy = std::make_shared<const world::World>(world);
  {
    const std::lock_guard lock(world_->mutex);
    world_->world = std::move(copy);
  }
  if (!hasSource_) useSimulated();
}

void LiveCameraFeed::useSimulated() {
  {
    const std::lock_guard lock(world_->mutex);
    if (!world_->world) return;
  }
  if (simulated_) return;
  perception::SimulatedCameraOptions options;
  options.width = kSimulatedWidth;
  options.height = kSimulatedHeight;
  options.noise = perception::CameraNoise::d455(1);
  // The provider runs on the worker: it copies the current world under the lock, so
  // setWorld never waits for a render.
  auto provider = [shared = world_] {
    std::shared_ptr<const world::World> current;
    {
      const std::lock_guard lock(shared->mutex);
      current = shared->world;
    }
    return *current;
  };
  auto source = std::make_shared<perception::SimulatedSource>(std::move(provider), options);
  installSource(source, QString::fromStdString(source->describe()), true);
}

void LiveCameraFeed::setSource(std::unique_ptr<perception::FrameSource> source) {
  if (!source) return;
  const QString description = QString::fromStdString(source->describe());
  installSource(std::shared_ptr<perception::FrameSource>(std::move(source)), description, false);
}

bool LiveCameraFeed::openVideo(const QString& deviceOrFile, const world::Camera& camera, QString* error) {
  static const QRegularExpression device(QStringLiteral("^(?:/dev/video)?(\\d+)$"));
  try {
    const QRegularExpressionMatch m = device.match(deviceOrFile.trimmed());
    std::unique_ptr<perception::FrameSource> source;
    if (m.hasMatch())
      source = std::make_unique<perception::VideoSource>(m.captured(1).toInt(), camera);
    else
      source = std::make_unique<LoopingVideoFile>(std::filesystem::path(deviceOrFile.toStdString()), camera);
    setSource(std::move(source));
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

bool LiveCameraFeed::hasWorld() const {
  const std::lock_guard lock(world_->mutex);
  return world_->world != nullptr;
}

world::Camera LiveCameraFeed::camera() const {
  const std::lock_guard lock(world_->mutex);
  return world_->world ? world_->world->cell.camera : world::Camera{};
}

void LiveCameraFeed::installSource(std::shared_ptr<perception::FrameSource> source, QString description,
                                   bool simulated) {
  // Handed to the worker in its own queue: a read in progress finishes with the old source.
  QMetaObject::invokeMethod(
      worker_, [worker = worker_, source = std::move(source)] { worker->source = source; }, Qt::QueuedConnection);
  hasSource_ = true;
  simulated_ = simulated;
  description_ = std::move(description);
  deliveredAt_.clear();
  emit sourceChanged();
}

void LiveCameraFeed::setDepthShown(bool shown) {
  depthShown_ = shown;
}

void LiveCameraFeed::start(int fps) {
  fps = std::clamp(fps, 1, 60);
  timer_.setInterval(std::max(1, static_cast<int>(1000.0 / fps + 0.5)));
  if (timer_.isActive()) return;
  deliveredAt_.clear();
  timer_.start();
  tick();  // the first frame now, not one period later
  emit runningChanged(true);
}

void LiveCameraFeed::stop() {
  if (!timer_.isActive()) return;
  timer_.stop();
  ++generation_;  // what the worker reads now arrives for a run that is over
  emit runningChanged(false);
}

void LiveCameraFeed::tick() {
  if (!hasSource_) return;
  if (busy_) {
    ++dropped_;
    return;
  }
  busy_ = true;
  const quint64 generation = generation_;
  const bool depth = depthShown_;
  QMetaObject::invokeMethod(
      worker_, [worker = worker_, generation, depth] { worker->grab(generation, depth); }, Qt::QueuedConnection);
}

void LiveCameraFeed::onGrabbed(quint64 generation, const QImage& frame, const QString& error, bool ended) {
  busy_ = false;
  if (generation != generation_ || !timer_.isActive()) return;
  if (!error.isEmpty() || ended) {
    stop();
    emit sourceFailed(ended ? tr("The camera source has no more frames (%1).").arg(description_) : error);
    return;
  }
  if (frame.isNull()) return;
  const qint64 now = clock_.elapsed();
  deliveredAt_.push_back(now);
  while (deliveredAt_.size() > 2 && now - deliveredAt_.front() > 1000) deliveredAt_.pop_front();
  ++delivered_;
  emit frameReady(frame);
}

double LiveCameraFeed::measuredFps() const {
  if (deliveredAt_.size() < 2) return 0;
  const qint64 span = deliveredAt_.back() - deliveredAt_.front();
  return span > 0 ? 1000.0 * static_cast<double>(deliveredAt_.size() - 1) / static_cast<double>(span) : 0;
}

}  // namespace nesy::widgets

#include "live_camera_feed.moc"
