#include "script/range.h"

#include <fmt/format.h>

#include "script/interpreter.h"

namespace nesy::script {

Value make_range(Interpreter& interp, const Range& range) {
  const std::string text = range.step == 1 ? fmt::format("range({}, {})", range.start, range.stop)
                                           : fmt::format("range({}, {}, {})", range.start, range.stop, range.step);
  HandleObject* h = interp.make_handle("range", text);
  h->payload = range;
  return h;
}

const Range* as_range(const Value& v) {
  const auto* h = std::get_if<HandleObject*>(&v);
  if (h == nullptr || (*h)->type_name != "range") return nullptr;
  return std::any_cast<Range>(&(*h)->payload);
}

std::int64_t range_length(const Range& r) {
  // In unsigned arithmetic: stop - start may not fit in int64 (range(-2**63, 2**63-1)).
  if (r.step > 0) {
    if (r.start >= r.stop) return 0;
    const auto span = static_cast<std::uint64_t>(r.stop) - static_cast<std::uint64_t>(r.start);
    return static_cast<std::int64_t>((span - 1) / static_cast<std::uint64_t>(r.step) + 1);
  }
  if (r.start <= r.stop) return 0;
  const auto span = static_cast<std::uint64_t>(r.start) - static_cast<std::uint64_t>(r.stop);
  const auto step = static_cast<std::uint64_t>(-(r.step + 1)) + 1;
  return static_cast<std::int64_t>((span - 1) / step + 1);
}

}  // namespace nesy::script
