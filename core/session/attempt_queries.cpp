#include "session/attempt_queries.h"

#include <algorithm>
#include <iterator>

namespace nesy::session {
namespace {

template <typename Matches>
const Attempt* last_matching(const Session& session, Matches matches) {
  const auto it = std::find_if(session.attempts.rbegin(), session.attempts.rend(), matches);
  return it == session.attempts.rend() ? nullptr : &*it;
}

}  // namespace

const Attempt* last_attempt(const Session& session, Stage stage) {
  return last_matching(session, [stage](const Attempt& a) { return a.stage == stage; });
}

const Attempt* last_attempt_in_loop(const Session& session, Stage loop) {
  return last_matching(session, [loop](const Attempt& a) { return loop_of(a.stage) == loop; });
}

int last_attempt_number(const Session& session, Stage stage) {
  const Attempt* a = last_attempt(session, stage);
  return a == nullptr ? 0 : a->number;
}

}  // namespace nesy::session
