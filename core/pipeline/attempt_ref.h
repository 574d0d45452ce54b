#pragma once

// An attempt the pipeline is recording, addressed by its place in the session. A stage that
// runs inside another (a dispatch's replan records formulate, check, plan, … while the
// dispatch attempt is open) appends to the session's attempts, which a reference into that
// vector would not survive; the index does.

#include <cstddef>

#include "session/session.h"

namespace nesy::pipeline {

class AttemptRef {
 public:
  AttemptRef(session::Session& session, std::size_t index) : session_(&session), index_(index) {}

  session::Attempt* operator->() const { return &session_->attempts[index_]; }
  session::Attempt& operator*() const { return session_->attempts[index_]; }
  [[nodiscard]] std::size_t index() const { return index_; }

 private:
  session::Session* session_;
  std::size_t index_;
};

}  // namespace nesy::pipeline
