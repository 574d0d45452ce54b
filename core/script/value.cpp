#include "script/value.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "script/ast.h"
#include "script/utf8.h"

namespace nesy::script {

namespace {

template <typename... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <typename... F>
Overloaded(F...) -> Overloaded<F...>;

void enter(int depth) {
  if (depth > kMaxValueDepth) throw ValueLimit{ValueLimit::Kind::Depth};
}

// The code point of the two- or three-byte sequence at s[i] when repr must escape it, as
// CPython's str.isprintable() decides: the C1 controls, U+00A0, U+00AD and surrogates. (Other
// non-printable code points beyond Latin-1 pass through: docs/script.md, differences.)
std::optional<char32_t> unprintable_at(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  if (b(0) == 0xC2 && i + 1 < s.size()) {
    const char32_t cp = 0x80 | (b(1) & 0x3F);
    if (cp <= 0xA0 || cp == 0xAD) return cp;
  }
  if (b(0) == 0xED && i + 2 < s.size() && b(1) >= 0xA0) {
    return static_cast<char32_t>(0xD000 | ((b(1) & 0x3F) << 6) | (b(2) & 0x3F));
  }
  return std::nullopt;
}

// Python's repr of a str: single quotes unless the text has a ' and no ", escapes for
// control characters; other UTF-8 passes through.
void quote(std::string& out, const std::string& s) {
  const bool dq = s.find('\'') != std::string::npos && s.find('"') == std::string::npos;
  const char q = dq ? '"' : '\'';
  out += q;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (const auto cp = unprintable_at(s, i)) {
      out += *cp <= 0xFF ? fmt::format("\\x{:02x}", static_cast<unsigned>(*cp))
                         : fmt::format("\\u{:04x}", static_cast<unsigned>(*cp));
      i += *cp <= 0xFF ? 1 : 2;
      continue;
    }
    switch (c) {
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\\':
        out += "\\\\";
        break;
      default:
        if (c == q) {
          out += '\\';
          out += c;
        } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) {
          out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
        } else {
          out += c;
        }
    }
  }
  out += q;
}

class Printer {
 public:
  explicit Printer(std::size_t limit) : limit_(limit) {}

  void value(const Value& v, bool top_str, int depth) {
    enter(depth);
    std::visit(Overloaded{
                   [&](NoneType) { add("None"); },
                   [&](bool b) { add(b ? "True" : "False"); },
                   [&](std::int64_t i) { add(fmt::format("{}", i)); },
                   [&](double d) { add(repr_float(d)); },
                   [&](const StrRef& s) {
                     if (top_str) {
                       add(*s);
                     } else {
                       std::string q;
                       quote(q, *s);
                       add(q);
                     }
                   },
                   [&](ListObject* l) { sequence(l, l->items, "[", "]", false, depth); },
                   [&](TupleObject* t) { sequence(t, t->items, "(", ")", t->items.size() == 1, depth); },
                   [&](DictObject* d) {
                     if (!open(d, "{...}")) return;
                     add("{");
                     for (std::size_t i = 0; i < d->items.size(); ++i) {
                       if (i > 0) add(", ");
                       value(d->items[i].first, false, depth + 1);
                       add(": ");
                       value(d->items[i].second, false, depth + 1);
                     }
                     add("}");
                     close();
                   },
                   [&](FunctionObject* f) { add(fmt::format("<function {}>", function_name(f))); },
                   [&](BuiltinObject* b) { add(fmt::format("<built-in function {}>", b->name)); },
                   [&](HandleObject* h) { add(h->repr); },
                   [&](MethodObject* m) {
                     add(fmt::format("<built-in method {} of {} object>", m->name, type_name(m->self)));
                   },
               },
               v);
  }

  std::string take() { return std::move(out_); }

 private:
  static std::string function_name(const FunctionObject* f) { return f->def != nullptr ? f->def->text : "?"; }

  void add(std::string_view s) {
    chars_ += utf8::code_points(s);  // the string budget counts characters, as len() does
    if (chars_ > limit_) throw ValueLimit{ValueLimit::Kind::Length};
    out_ += s;
  }
  // A container already being printed is shown as [...] / {...}, as CPython does.
  bool open(const void* p, std::string_view cycle) {
    for (const void* q : active_) {
      if (q == p) {
        add(cycle);
        return false;
      }
    }
    active_.push_back(p);
    return true;
  }
  void close() { active_.pop_back(); }

  void sequence(const void* p, const std::vector<Value>& items, std::string_view l, std::string_view r, bool one_tuple,
                int depth) {
    if (!open(p, std::string(l) + "..." + std::string(r))) return;
    add(l);
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (i > 0) add(", ");
      value(items[i], false, depth + 1);
    }
    if (one_tuple) add(",");
    add(r);
    close();
  }

  std::size_t limit_;
  std::size_t chars_ = 0;
  std::string out_;
  std::vector<const void*> active_;
};

}  // namespace

std::string repr_float(double d) {
  if (std::isnan(d)) return "nan";
  if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
  // fmt's shortest round-trip form is Python's repr except that Python keeps ".0" on
  // integral values and switches to exponents at 1e16 (fmt does too).
  std::string s = fmt::format("{}", d);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string type_name(const Value& v) {
  return std::visit(Overloaded{
                        [](NoneType) -> std::string { return "NoneType"; },
                        [](bool) -> std::string { return "bool"; },
                        [](std::int64_t) -> std::string { return "int"; },
                        [](double) -> std::string { return "float"; },
                        [](const StrRef&) -> std::string { return "str"; },
                        [](ListObject*) -> std::string { return "list"; },
                        [](TupleObject*) -> std::string { return "tuple"; },
                        [](DictObject*) -> std::string { return "dict"; },
                        [](FunctionObject*) -> std::string { return "function"; },
                        [](BuiltinObject*) -> std::string { return "builtin_function_or_method"; },
                        [](HandleObject* h) -> std::string { return h->type_name; },
                        [](MethodObject*) -> std::string { return "builtin_function_or_method"; },
                    },
                    v);
}

bool truthy(const Value& v) {
  return std::visit(Overloaded{
                        [](NoneType) { return false; },
                        [](bool b) { return b; },
                        [](std::int64_t i) { return i != 0; },
                        [](double d) { return d != 0.0; },
                        [](const StrRef& s) { return !s->empty(); },
                        [](ListObject* l) { return !l->items.empty(); },
                        [](TupleObject* t) { return !t->items.empty(); },
                        [](DictObject* d) { return !d->items.empty(); },
                        [](auto*) { return true; },
                    },
                    v);
}

bool is_number(const Value& v) {
  return std::holds_alternative<bool>(v) || std::holds_alternative<std::int64_t>(v) ||
         std::holds_alternative<double>(v);
}

double as_double(const Value& v) {
  if (const auto* b = std::get_if<bool>(&v)) return *b ? 1.0 : 0.0;
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return std::get<double>(v);
}

namespace {
constexpr std::size_t kMaxKeyLength = 1'000'000;

std::optional<std::string> key_at(const Value& v, int depth) {
  enter(depth);
  if (std::holds_alternative<NoneType>(v)) return "N";
  if (is_number(v)) {
    // Integral numbers share one key whatever their type: d[1] is d[1.0] is d[True].
    if (!std::holds_alternative<double>(v)) {
      const std::int64_t i = std::holds_alternative<bool>(v) ? (std::get<bool>(v) ? 1 : 0) : std::get<std::int64_t>(v);
      return fmt::format("i{}", i);
    }
    const double d = std::get<double>(v);
    if (std::isfinite(d) && d == std::trunc(d) && std::fabs(d) < 9.2e18) {
      return fmt::format("i{}", static_cast<std::int64_t>(d));
    }
    return "f" + repr_float(d);
  }
  if (const auto* s = std::get_if<StrRef>(&v)) return "s" + **s;
  if (const auto* t = std::get_if<TupleObject*>(&v)) {
    std::string k = "t(";
    for (const Value& item : (*t)->items) {
      const auto ik = key_at(item, depth + 1);
      if (!ik) return std::nullopt;
      k += fmt::format("{}:{}", ik->size(), *ik);
      if (k.size() > kMaxKeyLength) throw ValueLimit{ValueLimit::Kind::Length};
    }
    return k + ")";
  }
  if (std::holds_alternative<ListObject*>(v) || std::holds_alternative<DictObject*>(v)) return std::nullopt;
  // Functions and handles hash by identity.
  return std::visit([](const auto& x) -> std::string { return fmt::format("o{}", fmt::ptr(&x)); }, v);
}
}  // namespace

std::optional<std::string> dict_key(const Value& v) {
  if (const auto* h = std::get_if<HandleObject*>(&v)) return fmt::format("o{}", fmt::ptr(*h));
  if (const auto* f = std::get_if<FunctionObject*>(&v)) return fmt::format("o{}", fmt::ptr(*f));
  if (const auto* b = std::get_if<BuiltinObject*>(&v)) return fmt::format("o{}", fmt::ptr(*b));
  if (const auto* m = std::get_if<MethodObject*>(&v)) return fmt::format("o{}", fmt::ptr(*m));
  return key_at(v, 0);
}

std::string repr(const Value& v, std::size_t max_length) {
  Printer p(max_length);
  p.value(v, false, 0);
  return p.take();
}

std::string str(const Value& v, std::size_t max_length) {
  Printer p(max_length);
  p.value(v, true, 0);
  return p.take();
}

bool equal(const Value& a, const Value& b, int depth, std::int64_t* work) {
  enter(depth);
  if (work != nullptr && --*work < 0) throw ValueLimit{ValueLimit::Kind::Work};
  if (is_number(a) && is_number(b)) {
    if (!std::holds_alternative<double>(a) && !std::holds_alternative<double>(b)) {
      const auto ai = std::holds_alternative<bool>(a) ? std::int64_t{std::get<bool>(a)} : std::get<std::int64_t>(a);
      const auto bi = std::holds_alternative<bool>(b) ? std::int64_t{std::get<bool>(b)} : std::get<std::int64_t>(b);
      return ai == bi;
    }
    return as_double(a) == as_double(b);
  }
  if (a.index() != b.index()) return false;
  if (std::holds_alternative<NoneType>(a)) return true;
  if (const auto* s = std::get_if<StrRef>(&a)) return **s == *std::get<StrRef>(b);
  const auto items_equal = [depth, work](const std::vector<Value>& x, const std::vector<Value>& y) {
    if (x.size() != y.size()) return false;
    if (work != nullptr && (*work -= static_cast<std::int64_t>(x.size())) < 0) throw ValueLimit{ValueLimit::Kind::Work};
    for (std::size_t i = 0; i < x.size(); ++i) {
      // Identity first, as CPython does: a list inside itself equals itself.
      if (x[i] == y[i]) continue;
      if (!equal(x[i], y[i], depth + 1, work)) return false;
    }
    return true;
  };
  if (const auto* l = std::get_if<ListObject*>(&a)) {
    return *l == std::get<ListObject*>(b) || items_equal((*l)->items, std::get<ListObject*>(b)->items);
  }
  if (const auto* t = std::get_if<TupleObject*>(&a)) {
    return *t == std::get<TupleObject*>(b) || items_equal((*t)->items, std::get<TupleObject*>(b)->items);
  }
  if (const auto* d = std::get_if<DictObject*>(&a)) {
    const DictObject* x = *d;
    const DictObject* y = std::get<DictObject*>(b);
    if (x == y) return true;
    if (x->items.size() != y->items.size()) return false;
    for (const auto& [key, idx] : x->index) {
      const auto it = y->index.find(key);
      if (it == y->index.end()) return false;
      if (!equal(x->items[idx].second, y->items[it->second].second, depth + 1, work)) return false;
    }
    return true;
  }
  return a == b;  // identity for functions, handles, methods
}

}  // namespace nesy::script
