// Frame sources that read files and video (perception/frame_sources.h): images written here
// with cv::imwrite come back exactly (depth millimetres → metres), sequences keep their
// numeric order, and each kind of bad input is a one-line error naming the file or device.

#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "perception/frame_sources.h"
#include "perception/simulated_source.h"
#include "world/scenario.h"

namespace fs = std::filesystem;
using nesy::perception::Frame;
using nesy::perception::ImagePair;
using nesy::perception::StillImageSource;
using nesy::perception::VideoSource;

namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;

nesy::world::Camera test_camera() {
  nesy::world::Camera c;
  c.id = "test-cam";
  c.intrinsics = {kWidth, kHeight, 50.0, 51.0, 31.5, 23.5};
  c.pose.position = {0.1, -0.2, 1.5};
  c.pose.orientation = {0, 1, 0, 0};
  return c;
}

cv::Mat random_colour(int seed, int w = kWidth, int h = kHeight) {
  cv::Mat m(h, w, CV_8UC3);
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  return m;
}

// Millimetres with the edge cases: no reading (0), 1 mm, and the farthest value.
cv::Mat random_depth_mm(int seed, int w = kWidth, int h = kHeight) {
  cv::Mat m(h, w, CV_16UC1);
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  rng.fill(m, cv::RNG::UNIFORM, 0, 65536);
  m.at<std::uint16_t>(0, 0) = 0;
  m.at<std::uint16_t>(0, 1) = 1;
  m.at<std::uint16_t>(0, 2) = 65535;
  return m;
}

bool equal_bytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(cv::Mat(a != b).reshape(1)) == 0;
}

bool depth_is_metres_of(const cv::Mat& metres, const cv::Mat& mm) {
  if (metres.type() != CV_32FC1 || metres.size() != mm.size()) return false;
  for (int r = 0; r < mm.rows; ++r)
    for (int c = 0; c < mm.cols; ++c)
      if (metres.at<float>(r, c) != static_cast<float>(mm.at<std::uint16_t>(r, c) * 0.001)) return false;
  return true;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "<no error>";
}

void write(const fs::path& file, const cv::Mat& image) {
  QVERIFY2(cv::imwrite(file.string(), image), file.string().c_str());
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

}  // namespace

class TestPerceptionSources : public QObject {
  Q_OBJECT

  QTemporaryDir temp_;
  fs::path dir(const char* name) {
    const fs::path d = fs::path(temp_.path().toStdString()) / name;
    fs::create_directories(d);
    return d;
  }

 private slots:
  void initTestCase() {
    // videoio logs every backend it probes for a file it cannot open; the errors under
    // test are the exceptions, not that log.
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  }

  void onePairReadsBackExactly() {
    const fs::path d = dir("one");
    const cv::Mat colour = random_colour(1), mm = random_depth_mm(2);
    write(d / "c.png", colour);
    write(d / "d.png", mm);
    StillImageSource source({{d / "c.png", d / "d.png"}}, test_camera());
    const auto frame = source.next();
    QVERIFY(frame);
    QVERIFY(equal_bytes(frame->colour, colour));
    QVERIFY(depth_is_metres_of(frame->depth, mm));
    QCOMPARE(frame->depth.at<float>(0, 0), 0.0f);
    QCOMPARE(frame->depth.at<float>(0, 2), static_cast<float>(65.535));
    QVERIFY(frame->intrinsics == test_camera().intrinsics);
    QVERIFY(frame->camera_pose == test_camera().pose);
    QVERIFY(!frame->simulated);
    QCOMPARE(frame->timestamp, 0.0);
    QCOMPARE(frame->source, "images:" + (d / "c.png").string());
    QVERIFY(!nesy::perception::check_frame(*frame, true));
    QVERIFY(!source.next());  // one image, one frame
    QVERIFY(contains(source.describe(), "c.png"));
  }

  void colourOnlyAndJpeg() {
    const fs::path d = dir("jpeg");
    write(d / "c.jpg", random_colour(3));
    StillImageSource source({{d / "c.jpg", std::nullopt}}, test_camera());
    const auto frame = source.next();
    QVERIFY(frame);
    QCOMPARE(frame->colour.type(), CV_8UC3);
    QCOMPARE(frame->colour.cols, kWidth);
    QVERIFY(frame->depth.empty());
  }

  void directorySequenceIsInNumericOrderWithDepthWhereThereIsSome() {
    const fs::path d = dir("seq");
    const cv::Mat c1 = random_colour(11), c2 = random_colour(12), c10 = random_colour(13);
    const cv::Mat d1 = random_depth_mm(21), d10 = random_depth_mm(23);
    write(d / "frame_10.png", c10);
    write(d / "frame_2.png", c2);
    write(d / "frame_1.png", c1);
    write(d / "frame_1_depth.png", d1);
    write(d / "frame_10_depth.png", d10);
    write_text(d / "notes.txt", "ignored");
    StillImageSource source = StillImageSource::from_directory(d, test_camera());
    QVERIFY2(contains(source.describe(), "3 frames in"), source.describe().c_str());

    const auto f1 = source.next(), f2 = source.next(), f10 = source.next();
    QVERIFY(f1 && f2 && f10);
    QVERIFY(equal_bytes(f1->colour, c1));
    QVERIFY(depth_is_metres_of(f1->depth, d1));
    QVERIFY(equal_bytes(f2->colour, c2));
    QVERIFY(f2->depth.empty());
    QVERIFY(equal_bytes(f10->colour, c10));
    QVERIFY(depth_is_metres_of(f10->depth, d10));
    QCOMPARE(f2->timestamp, 1.0 / 30);
    QCOMPARE(f10->timestamp, 2.0 / 30);
    QVERIFY(contains(f10->source, "frame_10.png"));
    QVERIFY(!source.next());
  }

  void loopingStartsOver() {
    const fs::path d = dir("loop");
    write(d / "0001.png", random_colour(31));
    write(d / "0002.png", random_colour(32));
    nesy::perception::StillImageOptions options;
    options.loop = true;
    StillImageSource source = StillImageSource::from_directory(d, test_camera(), options);
    std::vector<std::string> seen;
    for (int i = 0; i < 5; ++i) seen.push_back(fs::path(source.next()->source).filename().string());
    QCOMPARE(seen, (std::vector<std::string>{"0001.png", "0002.png", "0001.png", "0002.png", "0001.png"}));
  }

  void stillImageErrorsNameTheFile() {
    const fs::path d = dir("errors");
    write(d / "colour.png", random_colour(41));
    write(d / "small.png", random_colour(42, 32, 24));
    write(d / "depth_small.png", random_depth_mm(43, 32, 24));
    write(d / "depth_8bit.png", cv::Mat(kHeight, kWidth, CV_8UC1, cv::Scalar(100)));
    write(d / "depth_rgb.png", random_colour(44));
    write_text(d / "garbage.png", "this is not a PNG");
    const auto cam = test_camera();
    const auto first_frame = [&](ImagePair p) {
      return error_of([&] { (void)StillImageSource({std::move(p)}, cam).next(); });
    };

    std::string e = first_frame({d / "missing.png", std::nullopt});
    QVERIFY2(contains(e, "colour image " + (d / "missing.png").string() + ": no such file"), e.c_str());
    e = first_frame({d / "colour.png", d / "missing_depth.png"});
    QVERIFY2(contains(e, "depth image " + (d / "missing_depth.png").string() + ": no such file"), e.c_str());
    e = first_frame({d / "garbage.png", std::nullopt});
    QVERIFY2(contains(e, "garbage.png: not a readable image"), e.c_str());
    e = first_frame({d / "colour.png", d / "garbage.png"});
    QVERIFY2(contains(e, "depth image " + (d / "garbage.png").string() + ": not a readable image"), e.c_str());
    e = first_frame({d / "colour.png", d / "depth_small.png"});
    QVERIFY2(contains(e, "depth_small.png is 32x24; its colour image"), e.c_str());
    e = first_frame({d / "colour.png", d / "depth_8bit.png"});
    QVERIFY2(contains(e, "depth_8bit.png: 8-bit; expected 16-bit"), e.c_str());
    e = first_frame({d / "colour.png", d / "depth_rgb.png"});
    QVERIFY2(contains(e, "depth_rgb.png: 3 channels"), e.c_str());
    e = first_frame({d / "small.png", std::nullopt});
    QVERIFY2(contains(e, "small.png is 32x24; camera 'test-cam' is 64x48"), e.c_str());
    e = error_of([&] { (void)StillImageSource({}, cam); });
    QVERIFY2(contains(e, "no images"), e.c_str());

    e = error_of([&] { (void)StillImageSource::from_directory(d / "nowhere", cam); });
    QVERIFY2(contains(e, (d / "nowhere").string() + ": no such directory"), e.c_str());
    e = error_of([&] { (void)StillImageSource::from_directory(dir("empty"), cam); });
    QVERIFY2(contains(e, "no colour images"), e.c_str());
    const fs::path orphan = dir("orphan");
    write(orphan / "0001.png", random_colour(45));
    write(orphan / "0002_depth.png", random_depth_mm(46));
    e = error_of([&] { (void)StillImageSource::from_directory(orphan, cam); });
    QVERIFY2(contains(e, "0002_depth.png has no colour image"), e.c_str());
  }

  void videoFileWithDepth() {
    const fs::path d = dir("video");
    const fs::path file = d / "clip.avi";
    const std::vector<cv::Scalar> colours{{200, 10, 10}, {10, 200, 10}, {10, 10, 200}, {120, 120, 30}};
    {
      // OpenCV's own MJPEG writer: needs no ffmpeg or GStreamer plugin.
      cv::VideoWriter writer(file.string(), cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30,
                             {kWidth, kHeight});
      if (!writer.isOpened()) QSKIP("this OpenCV cannot write an MJPEG AVI (videoio without its MJPEG backend)");
      for (const cv::Scalar& c : colours) writer.write(cv::Mat(kHeight, kWidth, CV_8UC3, c));
    }
    const fs::path depth_dir = dir("video_depth");
    std::vector<cv::Mat> depths;
    for (int i = 0; i < 4; ++i) {
      depths.push_back(random_depth_mm(50 + i));
      write(depth_dir / ("d" + std::to_string(i) + ".png"), depths.back());
    }

    nesy::perception::VideoOptions options;
    options.depth_directory = depth_dir;
    VideoSource source(file, test_camera(), options);
    QVERIFY2(contains(source.describe(), "video: file"), source.describe().c_str());
    for (std::size_t i = 0; i < colours.size(); ++i) {
      const auto frame = source.next();
      QVERIFY2(frame, std::to_string(i).c_str());
      QCOMPARE(frame->colour.type(), CV_8UC3);
      QCOMPARE(frame->colour.size(), cv::Size(kWidth, kHeight));
      const cv::Scalar mean = cv::mean(frame->colour);
      for (int ch = 0; ch < 3; ++ch) QVERIFY2(std::abs(mean[ch] - colours[i][ch]) < 6, std::to_string(i).c_str());
      QVERIFY(depth_is_metres_of(frame->depth, depths[i]));
      QCOMPARE(frame->source, "video:" + file.string());
      QVERIFY(frame->intrinsics == test_camera().intrinsics);
      QVERIFY(!frame->simulated);
    }
    QVERIFY(!source.next());

    // Less depth than video: an error at the first frame without one, not a silent stop.
    fs::remove(depth_dir / "d2.png");
    fs::remove(depth_dir / "d3.png");
    VideoSource short_depth(file, test_camera(), options);
    QVERIFY(short_depth.next() && short_depth.next());
    const std::string e = error_of([&] { (void)short_depth.next(); });
    QVERIFY2(contains(e, "frame 2 has no depth image"), e.c_str());

    // A camera of another size than the video.
    auto other = test_camera();
    other.intrinsics.width = 640;
    VideoSource mismatched(file, other);
    const std::string size_error = error_of([&] { (void)mismatched.next(); });
    QVERIFY2(contains(size_error, "frame 0 is 64x48; camera 'test-cam' is 640x48"), size_error.c_str());
  }

  void videoErrorsNameTheFileOrDevice() {
    const fs::path d = dir("video_errors");
    write_text(d / "not_a_video.avi", "plain text, no container");
    std::string e = error_of([&] { VideoSource(d / "missing.avi", test_camera()); });
    QVERIFY2(contains(e, "video file " + (d / "missing.avi").string() + ": no such file"), e.c_str());
    e = error_of([&] { VideoSource(d / "not_a_video.avi", test_camera()); });
    QVERIFY2(contains(e, "not_a_video.avi: cannot be opened"), e.c_str());
    e = error_of([&] { VideoSource(97, test_camera()); });  // no /dev/video97 here
    QVERIFY2(contains(e, "video device 97 does not open"), e.c_str());
  }

  void simulatedSourceRendersTheWorldAsItIsNow() {
    // The same interface over the renderer: each frame shows the provider's current world.
    nesy::world::World w = nesy::world::generate_scenario(nesy::world::TaskKind::Stack, 3).scene.world;
    nesy::perception::SimulatedCameraOptions options;
    options.width = 640;
    options.height = 360;
    nesy::perception::SimulatedSource source([&] { return w; }, options);
    std::unique_ptr<nesy::perception::FrameSource> as_source = std::make_unique<nesy::perception::SimulatedSource>(
        [&] { return w; }, options, nesy::perception::SimulatedSource::RequestProvider{}, 0.5);
    QCOMPARE(as_source->describe(), std::string("simulated: 640x360, noise off"));
    const auto a = source.next();
    QVERIFY(a && a->simulated && a->colour.cols == 640 && a->colour.rows == 360);
    QVERIFY(!nesy::perception::check_frame(*a, true));
    const int visible_before = cv::countNonZero(source.last_instances() == 1);
    // Move block 0 to the basket: the next frame sees it elsewhere.
    w.blocks.erase(w.blocks.begin() + 1, w.blocks.end());
    w.blocks[0].on = nesy::world::Support::table("basket");
    const auto b = source.next();
    QVERIFY(b);
    QVERIFY(cv::countNonZero(source.last_instances() == 1) > 0);
    QVERIFY(cv::norm(a->colour, b->colour, cv::NORM_L1) > 0);
    QVERIFY(b->timestamp > a->timestamp);
    (void)visible_before;
    const auto c = as_source->next();
    const auto d = as_source->next();
    QVERIFY(c && d);
    QCOMPARE(d->timestamp - c->timestamp, 0.5);
  }
};

QTEST_GUILESS_MAIN(TestPerceptionSources)
#include "tst_perception_sources.moc"
