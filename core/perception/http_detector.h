#pragma once

// The open-vocabulary detector behind a Grounded-SAM-style HTTP server: the frame's colour
// image and the query go out as JSON, boxes, scores and masks come back
// (docs/perception.md, "HTTP detector protocol"). Transport as the LLM backend's: libcurl
// loaded at run time, retries with back-off, one deadline, a reply-size cap.
//
// Thread-safe: each call has its own curl handle. The API key is read from the environment
// at each call and only placed in a request header, never in a message.

#include <string>
#include <vector>

#include "perception/detection.h"
#include "perception/http_detector_settings.h"

namespace nesy::perception {

class HttpDetector final : public Detector {
 public:
  explicit HttpDetector(HttpDetectorSettings settings);

  // Detections that answer the query (settings.label_filter) and score at least
  // settings.min_score, best first. Throws std::runtime_error for an unusable frame
  // (check_frame), a transport failure, a non-2xx reply, or a reply that breaks the protocol.
  std::vector<Detection> detect(const Frame& frame, const std::string& query) override;
  [[nodiscard]] std::string name() const override { return "http"; }
  [[nodiscard]] const HttpDetectorSettings& settings() const { return settings_; }

 private:
  HttpDetectorSettings settings_;
};

}  // namespace nesy::perception
