// core/perception's built-in detector and what follows from it: the query vocabulary, bad
// frames, synthetic frames of known geometry, the paper's three scenes and seeded
// generated scenes through the simulated camera (colour, letter, mask IoU against the
// rendered instance image, 3D centre, section, stacking, PDDL atoms), grasp selection, and
// the perceived-vs-:init comparison.

#include <QtTest>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <set>

#include "pddl/writer.h"
#include "perception/colour_detector.h"
#include "perception/colour_table.h"
#include "perception/detector_query.h"
#include "perception/grasp.h"
#include "perception/lifting.h"
#include "perception/perceived_atoms.h"
#include "perception/sim_camera.h"
#include "world/atoms.h"
#include "world/scenario.h"
#include "world/scene_file.h"

using namespace nesy;
using namespace nesy::perception;

namespace {

world::Scene load(const std::string& name) {
  const world::SceneLoad l = world::load_scene(std::string(NESY_RESOURCE_DIR) + "/scenes/" + name + ".scene.json");
  if (!l.ok()) qFatal("%s", l.error.c_str());
  return *l.scene;
}

std::set<std::string> perceivable(const std::vector<pddl::Atom>& atoms) {
  std::set<std::string> out;
  for (const pddl::Atom& a : atoms) {
    if (is_perceived_predicate(a.predicate)) out.insert(pddl::to_pddl(a));
  }
  return out;
}

std::set<std::string> texts(const PerceivedAtoms& p) {
  std::set<std::string> out;
  for (const PerceivedAtom& a : p.atoms) out.insert(a.text);
  return out;
}

std::string joined(const std::set<std::string>& s) {
  std::string out;
  for (const std::string& x : s) out += x + " ";
  return out;
}

// A camera 1 m above a 0.765 m table looking straight down, as in the paper's cell.
Frame synthetic_frame() {
  Frame f;
  f.intrinsics = world::default_cell().camera.intrinsics;
  f.camera_pose = world::default_cell().camera.pose;
  f.colour = cv::Mat(f.intrinsics.height, f.intrinsics.width, CV_8UC3, cv::Scalar(120, 128, 134));
  f.depth = cv::Mat(f.intrinsics.height, f.intrinsics.width, CV_32FC1, cv::Scalar(1.0F));
  f.source = "synthetic";
  return f;
}

// A 5 cm block's top face drawn as seen from 0.95 m (one block above the table): a square
// of 640 × 0.05 / 0.95 ≈ 33.7 px centred at `centre`, depth 0.95 inside.
void draw_block(Frame& f, cv::Point centre, const cv::Scalar& bgr, const std::string& letter = "") {
  const int half = 17;
  const cv::Rect r(centre.x - half, centre.y - half, 2 * half, 2 * half);
  cv::rectangle(f.colour, r, bgr, cv::FILLED);
  f.depth(r).setTo(0.95F);
  if (!letter.empty()) {
    cv::putText(f.colour, letter, {centre.x - 8, centre.y + 9}, cv::FONT_HERSHEY_DUPLEX, 0.7, cv::Scalar(25, 25, 25), 2,
                cv::LINE_8);
  }
}

struct Figures {
  double iou_min = 1;
  double centre_error_max = 0;
  int blocks = 0;
  int hidden = 0;
  int scenes = 0;
  int atoms_exact = 0;
};

// One rendered world through the detector: every block found, its colour and letter,
// mask and centre, and the atoms.
void check_world(const world::World& world, const CameraNoise& noise, Figures& figures, const std::string& what) {
  SimulatedCameraOptions options;
  options.noise = noise;
  SimulatedCamera camera(options);
  const RenderedFrame rendered = camera.render(world);
  ColourDetector detector(ColourDetectorOptions::for_cell(world.cell));
  const std::vector<Detection> all = detector.detect_all(rendered.frame);
  const PerceivedAtoms perceived = perceive_atoms(all, world.cell, &world);

  for (std::size_t i = 0; i < world.blocks.size(); ++i) {
    const world::Block& b = world.blocks[i];
    const auto it = std::find(perceived.names.begin(), perceived.names.end(), b.id);
    QVERIFY2(it != perceived.names.end(), (what + ": block '" + b.id + "' not found").c_str());
    const Detection& d = all[static_cast<std::size_t>(it - perceived.names.begin())];
    QCOMPARE(d.colour, b.colour);
    QCOMPARE(d.letter, b.letter);
    const cv::Mat truth = rendered.instances == static_cast<int>(i + 1);
    // Blocks under others show no top face: there is no ground-truth mask to compare.
    if (cv::countNonZero(truth) > 50) {
      const double iou = mask_iou(d.mask, truth);
      figures.iou_min = std::min(figures.iou_min, iou);
      QVERIFY2(iou >= 0.9, (what + ": " + b.id + " IoU " + std::to_string(iou)).c_str());
    } else {
      ++figures.hidden;
    }
    QVERIFY(d.box3d.has_value());
    const world::Pose truth_pose = *world::pose_of(world, b.id);
    const world::Vec3& c = d.box3d->pose.position;
    const double error =
        std::hypot(c.x - truth_pose.position.x, c.y - truth_pose.position.y, c.z - truth_pose.position.z);
    figures.centre_error_max = std::max(figures.centre_error_max, error);
    QVERIFY2(error < 0.005, (what + ": " + b.id + " centre error " + std::to_string(error)).c_str());
    ++figures.blocks;
  }
  const std::set<std::string> expected = perceivable(world::to_atoms(world));
  const std::set<std::string> got = texts(perceived);
  QVERIFY2(got == expected, (what + ": perceived " + joined(got) + "\nexpected " + joined(expected)).c_str());
  QVERIFY(compare_with_init(perceived, world::to_atoms(world)).agrees());
  ++figures.atoms_exact;
  ++figures.scenes;
}

}  // namespace

class TestPerceptionDetect : public QObject {
  Q_OBJECT

 private slots:
  void queries_in_the_vocabulary_parse() {
    const auto q = parse_detector_query("green block X");
    QVERIFY(q.has_value());
    QCOMPARE(q->colour, std::string("green"));
    QCOMPARE(q->letter, std::string("X"));
    QCOMPARE(parse_detector_query("block x")->letter, std::string("X"));
    QCOMPARE(parse_detector_query("a blue block")->colour, std::string("blue"));
    QCOMPARE(parse_detector_query("block a")->letter, std::string("A"));
    QCOMPARE(parse_detector_query("red cube")->colour, std::string("red"));
    QVERIFY(parse_detector_query("basket")->kind == DetectorQuery::Kind::Basket);
    QVERIFY(parse_detector_query("block").has_value());
  }

  void unknown_words_parse_to_nothing() {
    for (const char* q : {"mug", "blue mug", "purple elephant", "", "the", "red blue block", "block X Y", "red basket",
                          "magenta block"}) {
      QVERIFY2(!parse_detector_query(q).has_value(), q);
    }
  }

  void colour_table_is_unambiguous_on_the_renderer_colours() {
    // Each renderer colour, lit, shaded like a side face, and height-brightened, falls in its own word.
    for (const ColourEntry& e : block_colour_table()) {
      for (const double shade : {0.55, 0.75, 1.0, 1.1}) {
        cv::Mat px(1, 1, CV_8UC3, e.bgr * shade);
        const int k = classify_colours(px, true).at<std::uint8_t>(0, 0);
        QVERIFY2(k > 0, std::string(e.word).c_str());
        QCOMPARE(colour_table()[static_cast<std::size_t>(k - 1)].name, std::string(e.word));
      }
    }
    cv::Mat table(1, 1, CV_8UC3, kTableColour);
    QCOMPARE(int(classify_colours(table).at<std::uint8_t>(0, 0)), 0);
    for (const double shade : {0.55, 0.8, 1.0}) {
      cv::Mat basket(1, 1, CV_8UC3, kBasketColour * shade);
      QCOMPARE(int(classify_colours(basket, true).at<std::uint8_t>(0, 0)), 0);
      cv::Mat hsv;
      cv::cvtColor(basket, hsv, cv::COLOR_BGR2HSV);
      const cv::Vec3b v = hsv.at<cv::Vec3b>(0, 0);
      QVERIFY(basket_colour().contains(v[0], v[1], v[2]));
    }
    cv::Mat hsv;
    cv::cvtColor(cv::Mat(1, 1, CV_8UC3, kTableColour), hsv, cv::COLOR_BGR2HSV);
    QVERIFY(
        !basket_colour().contains(hsv.at<cv::Vec3b>(0, 0)[0], hsv.at<cv::Vec3b>(0, 0)[1], hsv.at<cv::Vec3b>(0, 0)[2]));
  }

  void bad_frames_throw_with_the_check_message() {
    ColourDetector detector;
    Frame empty;
    empty.source = "broken";
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, (void)detector.detect(empty, "blue block"));
    try {
      (void)detector.detect(empty, "blue block");
    } catch (const std::runtime_error& e) {
      QCOMPARE(std::string(e.what()), *check_frame(empty, false));
    }
    Frame f = synthetic_frame();
    f.depth = cv::Mat(10, 10, CV_32FC1, cv::Scalar(1.0F));  // depth of another size
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, (void)detector.detect(f, "blue block"));
    QVERIFY_THROWS_EXCEPTION(std::runtime_error,
                             (void)detector.detect(f, "mug"));  // bad frames throw whatever the query
  }

  void synthetic_blocks_are_found_with_colour_letter_and_place() {
    Frame f = synthetic_frame();
    // t5 (front centre: x = -0.625, y = -0.525) is at u = 640 + 640 × (-0.1125) / 0.95 …
    // computed rather than hard-coded: the lifting must land it back on t5.
    const auto pixel = [&](double x, double y) {
      return cv::Point(static_cast<int>(std::lround(640 + 640 * (x + 0.5125) / 0.95)),
                       static_cast<int>(std::lround(360 - 640 * (y + 0.525) / 0.95)));
    };
    draw_block(f, pixel(-0.625, -0.525), cv::Scalar(200, 90, 30));
    draw_block(f, pixel(-0.4, -0.3), cv::Scalar(225, 225, 225), "X");
    ColourDetector detector;
    const std::vector<Detection> blue = detector.detect(f, "blue block");
    QCOMPARE(blue.size(), std::size_t(1));
    QCOMPARE(blue[0].label, std::string("blue block"));
    QVERIFY(blue[0].box3d.has_value());
    const world::Vec3 c = blue[0].box3d->pose.position;
    QVERIFY2(std::hypot(c.x + 0.625, c.y + 0.525, c.z - 0.79) < 0.005, "blue centre");
    QCOMPARE(table_place(world::default_cell(), c)->table_object, std::string("t5"));
    const std::vector<Detection> x = detector.detect(f, "block X");
    QCOMPARE(x.size(), std::size_t(1));
    QCOMPARE(x[0].colour, std::string("white"));
    QCOMPARE(table_place(world::default_cell(), x[0].box3d->pose.position)->table_object, std::string("t1"));
    QVERIFY(detector.detect(f, "block Y").empty());
    QVERIFY(detector.detect(f, "red block").empty());
    QVERIFY(detector.detect(f, "blue mug").empty());
    // Without depth: found in 2D, no 3D box.
    f.depth = cv::Mat();
    const std::vector<Detection> flat = detector.detect(f, "blue block");
    QCOMPARE(flat.size(), std::size_t(1));
    QVERIFY(!flat[0].box3d.has_value());
  }

  void paper_scenes_are_perceived_exactly() {
    Figures figures;
    for (const char* name : {"pickplace", "stack", "rearrange"}) {
      check_world(load(name).world, {}, figures, name);
      if (QTest::currentTestFailed()) return;
    }
    qInfo("paper scenes: %d blocks (%d hidden under others), IoU min %.3f, centre error max %.2f mm, atoms exact %d/%d",
          figures.blocks, figures.hidden, figures.iou_min, figures.centre_error_max * 1000, figures.atoms_exact,
          figures.scenes);
  }

  void paper_scenes_survive_sensor_noise() {
    CameraNoise noise;
    noise.colour_sigma = 4;
    noise.blur_kernel = 3;
    noise.depth_sigma = 0.001;
    noise.seed = 7;
    Figures figures;
    for (const char* name : {"pickplace", "stack", "rearrange"}) {
      check_world(load(name).world, noise, figures, std::string(name) + " (noisy)");
      if (QTest::currentTestFailed()) return;
    }
    qInfo("noisy paper scenes: IoU min %.3f, centre error max %.2f mm, atoms exact %d/%d", figures.iou_min,
          figures.centre_error_max * 1000, figures.atoms_exact, figures.scenes);
  }

  void generated_scenes_are_perceived_exactly() {
    CameraNoise noise;
    noise.colour_sigma = 3;
    noise.blur_kernel = 3;
    noise.depth_sigma = 0.001;
    Figures figures;
    for (const world::TaskKind kind :
         {world::TaskKind::PickPlace, world::TaskKind::Stack, world::TaskKind::Rearrange}) {
      for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        noise.seed = seed;
        const world::Scenario s = world::generate_scenario(kind, seed);
        check_world(s.scene.world, noise, figures,
                    std::string(world::to_string(kind)) + " seed " + std::to_string(seed));
        if (QTest::currentTestFailed()) return;
      }
    }
    qInfo(
        "generated scenes: %d scenes, %d blocks (%d hidden), IoU min %.3f, centre error max %.2f mm, atoms exact %d/%d",
        figures.scenes, figures.blocks, figures.hidden, figures.iou_min, figures.centre_error_max * 1000,
        figures.atoms_exact, figures.scenes);
  }

  void thin_side_strips_keep_their_colour() {
    // Benchmark scenes (nesyplan bench perception, its noise) where a block under another
    // shows only a 2–3 px side strip near the image centre, blurred with the table and the
    // block above: read by the top-face ranges, purple became pink and orange brown.
    struct Case {
      world::TaskKind kind;
      std::uint64_t seed;
      const char* hidden;  // the colour under the tower's top
    };
    for (const Case& c : {Case{world::TaskKind::Stack, 35, "purple"}, Case{world::TaskKind::PickPlace, 37, "orange"},
                          Case{world::TaskKind::Stack, 56, "orange"},  // under yellow: not red mixed with it
                          Case{world::TaskKind::PickPlace, 193, "orange"}}) {
      world::ScenarioOptions so;
      so.min_blocks = 2;
      so.max_blocks = 6;
      so.max_initial_height = 4;
      const world::World w = world::generate_scenario(c.kind, c.seed, so).scene.world;
      SimulatedCameraOptions options;
      options.noise.depth_sigma = 0.0015;
      options.noise.depth_dropout = 0.005;
      options.noise.colour_sigma = 2;
      options.noise.blur_kernel = 3;
      options.noise.seed = c.seed;
      const RenderedFrame rendered = SimulatedCamera(options).render(w);
      ColourDetector detector(ColourDetectorOptions::for_cell(w.cell));
      const std::string what = std::string(world::to_string(c.kind)) + " seed " + std::to_string(c.seed);
      const std::vector<Detection> all = detector.detect_all(rendered.frame);
      const PerceivedAtoms perceived = perceive_atoms(all, w.cell, &w);
      const std::set<std::string> expected = perceivable(world::to_atoms(w));
      const std::set<std::string> got = texts(perceived);
      QVERIFY2(got == expected, (what + ": perceived " + joined(got) + "\nexpected " + joined(expected)).c_str());
      QVERIFY2(!detector.detect(rendered.frame, std::string(c.hidden) + " block").empty(),
               (what + ": " + c.hidden).c_str());
      std::set<std::string> present;
      for (const world::Block& b : w.blocks) present.insert(b.colour);
      for (const ColourRange& range : colour_table()) {
        if (present.contains(range.name)) continue;
        QVERIFY2(detector.detect(rendered.frame, range.name + " block").empty(),
                 (what + ": absent " + range.name).c_str());
      }
    }
  }

  void absent_colours_and_unknown_words_give_nothing() {
    const world::World w = load("pickplace").world;
    SimulatedCamera camera;
    const Frame f = camera.render(w).frame;
    ColourDetector detector;
    for (const char* q : {"purple block", "yellow block", "block X", "white block", "mug", "blue elephant"}) {
      QVERIFY2(detector.detect(f, q).empty(), q);
    }
    QCOMPARE(detector.detect(f, "blue block").size(), std::size_t(1));
    QCOMPARE(detector.detect(f, "block").size(), std::size_t(3));
    const std::vector<Detection> basket = detector.detect(f, "basket");
    QCOMPARE(basket.size(), std::size_t(1));
    QVERIFY(basket[0].box3d.has_value());
    const world::Vec3 c = basket[0].box3d->pose.position;
    QVERIFY(std::hypot(c.x - w.cell.basket.pose.position.x, c.y - w.cell.basket.pose.position.y) < 0.005);
  }

  void free_block_grasp_is_the_cells_orientation() {
    const world::World w = load("pickplace").world;
    SimulatedCamera camera;
    ColourDetector detector;
    const std::vector<Detection> all = detector.detect_all(camera.render(w).frame);
    const auto red = std::find_if(all.begin(), all.end(), [](const Detection& d) { return d.colour == "red"; });
    QVERIFY(red != all.end());
    const std::optional<Grasp> g = select_grasp(*red, all);
    QVERIFY(g.has_value());
    QVERIFY(std::abs(g->yaw) < 1e-9);
    const std::array<double, 7> p = g->as_array();
    const world::Pose truth = *world::pose_of(w, "red");
    QVERIFY(std::hypot(p[0] - truth.position.x, p[1] - truth.position.y, p[2] - truth.position.z) < 0.005);
    QVERIFY(std::abs(p[3] - 0.5) < 1e-9 && std::abs(p[4] + 0.5) < 1e-9 && std::abs(p[5] + 0.5) < 1e-9 &&
            std::abs(p[6] + 0.5) < 1e-9);
  }

  void crowded_grasp_turns_its_fingers_away() {
    // A neighbour 7 cm away along −y: finger 1 (along −y at yaw 0) would touch it.
    Detection target, neighbour;
    target.box3d = Box3d{{{0, 0, 0.79}, {}}, {0.05, 0.05, 0.05}};
    neighbour.box3d = Box3d{{{0, -0.07, 0.79}, {}}, {0.05, 0.05, 0.05}};
    const std::vector<Detection> scene{target, neighbour};
    const std::optional<Grasp> g = select_grasp(scene[0], scene);
    QVERIFY(g.has_value());
    QVERIFY2(std::abs(g->yaw) > 0.5, std::to_string(g->yaw).c_str());
    QVERIFY(g->clearance > 0.005);
    // The quaternion is Rz(yaw) · the cell's: its tool x (the rotation's first column,
    // whose z is 2(xz − wy)) still points down.
    const world::Quaternion q = g->pose.orientation;
    QVERIFY(std::abs(2 * (q.x * q.z - q.w * q.y) + 1) < 1e-9);
  }

  void stacking_from_heights() {
    const world::Cell cell = world::default_cell();
    const world::Vec3 t2 = cell.section("t2")->pose.position;
    std::vector<Box3d> boxes{{{{t2.x, t2.y, 0.79}, {}}, {0.05, 0.05, 0.05}},
                             {{{t2.x + 0.004, t2.y, 0.84}, {}}, {0.05, 0.05, 0.05}},
                             {{{t2.x, t2.y - 0.003, 0.89}, {}}, {0.05, 0.05, 0.05}}};
    const std::vector<Support3d> s = infer_supports(boxes, cell, 0.05);
    QVERIFY(s[0].kind == Support3d::Kind::Table);
    QCOMPARE(s[0].table_object, std::string("t2"));
    QVERIFY(s[1].kind == Support3d::Kind::Block && s[1].below == 0);
    QVERIFY(s[2].kind == Support3d::Kind::Block && s[2].below == 1);
    // Off every section by more than half a pitch: no table object.
    QVERIFY(!table_place(cell, {t2.x + 0.2, t2.y + 0.2, 0.79}).has_value());
  }

  void comparison_names_missing_and_extra_with_evidence() {
    const world::World w = load("stack").world;
    SimulatedCamera camera;
    ColourDetector detector;
    const std::vector<Detection> all = detector.detect_all(camera.render(w).frame);
    const PerceivedAtoms perceived = perceive_atoms(all, w.cell, &w);
    // An :init that swaps red and blue (the simulator's initial-relation fault).
    std::vector<pddl::Atom> init = world::to_atoms(w);
    for (pddl::Atom& a : init) {
      for (pddl::Term& t : a.args) t.name = t.name == "red" ? "blue" : t.name == "blue" ? "red" : t.name;
    }
    const PerceptionComparison c = compare_with_init(perceived, init);
    QVERIFY(!c.agrees());
    bool found = false;
    for (const AtomDisagreement& m : c.missing) {
      if (m.atom == "(on red blue)") {
        found = true;
        QVERIFY(!m.detections.empty());
        QVERIFY2(m.evidence.find("(on red green)") != std::string::npos, m.evidence.c_str());
      }
    }
    QVERIFY(found);
    QVERIFY(std::any_of(c.extra.begin(), c.extra.end(), [](const AtomDisagreement& e) {
      return e.atom == "(on blue red)" && e.detections.size() == 2 && e.confidence > 0;
    }));
  }
};

QTEST_GUILESS_MAIN(TestPerceptionDetect)
#include "tst_perception_detect.moc"
