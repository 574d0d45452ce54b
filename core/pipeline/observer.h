#pragma once

// What the pipeline tells whoever watches it (the GUI re-emits these as Qt signals; the
// CLI prints them). Called on the thread the pipeline runs on, synchronously: keep them
// short, and never call back into the pipeline from one except cancel().

#include <string>

#include "llm/chat.h"
#include "session/session.h"
#include "session/stage.h"

namespace nesy::pipeline {

using session::Stage;  // the stages are the session's (session/stage.h)

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void stage_started(Stage /*stage*/, int /*round*/) {}
  // `fraction` in [0, 1], or < 0 when unknown; `text` says what is happening.
  virtual void progress(Stage /*stage*/, double /*fraction*/, const std::string& /*text*/) {}
  virtual void diagnostic(Stage /*stage*/, const session::Diagnostic& /*diagnostic*/) {}
  // Every attempt, once it is complete and in the session (stage_finished follows).
  virtual void attempt_recorded(const session::Attempt& /*attempt*/) {}
  virtual void stage_finished(Stage /*stage*/, const session::Attempt& /*attempt*/) {}
  virtual void log(const session::LogEntry& /*entry*/) {}
  // A piece of the LLM's reply as it streams in, before the attempt is recorded (the
  // attempt's reply is the whole answer; a stream that breaks off records a failure).
  virtual void reply_streamed(Stage /*stage*/, const llm::StreamDelta& /*piece*/) {}
};

}  // namespace nesy::pipeline
