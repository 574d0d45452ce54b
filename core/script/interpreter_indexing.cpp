// Subscripts on values: indexing, item assignment and slices of lists, tuples, strings, dicts and ranges.

#include <fmt/format.h>

#include <optional>

#include "script/interpreter.h"
#include "script/interpreter_internal.h"
#include "script/range.h"
#include "script/utf8.h"

namespace nesy::script {

namespace {

using ast::Expr;
using detail::as_int;
using detail::is_int;

// A Python index into a sequence of `size`, or nullopt when out of range.
std::optional<std::size_t> normalise(std::int64_t i, std::size_t size) {
  const auto n = static_cast<std::int64_t>(size);
  if (i < 0) i += n;
  if (i < 0 || i >= n) return std::nullopt;
  return static_cast<std::size_t>(i);
}
}  // namespace

Value Interpreter::subscript(const Value& container, const Value& index) {
  const auto sequence = [&](const std::vector<Value>& items, const char* what) -> Value {
    if (!is_int(index)) {
      raise("TypeError", fmt::format("{} indices must be integers or slices, not {}", what, type_name(index)));
    }
    const auto i = normalise(as_int(index), items.size());
    if (!i) raise("IndexError", fmt::format("{} index out of range", what));
    return items[*i];
  };
  if (const auto* l = std::get_if<ListObject*>(&container)) return sequence((*l)->items, "list");
  if (const auto* t = std::get_if<TupleObject*>(&container)) return sequence((*t)->items, "tuple");
  if (const auto* s = std::get_if<StrRef>(&container)) {
    if (!is_int(index)) raise("TypeError", fmt::format("string indices must be integers, not '{}'", type_name(index)));
    // Python indexes code points; the text is UTF-8.
    const std::string& text = **s;
    const std::vector<std::size_t> at = utf8::offsets(text);
    const auto i = normalise(as_int(index), at.empty() ? text.size() : at.size() - 1);
    if (!i) raise("IndexError", "string index out of range");
    if (at.empty()) return make_str(std::string(1, text[*i]));
    return make_str(text.substr(at[*i], at[*i + 1] - at[*i]));
  }
  if (const auto* d = std::get_if<DictObject*>(&container)) {
    const auto key = dict_key(index);
    if (!key) raise("TypeError", fmt::format("unhashable type: '{}'", type_name(index)));
    const auto it = (*d)->index.find(*key);
    if (it == (*d)->index.end()) raise("KeyError", repr(index, 200));
    return (*d)->items[it->second].second;
  }
  if (const Range* r = as_range(container)) {
    if (!is_int(index)) {
      raise("TypeError", fmt::format("range indices must be integers or slices, not {}", type_name(index)));
    }
    const auto i = normalise(as_int(index), static_cast<std::size_t>(range_length(*r)));
    if (!i) raise("IndexError", "range object index out of range");
    return r->start + static_cast<std::int64_t>(*i) * r->step;
  }
  raise("TypeError", fmt::format("'{}' object is not subscriptable", type_name(container)));
}

void Interpreter::store_subscript(const Value& container, const Value& index, const Value& value) {
  if (const auto* l = std::get_if<ListObject*>(&container)) {
    if (!is_int(index)) {
      raise("TypeError", fmt::format("list indices must be integers or slices, not {}", type_name(index)));
    }
    const auto i = normalise(as_int(index), (*l)->items.size());
    if (!i) raise("IndexError", "list assignment index out of range");
    (*l)->items[*i] = value;
    return;
  }
  if (const auto* d = std::get_if<DictObject*>(&container)) {
    const auto key = dict_key(index);
    if (!key) raise("TypeError", fmt::format("unhashable type: '{}'", type_name(index)));
    const auto it = (*d)->index.find(*key);
    if (it != (*d)->index.end()) {
      (*d)->items[it->second].second = value;
      return;
    }
    grow((*d)->items.size() + 1, "dict");
    (*d)->index.emplace(*key, (*d)->items.size());
    (*d)->items.emplace_back(index, value);
    return;
  }
  raise("TypeError", fmt::format("'{}' object does not support item assignment", type_name(container)));
}

Value Interpreter::slice(const Value& container, const Expr& s) {
  std::optional<std::int64_t> bounds[3];
  for (int k = 0; k < 3; ++k) {
    if (!s.items[static_cast<std::size_t>(k)]) continue;
    const Value v = eval(*s.items[static_cast<std::size_t>(k)]);
    if (std::holds_alternative<NoneType>(v)) continue;
    if (!is_int(v)) raise("TypeError", "slice indices must be integers or None or have an __index__ method");
    bounds[k] = as_int(v);
  }
  frames_.back().line = s.line;
  const std::int64_t step = bounds[2].value_or(1);
  if (step == 0) raise("ValueError", "slice step cannot be zero");
  const auto pick = [&](std::size_t size) {
    // CPython's PySlice_AdjustIndices.
    const auto n = static_cast<std::int64_t>(size);
    const auto adjust = [&](std::optional<std::int64_t> v, std::int64_t dflt) {
      if (!v) return dflt;
      std::int64_t x = *v;
      if (x < 0) {
        x += n;
        if (x < 0) x = step < 0 ? -1 : 0;
      } else if (x >= n) {
        x = step < 0 ? n - 1 : n;
      }
      return x;
    };
    const std::int64_t start = adjust(bounds[0], step < 0 ? n - 1 : 0);
    const std::int64_t stop = adjust(bounds[1], step < 0 ? -1 : n);
    std::vector<std::size_t> out;
    for (std::int64_t i = start; step > 0 ? i < stop : i > stop; i += step) out.push_back(static_cast<std::size_t>(i));
    return out;
  };
  if (const auto* l = std::get_if<ListObject*>(&container)) {
    std::vector<Value> items;
    for (std::size_t i : pick((*l)->items.size())) items.push_back((*l)->items[i]);
    return make_list(std::move(items));
  }
  if (const auto* t = std::get_if<TupleObject*>(&container)) {
    std::vector<Value> items;
    for (std::size_t i : pick((*t)->items.size())) items.push_back((*t)->items[i]);
    return make_tuple(std::move(items));
  }
  if (const auto* str_value = std::get_if<StrRef>(&container)) {
    const std::string& text = **str_value;
    const std::vector<std::size_t> at = utf8::offsets(text);  // code points, as Python slices
    std::string out;
    if (at.empty()) {
      for (std::size_t i : pick(text.size())) out += text[i];
    } else {
      for (std::size_t i : pick(at.size() - 1)) out.append(text, at[i], at[i + 1] - at[i]);
    }
    return make_string(std::move(out));
  }
  raise("TypeError", fmt::format("'{}' object is not subscriptable", type_name(container)));
}

}  // namespace nesy::script
