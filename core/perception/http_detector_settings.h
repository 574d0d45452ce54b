#pragma once

// How the HTTP detector reaches a Grounded-SAM-style server (docs/perception.md, "HTTP
// detector protocol"). Like llm::HttpSettings these may be saved or printed, so they hold
// no secret: only the name of the environment variable with the API key.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace nesy::perception {

enum class ImageEncoding { Png, Jpeg };  // PNG is exact; JPEG is ~10× smaller for remote servers
enum class MaskEncoding { Rle, Png };    // what the request asks for; either is accepted back

// Which returned detections answer the query. Grounded-SAM labels each box with the prompt
// words it matched ("block" or "blue block" for "blue block"), so a label that is not a
// run of the query's words answers some other question.
enum class LabelFilter {
  SubPhraseOfQuery,  // keep a label whose words appear, in order and adjacent, in the query
  Any,               // keep everything the server returns
};

struct HttpDetectorSettings {
  std::string url = "http://127.0.0.1:8000/detect";  // the endpoint itself, nothing is appended

  // The environment variable holding the API key; empty or unset: no key is sent.
  std::string api_key_env;
  // "Authorization" sends "Bearer KEY"; any other header name sends the bare key.
  std::string api_key_header = "Authorization";
  std::vector<std::pair<std::string, std::string>> extra_headers;  // not for secrets

  ImageEncoding image_encoding = ImageEncoding::Png;
  int jpeg_quality = 90;
  MaskEncoding mask_encoding = MaskEncoding::Rle;
  // Sent when set, for servers that take Grounding DINO's thresholds.
  std::optional<double> box_threshold;
  std::optional<double> text_threshold;

  LabelFilter label_filter = LabelFilter::SubPhraseOfQuery;
  double min_score = 0;  // detections scoring less are dropped
  // A reply with more detections is refused: each mask costs a frame's worth of memory.
  std::size_t max_detections = 100;

  double timeout_seconds = 30;  // the whole call, retries and back-off included; 0 = none
  double connect_timeout_seconds = 10;
  std::size_t max_response_bytes = std::size_t{64} << 20;
  int max_retries = 2;  // after the first attempt, on 429/500/502/503/504 and dropped connections
  double backoff_base_seconds = 0.5;
  double backoff_cap_seconds = 8;
  double retry_after_cap_seconds = 30;
};

}  // namespace nesy::perception
