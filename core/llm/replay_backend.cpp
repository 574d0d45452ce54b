#include "llm/replay_backend.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "llm/fingerprint.h"

namespace nesy::llm {

std::unique_ptr<RecordingBackend> RecordingBackend::open(std::shared_ptr<Backend> inner, std::string path,
                                                         std::string model, std::string& error) {
  Cassette cassette;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    CassetteRead read = read_cassette(path);
    if (!read.cassette) {
      error = read.error;
      return nullptr;
    }
    cassette = std::move(*read.cassette);
  }
  if (error = write_cassette(path, cassette); !error.empty()) return nullptr;
  return std::unique_ptr<RecordingBackend>(
      new RecordingBackend(std::move(inner), std::move(path), std::move(model), std::move(cassette)));
}

RecordingBackend::RecordingBackend(std::shared_ptr<Backend> inner, std::string path, std::string model,
                                   Cassette cassette)
    : inner_(std::move(inner)), path_(std::move(path)), model_(std::move(model)), cassette_(std::move(cassette)) {}

Result RecordingBackend::complete(const Request& request) {
  Result result = inner_->complete(request);
  if (!result.ok()) return result;
  Exchange exchange{request_fingerprint(request, model_), request.purpose, canonical_request(request, model_),
                    *result.response};
  const std::lock_guard lock(mutex_);
  cassette_.exchanges.push_back(std::move(exchange));
  if (const std::string error = write_cassette(path_, cassette_); !error.empty()) {
    // The caller asked for a recording; an answer that cannot be replayed later is a failure.
    cassette_.exchanges.pop_back();
    Result failed;
    failed.error = Error{kTransportError, "cannot record the exchange: " + error, 0, 0};
    return failed;
  }
  return result;
}

std::size_t RecordingBackend::recorded() const {
  const std::lock_guard lock(mutex_);
  return cassette_.exchanges.size();
}

ReplayBackend::ReplayBackend(const Cassette& cassette, std::string model, std::string source)
    : model_(std::move(model)),
      source_(std::move(source)),
      size_(cassette.exchanges.size()),
      recorded_models_(cassette_models(cassette)) {
  for (const Exchange& e : cassette.exchanges) replies_[e.fingerprint].push_back(e.response);
}

Result ReplayBackend::complete(const Request& request) {
  const auto start = std::chrono::steady_clock::now();
  const std::string fingerprint = request_fingerprint(request, model_);
  const auto it = replies_.find(fingerprint);
  if (it == replies_.end()) {
    std::string message =
        fmt::format("no recorded reply in cassette {} for request {} (model {}, purpose '{}'; {} exchanges recorded",
                    source_, fingerprint, model_, request.purpose, size_);
    if (!recorded_models_.empty() &&
        std::find(recorded_models_.begin(), recorded_models_.end(), model_) == recorded_models_.end())
      message += fmt::format(", with model {}", fmt::join(recorded_models_, ", "));
    Result miss;
    miss.error = Error{kFormatError, message + ")", 0, 1};
    return miss;
  }
  std::size_t index = 0;
  {
    const std::lock_guard lock(mutex_);
    index = std::min(served_[fingerprint]++, it->second.size() - 1);
  }
  Result result;
  result.response = it->second[index];
  // A streamed exchange streams again, piece by piece, at once: the window shows a replay
  // as it showed the live run, without waiting the recorded time.
  if (request.on_stream && result.response->streamed)
    for (const StreamDelta& piece : result.response->stream) request.on_stream(piece);
  result.response->backend = name();
  result.response->latency_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace nesy::llm
