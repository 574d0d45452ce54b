// The Stmt half of the tree walk: blocks, assignment and unpacking, if/while/for, and Python's iteration.

#include <fmt/format.h>

#include <limits>

#include "script/interpreter.h"
#include "script/range.h"
#include "script/utf8.h"

namespace nesy::script {

namespace {
using ast::Expr;
using ast::ExprKind;
using ast::Stmt;
using ast::StmtKind;
}  // namespace

Interpreter::Flow Interpreter::exec_block(const ast::Block& block) {
  for (const auto& s : block) {
    const Flow f = exec(*s);
    if (f != Flow::Normal) return f;
  }
  return Flow::Normal;
}

Interpreter::Flow Interpreter::exec(const Stmt& s) {
  frames_.back().line = s.line;
  tick();
  try {
    return exec_inner(s);
  } catch (const ValueLimit& limit) {
    // equal()/dict_key() on a value nested deeper than the budget allows.
    if (limit.kind == ValueLimit::Kind::Depth) raise("RuntimeError", "recursion depth budget exceeded in comparison");
    raise("RuntimeError", "string length budget exceeded");
  }
}

Interpreter::Flow Interpreter::exec_inner(const Stmt& s) {
  switch (s.kind) {
    case StmtKind::Expr:
      (void)eval(*s.value);
      return Flow::Normal;
    case StmtKind::Assign: {
      const Value v = eval(*s.value);
      for (const auto& t : s.targets) assign(*t, v);
      return Flow::Normal;
    }
    case StmtKind::AugAssign: {
      const Expr& t = *s.targets[0];
      if (t.kind == ExprKind::Name) {
        const Value current = eval(t);
        const Value rhs = eval(*s.value);
        frames_.back().line = s.line;
        store_name(t.text, augmented(s.text, current, rhs));
      } else {
        // `pose[2] += 0.08`: the container and the index are evaluated once.
        const Value container = eval(*t.items[0]);
        if (t.items[1]->kind == ExprKind::Slice)
          raise("TypeError", "augmented assignment to a slice is not supported in robot programs");
        const Value index = eval(*t.items[1]);
        const Value current = subscript(container, index);
        const Value rhs = eval(*s.value);
        frames_.back().line = s.line;
        store_subscript(container, index, augmented(s.text, current, rhs));
      }
      return Flow::Normal;
    }
    case StmtKind::If:
      if (truthy(eval(*s.test))) return exec_block(s.body);
      return exec_block(s.orelse);
    case StmtKind::While:
      while (true) {
        frames_.back().line = s.line;
        if (!truthy(eval(*s.test))) break;
        const Flow f = exec_block(s.body);
        if (f == Flow::Break) break;
        if (f == Flow::Return) return f;
        tick();
      }
      return Flow::Normal;
    case StmtKind::For: {
      Flow flow = Flow::Normal;
      exec_for(s, flow);
      return flow;
    }
    case StmtKind::Def: {
      FunctionObject* f = heap_.make<FunctionObject>();
      f->def = &s;
      store_name(s.text, f);
      return Flow::Normal;
    }
    case StmtKind::Return:
      return_value_ = s.value ? eval(*s.value) : Value{NoneType{}};
      return Flow::Return;
    case StmtKind::Pass:
      return Flow::Normal;
    case StmtKind::Break:
      return Flow::Break;
    case StmtKind::Continue:
      return Flow::Continue;
  }
  return Flow::Normal;
}

void Interpreter::exec_for(const Stmt& s, Flow& flow) {
  const Value iterable = eval(*s.value);
  const auto body = [&](const Value& item) {
    frames_.back().line = s.line;
    tick();
    assign(*s.targets[0], item);
    const Flow f = exec_block(s.body);
    if (f == Flow::Return) flow = Flow::Return;
    return f == Flow::Normal || f == Flow::Continue;
  };
  // A range is walked lazily (range(10**9) costs steps, not memory); a list by index, so
  // appending inside the loop extends it, as in Python.
  if (const Range* r = as_range(iterable)) {
    for (std::int64_t i = r->start; r->step > 0 ? i < r->stop : i > r->stop; i += r->step) {
      if (!body(i)) return;
      if (r->step > 0 ? i > std::numeric_limits<std::int64_t>::max() - r->step
                      : i < std::numeric_limits<std::int64_t>::min() - r->step)
        return;
    }
    return;
  }
  if (const auto* l = std::get_if<ListObject*>(&iterable)) {
    for (std::size_t i = 0; i < (*l)->items.size(); ++i) {
      if (!body((*l)->items[i])) return;
    }
    return;
  }
  if (const auto* d = std::get_if<DictObject*>(&iterable)) {
    const std::size_t size = (*d)->items.size();
    for (std::size_t i = 0; i < size; ++i) {
      if ((*d)->items.size() != size) raise("RuntimeError", "dictionary changed size during iteration");
      if (!body((*d)->items[i].first)) return;
    }
    if ((*d)->items.size() != size) raise("RuntimeError", "dictionary changed size during iteration");
    return;
  }
  for (const Value& item : iterate(iterable)) {
    if (!body(item)) return;
  }
}

std::vector<Value> Interpreter::iterate(const Value& v) {
  if (const Range* r = as_range(v)) {
    const std::int64_t n = range_length(*r);
    check_collection(static_cast<std::size_t>(n), "range");
    std::vector<Value> out;
    out.reserve(static_cast<std::size_t>(n));
    for (std::int64_t k = 0; k < n; ++k) out.emplace_back(r->start + k * r->step);
    return out;
  }
  if (const auto* l = std::get_if<ListObject*>(&v)) {
    charge((*l)->items.size());
    return (*l)->items;
  }
  if (const auto* t = std::get_if<TupleObject*>(&v)) {
    charge((*t)->items.size());
    return (*t)->items;
  }
  if (const auto* d = std::get_if<DictObject*>(&v)) {
    std::vector<Value> keys;
    for (const auto& [key, value] : (*d)->items) keys.push_back(key);
    charge(keys.size());
    return keys;
  }
  if (const auto* s = std::get_if<StrRef>(&v)) {
    std::vector<Value> chars;
    const std::string& text = **s;
    check_collection(utf8::code_points(text), "str");
    for (std::size_t i = 0; i < text.size();) {
      // One code point per item (UTF-8 continuation bytes stay with their lead byte).
      std::size_t j = i + 1;
      while (j < text.size() && (static_cast<unsigned char>(text[j]) & 0xC0) == 0x80) ++j;
      chars.push_back(make_str(text.substr(i, j - i)));
      i = j;
    }
    return chars;
  }
  raise("TypeError", fmt::format("'{}' object is not iterable", type_name(v)));
}

void Interpreter::assign(const Expr& target, const Value& value) {
  switch (target.kind) {
    case ExprKind::Name:
      store_name(target.text, value);
      return;
    case ExprKind::Subscript: {
      const Value container = eval(*target.items[0]);
      if (target.items[1]->kind == ExprKind::Slice)
        raise("TypeError", "slice assignment is not supported in robot programs");
      const Value index = eval(*target.items[1]);
      store_subscript(container, index, value);
      return;
    }
    case ExprKind::Tuple:
    case ExprKind::List: {
      if (!std::holds_alternative<ListObject*>(value) && !std::holds_alternative<TupleObject*>(value) &&
          !std::holds_alternative<StrRef>(value) && !std::holds_alternative<DictObject*>(value) && !as_range(value)) {
        raise("TypeError", fmt::format("cannot unpack non-iterable {} object", type_name(value)));
      }
      const std::vector<Value> items = iterate(value);
      const std::size_t n = target.items.size();
      if (items.size() > n) raise("ValueError", fmt::format("too many values to unpack (expected {})", n));
      if (items.size() < n) {
        raise("ValueError", fmt::format("not enough values to unpack (expected {}, got {})", n, items.size()));
      }
      for (std::size_t i = 0; i < n; ++i) assign(*target.items[i], items[i]);
      return;
    }
    default:
      raise("SyntaxError", "cannot assign to expression");
  }
}

void Interpreter::store_name(const std::string& name, const Value& value) {
  Frame& f = frames_.back();
  if (f.locals != nullptr) {
    (*f.locals)[name] = value;
  } else {
    globals_[name] = value;
  }
}

}  // namespace nesy::script
