#pragma once

// Recording and replaying LLM exchanges (cassettes, llm/cassette.h).
//
// RecordingBackend wraps any backend and appends each successful exchange to a cassette,
// rewriting the file atomically after every call, so a session cut short still leaves
// everything answered so far. Failed calls are passed through and not recorded: a transient
// 503 should not be replayed forever.
//
// ReplayBackend answers from a cassette alone, without any network. A request that was
// not recorded fails loudly (llm.format) with its fingerprint, never with a guess. The same
// request asked again gets the recorded replies in their recorded order, then the last
// one again; so a replanning loop that repeats a prompt replays as it ran.

#include <absl/container/flat_hash_map.h>

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "llm/cassette.h"
#include "llm/chat.h"

namespace nesy::llm {

class RecordingBackend final : public Backend {
 public:
  // `model` is the model the inner backend talks to; it is part of each fingerprint. An
  // existing cassette at `path` is appended to (it must be readable); otherwise one is
  // started. The file is written at once, so an unwritable path fails here, not after the
  // first paid call. Null with `error` set on failure.
  [[nodiscard]] static std::unique_ptr<RecordingBackend> open(std::shared_ptr<Backend> inner, std::string path,
                                                              std::string model, std::string& error);

  [[nodiscard]] Result complete(const Request& request) override;
  // Transparent: replies keep the inner backend's name.
  [[nodiscard]] std::string name() const override { return inner_->name(); }
  [[nodiscard]] std::size_t recorded() const;

 private:
  RecordingBackend(std::shared_ptr<Backend> inner, std::string path, std::string model, Cassette cassette);

  std::shared_ptr<Backend> inner_;
  std::string path_;
  std::string model_;
  mutable std::mutex mutex_;
  Cassette cassette_;
};

class ReplayBackend final : public Backend {
 public:
  // `source` names the cassette in error messages (its path). `model` is the model the
  // requests are addressed to, as it was when recording.
  ReplayBackend(const Cassette& cassette, std::string model, std::string source);

  [[nodiscard]] Result complete(const Request& request) override;
  [[nodiscard]] std::string name() const override { return "replay"; }

 private:
  std::string model_;
  std::string source_;
  std::size_t size_ = 0;
  std::vector<std::string> recorded_models_;  // for the miss message: "recorded with ..."
  absl::flat_hash_map<std::string, std::vector<Response>> replies_;
  std::mutex mutex_;
  absl::flat_hash_map<std::string, std::size_t> served_;  // replies given per fingerprint
};

}  // namespace nesy::llm
