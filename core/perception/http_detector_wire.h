#pragma once

// The HTTP detector's wire format (docs/perception.md, "HTTP detector protocol"), apart from
// any transport, so it is testable and fuzzable on its own: the JSON request for a frame
// and a query, and the detections in a reply. Replies are untrusted: every fault is a
// std::runtime_error that says where and what ("detection 2: mask: RLE counts sum to 9,
// not h*w = 12"), never a crash or an allocation the reply's numbers choose.

#include <string>
#include <string_view>
#include <vector>

#include "perception/detection.h"
#include "perception/frame.h"
#include "perception/http_detector_settings.h"

namespace nesy::perception::wire {

// {"prompt", "image": {"mime_type", "width", "height", "data": base64}, "mask_format", …}.
[[nodiscard]] std::string detector_request_body(const Frame& frame, const std::string& query,
                                                const HttpDetectorSettings& settings);

// A 2xx body → detections in the server's order, masks decoded to height × width CV_8UC1
// (255 inside) or empty when the server sent none. Refuses more than `max_detections`.
[[nodiscard]] std::vector<Detection> parse_detector_reply(std::string_view body, int height, int width,
                                                          std::size_t max_detections);

// Whether `label`'s words are a contiguous run of `query`'s (case-insensitive; spaces, '.'
// and ',' separate words, as in Grounding DINO's "blue block ." prompts). An empty label
// answers nothing.
[[nodiscard]] bool label_answers_query(std::string_view label, std::string_view query);

}  // namespace nesy::perception::wire
