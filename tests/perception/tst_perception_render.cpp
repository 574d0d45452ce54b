// core/perception: the simulated RGB-D camera and the frame contract. Geometry agrees with
// camera_geometry to the pixel and depth to 0.1 mm; the instance image is the ground truth
// (only what the camera sees); colours and letters are as docs/perception.md states; noise
// has the asked-for size and repeats with its seed; every bad frame gets a one-line reason.

#include <QtTest>
#include <cmath>
#include <set>

#include "perception/camera_geometry.h"
#include "perception/detection.h"
#include "perception/frame.h"
#include "perception/sim_camera.h"
#include "support/pddl_test_helpers.h"
#include "world/scene_file.h"

using namespace nesy;
using namespace nesy::perception;
using nesy::test::read_file;
using nesy::test::resource_path;

namespace {

world::World scene(const std::string& name) {
  const world::SceneLoad l = world::load_scene(resource_path("scenes/" + name + ".scene.json"));
  if (!l.ok()) qFatal("%s", l.error.c_str());
  return l.scene->world;
}

// A cell with the given blocks standing on sections (id, colour, letter, on).
world::World with_blocks(std::vector<world::Block> blocks) {
  world::World w;
  w.cell = world::default_cell();
  w.blocks = std::move(blocks);
  return w;
}

world::Block block(std::string id, std::string colour, std::string letter, std::string on) {
  const bool on_table = on.size() == 2 && on[0] == 't';
  return {std::move(id), std::move(colour), std::move(letter), world::kBlockSize,
          on_table ? world::Support::table(on) : world::Support::block(on)};
}

world::Vec3 top_centre(const world::World& w, const std::string& id) {
  const world::Pose p = *world::pose_of(w, id);
  return {p.position.x, p.position.y, p.position.z + world::kBlockSize / 2};
}

std::uint16_t instance_of(const world::World& w, const std::string& id) {
  for (std::size_t i = 0; i < w.blocks.size(); ++i) {
    if (w.blocks[i].id == id) return static_cast<std::uint16_t>(i + 1);
  }
  qFatal("no block %s", id.c_str());
}

int count(const cv::Mat& instances, std::uint16_t value) {
  return cv::countNonZero(instances == value);
}

cv::Vec3b bgr(const cv::Scalar& s) {
  return {static_cast<uchar>(s[0]), static_cast<uchar>(s[1]), static_cast<uchar>(s[2])};
}

// The pixel of a point the test knows is in view.
cv::Point pixel(const CameraGeometry& camera, const world::Vec3& p) {
  const std::optional<cv::Point> px = camera.pixel_of(p);
  if (!px) qFatal("test point (%g, %g, %g) is out of view", p.x, p.y, p.z);
  return *px;
}

Frame good_frame() {
  Frame f;
  f.intrinsics = {4, 3, 4, 4, 2, 1.5};
  f.colour = cv::Mat(3, 4, CV_8UC3, cv::Scalar(10, 20, 30));
  f.depth = cv::Mat(3, 4, CV_32FC1, cv::Scalar(1.0F));
  f.source = "images:test.png";
  return f;
}

SimulatedCameraOptions at_size(int width, int height) {
  SimulatedCameraOptions o;
  o.width = width;
  o.height = height;
  return o;
}

}  // namespace

class TestPerceptionRender : public QObject {
  Q_OBJECT

 private slots:
  void projectionAndDeprojectionRoundTrip() {
    const world::World w = scene("stack");
    const CameraGeometry camera(w.cell.camera.intrinsics, w.cell.camera.pose);
    const world::Vec3 top = top_centre(w, "blue");
    const std::optional<PixelDepth> p = camera.project(top);
    QVERIFY(p.has_value());
    // Camera 1 m above the table looking down, top of a 3-block tower: 0.85 m away.
    QVERIFY(std::abs(p->depth - 0.85) < 1e-9);
    const world::Vec3 back = camera.deproject(p->pixel, p->depth);
    QVERIFY(std::abs(back.x - top.x) < 1e-9 && std::abs(back.y - top.y) < 1e-9 && std::abs(back.z - top.z) < 1e-9);
    QVERIFY(!camera.project({top.x, top.y, w.cell.camera.pose.position.z + 0.1}).has_value());  // behind
  }

  void blockTopProjectsWhereGeometrySays() {
    for (const auto& [width, height] : {std::pair{1280, 720}, std::pair{640, 360}}) {
      const world::World w = scene("stack");
      SimulatedCamera sim(at_size(width, height));
      const RenderedFrame r = sim.render(w);
      QCOMPARE(r.frame.colour.cols, width);
      QCOMPARE(r.frame.intrinsics.width, width);
      QCOMPARE(r.frame.intrinsics.fx, 640.0 * width / 1280);
      const CameraGeometry camera(r.frame.intrinsics, r.frame.camera_pose);
      const world::Vec3 top = top_centre(w, "blue");
      const std::optional<cv::Point> px = camera.pixel_of(top);
      QVERIFY(px.has_value());
      QCOMPARE(r.instances.at<std::uint16_t>(*px), instance_of(w, "blue"));
      const double depth = r.frame.depth.at<float>(*px);
      const world::Vec3 seen = camera.deproject(cv::Point2d(px->x, px->y), depth);
      const double error = std::hypot(seen.x - top.x, seen.y - top.y, seen.z - top.z);
      QVERIFY2(error < 1e-3,
               qPrintable(QString("deprojected %1 mm off at %2×%3").arg(error * 1e3).arg(width).arg(height)));
    }
  }

  void depthAtBlockTopsIsCameraHeightMinusTopHeight() {
    for (const char* name : {"pickplace", "stack", "rearrange"}) {
      const world::World w = scene(name);
      SimulatedCamera sim;
      const RenderedFrame r = sim.render(w);
      const CameraGeometry camera(r.frame.intrinsics, r.frame.camera_pose);
      for (const world::Block& b : w.blocks) {
        if (w.block_on(b.id) != nullptr) continue;  // covered
        const world::Vec3 top = top_centre(w, b.id);
        const cv::Point px = pixel(camera, top);
        const double expected = w.cell.camera.pose.position.z - top.z;
        QVERIFY2(std::abs(r.frame.depth.at<float>(px) - expected) < 1e-4, qPrintable(QString::fromStdString(b.id)));
      }
      // The bare table: camera height above it.
      const cv::Point corner = pixel(camera, {-0.30, -0.40, w.cell.table_height});
      QVERIFY(std::abs(r.frame.depth.at<float>(corner) - (w.cell.camera.pose.position.z - w.cell.table_height)) < 1e-4);
      QCOMPARE(r.instances.at<std::uint16_t>(corner), std::uint16_t{0});
    }
  }

  void stackShowsOnlyTheTopBlock() {
    const world::World w = scene("stack");
    SimulatedCamera sim;
    const RenderedFrame r = sim.render(w);
    QCOMPARE(count(r.instances, instance_of(w, "green")), 0);
    QCOMPARE(count(r.instances, instance_of(w, "red")), 0);
    // The whole top face: 5 cm at 0.85 m with f = 640 is ~37.6 px a side.
    const double side = 640 * 0.05 / 0.85;
    const int blue = count(r.instances, instance_of(w, "blue"));
    QVERIFY2(std::abs(blue - side * side) < 4 * side, qPrintable(QString::number(blue)));
    // Off-centre, the tower's sides show; with instance_sides they belong to their blocks.
    SimulatedCameraOptions o;
    o.instance_sides = true;
    SimulatedCamera with_sides(o);
    const RenderedFrame s = with_sides.render(w);
    QVERIFY(count(s.instances, instance_of(w, "green")) > 0);
    QVERIFY(count(s.instances, instance_of(w, "red")) > 0);
    QVERIFY(count(s.instances, instance_of(w, "blue")) > blue);
  }

  void paperScenesShowEveryBlock() {
    for (const char* name : {"pickplace", "stack", "rearrange"}) {
      const world::World w = scene(name);
      SimulatedCameraOptions o;
      o.instance_sides = true;
      for (const auto& [width, height] : {std::pair{1280, 720}, std::pair{640, 360}}) {
        o.width = width;
        o.height = height;
        SimulatedCamera sim(o);
        const RenderedFrame r = sim.render(w);
        QVERIFY(!check_frame(r.frame, true).has_value());
        QVERIFY(r.frame.simulated);
        QCOMPARE(r.frame.source, std::string("simulated"));
        QVERIFY(count(r.instances, kBasketInstance) > 0);
        for (std::size_t i = 0; i < w.blocks.size(); ++i) {
          QVERIFY2(count(r.instances, static_cast<std::uint16_t>(i + 1)) > 20,
                   qPrintable(QString("%1: %2").arg(name).arg(QString::fromStdString(w.blocks[i].id))));
        }
      }
    }
  }

  void coloursAreDistinctAndAsDocumented() {
    const std::string doc = read_file(std::string(NESY_SOURCE_DIR) + "/docs/perception.md");
    std::set<std::tuple<int, int, int>> seen;
    for (const ColourEntry& e : block_colour_table()) {
      const auto value = std::tuple{static_cast<int>(e.bgr[0]), static_cast<int>(e.bgr[1]), static_cast<int>(e.bgr[2])};
      QVERIFY2(seen.insert(value).second, std::string(e.word).c_str());
      const std::string row = "| " + std::string(e.word) + " | " + std::to_string(std::get<0>(value)) + ", " +
                              std::to_string(std::get<1>(value)) + ", " + std::to_string(std::get<2>(value)) + " |";
      QVERIFY2(doc.find(row) != std::string::npos, row.c_str());

      // Rendered: a block of that colour standing on the table shows exactly that BGR on top.
      const world::World w = with_blocks({block("b", std::string(e.word), "", "t1")});
      SimulatedCamera sim;
      const RenderedFrame r = sim.render(w);
      const cv::Point px = pixel(CameraGeometry(r.frame.intrinsics, r.frame.camera_pose), top_centre(w, "b"));
      QCOMPARE(r.frame.colour.at<cv::Vec3b>(px), bgr(e.bgr));
    }
    QCOMPARE(block_colour_bgr("Blue"), block_colour_bgr("blue"));
    QVERIFY(!block_colour_bgr("chartreuse").has_value());
    QCOMPARE(render_colour("chartreuse"), kUnknownBlockColour);
  }

  void higherTopsAreBrighter() {
    const world::World w =
        with_blocks({block("a", "red", "", "t1"), block("b", "red", "", "t2"), block("c", "red", "", "b")});
    SimulatedCamera sim;
    const RenderedFrame r = sim.render(w);
    const CameraGeometry camera(r.frame.intrinsics, r.frame.camera_pose);
    const cv::Vec3b low = r.frame.colour.at<cv::Vec3b>(pixel(camera, top_centre(w, "a")));
    const cv::Vec3b high = r.frame.colour.at<cv::Vec3b>(pixel(camera, top_centre(w, "c")));
    QVERIFY(high[2] > low[2]);
    QVERIFY(high[2] < low[2] * 1.06);  // a few %, the hue kept
  }

  void lettersAreDrawnOnLetterBlocksOnly() {
    const world::World w = with_blocks(
        {block("plain", "white", "", "t1"), block("x", "white", "X", "t2"), block("m", "white", "M", "t5")});
    SimulatedCamera sim(at_size(640, 360));
    const RenderedFrame r = sim.render(w);
    const cv::Mat ink = [&] {
      cv::Mat m;
      cv::inRange(r.frame.colour, kLetterColour, kLetterColour, m);
      return m;
    }();
    const auto ink_on = [&](const std::string& id) {
      return cv::countNonZero(ink & (r.instances == instance_of(w, id)));
    };
    QCOMPARE(ink_on("plain"), 0);
    QVERIFY(ink_on("x") > 10);
    QVERIFY(ink_on("m") > 10);
    // Ink stays inside the top face: it never lands on the table.
    QCOMPARE(cv::countNonZero(ink & (r.instances == 0)), 0);
    // The rearrange scene's letter blocks carry their letters too.
    const world::World rw = scene("rearrange");
    const RenderedFrame rr = SimulatedCamera().render(rw);
    cv::Mat rink;
    cv::inRange(rr.frame.colour, kLetterColour, kLetterColour, rink);
    for (const char* id : {"x", "y", "z"}) QVERIFY(cv::countNonZero(rink & (rr.instances == instance_of(rw, id))) > 10);
  }

  void heldBlocksAreDrawnWhereTheCallerSaysOrSkipped() {
    world::World w = with_blocks({block("red", "red", "", "t1")});
    w.blocks[0].on = world::Support::held("left");
    SimulatedCamera sim;
    QCOMPARE(count(sim.render(w).instances, 1), 0);
    RenderRequest request;
    request.held["red"] = world::Pose{{-0.5, -0.5, 1.0}, {}};
    const RenderedFrame r = sim.render(w, request);
    const cv::Point px = pixel(CameraGeometry(r.frame.intrinsics, r.frame.camera_pose), {-0.5, -0.5, 1.025});
    QCOMPARE(r.instances.at<std::uint16_t>(px), std::uint16_t{1});
    QVERIFY(std::abs(r.frame.depth.at<float>(px) - (1.765 - 1.025)) < 1e-4);
  }

  void shapesOccludeWhatIsBelow() {
    const world::World w = scene("pickplace");
    RenderRequest request;
    const world::Vec3 top = top_centre(w, "red");
    // A gripper-like box and an arm link (cylinder) right over the red block.
    request.shapes.push_back(
        {RenderShape::Kind::Box, {{top.x, top.y, top.z + 0.10}, {}}, {0.08, 0.08, 0.04}, cv::Scalar(90, 90, 90)});
    request.shapes.push_back({RenderShape::Kind::Cylinder,
                              {{top.x + 0.1, top.y, top.z + 0.2}, {0.7071068, 0, 0, 0.7071068}},
                              {0.06, 0.06, 0.3},
                              cv::Scalar(200, 200, 200)});
    SimulatedCamera sim;
    const RenderedFrame r = sim.render(w, request);
    const CameraGeometry camera(r.frame.intrinsics, r.frame.camera_pose);
    const cv::Point px = pixel(camera, top);
    QCOMPARE(r.instances.at<std::uint16_t>(px), kShapeInstance);
    QVERIFY(std::abs(r.frame.depth.at<float>(px) - (1.765 - (top.z + 0.12))) < 1e-4);
    // The cylinder lies along world y (a quarter turn about x); its upper surface is nearest.
    const cv::Point on_cylinder = pixel(camera, {top.x + 0.1, top.y, top.z + 0.23});
    QCOMPARE(r.instances.at<std::uint16_t>(on_cylinder), kShapeInstance);
    QVERIFY(std::abs(r.frame.depth.at<float>(on_cylinder) - (1.765 - (top.z + 0.23))) < 2e-3);  // a 16-gon
  }

  void depthNoiseHasTheAskedSpreadAndRepeats() {
    const world::World w = scene("pickplace");
    const RenderedFrame clean = SimulatedCamera(at_size(640, 360)).render(w);
    for (const double sigma : {0.001, 0.002}) {
      SimulatedCameraOptions o = at_size(640, 360);
      o.noise.depth_sigma = sigma;
      o.noise.seed = 7;
      const RenderedFrame noisy = SimulatedCamera(o).render(w);
      cv::Mat error = noisy.frame.depth - clean.frame.depth;
      cv::Scalar mean, stddev;
      cv::meanStdDev(error, mean, stddev, clean.frame.depth > 0);
      QVERIFY2(std::abs(stddev[0] - sigma) < 0.2 * sigma, qPrintable(QString::number(stddev[0])));
      QVERIFY(std::abs(mean[0]) < 0.2 * sigma);
    }
    // Dropout: that fraction of readings becomes "no reading".
    SimulatedCameraOptions o = at_size(640, 360);
    o.noise.depth_dropout = 0.1;
    const RenderedFrame dropped = SimulatedCamera(o).render(w);
    const double zero = 1.0 - cv::countNonZero(dropped.frame.depth) / static_cast<double>(dropped.frame.depth.total());
    QVERIFY2(std::abs(zero - 0.1) < 0.01, qPrintable(QString::number(zero)));
  }

  void colourJitterAndBlur() {
    const world::World w = scene("pickplace");
    const RenderedFrame clean = SimulatedCamera(at_size(640, 360)).render(w);
    SimulatedCameraOptions o = at_size(640, 360);
    o.noise.colour_sigma = 4;
    const RenderedFrame noisy = SimulatedCamera(o).render(w);
    cv::Mat a, b;
    clean.frame.colour.convertTo(a, CV_32FC3);
    noisy.frame.colour.convertTo(b, CV_32FC3);
    cv::Scalar mean, stddev;
    const cv::Mat diff = b - a;
    cv::meanStdDev(diff.reshape(1), mean, stddev);
    QVERIFY2(std::abs(stddev[0] - 4) < 0.8, qPrintable(QString::number(stddev[0])));
    o.noise = {};
    o.noise.blur_kernel = 5;
    const RenderedFrame blurred = SimulatedCamera(o).render(w);
    QVERIFY(cv::norm(blurred.frame.colour, clean.frame.colour, cv::NORM_INF) > 0);
    QCOMPARE(cv::norm(blurred.frame.depth, clean.frame.depth, cv::NORM_INF), 0.0);  // blur is the lens, not depth
  }

  void noiseIsSeededAndReproducible() {
    const world::World w = scene("rearrange");
    SimulatedCameraOptions o = at_size(640, 360);
    o.noise = {0.0015, 0.02, 3, 3, 42};
    SimulatedCamera a(o), b(o);
    const RenderedFrame fa = a.render(w), fb = b.render(w);
    QCOMPARE(cv::norm(fa.frame.colour, fb.frame.colour, cv::NORM_INF), 0.0);
    QCOMPARE(cv::norm(fa.frame.depth, fb.frame.depth, cv::NORM_INF), 0.0);
    // The next frame has fresh noise, a 30 fps feed is not frozen; reseeding repeats it.
    const RenderedFrame second = a.render(w);
    QVERIFY(cv::norm(second.frame.depth, fa.frame.depth, cv::NORM_INF) > 0);
    a.reseed(42);
    QCOMPARE(cv::norm(a.render(w).frame.depth, fa.frame.depth, cv::NORM_INF), 0.0);
    o.noise.seed = 43;
    QVERIFY(cv::norm(SimulatedCamera(o).render(w).frame.depth, fa.frame.depth, cv::NORM_INF) > 0);
    // The ground truth is never noisy.
    QCOMPARE(cv::norm(fa.instances, SimulatedCamera(at_size(640, 360)).render(w).instances, cv::NORM_INF), 0.0);
  }

  void renderSpeedIsMeasurable() {
    // Timing is reported by the benchmark, not asserted here.
    QVERIFY(measure_render_fps(scene("stack"), 640, 360, 3) > 0);
  }

  void checkFrameAcceptsAGoodFrame() {
    QVERIFY(!check_frame(good_frame(), true).has_value());
    Frame no_depth = good_frame();
    no_depth.depth = cv::Mat();
    QVERIFY(!check_frame(no_depth, false).has_value());
  }

  void checkFrameNamesEveryBadFrame_data() {
    QTest::addColumn<int>("broken");
    QTest::addColumn<bool>("needDepth");
    QTest::addColumn<QString>("expected");
    QTest::newRow("empty") << 0 << false << "no colour image";
    QTest::newRow("grey") << 1 << false << "8UC1";
    QTest::newRow("16-bit") << 2 << false << "16UC3";
    QTest::newRow("1x1") << 3 << false << "smaller than 2×2";
    QTest::newRow("1-row") << 4 << false << "smaller than 2×2";
    QTest::newRow("all black") << 5 << false << "all black";
    QTest::newRow("intrinsics") << 6 << false << "intrinsics are for 4×3";
    QTest::newRow("no depth") << 7 << true << "no depth image";
    QTest::newRow("depth size") << 8 << true << "depth is 2×2 but colour is 4×3";
    QTest::newRow("depth 16-bit") << 9 << true << "16UC1";
    QTest::newRow("depth zero") << 10 << true << "no valid reading";
    QTest::newRow("depth NaN") << 11 << true << "no valid reading";
    QTest::newRow("depth negative") << 12 << true << "no valid reading";
  }

  void checkFrameNamesEveryBadFrame() {
    QFETCH(int, broken);
    QFETCH(bool, needDepth);
    QFETCH(QString, expected);
    Frame f = good_frame();
    switch (broken) {
      case 0:
        f.colour = cv::Mat();
        break;
      case 1:
        f.colour = cv::Mat(3, 4, CV_8UC1, cv::Scalar(9));
        break;
      case 2:
        f.colour = cv::Mat(3, 4, CV_16UC3, cv::Scalar(9, 9, 9));
        break;
      case 3:
        f.colour = cv::Mat(1, 1, CV_8UC3, cv::Scalar(9, 9, 9));
        f.intrinsics.width = f.intrinsics.height = 1;
        break;
      case 4:
        f.colour = cv::Mat(1, 4, CV_8UC3, cv::Scalar(9, 9, 9));
        break;
      case 5:
        f.colour.setTo(cv::Scalar(0, 0, 0));
        break;
      case 6:
        f.colour = cv::Mat(4, 6, CV_8UC3, cv::Scalar(9, 9, 9));
        break;
      case 7:
        f.depth = cv::Mat();
        break;
      case 8:
        f.depth = cv::Mat(2, 2, CV_32FC1, cv::Scalar(1.0F));
        break;
      case 9:
        f.depth = cv::Mat(3, 4, CV_16UC1, cv::Scalar(1000));
        break;
      case 10:
        f.depth.setTo(0);
        break;
      case 11:
        f.depth.setTo(std::nanf(""));
        break;
      case 12:
        f.depth.setTo(-1.0F);
        break;
      default:
        QFAIL("no such case");
    }
    const std::optional<std::string> why = check_frame(f, needDepth);
    QVERIFY(why.has_value());
    QVERIFY2(why->find(expected.toStdString()) != std::string::npos, why->c_str());
    QVERIFY2(why->find("images:test.png") != std::string::npos, why->c_str());
    QVERIFY(why->find('\n') == std::string::npos);
    // Depth problems do not matter when depth is not needed.
    if (broken >= 7) QVERIFY(!check_frame(f, false).has_value());
  }

  void maskIouOnSimpleMasks() {
    cv::Mat a = cv::Mat::zeros(10, 10, CV_8UC1), b = cv::Mat::zeros(10, 10, CV_8UC1);
    a(cv::Rect(0, 0, 4, 5)).setTo(255);  // 20 px
    b(cv::Rect(2, 0, 4, 5)).setTo(1);    // 20 px, 10 shared; any non-zero is inside
    QCOMPARE(mask_iou(a, b), 10.0 / 30.0);
    QCOMPARE(mask_iou(a, a), 1.0);
    QCOMPARE(mask_iou(a, cv::Mat::zeros(10, 10, CV_8UC1)), 0.0);
    QCOMPARE(mask_iou(cv::Mat::zeros(10, 10, CV_8UC1), cv::Mat::zeros(10, 10, CV_8UC1)), 0.0);
    QCOMPARE(mask_iou(a, cv::Mat()), 0.0);  // a box-only detection
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)mask_iou(a, cv::Mat::zeros(5, 5, CV_8UC1)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)mask_iou(a, cv::Mat::zeros(10, 10, CV_16UC1)));
  }

  void boxIouOnSimpleBoxes() {
    const Box2d a{0, 0, 4, 5}, b{2, 0, 6, 5};  // 20 each, 10 shared
    QCOMPARE(box_iou(a, b), 10.0 / 30.0);
    QCOMPARE(box_iou(a, a), 1.0);
    QCOMPARE(box_iou(a, Box2d{4, 0, 8, 5}), 0.0);  // touching edges share nothing
    QCOMPARE(box_iou(Box2d{}, Box2d{}), 0.0);
  }
};

QTEST_APPLESS_MAIN(TestPerceptionRender)
#include "tst_perception_render.moc"
