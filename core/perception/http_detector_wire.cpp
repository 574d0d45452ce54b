#include "perception/http_detector_wire.h"

#include <absl/strings/escaping.h>
#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "perception/rle.h"

namespace nesy::perception::wire {
namespace {

using nlohmann::json;

// A box may overhang the image by this much (servers round their float boxes outwards);
// it is clipped. Further out, the box belongs to some other image: an error.
constexpr double kBoxSlackPixels = 1.0;

[[noreturn]] void fail(const std::string& message) {
  throw std::runtime_error(message);
}

std::string type_name(const json& j) {
  return j.type_name();  // "null", "string", "array", …
}

std::string image_bytes(const cv::Mat& colour, const HttpDetectorSettings& s) {
  std::vector<unsigned char> bytes;
  const bool jpeg = s.image_encoding == ImageEncoding::Jpeg;
  const std::vector<int> params =
      jpeg ? std::vector<int>{cv::IMWRITE_JPEG_QUALITY, std::clamp(s.jpeg_quality, 1, 100)} : std::vector<int>{};
  if (!cv::imencode(jpeg ? ".jpg" : ".png", colour, bytes, params))
    fail(fmt::format("cannot encode the frame as {}", jpeg ? "JPEG" : "PNG"));
  return {bytes.begin(), bytes.end()};
}

// Big-endian u32 at `at`.
std::uint32_t be32(const std::string& b, std::size_t at) {
  return (std::uint32_t{static_cast<unsigned char>(b[at])} << 24) |
         (std::uint32_t{static_cast<unsigned char>(b[at + 1])} << 16) |
         (std::uint32_t{static_cast<unsigned char>(b[at + 2])} << 8) |
         std::uint32_t{static_cast<unsigned char>(b[at + 3])};
}

cv::Mat png_mask(const std::string& text, int height, int width) {
  std::string_view encoded = text;
  for (const std::string_view prefix : {"data:image/png;base64,"})
    if (encoded.substr(0, prefix.size()) == prefix) encoded.remove_prefix(prefix.size());
  std::string bytes;
  if (!absl::Base64Unescape(absl::string_view(encoded.data(), encoded.size()), &bytes)) fail("mask: not valid base64");
  // The size is read from the header before decoding: a small PNG can claim a gigapixel.
  static const std::string kSignature = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 33 || bytes.compare(0, 8, kSignature) != 0 || bytes.compare(12, 4, "IHDR") != 0)
    fail("mask: not a PNG image");
  const std::uint32_t w = be32(bytes, 16), h = be32(bytes, 20);
  if (h != static_cast<std::uint32_t>(height) || w != static_cast<std::uint32_t>(width))
    fail(fmt::format("mask: PNG is {}x{} (w x h), the image is {}x{}", w, h, width, height));
  const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8UC1, bytes.data());
  cv::Mat decoded;
  try {
    decoded = cv::imdecode(raw, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    decoded.release();  // OpenCV throws for some corrupt streams, returns empty for others
  }
  if (decoded.empty()) fail("mask: PNG data cannot be decoded");
  if (decoded.channels() != 1) fail(fmt::format("mask: PNG has {} channels; expected grey", decoded.channels()));
  if (decoded.rows != height || decoded.cols != width) fail("mask: decoded PNG has another size than its header");
  cv::Mat mask;
  cv::compare(decoded, 0, mask, cv::CMP_NE);  // non-zero inside → 255, CV_8UC1 whatever the bit depth
  return mask;
}

cv::Mat rle_mask(const json& m, int height, int width) {
  const auto size = m.find("size");
  if (size == m.end() || !size->is_array() || size->size() != 2 || !(*size)[0].is_number_integer() ||
      !(*size)[1].is_number_integer())
    fail("mask: \"size\" must be [height, width] integers");
  const std::int64_t h = (*size)[0].get<std::int64_t>(), w = (*size)[1].get<std::int64_t>();
  if (h != height || w != width)
    fail(fmt::format("mask: RLE size is [{}, {}], the image is [{}, {}]", h, w, height, width));
  const std::int64_t total = h * w;
  const auto counts = m.find("counts");
  if (counts == m.end()) fail("mask: RLE has no \"counts\"");
  std::vector<std::int64_t> runs;
  if (counts->is_string()) {
    runs = decompress_rle_counts(counts->get_ref<const std::string&>(), total);
  } else if (counts->is_array()) {
    if (static_cast<std::int64_t>(counts->size()) > total + 1)
      fail(fmt::format("mask: {} RLE counts for {} pixels", counts->size(), total));
    runs.reserve(counts->size());
    for (std::size_t i = 0; i < counts->size(); ++i) {
      const json& c = (*counts)[i];
      if (!c.is_number_integer()) fail(fmt::format("mask: RLE count {} is {}, not an integer", i, type_name(c)));
      // Unsigned values above int64's range would wrap in the conversion: refused first.
      if (c.is_number_unsigned() && c.get<std::uint64_t>() > static_cast<std::uint64_t>(total))
        fail(fmt::format("mask: RLE count {} ({}) exceeds h*w = {}", i, c.get<std::uint64_t>(), total));
      runs.push_back(c.get<std::int64_t>());
    }
  } else {
    fail(fmt::format("mask: RLE \"counts\" is {}; expected an array or a string", type_name(*counts)));
  }
  try {
    return decode_rle(height, width, runs);
  } catch (const std::runtime_error& e) {
    fail(std::string("mask: ") + e.what());
  }
}

double number(const json& j, const char* what) {
  if (!j.is_number()) fail(fmt::format("{} is {}, not a number", what, type_name(j)));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(fmt::format("{} is not finite", what));
  return v;
}

Box2d box_of(const json& j, int height, int width) {
  if (!j.is_array() || j.size() != 4) fail("\"box\" must be [x0, y0, x1, y1]");
  double v[4];
  for (std::size_t i = 0; i < 4; ++i) v[i] = number(j[i], "box coordinate");
  const auto outside = [](double lo, double hi, double limit) {
    return lo < -kBoxSlackPixels || hi > limit + kBoxSlackPixels || lo > limit || hi < 0;
  };
  if (outside(v[0], v[2], width) || outside(v[1], v[3], height))
    fail(fmt::format("box [{:g}, {:g}, {:g}, {:g}] lies outside the {}x{} image", v[0], v[1], v[2], v[3], width,
                     height));
  Box2d b{std::clamp(v[0], 0.0, double(width)), std::clamp(v[1], 0.0, double(height)),
          std::clamp(v[2], 0.0, double(width)), std::clamp(v[3], 0.0, double(height))};
  if (!(b.x_min < b.x_max && b.y_min < b.y_max))
    fail(fmt::format("box [{:g}, {:g}, {:g}, {:g}] is empty or inverted", v[0], v[1], v[2], v[3]));
  return b;
}

Detection detection_of(const json& d, int height, int width) {
  if (!d.is_object()) fail(fmt::format("is {}, not an object", type_name(d)));
  Detection out;
  const auto label = d.find("label");
  if (label == d.end() || !label->is_string()) fail("\"label\" must be a string");
  out.label = label->get<std::string>();
  const auto score = d.find("score");
  if (score == d.end()) fail("has no \"score\"");
  out.score = number(*score, "score");
  // Refused rather than clamped: a score of 3.2 means the server sends logits, and clamping
  // would make every such detection look certain.
  if (out.score < 0 || out.score > 1) fail(fmt::format("score {:g} is outside [0, 1]", out.score));
  const auto box = d.find("box");
  if (box == d.end()) fail("has no \"box\"");
  out.box = box_of(*box, height, width);
  const auto mask = d.find("mask");
  if (mask == d.end() || mask->is_null()) return out;
  if (mask->is_string())
    out.mask = png_mask(mask->get_ref<const std::string&>(), height, width);
  else if (mask->is_object())
    out.mask = rle_mask(*mask, height, width);
  else
    fail(fmt::format("mask: is {}; expected an RLE object, a base64 PNG string or null", type_name(*mask)));
  return out;
}

std::vector<std::string> words(std::string_view text) {
  std::vector<std::string> out;
  std::string word;
  for (const char c : text) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == '.' || c == ',') {
      if (!word.empty()) out.push_back(std::move(word));
      word.clear();
    } else {
      word.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    }
  }
  if (!word.empty()) out.push_back(std::move(word));
  return out;
}

}  // namespace

std::string detector_request_body(const Frame& frame, const std::string& query, const HttpDetectorSettings& s) {
  const bool jpeg = s.image_encoding == ImageEncoding::Jpeg;
  json body = {{"prompt", query},
               {"image",
                {{"mime_type", jpeg ? "image/jpeg" : "image/png"},
                 {"width", frame.colour.cols},
                 {"height", frame.colour.rows},
                 {"data", absl::Base64Escape(image_bytes(frame.colour, s))}}},
               {"mask_format", s.mask_encoding == MaskEncoding::Rle ? "rle" : "png"}};
  if (s.box_threshold) body["box_threshold"] = *s.box_threshold;
  if (s.text_threshold) body["text_threshold"] = *s.text_threshold;
  return body.dump();
}

std::vector<Detection> parse_detector_reply(std::string_view body, int height, int width, std::size_t max_detections) {
  const json reply = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (reply.is_discarded()) fail("not valid JSON");
  if (!reply.is_object()) fail(fmt::format("the reply is {}, not an object", type_name(reply)));
  const auto list = reply.find("detections");
  if (list == reply.end()) fail("the reply has no \"detections\"");
  if (!list->is_array()) fail(fmt::format("\"detections\" is {}, not an array", type_name(*list)));
  if (list->size() > max_detections)
    fail(fmt::format("{} detections exceed the limit of {} (max_detections)", list->size(), max_detections));
  std::vector<Detection> out;
  out.reserve(list->size());
  for (std::size_t i = 0; i < list->size(); ++i) {
    try {
      out.push_back(detection_of((*list)[i], height, width));
    } catch (const std::runtime_error& e) {
      fail(fmt::format("detection {}: {}", i, e.what()));
    }
  }
  return out;
}

bool label_answers_query(std::string_view label, std::string_view query) {
  const std::vector<std::string> l = words(label), q = words(query);
  if (l.empty() || l.size() > q.size()) return false;
  for (std::size_t start = 0; start + l.size() <= q.size(); ++start)
    if (std::equal(l.begin(), l.end(), q.begin() + static_cast<std::ptrdiff_t>(start))) return true;
  return false;
}

}  // namespace nesy::perception::wire
