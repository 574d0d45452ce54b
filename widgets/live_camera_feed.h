#pragma once

#include <QElapsedTimer>
#include <QImage>
#include <QObject>
#include <QString>
#include <QThread>
#include <QTimer>
#include <QVector>
#include <memory>
#include <mutex>

#include "world/world.h"

namespace cv {
class Mat;
}

namespace nesy::perception {
class FrameSource;
}

namespace nesy::widgets {

// A camera's colour image (CV_8UC3, BGR) as a QImage of its own (a deep copy, RGB32).
[[nodiscard]] QImage colourImage(const cv::Mat& bgr);
// A depth image (CV_32FC1, metres, 0 = no reading) as grey: near bright, far dark, no
// reading black, stretched over the frame's own range of readings.
[[nodiscard]] QImage depthImage(const cv::Mat& depth);

// The camera dock's live picture (docs/operator-window.md): frames from a perception::FrameSource at
// up to `fps` — the simulated D455 rendering the cell (perception::SimulatedSource) or a
// real one (perception::VideoSource: a file, which loops, or /dev/videoN). The source is read
// on a worker thread of the feed's own, never on the UI thread (but a video file's first frame,
// read where it is opened so that a file the camera cannot show fails there); a tick that finds the worker still busy
// is dropped rather than queued, so a slow source lowers the rate instead of building a lag.
// The live picture is for watching only: detections refer to the pipeline's captured frame.
class LiveCameraFeed : public QObject {
  Q_OBJECT

 public:
  // The simulated picture's size: 30 fps with the D455 noise on two shared cores (the
  // captured frame stays 1280×720; see the dock's test for the rate measured here).
  static constexpr int kSimulatedWidth = 640;
  static constexpr int kSimulatedHeight = 360;

  explicit LiveCameraFeed(QObject* parent = nullptr);
  // Stops and joins the worker.
  ~LiveCameraFeed() override;

  // The world the simulated camera renders (copied, world.cell's camera included; call it
  // whenever the cell changes, from the UI thread — it never waits for a render). Without a
  // source yet, the simulated one starts rendering it; a real source stays in use.
  void setWorld(const world::World& world);
  // Back to the simulated camera after setSource/openVideo (needs a world set before).
  void useSimulated();
  // Any other source instead (read on the worker from now on, never again here).
  void setSource(std::unique_ptr<perception::FrameSource> source);
  // A device ("/dev/video2", "2") or a video file seen through `camera` (its intrinsics give
  // the expected size). False with a one-line `error` when it does not open, and then the
  // feed keeps the source it had. A file starts over at its end (a live picture never runs
  // out); its first frame is read here, so a file of another size fails here, not a tick later.
  bool openVideo(const QString& deviceOrFile, const world::Camera& camera, QString* error = nullptr);
  // Whether setWorld was called: the simulated camera needs a world to render.
  [[nodiscard]] bool hasWorld() const;
  // The camera a real source is seen through: the world's (world.cell.camera), or the
  // default one (1280×720) before there is a world.
  [[nodiscard]] world::Camera camera() const;
  [[nodiscard]] bool hasSource() const { return hasSource_; }
  [[nodiscard]] bool isSimulated() const { return simulated_; }
  // "simulated: 640x360, noise on", "video: device 0".
  [[nodiscard]] QString sourceDescription() const { return description_; }

  // The depth picture (depthImage) instead of the colour one, when the source has depth.
  void setDepthShown(bool shown);
  [[nodiscard]] bool depthShown() const { return depthShown_; }

  // Ticks at `fps` (1…60) until stop(); nothing happens without a source.
  void start(int fps = 30);
  // No frameReady after this returns, also from a frame being read now.
  void stop();
  [[nodiscard]] bool isRunning() const { return timer_.isActive(); }

  // Frames delivered per second over the last second or so (0 until two frames).
  [[nodiscard]] double measuredFps() const;
  [[nodiscard]] int framesDelivered() const { return delivered_; }
  // Ticks skipped because the worker was still reading the previous frame.
  [[nodiscard]] int framesDropped() const { return dropped_; }

 signals:
  void frameReady(const QImage& frame);
  // The source threw or ran out; the feed stops.
  void sourceFailed(const QString& message);
  void runningChanged(bool running);
  void sourceChanged();

 private:
  class Worker;
  void tick();
  void onGrabbed(quint64 generation, const QImage& frame, const QString& error, bool ended);
  void installSource(std::shared_ptr<perception::FrameSource> source, QString description, bool simulated);

  QThread thread_;
  Worker* worker_ = nullptr;  // lives on thread_
  QTimer timer_;
  // The world the simulated source renders, swapped whole under its lock (the worker reads it).
  struct SharedWorld {
    std::mutex mutex;
    std::shared_ptr<const world::World> world;
  };
  std::shared_ptr<SharedWorld> world_ = std::make_shared<SharedWorld>();
  bool hasSource_ = false;
  bool simulated_ = false;
  QString description_;
  bool depthShown_ = false;
  bool busy_ = false;       // a grab is on the worker
  quint64 generation_ = 0;  // bumped by stop(): results of an older run are dropped
  int delivered_ = 0;
  int dropped_ = 0;
  QElapsedTimer clock_;
  QVector<qint64> deliveredAt_;  // ms on clock_, the last ~second of deliveries
};

}  // namespace nesy::widgets
