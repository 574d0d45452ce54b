// Python's operators on values, no AST: ==, <, in, arithmetic, sequence + and *, in-place list += and *=.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "script/interpreter.h"
#include "script/interpreter_internal.h"
#include "script/range.h"
#include "script/utf8.h"

namespace nesy::script {

namespace {

using detail::as_int;
using detail::is_int;
using detail::kWorkPerStep;

// Python's floor division and modulo on 64-bit ints (the sign follows the divisor).
std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
  return q;
}
std::int64_t floor_mod(std::int64_t a, std::int64_t b) {
  std::int64_t r = a % b;
  if (r != 0 && ((r < 0) != (b < 0))) r += b;
  return r;
}

}  // namespace

bool Interpreter::equals(const Value& a, const Value& b) {
  const std::int64_t allowance =
      std::max<std::int64_t>(0, budgets_.max_steps - steps_) * static_cast<std::int64_t>(kWorkPerStep);
  std::int64_t work = allowance;
  try {
    const bool same = equal(a, b, 0, &work);
    charge(static_cast<std::size_t>(allowance - work));
    return same;
  } catch (const ValueLimit& limit) {
    if (limit.kind != ValueLimit::Kind::Work) throw;
    raise("RuntimeError", fmt::format("step budget exceeded ({} steps) in comparison", budgets_.max_steps));
  }
}

bool Interpreter::less(const Value& a, const Value& b, std::string_view op) {
  if (is_number(a) && is_number(b)) {
    if (is_int(a) && is_int(b)) return as_int(a) < as_int(b);
    return as_double(a) < as_double(b);
  }
  if (std::holds_alternative<StrRef>(a) && std::holds_alternative<StrRef>(b)) {
    return *std::get<StrRef>(a) < *std::get<StrRef>(b);
  }
  const auto seq = [&](const std::vector<Value>& x, const std::vector<Value>& y) {
    charge(std::min(x.size(), y.size()));
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
      if (!equals(x[i], y[i])) return less(x[i], y[i], op);
    }
    return x.size() < y.size();
  };
  if (std::holds_alternative<ListObject*>(a) && std::holds_alternative<ListObject*>(b)) {
    return seq(std::get<ListObject*>(a)->items, std::get<ListObject*>(b)->items);
  }
  if (std::holds_alternative<TupleObject*>(a) && std::holds_alternative<TupleObject*>(b)) {
    return seq(std::get<TupleObject*>(a)->items, std::get<TupleObject*>(b)->items);
  }
  // The operands are named in the order the program wrote them.
  const bool swapped = op == ">" || op == "<=";
  raise("TypeError", fmt::format("'{}' not supported between instances of '{}' and '{}'", op,
                                 type_name(swapped ? b : a), type_name(swapped ? a : b)));
}

bool Interpreter::contains(const Value& container, const Value& item) {
  if (const auto* s = std::get_if<StrRef>(&container)) {
    const auto* needle = std::get_if<StrRef>(&item);
    if (needle == nullptr) {
      raise("TypeError", fmt::format("'in <string>' requires string as left operand, not {}", type_name(item)));
    }
    charge((*s)->size());
    return (*s)->find(**needle) != std::string::npos;
  }
  if (const auto* d = std::get_if<DictObject*>(&container)) {
    const auto key = dict_key(item);
    if (!key) raise("TypeError", fmt::format("unhashable type: '{}'", type_name(item)));
    return (*d)->index.count(*key) != 0;
  }
  if (const Range* r = as_range(container)) {
    if (!is_int(item)) return false;
    const std::int64_t v = as_int(item);
    const std::int64_t n = range_length(*r);
    if (n == 0) return false;
    std::int64_t offset = 0;
    if (__builtin_sub_overflow(v, r->start, &offset)) return false;  // too far from the range to be in it
    return offset % r->step == 0 && offset / r->step >= 0 && offset / r->step < n;
  }
  const std::vector<Value>* items = nullptr;
  if (const auto* l = std::get_if<ListObject*>(&container)) items = &(*l)->items;
  if (const auto* t = std::get_if<TupleObject*>(&container)) items = &(*t)->items;
  if (items == nullptr) raise("TypeError", fmt::format("argument of type '{}' is not iterable", type_name(container)));
  charge(items->size());
  for (const Value& v : *items) {
    if (equals(v, item)) return true;
  }
  return false;
}

Value Interpreter::unary(std::string_view op, const Value& v) {
  if (op == "not") return !truthy(v);
  if (is_int(v)) {
    const std::int64_t i = as_int(v);
    if (op == "+") return i;
    if (i == std::numeric_limits<std::int64_t>::min()) {
      raise("OverflowError", "integer overflow: the result does not fit in 64 bits");
    }
    return -i;
  }
  if (const auto* d = std::get_if<double>(&v)) return op == "-" ? -*d : *d;
  raise("TypeError", fmt::format("bad operand type for unary {}: '{}'", op, type_name(v)));
}

// `xs += ys` and `xs *= n` change a list in place (so every alias sees it), as in Python;
// everything else is the binary operator.
Value Interpreter::augmented(std::string_view op, const Value& target, const Value& rhs) {
  auto* const* list = std::get_if<ListObject*>(&target);
  if (list == nullptr || (op != "+" && op != "*")) return binary(op, target, rhs);
  ListObject* l = *list;
  if (op == "+") {
    const std::vector<Value> items = iterate(rhs);  // any iterable, like list.extend
    check_collection(l->items.size() + items.size(), "list");
    l->items.insert(l->items.end(), items.begin(), items.end());
    return l;
  }
  const Value repeated = binary(op, target, rhs);  // checks the count and the budget
  l->items = std::get<ListObject*>(repeated)->items;
  return l;
}

Value Interpreter::binary(std::string_view op, const Value& a, const Value& b) {
  const auto overflow = [&]() -> Value {
    raise("OverflowError", "integer overflow: the result does not fit in 64 bits");
  };
  if (is_number(a) && is_number(b)) {
    if (is_int(a) && is_int(b)) {
      const std::int64_t x = as_int(a);
      const std::int64_t y = as_int(b);
      std::int64_t r = 0;
      if (op == "+") return __builtin_add_overflow(x, y, &r) ? overflow() : Value{r};
      if (op == "-") return __builtin_sub_overflow(x, y, &r) ? overflow() : Value{r};
      if (op == "*") return __builtin_mul_overflow(x, y, &r) ? overflow() : Value{r};
      if (op == "/") {
        if (y == 0) raise("ZeroDivisionError", "division by zero");
        return static_cast<double>(x) / static_cast<double>(y);
      }
      if (op == "//" || op == "%") {
        if (y == 0) raise("ZeroDivisionError", "integer division or modulo by zero");
        if (x == std::numeric_limits<std::int64_t>::min() && y == -1) {
          return op == "%" ? Value{std::int64_t{0}} : overflow();
        }
        return op == "//" ? floor_div(x, y) : floor_mod(x, y);
      }
      if (op == "**") {
        if (y < 0) {
          if (x == 0) raise("ZeroDivisionError", "0.0 cannot be raised to a negative power");
          return std::pow(static_cast<double>(x), static_cast<double>(y));
        }
        std::int64_t result = 1;
        std::int64_t base = x;
        std::int64_t e = y;
        while (e > 0) {
          if ((e & 1) != 0 && __builtin_mul_overflow(result, base, &result)) return overflow();
          e >>= 1;
          if (e > 0 && __builtin_mul_overflow(base, base, &base)) return overflow();
        }
        return result;
      }
    }
    const double x = as_double(a);
    const double y = as_double(b);
    if (op == "+") return x + y;
    if (op == "-") return x - y;
    if (op == "*") return x * y;
    if (op == "/") {
      if (y == 0) raise("ZeroDivisionError", "float division by zero");
      return x / y;
    }
    if (op == "//") {
      if (y == 0) raise("ZeroDivisionError", "float floor division by zero");
      return std::floor(x / y);
    }
    if (op == "%") {
      if (y == 0) raise("ZeroDivisionError", "float modulo by zero");
      double r = std::fmod(x, y);
      if (r != 0 && ((r < 0) != (y < 0))) r += y;
      return r;
    }
    if (op == "**") {
      if (x == 0 && y < 0) raise("ZeroDivisionError", "0.0 cannot be raised to a negative power");
      if (x < 0 && y != std::trunc(y)) {
        raise("ValueError", "a negative number cannot be raised to a fractional power in robot programs");
      }
      const double r = std::pow(x, y);
      if (std::isinf(r) && std::isfinite(x) && std::isfinite(y)) {
        raise("OverflowError", "(34, 'Numerical result out of range')");
      }
      return r;
    }
  }
  // Sequences: concatenation and repetition.
  if (op == "+") {
    if (std::holds_alternative<StrRef>(a) && std::holds_alternative<StrRef>(b)) {
      const std::size_t n = utf8::code_points(*std::get<StrRef>(a)) + utf8::code_points(*std::get<StrRef>(b));
      if (n > budgets_.max_string) {
        raise("RuntimeError", fmt::format("string length budget exceeded: a string of {} characters (limit {})", n,
                                          budgets_.max_string));
      }
      return make_string(*std::get<StrRef>(a) + *std::get<StrRef>(b));
    }
    if (std::holds_alternative<ListObject*>(a) && std::holds_alternative<ListObject*>(b)) {
      const auto& x = std::get<ListObject*>(a)->items;
      const auto& y = std::get<ListObject*>(b)->items;
      check_collection(x.size() + y.size(), "list");
      std::vector<Value> items(x);
      items.insert(items.end(), y.begin(), y.end());
      return make_list(std::move(items));
    }
    if (std::holds_alternative<TupleObject*>(a) && std::holds_alternative<TupleObject*>(b)) {
      const auto& x = std::get<TupleObject*>(a)->items;
      const auto& y = std::get<TupleObject*>(b)->items;
      check_collection(x.size() + y.size(), "tuple");
      std::vector<Value> items(x);
      items.insert(items.end(), y.begin(), y.end());
      return make_tuple(std::move(items));
    }
    if (std::holds_alternative<StrRef>(a) || std::holds_alternative<ListObject*>(a) ||
        std::holds_alternative<TupleObject*>(a)) {
      raise("TypeError",
            fmt::format("can only concatenate {} (not \"{}\") to {}", type_name(a), type_name(b), type_name(a)));
    }
  }
  if (op == "*") {
    const bool a_seq = std::holds_alternative<StrRef>(a) || std::holds_alternative<ListObject*>(a) ||
                       std::holds_alternative<TupleObject*>(a);
    const bool b_seq = std::holds_alternative<StrRef>(b) || std::holds_alternative<ListObject*>(b) ||
                       std::holds_alternative<TupleObject*>(b);
    if (a_seq || b_seq) {
      const Value& seq = a_seq ? a : b;
      const Value& count = a_seq ? b : a;
      if (!is_int(count)) {
        raise("TypeError", fmt::format("can't multiply sequence by non-int of type '{}'", type_name(count)));
      }
      std::int64_t n = std::max<std::int64_t>(0, as_int(count));
      if (const auto* s = std::get_if<StrRef>(&seq)) {
        const auto len = static_cast<std::int64_t>(utf8::code_points(**s));  // the budget counts characters
        if (len == 0) n = 0;  // '' * 10**18 is '' — without looping 10**18 times
        if (len > 0 && n > static_cast<std::int64_t>(budgets_.max_string) / len) {
          raise("RuntimeError", fmt::format("string length budget exceeded: a string of {} characters (limit {})",
                                            static_cast<double>(len) * static_cast<double>(n), budgets_.max_string));
        }
        std::string out;
        out.reserve((*s)->size() * static_cast<std::size_t>(n));
        for (std::int64_t i = 0; i < n; ++i) out += **s;
        return make_string(std::move(out));
      }
      const std::vector<Value>& items = std::holds_alternative<ListObject*>(seq) ? std::get<ListObject*>(seq)->items
                                                                                 : std::get<TupleObject*>(seq)->items;
      const char* what = std::holds_alternative<ListObject*>(seq) ? "list" : "tuple";
      const auto len = static_cast<std::int64_t>(items.size());
      if (len == 0) n = 0;
      if (len > 0 && n > static_cast<std::int64_t>(budgets_.max_collection) / len) {
        raise("RuntimeError",
              fmt::format("collection size budget exceeded: a {} of {} items (limit {})", what,
                          static_cast<std::uint64_t>(len) * static_cast<std::uint64_t>(n), budgets_.max_collection));
      }
      std::vector<Value> out;
      out.reserve(static_cast<std::size_t>(len * n));
      for (std::int64_t i = 0; i < n; ++i) out.insert(out.end(), items.begin(), items.end());
      return std::holds_alternative<ListObject*>(seq) ? make_list(std::move(out)) : make_tuple(std::move(out));
    }
  }
  if (op == "%" && std::holds_alternative<StrRef>(a)) {
    raise("TypeError", "'%' string formatting is not supported in robot programs; use an f-string");
  }
  raise("TypeError", fmt::format("unsupported operand type(s) for {}: '{}' and '{}'", op, type_name(a), type_name(b)));
}

}  // namespace nesy::script
