#include "script/interpreter.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>

#include "pddl/did_you_mean.h"
#include "script/arity.h"
#include "script/range.h"

namespace nesy::script {

namespace {

using ast::Expr;
using ast::ExprKind;
using ast::Stmt;
using ast::StmtKind;

// The wall clock is read every this many steps: cheap, and a step is short.
constexpr std::int64_t kClockInterval = 256;
// O(n) work inside one operation (copying, comparing, repeating) costs n / kWorkPerStep steps.
constexpr std::size_t kWorkPerStep = 64;

std::int64_t as_int(const Value& v) {
  if (const auto* b = std::get_if<bool>(&v)) return *b ? 1 : 0;
  return std::get<std::int64_t>(v);
}
bool is_int(const Value& v) {
  return std::holds_alternative<std::int64_t>(v) || std::holds_alternative<bool>(v);
}

// Names a def assigns: its locals, by Python's rule (assignment anywhere in the body).
void collect_targets(const Expr& target, std::unordered_set<std::string>& out) {
  if (target.kind == ExprKind::Name) out.insert(target.text);
  if (target.kind == ExprKind::Tuple || target.kind == ExprKind::List) {
    for (const auto& item : target.items) collect_targets(*item, out);
  }
}
void collect_locals(const ast::Block& block, std::unordered_set<std::string>& out) {
  for (const auto& s : block) {
    switch (s->kind) {
      case StmtKind::Assign:
      case StmtKind::AugAssign:
      case StmtKind::For:
        for (const auto& t : s->targets) collect_targets(*t, out);
        break;
      case StmtKind::Def:
        out.insert(s->text);
        continue;  // a nested def's body has its own scope
      default:
        break;
    }
    collect_locals(s->body, out);
    collect_locals(s->orelse, out);
  }
}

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

Interpreter::Interpreter(Budgets budgets) : budgets_(budgets) {
  frames_.push_back(Frame{"<module>", 0, nullptr, nullptr});
  install_builtins(*this, builtins_);
}

void Interpreter::define(const std::string& name, Value value) {
  globals_[name] = std::move(value);
}

const Value* Interpreter::global(const std::string& name) const {
  const auto it = globals_.find(name);
  return it == globals_.end() ? nullptr : &it->second;
}

const Value* Interpreter::builtin(const std::string& name) const {
  const auto it = builtins_.find(name);
  return it == builtins_.end() ? nullptr : &it->second;
}

std::vector<std::string> Interpreter::global_names() const {
  std::vector<std::string> names;
  for (const auto& [name, value] : globals_) names.push_back(name);
  std::sort(names.begin(), names.end());
  return names;
}

void Interpreter::run(const ast::Module& module) {
  deadline_ = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                     std::chrono::duration<double>(budgets_.max_seconds));
  try {
    exec_block(module.body);
  } catch (const std::bad_alloc&) {
    raise("RuntimeError", "memory budget exceeded (the host ran out of memory)");
  }
}

// --- budgets and errors ---

void Interpreter::raise(const std::string& type, const std::string& message) {
  std::vector<TraceFrame> trace;
  trace.reserve(frames_.size());
  for (const Frame& f : frames_) trace.push_back(TraceFrame{f.function, f.line});
  throw ScriptError(type, message, frames_.back().line, std::move(trace));
}

void Interpreter::tick() {
  ++steps_;
  if (steps_ > budgets_.max_steps) {
    raise("RuntimeError", fmt::format("step budget exceeded ({} steps)", budgets_.max_steps));
  }
  if (steps_ % kClockInterval == 0 && std::chrono::steady_clock::now() > deadline_) {
    raise("RuntimeError", fmt::format("wall-clock budget exceeded ({} s)", budgets_.max_seconds));
  }
}

void Interpreter::charge(std::size_t work) {
  steps_ += static_cast<std::int64_t>(work / kWorkPerStep);
  tick();
}

void Interpreter::allocate(std::size_t cells) {
  cells_ += cells;
  if (cells_ > budgets_.max_memory_cells) {
    raise("RuntimeError", fmt::format("memory budget exceeded ({} cells allocated)", budgets_.max_memory_cells));
  }
}

void Interpreter::check_collection(std::size_t size, std::string_view what) {
  if (size > budgets_.max_collection) {
    raise("RuntimeError", fmt::format("collection size budget exceeded: a {} of {} items (limit {})", what, size,
                                      budgets_.max_collection));
  }
  allocate(size);
  charge(size);
}

// One more item: the collection limit on the new size, one cell of memory.
void Interpreter::grow(std::size_t new_size, std::string_view what) {
  if (new_size > budgets_.max_collection) {
    raise("RuntimeError", fmt::format("collection size budget exceeded: a {} of {} items (limit {})", what, new_size,
                                      budgets_.max_collection));
  }
  allocate(1);
}

Value Interpreter::make_list(std::vector<Value> items) {
  check_collection(items.size(), "list");
  ListObject* l = heap_.make<ListObject>();
  l->items = std::move(items);
  return l;
}

Value Interpreter::make_tuple(std::vector<Value> items) {
  check_collection(items.size(), "tuple");
  TupleObject* t = heap_.make<TupleObject>();
  t->items = std::move(items);
  return t;
}

Value Interpreter::make_string(std::string text) {
  if (text.size() > budgets_.max_string) {
    raise("RuntimeError", fmt::format("string length budget exceeded: a string of {} characters (limit {})",
                                      text.size(), budgets_.max_string));
  }
  allocate(text.size() / 16 + 1);
  charge(text.size() / 16);
  return make_str(std::move(text));
}

BuiltinObject* Interpreter::make_builtin(std::string name, Signature signature,
                                         std::function<Value(Interpreter&, CallArgs&)> fn) {
  BuiltinObject* b = heap_.make<BuiltinObject>();
  b->name = std::move(name);
  b->signature = std::move(signature);
  b->call = std::move(fn);
  return b;
}

HandleObject* Interpreter::make_handle(std::string type_name, std::string repr_text) {
  HandleObject* h = heap_.make<HandleObject>();
  h->type_name = std::move(type_name);
  h->repr = std::move(repr_text);
  return h;
}

void Interpreter::write_output(std::string_view text) {
  if (output_.size() + text.size() > budgets_.max_output) {
    raise("RuntimeError", fmt::format("output budget exceeded ({} characters printed)", budgets_.max_output));
  }
  output_ += text;
}

std::string Interpreter::to_str(const Value& v) {
  try {
    return str(v, budgets_.max_string);
  } catch (const ValueLimit& limit) {
    if (limit.kind == ValueLimit::Kind::Depth)
      raise("RuntimeError", "recursion depth budget exceeded while converting a value to a string");
    raise("RuntimeError",
          fmt::format("string length budget exceeded: a string of more than {} characters", budgets_.max_string));
  }
}

// --- statements ---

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
    check_collection(text.size(), "str");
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

// --- expressions ---

Value Interpreter::eval(const Expr& e) {
  switch (e.kind) {
    case ExprKind::Name:
      return eval_name(e);
    case ExprKind::Int:
      return e.int_value;
    case ExprKind::Float:
      return e.float_value;
    case ExprKind::Bool:
      return e.int_value != 0;
    case ExprKind::None:
      return NoneType{};
    case ExprKind::Str:
      return make_string(e.text);
    case ExprKind::FString:
      return eval_fstring(e);
    case ExprKind::List:
    case ExprKind::Tuple: {
      std::vector<Value> items;
      items.reserve(e.items.size());
      for (const auto& item : e.items) items.push_back(eval(*item));
      return e.kind == ExprKind::List ? make_list(std::move(items)) : make_tuple(std::move(items));
    }
    case ExprKind::Dict: {
      DictObject* d = heap_.make<DictObject>();
      for (std::size_t i = 0; i + 1 < e.items.size(); i += 2) {
        const Value key = eval(*e.items[i]);
        const Value value = eval(*e.items[i + 1]);
        store_subscript(d, key, value);
      }
      return d;
    }
    case ExprKind::Unary: {
      const Value v = eval(*e.items[0]);
      frames_.back().line = e.line;
      return unary(e.text, v);
    }
    case ExprKind::Binary: {
      const Value a = eval(*e.items[0]);
      const Value b = eval(*e.items[1]);
      frames_.back().line = e.line;
      return binary(e.text, a, b);
    }
    case ExprKind::BoolOp: {
      Value a = eval(*e.items[0]);
      if (e.text == "and" ? !truthy(a) : truthy(a)) return a;
      return eval(*e.items[1]);
    }
    case ExprKind::Compare:
      return eval_compare(e);
    case ExprKind::Call:
      return eval_call(e);
    case ExprKind::Attribute:
      return eval_attribute(e);
    case ExprKind::Subscript: {
      const Value container = eval(*e.items[0]);
      if (e.items[1]->kind == ExprKind::Slice) return slice(container, *e.items[1]);
      const Value index = eval(*e.items[1]);
      frames_.back().line = e.line;
      return subscript(container, index);
    }
    case ExprKind::Slice:
      raise("SyntaxError", "invalid syntax");
    case ExprKind::IfExp:
      return truthy(eval(*e.items[1])) ? eval(*e.items[0]) : eval(*e.items[2]);
  }
  return NoneType{};
}

std::vector<std::string> Interpreter::visible_names() const {
  std::vector<std::string> names;
  const Frame& f = frames_.back();
  if (f.locals != nullptr) {
    for (const auto& [name, value] : *f.locals) names.push_back(name);
  }
  for (const auto& [name, value] : globals_) names.push_back(name);
  for (const auto& [name, value] : builtins_) names.push_back(name);
  std::sort(names.begin(), names.end());
  return names;
}

Value Interpreter::eval_name(const Expr& e) {
  const Frame& f = frames_.back();
  if (f.local_names != nullptr && f.local_names->count(e.text) != 0) {
    const auto it = f.locals->find(e.text);
    if (it != f.locals->end()) return it->second;
    frames_.back().line = e.line;
    raise("UnboundLocalError",
          fmt::format("cannot access local variable '{}' where it is not associated with a value", e.text));
  }
  if (const auto it = globals_.find(e.text); it != globals_.end()) return it->second;
  if (const auto it = builtins_.find(e.text); it != builtins_.end()) return it->second;
  frames_.back().line = e.line;
  const std::vector<std::string> names = visible_names();
  const std::vector<std::string_view> views(names.begin(), names.end());
  const std::string close = pddl::closest_name(e.text, views);
  raise("NameError", close.empty() ? fmt::format("name '{}' is not defined", e.text)
                                   : fmt::format("name '{}' is not defined. Did you mean: '{}'?", e.text, close));
}

Value Interpreter::eval_fstring(const Expr& e) {
  std::string out;
  for (const auto& part : e.items) {
    if (part->kind == ExprKind::Str) {
      out += part->text;
    } else {
      out += to_str(eval(*part));
    }
    if (out.size() > budgets_.max_string) break;
  }
  return make_string(std::move(out));
}

Value Interpreter::eval_attribute(const Expr& e) {
  const Value target = eval(*e.items[0]);
  frames_.back().line = e.line;
  const std::string& name = e.text;
  if (const auto* h = std::get_if<HandleObject*>(&target)) {
    const auto it = (*h)->attributes.find(name);
    if (it != (*h)->attributes.end()) return it->second;
    if ((*h)->type_name == "module") {
      std::vector<std::string_view> names;
      for (const auto& [n, v] : (*h)->attributes) names.push_back(n);
      std::sort(names.begin(), names.end());
      const std::string close = pddl::closest_name(name, names);
      // The module's repr is "<module 'rw'>"; its name sits between the quotes.
      const std::string module = (*h)->repr.substr(9, (*h)->repr.size() - 11);
      raise("AttributeError",
            close.empty() ? fmt::format("module '{}' has no attribute '{}'", module, name)
                          : fmt::format("module '{}' has no attribute '{}'. Did you mean: '{}'?", module, name, close));
    }
  }
  if (std::holds_alternative<ListObject*>(target) && (name == "append" || name == "copy")) {
    MethodObject* m = heap_.make<MethodObject>();
    m->self = target;
    m->name = name;
    return m;
  }
  raise("AttributeError", fmt::format("'{}' object has no attribute '{}'", type_name(target), name));
}

Value Interpreter::eval_call(const Expr& e) {
  const Value callee = eval(*e.items[0]);
  CallArgs args;
  args.line = e.line;
  for (std::size_t i = 1; i < e.items.size(); ++i) args.positional.push_back(eval(*e.items[i]));
  for (const auto& k : e.keywords) args.keywords.emplace_back(k.name, eval(*k.value));
  frames_.back().line = e.line;
  tick();
  std::vector<std::string> keyword_names;
  for (const auto& [k, v] : args.keywords) keyword_names.push_back(k);
  if (auto* f = std::get_if<FunctionObject*>(&callee)) {
    Signature sig;
    sig.params = (*f)->def->params;
    if (auto msg = arity_error((*f)->def->text, sig, args.positional.size(), keyword_names)) raise("TypeError", *msg);
    return call_function(*f, args);
  }
  if (auto* b = std::get_if<BuiltinObject*>(&callee)) {
    if (auto msg = arity_error((*b)->name, (*b)->signature, args.positional.size(), keyword_names)) {
      raise("TypeError", *msg);
    }
    return (*b)->call(*this, args);
  }
  if (auto* m = std::get_if<MethodObject*>(&callee)) return call_method(*m, args);
  raise("TypeError", fmt::format("'{}' object is not callable", type_name(callee)));
}

const std::unordered_set<std::string>& Interpreter::locals_of(const Stmt& def) {
  auto it = local_names_.find(&def);
  if (it != local_names_.end()) return it->second;
  std::unordered_set<std::string> names(def.params.begin(), def.params.end());
  collect_locals(def.body, names);
  return local_names_.emplace(&def, std::move(names)).first->second;
}

Value Interpreter::call_function(FunctionObject* f, CallArgs& args) {
  const Stmt& def = *f->def;
  // frames_[0] is the module; the budget counts the program's own nested calls.
  if (static_cast<int>(frames_.size()) > budgets_.max_depth) {
    raise("RuntimeError", fmt::format("recursion depth budget exceeded ({} nested calls)", budgets_.max_depth));
  }
  std::unordered_map<std::string, Value> locals;
  for (std::size_t i = 0; i < args.positional.size(); ++i) locals[def.params[i]] = args.positional[i];
  for (auto& [k, v] : args.keywords) locals[k] = v;
  frames_.push_back(Frame{def.text, def.line, &locals, &locals_of(def)});
  return_value_ = NoneType{};
  const Flow flow = exec_block(def.body);
  Value result = flow == Flow::Return ? return_value_ : Value{NoneType{}};
  frames_.pop_back();
  return result;
}

Value Interpreter::call_method(MethodObject* m, CallArgs& args) {
  ListObject* l = std::get<ListObject*>(m->self);
  if (!args.keywords.empty()) raise("TypeError", fmt::format("list.{}() takes no keyword arguments", m->name));
  if (m->name == "append") {
    if (args.positional.size() != 1) {
      raise("TypeError", fmt::format("list.append() takes exactly one argument ({} given)", args.positional.size()));
    }
    grow(l->items.size() + 1, "list");
    l->items.push_back(args.positional[0]);
    return NoneType{};
  }
  if (!args.positional.empty()) {
    raise("TypeError", fmt::format("list.copy() takes no arguments ({} given)", args.positional.size()));
  }
  return make_list(l->items);
}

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

Value Interpreter::eval_compare(const Expr& e) {
  Value left = eval(*e.items[0]);
  for (std::size_t i = 0; i < e.ops.size(); ++i) {
    const Value right = eval(*e.items[i + 1]);
    frames_.back().line = e.line;
    const std::string& op = e.ops[i];
    bool result = false;
    if (op == "==") {
      result = equals(left, right);
    } else if (op == "!=") {
      result = !equals(left, right);
    } else if (op == "in") {
      result = contains(right, left);
    } else if (op == "not in") {
      result = !contains(right, left);
    } else if (op == "is" || op == "is not") {
      const bool same =
          left.index() == right.index() &&
          (std::holds_alternative<StrRef>(left) ? std::get<StrRef>(left) == std::get<StrRef>(right) : left == right);
      result = op == "is" ? same : !same;
    } else if (op == "<") {
      result = less(left, right, op);
    } else if (op == ">") {
      result = less(right, left, op);
    } else if (op == "<=") {
      result = !less(right, left, op);
    } else {
      result = !less(left, right, op);
    }
    if (!result) return false;
    left = right;
  }
  return true;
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
      const std::size_t n = std::get<StrRef>(a)->size() + std::get<StrRef>(b)->size();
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
        const auto len = static_cast<std::int64_t>((*s)->size());
        if (len == 0) n = 0;  // '' * 10**18 is '' — without looping 10**18 times
        if (len > 0 && n > static_cast<std::int64_t>(budgets_.max_string) / len) {
          raise("RuntimeError", fmt::format("string length budget exceeded: a string of {} characters (limit {})",
                                            static_cast<double>(len) * static_cast<double>(n), budgets_.max_string));
        }
        std::string out;
        out.reserve(static_cast<std::size_t>(len * n));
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

// --- indexing ---

namespace {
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
    const auto i = normalise(as_int(index), (*s)->size());
    if (!i) raise("IndexError", "string index out of range");
    return make_str(std::string(1, (**s)[*i]));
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
    std::string out;
    for (std::size_t i : pick((*str_value)->size())) out += (**str_value)[i];
    return make_string(std::move(out));
  }
  raise("TypeError", fmt::format("'{}' object is not subscriptable", type_name(container)));
}

}  // namespace nesy::script
