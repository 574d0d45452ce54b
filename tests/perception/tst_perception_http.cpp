// The HTTP detector against a real server on 127.0.0.1 (support/http_test_server.h): what it
// sends, how it decodes boxes and masks, when it retries, and that every broken reply is a
// clear error. The test encodes masks itself (RLE written here, independently of
// perception/rle.cpp), so a shared misreading of the format cannot pass unnoticed.

#include <QByteArray>
#include <QtTest>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "perception/http_detector.h"
#include "perception/http_detector_wire.h"
#include "support/http_test_server.h"

using nesy::perception::Detection;
using nesy::perception::Frame;
using nesy::perception::HttpDetector;
using nesy::perception::HttpDetectorSettings;
using nesy::test::CannedResponse;
using nesy::test::HttpTestServer;
using nlohmann::json;

namespace {

constexpr const char* kKeyEnv = "NESY_TEST_DETECTOR_KEY";
constexpr const char* kKey = "det-test-not-a-real-key-777";
constexpr int kWidth = 64;
constexpr int kHeight = 48;

Frame test_frame() {
  Frame f;
  f.colour.create(kHeight, kWidth, CV_8UC3);
  cv::RNG rng(1234);
  rng.fill(f.colour, cv::RNG::UNIFORM, 0, 256);  // every byte matters for the round trip
  f.intrinsics.width = kWidth;
  f.intrinsics.height = kHeight;
  f.intrinsics.cx = kWidth / 2.0;
  f.intrinsics.cy = kHeight / 2.0;
  f.source = "test";
  return f;
}

HttpDetectorSettings settings_for(const HttpTestServer& server) {
  HttpDetectorSettings s;
  s.url = "http://127.0.0.1:" + std::to_string(server.port()) + "/detect";
  s.api_key_env = kKeyEnv;
  s.max_retries = 2;
  s.backoff_base_seconds = 0.005;
  s.backoff_cap_seconds = 0.02;
  s.timeout_seconds = 60;  // a hang guard
  return s;
}

// A blob and a few stray pixels: runs of many lengths, in both columns and rows.
cv::Mat test_mask(int variant) {
  cv::Mat m(kHeight, kWidth, CV_8UC1, cv::Scalar(0));
  cv::ellipse(m, {20 + 10 * variant, 24}, {9, 14}, 30.0 * variant, 0, 360, cv::Scalar(255), cv::FILLED);
  m.at<uchar>(0, 0) = 255;  // inside at the first pixel: COCO's first run is then 0
  m.at<uchar>(kHeight - 1, kWidth - 1) = 255;
  m.at<uchar>(5, 40 + variant) = 255;
  return m;
}

// COCO RLE, column-major, starting with a background run.
std::vector<long long> rle_counts(const cv::Mat& mask) {
  std::vector<long long> counts;
  bool inside = false;
  long long run = 0;
  for (int x = 0; x < mask.cols; ++x) {
    for (int y = 0; y < mask.rows; ++y) {
      const bool v = mask.at<uchar>(y, x) != 0;
      if (v != inside) {
        counts.push_back(run);
        run = 0;
        inside = v;
      }
      ++run;
    }
  }
  counts.push_back(run);
  return counts;
}

// pycocotools' rleToString: 5 bits a character from '0', runs after the second as deltas.
std::string rle_string(const std::vector<long long>& counts) {
  std::string s;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    long long x = counts[i];
    if (i > 2) x -= counts[i - 2];
    bool more = true;
    while (more) {
      long long c = x & 0x1f;
      x >>= 5;
      more = (c & 0x10) ? x != -1 : x != 0;
      if (more) c |= 0x20;
      s.push_back(static_cast<char>(c + 48));
    }
  }
  return s;
}

std::string base64(const std::vector<uchar>& bytes) {
  return QByteArray(reinterpret_cast<const char*>(bytes.data()), static_cast<qsizetype>(bytes.size()))
      .toBase64()
      .toStdString();
}

std::string png_base64(const cv::Mat& image) {
  std::vector<uchar> bytes;
  cv::imencode(".png", image, bytes);
  return base64(bytes);
}

json rle_json(const cv::Mat& mask) {
  return {{"size", {mask.rows, mask.cols}}, {"counts", rle_counts(mask)}};
}

json detection(const std::string& label, double score, json box, json mask = nullptr) {
  json d = {{"label", label}, {"score", score}, {"box", std::move(box)}};
  if (!mask.is_null()) d["mask"] = std::move(mask);
  return d;
}

json with(json d, const char* key, json value) {
  d[key] = std::move(value);
  return d;
}

// A vector, not a json: a braced list of one object would make nlohmann build that object.
CannedResponse reply(const std::vector<json>& detections) {
  CannedResponse r;
  r.body = json{{"detections", json(detections)}}.dump();
  return r;
}

CannedResponse raw_reply(const std::string& body) {
  CannedResponse r;
  r.body = body;
  return r;
}

bool same_mask(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == CV_8UC1 && b.type() == CV_8UC1 && cv::countNonZero(a != b) == 0;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The message of the runtime_error `detect` throws, or "<no error>".
std::string detect_error(HttpDetector& detector, const Frame& frame, const std::string& query = "blue block") {
  try {
    (void)detector.detect(frame, query);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "<no error>";
}

}  // namespace

class TestPerceptionHttp : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    qputenv("no_proxy", "127.0.0.1,localhost");
    qputenv("NO_PROXY", "127.0.0.1,localhost");
    qputenv(kKeyEnv, kKey);
  }

  void rleMasksDecodeExactlyBestFirst() {
    HttpTestServer server;
    const cv::Mat m0 = test_mask(0), m1 = test_mask(1);
    server.push(reply({detection("blue block", 0.6, {1, 2, 30, 40}, rle_json(m0)),
                       detection("blue block", 0.9, {10.5, 3.25, 50, 47}, rle_json(m1))}));
    HttpDetector detector(settings_for(server));
    const std::vector<Detection> found = detector.detect(test_frame(), "blue block");
    QCOMPARE(found.size(), std::size_t{2});
    QCOMPARE(found[0].score, 0.9);  // best first, whatever the server's order
    QCOMPARE(found[1].score, 0.6);
    QCOMPARE(found[0].label, std::string("blue block"));
    QVERIFY(found[0].box == (nesy::perception::Box2d{10.5, 3.25, 50, 47}));
    QVERIFY(found[1].box == (nesy::perception::Box2d{1, 2, 30, 40}));
    QVERIFY(same_mask(found[0].mask, m1));
    QVERIFY(same_mask(found[1].mask, m0));
    QVERIFY(!found[0].box3d);
  }

  void compressedRleStringsDecodeExactly() {
    HttpTestServer server;
    const cv::Mat m = test_mask(2);
    server.push(reply({detection("blue block", 0.8, {0, 0, 64, 48},
                                 {{"size", {kHeight, kWidth}}, {"counts", rle_string(rle_counts(m))}})}));
    HttpDetector detector(settings_for(server));
    const auto found = detector.detect(test_frame(), "blue block");
    QCOMPARE(found.size(), std::size_t{1});
    QVERIFY(same_mask(found[0].mask, m));
  }

  void pngMasksDecodeExactly() {
    HttpTestServer server;
    const cv::Mat m0 = test_mask(0);
    cv::Mat grey = test_mask(1) / 255 * 7;  // any non-zero grey is inside
    server.push(reply({detection("blue block", 0.7, {0, 0, 10, 10}, png_base64(m0)),
                       detection("blue block", 0.5, {0, 0, 10, 10}, "data:image/png;base64," + png_base64(grey))}));
    HttpDetector detector(settings_for(server));
    const auto found = detector.detect(test_frame(), "blue block");
    QCOMPARE(found.size(), std::size_t{2});
    QVERIFY(same_mask(found[0].mask, m0));
    QVERIFY(same_mask(found[1].mask, test_mask(1)));
  }

  void boxOnlyDetectionsHaveNoMask() {
    HttpTestServer server;
    json no_mask = detection("blue block", 0.5, {0, 0, 10, 10});
    json null_mask = detection("blue block", 0.4, {0, 0, 10, 10});
    null_mask["mask"] = nullptr;
    server.push(reply({no_mask, null_mask}));
    HttpDetector detector(settings_for(server));
    const auto found = detector.detect(test_frame(), "blue block");
    QCOMPARE(found.size(), std::size_t{2});
    QVERIFY(found[0].mask.empty());
    QVERIFY(found[1].mask.empty());
  }

  void theRequestCarriesTheExactImageThePromptAndTheKey() {
    HttpTestServer server;
    server.push(reply({}));
    HttpDetectorSettings s = settings_for(server);
    s.box_threshold = 0.35;
    HttpDetector detector(s);
    const Frame frame = test_frame();
    QVERIFY(detector.detect(frame, "green block X").empty());

    QCOMPARE(server.request_count(), std::size_t{1});
    const auto received = server.requests()[0];
    QCOMPARE(received.method, std::string("POST"));
    QCOMPARE(received.path, std::string("/detect"));
    QCOMPARE(received.header("Content-Type").value_or(""), std::string("application/json"));
    QCOMPARE(received.header("Authorization").value_or(""), std::string("Bearer ") + kKey);
    const json body = json::parse(received.body);
    QCOMPARE(body["prompt"], json("green block X"));
    QCOMPARE(body["mask_format"], json("rle"));
    QCOMPARE(body["box_threshold"].get<double>(), 0.35);
    QVERIFY(!body.contains("text_threshold"));
    QCOMPARE(body["image"]["mime_type"], json("image/png"));
    QCOMPARE(body["image"]["width"], json(kWidth));
    QCOMPARE(body["image"]["height"], json(kHeight));
    const auto bytes = QByteArray::fromBase64Encoding(
        QByteArray::fromStdString(body["image"]["data"].get<std::string>()), QByteArray::AbortOnBase64DecodingErrors);
    QVERIFY(bytes);
    const cv::Mat sent = cv::imdecode(
        cv::Mat(1, static_cast<int>(bytes.decoded.size()), CV_8UC1, const_cast<char*>(bytes.decoded.data())),
        cv::IMREAD_UNCHANGED);
    QCOMPARE(sent.type(), CV_8UC3);
    QCOMPARE(sent.size(), frame.colour.size());
    QCOMPARE(cv::countNonZero(cv::Mat(sent != frame.colour).reshape(1)), 0);  // byte for byte
  }

  void jpegAndAnotherKeyHeaderOnRequest() {
    HttpTestServer server;
    server.push(reply({}));
    HttpDetectorSettings s = settings_for(server);
    s.image_encoding = nesy::perception::ImageEncoding::Jpeg;
    s.mask_encoding = nesy::perception::MaskEncoding::Png;
    s.api_key_header = "X-Api-Key";
    HttpDetector(s).detect(test_frame(), "basket");
    const auto received = server.requests().at(0);
    QCOMPARE(received.header("X-Api-Key").value_or(""), std::string(kKey));
    QVERIFY(!received.header("Authorization"));
    const json body = json::parse(received.body);
    QCOMPARE(body["image"]["mime_type"], json("image/jpeg"));
    QCOMPARE(body["mask_format"], json("png"));
    const auto bytes = QByteArray::fromBase64(QByteArray::fromStdString(body["image"]["data"].get<std::string>()));
    QVERIFY(bytes.startsWith("\xFF\xD8\xFF"));  // a JPEG
  }

  void onlyLabelsFromTheQueryAreKept() {
    const std::vector<json> detections = {
        detection("blue block", 0.9, {0, 0, 5, 5}), detection("Block", 0.8, {0, 0, 5, 5}),
        detection("basket", 0.7, {0, 0, 5, 5}),     detection("red block", 0.6, {0, 0, 5, 5}),
        detection("", 0.5, {0, 0, 5, 5}),           detection("blue block .", 0.4, {0, 0, 5, 5})};
    HttpTestServer server;
    server.push(reply(detections));
    server.push(reply(detections));
    HttpDetectorSettings s = settings_for(server);
    std::vector<std::string> labels;
    for (const Detection& d : HttpDetector(s).detect(test_frame(), "blue block")) labels.push_back(d.label);
    QCOMPARE(labels, (std::vector<std::string>{"blue block", "Block", "blue block ."}));
    s.label_filter = nesy::perception::LabelFilter::Any;
    QCOMPARE(HttpDetector(s).detect(test_frame(), "blue block").size(), std::size_t{6});
  }

  void minScoreDropsWeakDetections() {
    HttpTestServer server;
    server.push(reply({detection("block", 0.2, {0, 0, 5, 5}), detection("block", 0.5, {0, 0, 5, 5})}));
    HttpDetectorSettings s = settings_for(server);
    s.min_score = 0.3;
    const auto found = HttpDetector(s).detect(test_frame(), "block");
    QCOMPARE(found.size(), std::size_t{1});
    QCOMPARE(found[0].score, 0.5);
  }

  void boxesOverhangingByRoundingAreClipped() {
    HttpTestServer server;
    server.push(reply({detection("block", 0.5, {-0.5, -1, 64.7, 48.2})}));
    const auto found = HttpDetector(settings_for(server)).detect(test_frame(), "block");
    QCOMPARE(found.size(), std::size_t{1});
    QVERIFY(found[0].box == (nesy::perception::Box2d{0, 0, 64, 48}));
  }

  void emptyResult() {
    HttpTestServer server;
    server.push(reply({}));
    QVERIFY(HttpDetector(settings_for(server)).detect(test_frame(), "purple block").empty());
  }

  void serverErrorThenSuccessIsRetried() {
    HttpTestServer server;
    server.push(nesy::test::error_reply(500, "model loading"));
    server.push(reply({detection("block", 0.5, {0, 0, 5, 5})}));
    const auto found = HttpDetector(settings_for(server)).detect(test_frame(), "block");
    QCOMPARE(found.size(), std::size_t{1});
    QCOMPARE(server.request_count(), std::size_t{2});
  }

  void serverErrorsExhaustTheRetries() {
    HttpTestServer server;
    for (int i = 0; i < 3; ++i) server.push(nesy::test::error_reply(503, "overloaded"));
    server.push(reply({}));  // never asked for: max_retries is 2
    HttpDetector detector(settings_for(server));
    const std::string error = detect_error(detector, test_frame());
    QCOMPARE(server.request_count(), std::size_t{3});
    QVERIFY2(contains(error, "HTTP 503 from http://127.0.0.1:"), error.c_str());
    QVERIFY2(contains(error, "overloaded"), error.c_str());
    QVERIFY2(contains(error, "3 attempts"), error.c_str());
  }

  void unauthorizedNamesTheMissingVariableNeverAKey() {
    HttpTestServer server;
    server.push(nesy::test::error_reply(401, "no key"));
    HttpDetectorSettings s = settings_for(server);
    s.api_key_env = "NESY_TEST_DETECTOR_KEY_THAT_IS_NOT_SET";
    HttpDetector detector(s);
    const std::string error = detect_error(detector, test_frame());
    QCOMPARE(server.request_count(), std::size_t{1});  // 401 is an answer, not retried
    QVERIFY(!server.requests()[0].header("Authorization"));
    QVERIFY2(contains(error, "HTTP 401"), error.c_str());
    QVERIFY2(contains(error, "NESY_TEST_DETECTOR_KEY_THAT_IS_NOT_SET is not set"), error.c_str());

    server.push(nesy::test::error_reply(403, "forbidden"));
    HttpDetector with_key(settings_for(server));
    QVERIFY(!contains(detect_error(with_key, test_frame()), kKey));
  }

  void slowServerTimesOut() {
    HttpTestServer server;
    CannedResponse slow = reply({});
    slow.delay_seconds = 20;
    server.push(slow);
    HttpDetectorSettings s = settings_for(server);
    s.timeout_seconds = 0.3;
    HttpDetector detector(s);
    const std::string error = detect_error(detector, test_frame());
    QVERIFY2(contains(error, "no reply from http://127.0.0.1:"), error.c_str());
    QVERIFY2(contains(error, "within 0.3 s"), error.c_str());
  }

  void connectionRefusedIsRetriedThenReported() {
    HttpDetectorSettings s;
    s.url = "http://127.0.0.1:" + std::to_string(nesy::test::unused_port()) + "/detect";
    s.max_retries = 2;
    s.backoff_base_seconds = 0.005;
    s.backoff_cap_seconds = 0.02;
    HttpDetector detector(s);
    const std::string error = detect_error(detector, test_frame());
    QVERIFY2(contains(error, "cannot reach http://127.0.0.1:"), error.c_str());
    QVERIFY2(contains(error, "3 attempts"), error.c_str());
  }

  void oversizedReplyIsRefused() {
    HttpTestServer server;
    CannedResponse huge = reply({});
    huge.padding_bytes = std::size_t{4} << 20;
    server.push(huge);
    HttpDetectorSettings s = settings_for(server);
    s.max_response_bytes = std::size_t{1} << 20;
    HttpDetector detector(s);
    const std::string error = detect_error(detector, test_frame());
    QVERIFY2(contains(error, "exceeded 1048576 bytes"), error.c_str());
  }

  void unusableFrameIsRefusedBeforeAnyRequest() {
    // Nothing listens: had a request been tried, the error would be "cannot reach".
    // (No test server here: one that never receives a request can miss its stop().)
    HttpDetectorSettings s;
    s.url = "http://127.0.0.1:" + std::to_string(nesy::test::unused_port()) + "/detect";
    Frame black = test_frame();
    black.colour.setTo(cv::Scalar::all(0));
    HttpDetector detector(s);
    const std::string error = detect_error(detector, black);
    QVERIFY2(contains(error, "all black"), error.c_str());
    QVERIFY2(!contains(error, "cannot reach"), error.c_str());
  }

  void malformedRepliesAreClearErrors_data() {
    QTest::addColumn<QString>("body");
    QTest::addColumn<QString>("expected");
    const auto row = [](const char* name, const json& body, const char* expected) {
      QTest::newRow(name) << QString::fromStdString(body.dump()) << QString(expected);
    };
    const auto one = [&](const char* name, const json& d, const char* expected) {
      row(name, json{{"detections", json::array({d})}}, expected);
    };
    const json box = {0, 0, 10, 10};
    const auto rle = [](json size, json counts) {
      return json{{"size", std::move(size)}, {"counts", std::move(counts)}};
    };
    const long long pixels = kWidth * kHeight;

    QTest::newRow("not json") << "<html>502 {"
                              << "not valid JSON";
    QTest::newRow("truncated json") << "{\"detections\": [{\"label\": \"bl"
                                    << "not valid JSON";
    row("array at top", json::array(), "is array, not an object");
    row("no detections", json::object(), "has no \"detections\"");
    row("detections not array", json{{"detections", {{"a", 1}}}}, "\"detections\" is object, not an array");
    one("detection not object", 5, "detection 0: is number, not an object");
    one("label missing", json{{"score", 0.5}, {"box", box}}, "detection 0: \"label\" must be a string");
    one("label number", with(detection("x", 0.5, box), "label", 3), "\"label\" must be a string");
    one("score missing", json{{"label", "block"}, {"box", box}}, "has no \"score\"");
    one("score string", with(detection("block", 0, box), "score", "high"), "score is string, not a number");
    one("score above one", detection("block", 1.5, box), "score 1.5 is outside [0, 1]");
    one("score negative", detection("block", -0.25, box), "score -0.25 is outside [0, 1]");
    one("box missing", json{{"label", "block"}, {"score", 0.5}}, "has no \"box\"");
    one("box three numbers", detection("block", 0.5, {1, 2, 3}), "\"box\" must be [x0, y0, x1, y1]");
    one("box strings", detection("block", 0.5, {"a", 0, 1, 1}), "box coordinate is string");
    one("box outside", detection("block", 0.5, {70, 0, 90, 10}), "box [70, 0, 90, 10] lies outside the 64x48 image");
    one("box far negative", detection("block", 0.5, {-20, 0, 10, 10}), "lies outside the 64x48 image");
    one("box inverted", detection("block", 0.5, {10, 10, 5, 20}), "box [10, 10, 5, 20] is empty or inverted");
    one("mask wrong type", detection("block", 0.5, box, 17), "expected an RLE object, a base64 PNG string or null");
    one("rle no size", detection("block", 0.5, box, {{"counts", {pixels}}}), "\"size\" must be [height, width]");
    one("rle wrong size", detection("block", 0.5, box, rle({10, 10}, {100})),
        "RLE size is [10, 10], the image is [48, 64]");
    one("rle no counts", detection("block", 0.5, box, {{"size", {kHeight, kWidth}}}), "RLE has no \"counts\"");
    one("rle counts object", detection("block", 0.5, box, rle({kHeight, kWidth}, {{"a", 1}})),
        "RLE \"counts\" is object; expected an array or a string");
    one("rle sum short", detection("block", 0.5, box, rle({kHeight, kWidth}, {100, 20})),
        "RLE counts sum to 120, not h*w = 3072");
    one("rle sum long", detection("block", 0.5, box, rle({kHeight, kWidth}, {3000, 100})),
        "RLE counts exceed h*w = 3072 at count 1");
    one("rle huge count", detection("block", 0.5, box, rle({kHeight, kWidth}, {1000000000000LL})),
        "exceeds h*w = 3072");
    one("rle count beyond int64", detection("block", 0.5, box, rle({kHeight, kWidth}, {18446744073709551615ULL})),
        "RLE count 0 (18446744073709551615) exceeds h*w");
    one("rle negative", detection("block", 0.5, box, rle({kHeight, kWidth}, {-5, 100})), "RLE count 0 is negative");
    one("rle float count", detection("block", 0.5, box, rle({kHeight, kWidth}, {1.5, 3070.5})),
        "RLE count 0 is number, not an integer");
    one("rle too many counts", detection("block", 0.5, box, rle({kHeight, kWidth}, std::vector<int>(4000, 0))),
        "4000 RLE counts for 3072 pixels");
    one("rle string bad char", detection("block", 0.5, box, rle({kHeight, kWidth}, "01\x7f")), "invalid character");
    one("rle string truncated", detection("block", 0.5, box, rle({kHeight, kWidth}, "P")), "ends inside a run");
    one("rle string short", detection("block", 0.5, box, rle({kHeight, kWidth}, rle_string({100, 20}))),
        "RLE counts sum to 120");
    one("rle string huge run", detection("block", 0.5, box, rle({kHeight, kWidth}, rle_string({1LL << 40}))),
        "exceeds h*w = 3072");
    one("rle string endless", detection("block", 0.5, box, rle({kHeight, kWidth}, std::string(40, 'o'))), "overflows");
    one("png not base64", detection("block", 0.5, box, "@@@ not base64 @@@"), "mask: not valid base64");
    one("png not a png",
        detection("block", 0.5, box, QByteArray("GIF89a this is not a PNG at all, no").toBase64().toStdString()),
        "mask: not a PNG image");
    one("png wrong size", detection("block", 0.5, box, png_base64(cv::Mat(10, 12, CV_8UC1, cv::Scalar(255)))),
        "mask: PNG is 12x10 (w x h), the image is 64x48");
    one("png colour", detection("block", 0.5, box, png_base64(cv::Mat(kHeight, kWidth, CV_8UC3, cv::Scalar(1, 2, 3)))),
        "mask: PNG has 3 channels; expected grey");
    // A valid header followed by garbage where the image data should be.
    std::vector<uchar> png;
    cv::imencode(".png", test_mask(0), png);
    png.resize(40);
    for (int i = 0; i < 200; ++i) png.push_back(static_cast<uchar>(i * 37));
    one("png corrupt", detection("block", 0.5, box, base64(png)), "mask: PNG data cannot be decoded");
    json many = json::array();
    for (int i = 0; i < 101; ++i) many.push_back(detection("block", 0.5, box));
    row("too many detections", json{{"detections", many}}, "101 detections exceed the limit of 100");
  }
  void malformedRepliesAreClearErrors() {
    QFETCH(QString, body);
    QFETCH(QString, expected);
    HttpTestServer server;
    server.push(raw_reply(body.toStdString()));
    HttpDetector detector(settings_for(server));
    const std::string error = detect_error(detector, test_frame(), "block");
    QVERIFY2(contains(error, expected.toStdString()), error.c_str());
    QVERIFY2(contains(error, "invalid reply from http://127.0.0.1:"), error.c_str());
    QCOMPARE(server.request_count(), std::size_t{1});  // a broken reply is not retried
  }

  void theFaultyDetectionIsNamedByIndex() {
    HttpTestServer server;
    server.push(reply({detection("block", 0.5, {0, 0, 5, 5}), detection("block", 2, {0, 0, 5, 5})}));
    HttpDetector detector(settings_for(server));
    const std::string error = detect_error(detector, test_frame(), "block");
    QVERIFY2(contains(error, "detection 1: score 2 is outside [0, 1]"), error.c_str());
  }

  void labelMatchingRules() {
    using nesy::perception::wire::label_answers_query;
    QVERIFY(label_answers_query("blue block", "blue block"));
    QVERIFY(label_answers_query("BLOCK", "blue block"));
    QVERIFY(label_answers_query("green block", "green block X"));
    QVERIFY(label_answers_query("block", "blue block . basket ."));
    QVERIFY(!label_answers_query("block blue", "blue block"));
    QVERIFY(!label_answers_query("bloc", "blue block"));
    QVERIFY(!label_answers_query("blue block x", "blue block"));
    QVERIFY(!label_answers_query(" . ", "blue block"));
  }
};

QTEST_GUILESS_MAIN(TestPerceptionHttp)
#include "tst_perception_http.moc"
