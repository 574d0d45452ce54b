#pragma once

#include <QElapsedTimer>
#include <QImage>
#include <QTimer>
#include <QWidget>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exec/execution_trace.h"
#include "robot/robot_model.h"
#include "widgets/views/scene_camera.h"
#include "widgets/views/scene_geometry.h"
#include "widgets/views/triangle_renderer.h"
#include "world/scene_file.h"
#include "world/world.h"

namespace nesy::widgets {

class PlaybackBar;
class SceneView3d;

// The viewport of SceneView3d: paints the view's current frame and turns the mouse into
// camera moves (left drag orbit, middle or Shift+left drag pan, wheel zoom, double-click home).
class SceneCanvas3d : public QWidget {
  Q_OBJECT

 public:
  explicit SceneCanvas3d(SceneView3d* view);
  [[nodiscard]] QSize sizeHint() const override { return {640, 440}; }
  [[nodiscard]] QSize minimumSizeHint() const override { return {240, 160}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  SceneView3d* view_;
};

// The operator window's central 3D view (docs/operator-window.md, issue 9): both arms with their
// grippers, the table with its sections, the blocks with their letters, the basket, the
// camera and the dry run's tool paths, drawn by a QPainter renderer (triangle_renderer.h), so
// it renders and grabs under -platform offscreen. Below the viewport, the playback bar.
//
// What it shows: the cell at rest (setWorld: arms in their park posture), a still
// state (showState: "the world after this action"), or the dry run at time() (setTrace:
// arms at trace.joints_at(t), a block held between its gripper's close and open following
// the tool centre point). Playback runs on wall-clock time at speed()×; stepping walks the
// trace's primitive steps (one per robot-program call), landing on a step's end.
class SceneView3d : public QWidget {
  Q_OBJECT

 public:
  using ArmJoints = std::map<std::string, robot::Joints>;  // by arm name

  explicit SceneView3d(QWidget* parent = nullptr);
  ~SceneView3d() override;

  // --- what is shown
  void setRobotModel(std::shared_ptr<const robot::RobotModel> model);
  [[nodiscard]] const std::shared_ptr<const robot::RobotModel>& robotModel() const { return geometry_.robotModel(); }
  // The cell at rest: shown while there is no trace (and the cell the view is built for).
  void setWorld(const world::World& world);
  [[nodiscard]] const world::World& world() const { return world_; }
  // Where an arm stands at rest (default: SceneGeometry::restJoints, the executor's park).
  void setRestJoints(const ArmJoints& joints);

  // Enables playback from time 0 with `before` the world the dry run started in. `initial`:
  // the arms' joints before their first motion (default: where their first segment starts,
  // else at rest) — SimulatedExecutor::initial_joints.
  void setTrace(const exec::ExecutionTrace& trace, const world::World& before, const ArmJoints& initial = {});
  void clearTrace();
  [[nodiscard]] bool hasTrace() const { return trace_.has_value(); }

  // A still world ("the state after this action"), arms at `joints` or at rest; pauses
  // playback. The next playback call (setTime, play, step…) returns to the trace.
  // `caption` says what it is ("after (unstack blue red)"); empty: "planned state".
  void showState(const world::World& world, const std::optional<ArmJoints>& joints = std::nullopt,
                 const QString& caption = {});
  [[nodiscard]] bool showingState() const { return mode_ == Mode::Still; }
  // Playback jumps to the end of the trace's step `stepIndex` (and pauses).
  void showStep(int stepIndex);

  // --- playback
  void play();
  void pause();
  void togglePlay();
  void stepForward();
  void stepBackward();
  void setTime(double seconds);
  void setSpeed(double factor);
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] double duration() const;
  [[nodiscard]] bool playing() const { return timer_.isActive(); }
  [[nodiscard]] double speed() const { return speed_; }
  [[nodiscard]] int stepIndex() const { return step_; }  // -1 before the first step
  [[nodiscard]] int stepCount() const;

  // --- camera and pictures
  void resetView();
  [[nodiscard]] SceneCamera& camera() { return camera_; }
  [[nodiscard]] const SceneCamera& camera() const { return camera_; }
  // The current frame at `size`, with the current camera (tests, screenshots).
  [[nodiscard]] QImage render(QSize size) const;
  [[nodiscard]] const RenderStats& lastStats() const { return stats_; }
  // Where the caption (what is shown: "Dry run, step 3 of 8 — …") is painted in a frame of
  // `area`: its box, drawn over the scene after it (opaque to kCaptionBoxAlpha); empty when
  // there is no caption.
  [[nodiscard]] QRect captionRect(const QRect& area) const;
  static constexpr int kCaptionBoxAlpha = 235;
  // The caption's text (the translation walk reads what is painted).
  [[nodiscard]] QString caption() const;

  // --- what the current frame holds (tests)
  [[nodiscard]] const SceneFrame& frame() const;
  [[nodiscard]] std::vector<robot::Joints> currentJoints() const;  // per model arm
  [[nodiscard]] std::optional<Eigen::Isometry3d> blockPose(const std::string& id) const;
  [[nodiscard]] const SceneGeometry& sceneGeometry() const { return geometry_; }

  [[nodiscard]] SceneCanvas3d* canvas() const { return canvas_; }
  [[nodiscard]] PlaybackBar* playbackBar() const { return bar_; }

 signals:
  void timeChanged(double seconds);
  // The primitive step running at the current time (-1 before the first): for the lead to
  // highlight the timeline action and the program line.
  void stepChanged(int stepIndex);
  void playingChanged(bool playing);

 private:
  friend class SceneCanvas3d;
  enum class Mode { Rest, Still, Playback };
  // A block in a gripper from `from` to `to` (the close and open events), at tcpToBlock from
  // the tool centre point; afterwards it stays at `released`.
  struct Hold {
    std::size_t block = 0;  // index into before_.blocks
    int arm = -1;
    double from = 0, to = 0;
    Eigen::Isometry3d tcpToBlock = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d released = Eigen::Isometry3d::Identity();
  };
  struct ToolPath {
    int arm = -1;
    double start = 0, end = 0;
    std::vector<Eigen::Vector3f> points;
  };

  RenderStats paintScene(QPainter& painter, const QRect& area, const SceneCamera& camera) const;
  void invalidate();
  void applyTime(double seconds, std::optional<int> forcedStep);
  [[nodiscard]] int stepAt(double seconds) const;
  void tick();
  void buildHolds();
  void buildToolPaths();
  void syncBar();
  void fitHomeView();
  void updateRest();
  [[nodiscard]] std::vector<robot::Joints> jointsAt(double seconds) const;
  [[nodiscard]] std::vector<PlacedBlock> blocksAt(double seconds, const std::vector<robot::Joints>& joints) const;
  [[nodiscard]] std::vector<PlacedBlock> currentBlocks(const std::vector<robot::Joints>& joints) const;
  [[nodiscard]] std::vector<ScenePolyline> toolPathLines() const;

  SceneGeometry geometry_;
  TriangleRenderer renderer_;
  SceneCamera camera_;
  SceneCanvas3d* canvas_ = nullptr;
  PlaybackBar* bar_ = nullptr;

  Mode mode_ = Mode::Rest;
  world::World world_;
  std::vector<robot::Joints> rest_;  // per model arm
  ArmJoints restOverrides_;
  world::World still_;
  std::vector<robot::Joints> stillJoints_;
  QString stillCaption_;

  std::optional<exec::ExecutionTrace> trace_;
  world::World before_;
  std::vector<robot::Joints> initial_;  // per model arm
  ArmJoints initialGiven_;              // as setTrace was given them
  std::vector<Hold> holds_;
  std::vector<std::optional<Eigen::Isometry3d>> startPoses_;  // per before_ block, nullopt: not drawn
  std::vector<ToolPath> toolPaths_;

  double time_ = 0;
  int step_ = -1;
  double speed_ = 1.0;
  QTimer timer_;
  QElapsedTimer clock_;

  mutable std::optional<SceneFrame> frame_;  // built on demand, dropped when the state changes
  mutable RenderStats stats_;
};

}  // namespace nesy::widgets
