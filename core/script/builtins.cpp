// The builtins of the subset (README "Layout"): print, len, range, abs, min, max, round. Their
// argument errors follow CPython's wording (script/arity.h), their results CPython's rules
// (round half to even, min/max over one iterable or several arguments).

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "script/interpreter.h"
#include "script/interpreter_internal.h"
#include "script/range.h"
#include "script/utf8.h"

namespace nesy::script {

namespace {

using Style = Signature::Style;
using detail::as_int;
using detail::is_int;

Value builtin_print(Interpreter& in, CallArgs& args) {
  std::string sep = " ";
  std::string end = "\n";
  for (const auto& [name, value] : args.keywords) {
    std::string& target = name == "sep" ? sep : end;
    if (std::holds_alternative<NoneType>(value)) continue;
    const auto* s = std::get_if<StrRef>(&value);
    if (s == nullptr) in.raise("TypeError", fmt::format("{} must be None or a string, not {}", name, type_name(value)));
    target = **s;
  }
  std::string line;
  // Each piece goes to stdout on its own, as CPython writes it: a lone surrogate from a
  // "\ud800" escape cannot be encoded, and what came before it is still printed.
  const auto add = [&](const std::string& piece) {
    if (const auto s = utf8::find_surrogate(piece)) {
      in.write_output(line);
      in.raise("UnicodeEncodeError",
               fmt::format("'utf-8' codec can't encode character '\\u{:04x}' in position {}: surrogates not allowed",
                           static_cast<unsigned>(s->cp), s->index));
    }
    line += piece;
  };
  for (std::size_t i = 0; i < args.positional.size(); ++i) {
    if (i > 0) add(sep);
    try {
      add(str(args.positional[i], in.budgets().max_output));
    } catch (const ValueLimit&) {
      in.raise("RuntimeError", fmt::format("output budget exceeded ({} characters printed)", in.budgets().max_output));
    }
    if (line.size() > in.budgets().max_output && utf8::code_points(line) > in.budgets().max_output) break;
  }
  add(end);
  in.write_output(line);
  return NoneType{};
}

Value builtin_len(Interpreter& in, CallArgs& args) {
  const Value& v = args.positional[0];
  if (const auto* s = std::get_if<StrRef>(&v)) {
    std::int64_t n = 0;  // code points, as Python counts
    for (const char c : **s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
    return n;
  }
  if (const auto* l = std::get_if<ListObject*>(&v)) return static_cast<std::int64_t>((*l)->items.size());
  if (const auto* t = std::get_if<TupleObject*>(&v)) return static_cast<std::int64_t>((*t)->items.size());
  if (const auto* d = std::get_if<DictObject*>(&v)) return static_cast<std::int64_t>((*d)->items.size());
  if (const Range* r = as_range(v)) return range_length(*r);
  in.raise("TypeError", fmt::format("object of type '{}' has no len()", type_name(v)));
}

Value builtin_range(Interpreter& in, CallArgs& args) {
  std::int64_t bounds[3] = {0, 0, 1};
  for (std::size_t i = 0; i < args.positional.size(); ++i) {
    const Value& v = args.positional[i];
    if (!is_int(v)) {
      in.raise("TypeError", fmt::format("'{}' object cannot be interpreted as an integer", type_name(v)));
    }
  }
  if (args.positional.size() == 1) {
    bounds[1] = as_int(args.positional[0]);
  } else {
    bounds[0] = as_int(args.positional[0]);
    bounds[1] = as_int(args.positional[1]);
    if (args.positional.size() == 3) bounds[2] = as_int(args.positional[2]);
  }
  if (bounds[2] == 0) in.raise("ValueError", "range() arg 3 must not be zero");
  return make_range(in, Range{bounds[0], bounds[1], bounds[2]});
}

Value builtin_abs(Interpreter& in, CallArgs& args) {
  const Value& v = args.positional[0];
  if (is_int(v)) {
    const std::int64_t i = as_int(v);
    if (i == std::numeric_limits<std::int64_t>::min()) {
      in.raise("OverflowError", "integer overflow: the result does not fit in 64 bits");
    }
    return i < 0 ? -i : i;
  }
  if (const auto* d = std::get_if<double>(&v)) return std::fabs(*d);
  in.raise("TypeError", fmt::format("bad operand type for abs(): '{}'", type_name(v)));
}

Value min_max(Interpreter& in, CallArgs& args, bool want_max) {
  const char* name = want_max ? "max" : "min";
  std::vector<Value> items = args.positional.size() == 1 ? in.iterate(args.positional[0]) : args.positional;
  if (items.empty()) in.raise("ValueError", fmt::format("{}() arg is an empty sequence", name));
  Value best = items[0];
  for (std::size_t i = 1; i < items.size(); ++i) {
    // Python keeps the first of equal items: replace only on strict improvement.
    if (want_max ? in.less(best, items[i], "<") : in.less(items[i], best, "<")) best = items[i];
  }
  return best;
}

// Python's round: half to even, correctly rounded through the decimal text (as CPython
// does it), so round(2.675, 2) is 2.67 like in Python.
Value builtin_round(Interpreter& in, CallArgs& args) {
  const Value& x = args.positional[0];
  const bool has_digits = args.positional.size() == 2 && !std::holds_alternative<NoneType>(args.positional[1]);
  if (has_digits && !is_int(args.positional[1])) {
    in.raise("TypeError",
             fmt::format("'{}' object cannot be interpreted as an integer", type_name(args.positional[1])));
  }
  if (is_int(x)) return as_int(x);  // ndigits >= 0 leaves an int unchanged; < 0 is rare in robot code
  const auto* d = std::get_if<double>(&x);
  if (d == nullptr) in.raise("TypeError", fmt::format("type {} doesn't define __round__ method", type_name(x)));
  if (!has_digits) {
    if (!std::isfinite(*d)) {
      in.raise(std::isnan(*d) ? "ValueError" : "OverflowError",
               std::isnan(*d) ? "cannot convert float NaN to integer" : "cannot convert float infinity to integer");
    }
    const double r = std::nearbyint(*d);  // the default rounding mode is to nearest, ties to even
    if (std::fabs(r) >= 9.2e18) in.raise("OverflowError", "integer overflow: the result does not fit in 64 bits");
    return static_cast<std::int64_t>(r);
  }
  const std::int64_t digits = as_int(args.positional[1]);
  if (!std::isfinite(*d) || digits > 300) return *d;
  if (digits < -400) return 0.0 * *d;  // every finite float rounds to (signed) zero
  if (digits < 0) {
    const double scale = std::pow(10.0, static_cast<double>(-digits));
    return std::nearbyint(*d / scale) * scale;
  }
  const std::string text = fmt::format("{:.{}f}", *d, digits);
  return std::strtod(text.c_str(), nullptr);
}

Signature exactly_one() {
  Signature s;
  s.style = Style::Exactly;
  s.min = s.max = 1;
  return s;
}

Signature expected(int min, int max) {
  Signature s;
  s.style = Style::Expected;
  s.min = min;
  s.max = max;
  return s;
}

}  // namespace

void install_builtins(Interpreter& interp, std::unordered_map<std::string, Value>& into) {
  Signature print_sig;
  print_sig.style = Style::Any;
  print_sig.keywords = {"sep", "end"};
  into["print"] = interp.make_builtin("print", print_sig, builtin_print);
  into["len"] = interp.make_builtin("len", exactly_one(), builtin_len);
  into["abs"] = interp.make_builtin("abs", exactly_one(), builtin_abs);
  into["range"] = interp.make_builtin("range", expected(1, 3), builtin_range);
  into["min"] =
      interp.make_builtin("min", expected(1, -1), [](Interpreter& i, CallArgs& a) { return min_max(i, a, false); });
  into["max"] =
      interp.make_builtin("max", expected(1, -1), [](Interpreter& i, CallArgs& a) { return min_max(i, a, true); });
  Signature round_sig;
  round_sig.style = Style::AtMost;
  round_sig.min = 1;
  round_sig.max = 2;
  round_sig.params = {"number", "ndigits"};
  into["round"] = interp.make_builtin("round", round_sig, builtin_round);
}

}  // namespace nesy::script
