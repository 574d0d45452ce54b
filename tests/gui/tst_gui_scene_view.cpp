// The central 3D view (issue 9): the frame's geometry (both arms link by link, grippers where
// core's forward kinematics puts the tool, blocks with their letters, sections, basket), the
// orbit camera under the mouse, dry-run playback over a real simulated trace of the stack
// scene (joints from the trace, steps, play on the wall clock, a held block riding with the
// tool), the still "state after" view, the keyboard, and rendering under -platform offscreen
// (with the frame time printed, not asserted).
#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QLabel>
#include <QMouseEvent>
#include <QPalette>
#include <QSet>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QToolButton>
#include <QWheelEvent>
#include <cmath>
#include <ctime>
#include <memory>

#include "about/resource_path.h"
#include "exec/simulated_executor.h"
#include "robot/collision_world.h"
#include "robot/pose_conversion.h"
#include "robot/robot_model.h"
#include "script/program.h"
#include "widgets/views/playback_bar.h"
#include "widgets/views/scene_geometry.h"
#include "widgets/views/scene_view_3d.h"
#include "world/scene_file.h"

using namespace nesy;
using widgets::SceneFrame;
using widgets::SceneGeometry;
using widgets::SceneOwner;
using widgets::SceneView3d;

namespace {

std::shared_ptr<const robot::RobotModel> model() {
  static const auto m =
      std::make_shared<const robot::RobotModel>(robot::load_robot_model(robot::default_robot_model_path()));
  return m;
}

world::World sceneWorld(const std::string& name) {
  const world::SceneLoad load = world::load_scene(about::resource_path("scenes/" + name + ".scene.json"));
  if (!load.ok()) qFatal("scene %s: %s", name.c_str(), load.error.c_str());
  return load.scene->world;
}

// A dry run on the simulated executor: blue taken off the stack at t2 and put down on t5.
struct DryRun {
  world::World before;
  exec::ExecutionTrace trace;
  SceneView3d::ArmJoints initial;
};

const DryRun& dryRun() {
  static const DryRun run = [] {
    DryRun r;
    r.before = sceneWorld("stack");
    exec::SimulatedExecutor ex(r.before, *model());
    const script::RunResult result = script::run_robot_program(
        "bbox = rw.detect_object('blue block')\n"
        "grasp = rw.get_grasp_pose('blue block', bbox)\n"
        "rw.pick_up_object(grasp)\n"
        "rw.place_object(t5.copy())\n",
        ex, r.before.cell);
    if (!result.ok()) qFatal("dry run: %s", result.error->headline().c_str());
    r.trace = ex.trace();
    for (const world::Arm& a : r.before.cell.arms) r.initial[a.id] = ex.initial_joints(a.id);
    return r;
  }();
  return run;
}

Eigen::Vector3d centroid(const SceneFrame& f, int owner) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const widgets::SceneFace& face : f.faces) {
    if (face.owner != owner) continue;
    for (int k = 0; k < face.count; ++k) sum += face.v[k].cast<double>();
    n += face.count;
  }
  return n > 0 ? Eigen::Vector3d(sum / n) : Eigen::Vector3d::Constant(std::nan(""));
}

QStringList blockTexts(const SceneFrame& f) {
  QStringList out;
  for (const widgets::SceneDecal& d : f.decals)
    if (f.owners[d.owner].kind == SceneOwner::Kind::Block) out << d.text;
  out.sort();
  return out;
}

void sendMouse(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButton button, Qt::MouseButtons buttons,
               Qt::KeyboardModifiers mods = Qt::NoModifier) {
  QMouseEvent e(type, pos, w->mapToGlobal(pos), button, buttons, mods);
  QApplication::sendEvent(w, &e);
}

void drag(QWidget* w, QPointF from, QPointF to, Qt::MouseButton button, Qt::KeyboardModifiers mods = Qt::NoModifier) {
  sendMouse(w, QEvent::MouseButtonPress, from, button, button, mods);
  for (int i = 1; i <= 4; ++i)
    sendMouse(w, QEvent::MouseMove, from + (to - from) * i / 4.0, Qt::NoButton, button, mods);
  sendMouse(w, QEvent::MouseButtonRelease, to, button, Qt::NoButton, mods);
}

double hueDistance(int a, int b) {
  const int d = std::abs(a - b) % 360;
  return std::min(d, 360 - d);
}

}  // namespace

class TestGuiSceneView : public QObject {
  Q_OBJECT

 private slots:
  void geometryHasBothArmsLinkByLink() {
    SceneGeometry g;
    g.setRobotModel(model());
    const world::World w = sceneWorld("stack");
    g.setCell(w.cell);
    QCOMPARE(g.armCount(), 2);
    std::vector<robot::Joints> q{g.restJoints(0), g.restJoints(1)};
    const SceneFrame f = g.build(q, g.placeBlocks(w, q));
    for (int arm = 0; arm < 2; ++arm) {
      const robot::ArmModel& m = model()->arms[arm];
      QVERIFY(f.facesOf(SceneOwner::Kind::ArmBase, arm) > 0);
      QVERIFY(f.facesOf(SceneOwner::Kind::ArmLink, arm) > 0);
      QVERIFY(f.facesOf(SceneOwner::Kind::Tool, arm) > 0);
      QVERIFY2(f.ownerIndex(m.base.link) >= 0, m.base.link.c_str());
      for (const robot::PartModel& link : m.links) {
        const int owner = f.ownerIndex(link.link);
        QVERIFY2(owner >= 0, link.link.c_str());
        QCOMPARE(f.owners[owner].arm, arm);
        QVERIFY2(std::isfinite(centroid(f, owner).x()), link.link.c_str());  // it has faces
      }
      QVERIFY(f.ownerIndex(m.name + "_gripper_palm") >= 0);
    }
    QVERIFY(f.facesOf(SceneOwner::Kind::Table) > 0);
    QVERIFY(f.facesOf(SceneOwner::Kind::Basket) > 0);
    QVERIFY(f.facesOf(SceneOwner::Kind::Camera) > 0);
    QCOMPARE(f.facesOf(SceneOwner::Kind::Block), std::size_t{3 * 6});
  }

  void blocksAndSectionsCarryTheirNames() {
    SceneGeometry g;
    g.setRobotModel(model());
    for (const auto& [scene, want] : std::vector<std::pair<std::string, QStringList>>{
             {"stack", {"blue", "green", "red"}}, {"rearrange", {"X", "Y", "Z", "blue", "green", "red"}}}) {
      const world::World w = sceneWorld(scene);
      g.setCell(w.cell);
      const SceneFrame f = g.build({}, g.placeBlocks(w, {}));
      QCOMPARE(blockTexts(f), want);
      QStringList sections;
      for (const widgets::SceneDecal& d : f.decals)
        if (f.owners[d.owner].kind == SceneOwner::Kind::Table) sections << d.text;
      QCOMPARE(sections, (QStringList{"t1", "t2", "t3", "t4", "t5", "t6"}));
    }
    // A block's faces sit where the world says it stands.
    const world::World w = sceneWorld("stack");
    g.setCell(w.cell);
    const SceneFrame f = g.build({}, g.placeBlocks(w, {}));
    const Eigen::Vector3d red = robot::to_eigen(*world::pose_of(w, "red")).translation();
    QVERIFY((centroid(f, f.ownerIndex("red")) - red).norm() < 1e-6);
  }

  void toolIsWhereCoreKinematicsPutsIt() {
    SceneGeometry g;
    g.setRobotModel(model());
    const world::World w = sceneWorld("stack");
    g.setCell(w.cell);
    robot::CollisionWorld core(*model(), w.cell);  // mounts from the cell, FK from the model
    const std::vector<robot::Joints> configs{
        g.restJoints(0), {0.3, -1.2, 1.4, -1.9, -1.5, 0.4}, {-0.8, -1.9, 2.0, -0.6, -1.2, -2.0}};
    for (int arm = 0; arm < 2; ++arm) {
      double offset = -1;
      for (const robot::Joints& q : configs) {
        std::vector<robot::Joints> joints{g.restJoints(0), g.restJoints(1)};
        joints[arm] = q;
        const SceneFrame f = g.build(joints, {});
        core.set_joints(arm, q);
        const Eigen::Isometry3d want = core.tcp_pose(arm);
        QVERIFY((f.tcp[arm].translation() - want.translation()).norm() < 1e-9);
        QVERIFY((f.tcp[arm].linear() - want.linear()).norm() < 1e-9);
        // The fingers ride with the tool centre point: same distance in every configuration.
        const int finger = f.ownerIndex(model()->arms[arm].name + "_gripper_finger_1");
        QVERIFY(finger >= 0);
        const double d = (centroid(f, finger) - want.translation()).norm();
        QVERIFY2(d < 0.1, qPrintable(QString::number(d)));
        if (offset >= 0) QVERIFY2(std::abs(d - offset) < 1e-4, qPrintable(QString("%1 vs %2").arg(d).arg(offset)));
        offset = d;
      }
    }
  }

  void mouseOrbitsPansAndZooms() {
    SceneView3d view;
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QWidget* canvas = view.canvas();
    const widgets::SceneCamera home = view.camera();

    drag(canvas, {400, 300}, {480, 320}, Qt::LeftButton);
    QVERIFY(std::abs(view.camera().yaw() - home.yaw()) > 0.1);
    QVERIFY(std::abs(view.camera().pitch() - home.pitch()) > 0.05);
    QCOMPARE(view.camera().target(), home.target());

    const Eigen::Vector3d before = view.camera().target();
    const double yaw = view.camera().yaw();
    drag(canvas, {400, 300}, {300, 250}, Qt::LeftButton, Qt::ShiftModifier);
    QVERIFY((view.camera().target() - before).norm() > 0.05);
    QCOMPARE(view.camera().yaw(), yaw);
    const Eigen::Vector3d panned = view.camera().target();
    drag(canvas, {400, 300}, {420, 360}, Qt::MiddleButton);
    QVERIFY((view.camera().target() - panned).norm() > 0.02);

    const double distance = view.camera().distance();
    QWheelEvent wheel(QPointF(400, 300), canvas->mapToGlobal(QPointF(400, 300)), QPoint(), QPoint(0, 240), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(canvas, &wheel);
    QVERIFY(view.camera().distance() < distance * 0.9);

    view.resetView();
    QCOMPARE(view.camera().yaw(), home.yaw());
    QCOMPARE(view.camera().distance(), home.distance());
    QCOMPARE(view.camera().target(), home.target());
  }

  void playbackFollowsTheTrace() {
    const DryRun& run = dryRun();
    SceneView3d view;
    view.setRobotModel(model());
    view.setWorld(run.before);
    view.setTrace(run.trace, run.before, run.initial);
    QVERIFY(view.hasTrace());
    QCOMPARE(view.stepCount(), static_cast<int>(run.trace.steps.size()));
    QCOMPARE(view.stepIndex(), -1);
    QVERIFY(view.duration() >= run.trace.duration());
    QVERIFY(view.duration() > 1);

    QSignalSpy times(&view, &SceneView3d::timeChanged);
    for (double t : {0.1, view.duration() * 0.3, view.duration() * 0.71, view.duration()}) {
      view.setTime(t);
      QCOMPARE(view.time(), t);
      const std::vector<robot::Joints> q = view.currentJoints();
      for (int arm = 0; arm < 2; ++arm) {
        const std::string& name = model()->arms[arm].name;
        QCOMPARE(q[arm], run.trace.joints_at(name, t, run.initial.at(name)));
      }
    }
    QCOMPARE(times.count(), 4);
    view.setTime(-5);
    QCOMPARE(view.time(), 0.0);
    view.setTime(1e6);
    QCOMPARE(view.time(), view.duration());
  }

  void steppingWalksThePrimitiveSteps() {
    const DryRun& run = dryRun();
    SceneView3d view;
    view.setRobotModel(model());
    view.setTrace(run.trace, run.before, run.initial);
    QSignalSpy steps(&view, &SceneView3d::stepChanged);
    const int n = view.stepCount();
    QCOMPARE(n, 4);  // detect, grasp pose, pick, place
    for (int k = 0; k < n; ++k) {
      view.stepForward();
      QCOMPARE(view.stepIndex(), k);
      QCOMPARE(view.time(), run.trace.steps[k].end_time);
      QCOMPARE(steps.takeLast().at(0).toInt(), k);
    }
    view.stepForward();  // at the last step: stays
    QCOMPARE(view.stepIndex(), n - 1);
    for (int k = n - 2; k >= -1; --k) {
      view.stepBackward();
      QCOMPARE(view.stepIndex(), k);
      QCOMPARE(view.time(), k < 0 ? 0.0 : run.trace.steps[k].end_time);
    }
    // Time decides the step while scrubbing: halfway through the place, the place runs.
    const double placeMid = (run.trace.steps[2].end_time + run.trace.steps[3].end_time) / 2;
    view.setTime(placeMid);
    QCOMPARE(view.stepIndex(), 3);
    view.stepBackward();  // back to the end of the pick
    QCOMPARE(view.stepIndex(), 2);
    view.showStep(3);
    QCOMPARE(view.stepIndex(), 3);
    QCOMPARE(view.time(), run.trace.steps[3].end_time);
    view.showStep(99);  // out of range: nothing
    QCOMPARE(view.stepIndex(), 3);
  }

  void playAdvancesOnTheWallClock() {
    const DryRun& run = dryRun();
    SceneView3d view;
    view.setRobotModel(model());
    view.setTrace(run.trace, run.before, run.initial);
    QSignalSpy playing(&view, &SceneView3d::playingChanged);
    view.play();
    QVERIFY(view.playing());
    QTest::qWait(300);
    const double t = view.time();
    QVERIFY2(t > 0.05, qPrintable(QString::number(t)));
    QVERIFY(t < view.duration());
    view.pause();
    QVERIFY(!view.playing());
    QCOMPARE(playing.count(), 2);
    QTest::qWait(100);
    QCOMPARE(view.time(), t);
    // Faster: 4× covers more trace time in the same wall time.
    view.setSpeed(4);
    view.play();
    QTest::qWait(300);
    view.pause();
    QVERIFY(view.time() - t > 0.6);
    // Played to the end, it stops there; play again starts over.
    view.setTime(view.duration() - 0.05);
    view.play();
    QTRY_VERIFY(!view.playing());
    QCOMPARE(view.time(), view.duration());
    view.play();
    QVERIFY(view.time() < 0.5);
    view.pause();
  }

  void heldBlockRidesWithTheTool() {
    const DryRun& run = dryRun();
    SceneView3d view;
    view.setRobotModel(model());
    view.setTrace(run.trace, run.before, run.initial);
    const auto close = std::find_if(run.trace.gripper.begin(), run.trace.gripper.end(),
                                    [](const exec::GripperEvent& e) { return e.closed && e.block == "blue"; });
    QVERIFY(close != run.trace.gripper.end());
    const auto open = std::find_if(close, run.trace.gripper.end(),
                                   [](const exec::GripperEvent& e) { return !e.closed && e.block == "blue"; });
    QVERIFY(open != run.trace.gripper.end());
    const int arm = view.sceneGeometry().armIndex(close->arm);
    QVERIFY(arm >= 0);

    // Before the grasp: on the stack.
    const Eigen::Vector3d start = robot::to_eigen(*world::pose_of(run.before, "blue")).translation();
    view.setTime(close->time * 0.5);
    QVERIFY((view.blockPose("blue")->translation() - start).norm() < 1e-9);
    // Held: at the tool centre point (grasped at its centre), wherever the tool goes.
    Eigen::Vector3d previous = start;
    for (double f : {0.25, 0.5, 0.75}) {
      view.setTime(close->time + f * (open->time - close->time));
      const Eigen::Vector3d block = view.blockPose("blue")->translation();
      const Eigen::Vector3d tcp = view.frame().tcp[arm].translation();
      QVERIFY2((block - tcp).norm() < 1e-3, qPrintable(QString::number((block - tcp).norm())));
      QVERIFY((block - previous).norm() > 0.01);
      previous = block;
    }
    // Let go: on t5, where the world after the place has it.
    view.setTime(view.duration());
    const world::World& after = run.trace.steps.back().world_after;
    QCOMPARE(after.block("blue")->on, world::Support::table("t5"));
    QVERIFY(
        (view.blockPose("blue")->translation() - robot::to_eigen(*world::pose_of(after, "blue")).translation()).norm() <
        1e-6);
    // The untouched blocks never move.
    QVERIFY((view.blockPose("red")->translation() - robot::to_eigen(*world::pose_of(run.before, "red")).translation())
                .norm() < 1e-9);
  }

  void showStateShowsAStillWorld() {
    const DryRun& run = dryRun();
    SceneView3d view;
    view.setRobotModel(model());
    view.setTrace(run.trace, run.before, run.initial);
    view.setTime(view.duration() / 2);
    const world::World& after = run.trace.steps.back().world_after;
    view.showState(after);
    QVERIFY(view.showingState());
    QVERIFY(!view.playing());
    QVERIFY(
        (view.blockPose("blue")->translation() - robot::to_eigen(*world::pose_of(after, "blue")).translation()).norm() <
        1e-9);
    const robot::Joints raised{0.1, -1.0, 1.0, -1.5, -1.6, 0.2};
    view.showState(run.before, SceneView3d::ArmJoints{{"left", raised}});
    QCOMPARE(view.currentJoints()[0], raised);
    QCOMPARE(view.currentJoints()[1], view.sceneGeometry().restJoints(1));
    // A playback call goes back to the trace.
    view.setTime(1.0);
    QVERIFY(!view.showingState());
    QCOMPARE(view.currentJoints()[0], run.trace.joints_at("left", 1.0, run.initial.at("left")));
    view.clearTrace();
    QVERIFY(!view.hasTrace());
    QCOMPARE(view.duration(), 0.0);
    QVERIFY(!view.playbackBar()->playButton()->isEnabled());
  }

  void barAndKeyboardDrivePlayback() {
    const DryRun& run = dryRun();
    SceneView3d view;
    view.setRobotModel(model());
    view.setTrace(run.trace, run.before, run.initial);
    view.resize(900, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&view));
    view.canvas()->setFocus();

    widgets::PlaybackBar* bar = view.playbackBar();
    QVERIFY(bar->playButton()->isEnabled());
    QTest::keyClick(view.canvas(), Qt::Key_Right);
    QCOMPARE(view.stepIndex(), 0);
    QTest::keyClick(view.canvas(), Qt::Key_Right);
    QCOMPARE(view.stepIndex(), 1);
    QTest::keyClick(view.canvas(), Qt::Key_Left);
    QCOMPARE(view.stepIndex(), 0);
    QTest::keyClick(view.canvas(), Qt::Key_Space);
    QVERIFY(view.playing());
    QTest::keyClick(view.canvas(), Qt::Key_Space);
    QVERIFY(!view.playing());

    bar->playButton()->click();
    QVERIFY(view.playing());
    bar->slider()->setValue(1500);  // a scrub pauses and moves time
    QVERIFY(!view.playing());
    QCOMPARE(view.time(), 1.5);
    bar->stepForwardButton()->click();
    QCOMPARE(view.time(), run.trace.steps[view.stepIndex()].end_time);
    // The bar follows the view.
    QCOMPARE(bar->slider()->value(), static_cast<int>(std::lround(view.time() * 1000)));
    QVERIFY(bar->timeLabel()->text().contains(QString::number(view.duration(), 'f', 1)));
  }

  void rendersOffscreen() {
    const DryRun& run = dryRun();
    SceneView3d view;
    view.setRobotModel(model());
    view.setWorld(run.before);
    const QSize size(1280, 720);
    const QImage image = view.render(size);
    QCOMPARE(image.size(), size);
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 7)
      for (int x = 0; x < image.width(); x += 7) colours.insert(image.pixel(x, y));
    QVERIFY2(colours.size() > 200, qPrintable(QString::number(colours.size())));
    QVERIFY(view.lastStats().drawn > 1000);
    QVERIFY(view.lastStats().culled > 0);  // back faces are skipped

    // The blocks' operator-facing sides show their colours where the camera projects them.
    widgets::SceneCamera camera = view.camera();
    camera.setViewport(size);
    for (const char* id : {"green", "blue"}) {
      const Eigen::Isometry3d pose = *view.blockPose(id);
      QPointF pixel;
      QVERIFY(camera.project(pose * Eigen::Vector3d(-0.02, 0, 0), pixel));
      QVERIFY(QRectF(QPointF(0, 0), QSizeF(size)).contains(pixel));
      const QColor seen = image.pixelColor(pixel.toPoint());
      const QColor want = widgets::blockColour(id);
      QVERIFY2(hueDistance(seen.hue(), want.hue()) < 25 && seen.saturation() > 60,
               qPrintable(QString("%1: %2 vs %3").arg(id, seen.name(), want.name())));
    }

    // grab() of the widget works too.
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const QImage grabbed = view.grab().toImage();
    QCOMPARE(grabbed.size(), view.size() * grabbed.devicePixelRatio());
    QVERIFY(grabbed.pixel(50, 50) != grabbed.pixel(320, 250));
  }

  void screenshotsWhenAsked() {
    // NESY_SCREENSHOT_DIR=DIR saves the rest view, mid-carry and a close-up, for people to look at.
    const QString dir = qEnvironmentVariable("NESY_SCREENSHOT_DIR");
    if (dir.isEmpty()) QSKIP("NESY_SCREENSHOT_DIR not set");
    const DryRun& run = dryRun();
    SceneView3d view;
    view.setRobotModel(model());
    view.setWorld(run.before);
    const QSize size(1280, 720);
    QVERIFY(view.render(size).save(dir + "/scene_view_rest.png"));
    view.setTrace(run.trace, run.before, run.initial);
    const auto close = std::find_if(run.trace.gripper.begin(), run.trace.gripper.end(),
                                    [](const exec::GripperEvent& e) { return e.closed; });
    view.setTime(close->time + 1.2);
    QVERIFY(view.render(size).save(dir + "/scene_view_carry.png"));
    view.camera().setView(view.camera().target(), view.camera().yaw() + 0.9, 0.35, view.camera().distance() * 0.55);
    QVERIFY(view.render(size).save(dir + "/scene_view_close.png"));
    const world::World w = sceneWorld("rearrange");
    view.clearTrace();
    view.setWorld(w);
    view.resetView();
    view.camera().setView(view.camera().target(), view.camera().yaw(), 1.1, view.camera().distance() * 0.6);
    QVERIFY(view.render(size).save(dir + "/scene_view_letters.png"));
    QPalette dark;
    dark.setColor(QPalette::Window, QColor(0x2b, 0x2b, 0x2b));
    dark.setColor(QPalette::WindowText, QColor(0xe0, 0xe0, 0xe0));
    view.setPalette(dark);
    view.resetView();
    QVERIFY(view.render(size).save(dir + "/scene_view_dark.png"));
    const Eigen::Vector3d shoulder = view.sceneGeometry().mount(0) * Eigen::Vector3d(0, 0, 0.2);
    view.camera().setView(shoulder, view.camera().yaw(), 0.5, 0.7);
    QVERIFY(view.render(size).save(dir + "/scene_view_joint.png"));
  }

  void frameTimeAt720p() {
    // Informative only: printed, never asserted.
    const DryRun& run = dryRun();
    SceneView3d view;
    view.setRobotModel(model());
    view.setTrace(run.trace, run.before, run.initial);
    const QSize size(1280, 720);
    (void)view.render(size);  // warm-up
    // Wall and processor time: the machine is shared, so the wall clock alone says little.
    constexpr int kFrames = 12;
    QElapsedTimer clock;
    auto measure = [&](auto&& frame) {
      clock.restart();
      const std::clock_t cpu = std::clock();
      for (int i = 0; i < kFrames; ++i) frame(i);
      return std::pair{static_cast<double>(clock.nsecsElapsed()) / 1e6 / kFrames,
                       1000.0 * static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC / kFrames};
    };
    clock.start();
    const auto [paintWall, paintCpu] = measure([&](int) { (void)view.render(size); });
    const auto [frameWall, frameCpu] = measure([&](int i) {
      view.setTime(view.duration() * (i + 1) / (kFrames + 1));  // a new frame each time
      (void)view.render(size);
    });
    qInfo(
        "3D view at 1280x720: repaint %.1f ms (%.1f ms CPU), new playback frame %.1f ms (%.1f ms CPU); %d faces, "
        "%d drawn",
        paintWall, paintCpu, frameWall, frameCpu, view.lastStats().faces, view.lastStats().drawn);
  }
};

QTEST_MAIN(TestGuiSceneView)
#include "tst_gui_scene_view.moc"
